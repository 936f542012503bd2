#include "tools/scenario/scenario_loader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>
#include <utility>

#include "controller/parameters.h"
#include "controller/safety_zone.h"
#include "sim/robot_model.h"
#include "tools/scenario/input_file.h"
#include "tools/scenario/sha256.h"
#include "tools/scenario/yaml_reader.h"

namespace ltsim::tools {
namespace {

using Names = std::vector<std::string>;

const Names kScenarioKeys{"name",     "description", "duration",    "seed",    "timing",
                          "robot",    "wall",        "controller",  "safety_zone",
                          "sensors",  "operator",    "disturbance", "f_switch", "expect",
                          "video",    "sweep"};
const Names kTimingKeys{"Ts", "physics_dt", "delay_samples"};
const Names kRobotKeys{"q0_deg", "scene", "model", "arm_stiffness_N_per_mm", "servo_position_gain_per_s",
                        "servo_integral_gain_per_s"};
const Names kWallKeys{"preset",        "stiffness_N_per_mm",         "damping_N_s_per_mm",
                      "crush_force_N", "elastic_stiffness_N_per_mm", "distance_mm",
                      "direction"};
const Names kControllerKeys{"type", "params", "rotational"};
const Names kSafetyZoneKeys{"limit_mm", "hyst_mm", "ctrldir", "rotation_deg", "planes"};
const Names kZonePlaneKeys{"point_mm", "normal"};
const Names kSensorKeys{"noise_N", "deadband_N", "torque_noise_Nmm", "torque_deadband_Nmm"};
const Names kOperatorKeys{"F1", "F1_scale", "hand"};
const Names kHandKeys{"preset", "stiffness_N_per_mm", "damping_N_s_per_mm", "target"};
const Names kTargetPointKeys{"t", "position_mm", "ramp"};
const Names kDisturbanceKeys{"F2", "F2_scale"};
const Names kForcePointKeys{"t", "force", "torque_Nmm", "ramp"};
const Names kSwitchPointKeys{"t", "on"};
const Names kBoundKeys{"min", "max"};
const Names kVideoKeys{"name", "camera", "width", "height", "fps", "slowmo", "window", "variants"};
const Names kVideoVariants{"all", "first"};

std::string format_number(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

void read_name(YamlReader& r, const YAML::Node& root, Scenario* s) {
  const YamlField f = field(root, "", "name");
  if (!r.require(root, f)) return;
  const std::optional<std::string> name = r.text(f);
  if (!name) return;
  if (!is_folder_safe_name(*name)) {
    r.error(f.node, f.path,
            "'" + *name + "' is not a folder-safe name: use letters, digits and _ . = - only");
  } else if (name->size() > kMaxNameLength) {
    r.error(f.node, f.path,
            "'" + *name + "' is longer than " + std::to_string(kMaxNameLength) +
                " characters, the most that its staging folder .NAME.tmp-PID-N leaves of NAME_MAX (" +
                std::to_string(NAME_MAX) + ")");
  } else {
    s->name = *name;
  }
  const SourcePosition position = position_of(f.node);
  s->name_line = position.line;
  s->name_column = position.column;
}

void read_timing(YamlReader& r, const YAML::Node& node, sim::SampleTiming* timing) {
  if (!r.mapping(node, "timing", &kTimingKeys)) return;
  const YamlField Ts = field(node, "timing", "Ts");
  const YamlField physics_dt = field(node, "timing", "physics_dt");
  const std::optional<double> Ts_s = r.within(Ts, kMinTs_s, kMaxTs_s);
  const std::optional<double> physics_dt_s = r.within(physics_dt, kMinPhysicsDt_s, kMaxTs_s);
  const bool Ts_ok = !Ts.present() || Ts_s;
  const bool physics_dt_ok = !physics_dt.present() || physics_dt_s;
  if (Ts_ok && physics_dt_ok) {
    const double sample_s = Ts_s.value_or(timing->Ts_s);
    const double step_s = physics_dt_s.value_or(timing->physics_dt_s);
    const double steps = std::round(sample_s / step_s);
    if (steps < 1.0 || std::abs(steps * step_s - sample_s) > 1e-9 * sample_s) {
      // Point at whichever of the two the file gives, preferring physics_dt.
      const std::string ratio = "Ts / physics_dt = " + format_number(sample_s) + " / " +
                                format_number(step_s) + " is not a whole number";
      if (physics_dt.present()) {
        r.error(physics_dt.node, physics_dt.path, "must divide timing.Ts: " + ratio);
      } else {
        r.error(Ts.node, Ts.path, "must be a whole multiple of timing.physics_dt: " + ratio);
      }
    } else {
      timing->Ts_s = sample_s;
      timing->physics_dt_s = step_s;
    }
  }
  if (const auto delay = r.integer_within(field(node, "timing", "delay_samples"), 0, kMaxDelaySamples)) {
    timing->delay_samples = static_cast<int>(*delay);
  }
}

void read_duration(YamlReader& r, const YAML::Node& root, Scenario* s) {
  const YamlField f = field(root, "", "duration");
  if (!r.require(root, f)) return;
  const std::optional<double> duration_s = r.above(f, 0.0);
  if (!duration_s) return;
  if (*duration_s > kMaxDuration_s) {
    r.error(f.node, f.path, "must be <= " + format_number(kMaxDuration_s) + " (got " + f.node.Scalar() + ")");
    return;
  }
  if (*duration_s < s->timing.Ts_s) {
    r.error(f.node, f.path,
            "must be at least one control sample, timing.Ts = " + format_number(s->timing.Ts_s) +
                " (got " + f.node.Scalar() + ")");
    return;
  }
  s->duration_s = *duration_s;
}

void read_robot(YamlReader& r, const YAML::Node& node, RobotConfig* robot) {
  if (!r.mapping(node, "robot", &kRobotKeys)) return;
  if (const auto q0 = r.numbers(field(node, "robot", "q0_deg"), robot->q0_deg.size())) {
    std::copy(q0->begin(), q0->end(), robot->q0_deg.begin());
  }
  if (const auto model = r.choice(field(node, "robot", "model"), "robot model", robot_model_names())) {
    robot->model = robot_models()[*model].model;
  }
  const YamlField stiffness = field(node, "robot", "arm_stiffness_N_per_mm");
  if (const auto k = r.above(stiffness, 0.0)) {
    if (*k > kMaxArmStiffness_N_per_mm) {
      r.error(stiffness.node, stiffness.path,
              "must be at most " + format_number(kMaxArmStiffness_N_per_mm) +
                  " (a stiffer arm's elastic modes are faster than the physics step resolves; got " +
                  stiffness.node.Scalar() + ")");
    } else {
      robot->arm_stiffness_N_per_mm = *k;
    }
  }
  // 0 turns a loop off; above the bound a loop is no longer slower than the motor's 1 ms velocity
  // loop, which the servo model takes as instantaneous.
  const std::string servo_range = "must be within [0, " + format_number(kMaxServoGain_per_s) + "] per second";
  const auto servo_gain = [&](const char* key, double* gain) {
    const auto in_range = [](double g) { return g >= 0.0 && g <= kMaxServoGain_per_s; };
    if (const auto g = r.number(field(node, "robot", key), in_range, servo_range)) *gain = *g;
  };
  servo_gain("servo_position_gain_per_s", &robot->servo.position_gain_per_s);
  servo_gain("servo_integral_gain_per_s", &robot->servo.integral_gain_per_s);
  const YamlField scene = field(node, "robot", "scene");
  if (const auto path = r.text(scene)) {
    std::filesystem::path resolved(*path);
    if (resolved.is_relative()) {
      resolved = std::filesystem::path(r.file()).parent_path() / resolved;
    }
    resolved = resolved.lexically_normal();
    std::error_code ignored;
    if (!std::filesystem::is_regular_file(resolved, ignored)) {
      r.error(scene.node, scene.path, "no such file: " + resolved.string());
    } else {
      robot->scene_path = resolved.string();
    }
  }
}

void read_wall(YamlReader& r, const YAML::Node& node, std::optional<WallConfig>* out) {
  if (!r.mapping(node, "wall", &kWallKeys)) return;
  WallConfig wall;
  const YamlField preset = field(node, "wall", "preset");
  const YamlField stiffness = field(node, "wall", "stiffness_N_per_mm");
  if (preset.present() && stiffness.present()) {
    r.error(stiffness.node, stiffness.path,
            "give either wall.preset or wall.stiffness_N_per_mm, not both");
  } else if (!preset.present() && !stiffness.present()) {
    r.error(node, stiffness.path, "missing required key 'stiffness_N_per_mm' (or 'preset')");
  }
  std::optional<std::size_t> preset_index;
  if (preset.present()) {
    preset_index = r.choice(preset, "wall preset", sim::wall_preset_names());
    if (preset_index) wall.preset = sim::wall_presets()[*preset_index].preset;
  }
  wall.stiffness_N_per_mm = r.above(stiffness, 0.0);
  wall.damping_N_s_per_mm = r.at_least(field(node, "wall", "damping_N_s_per_mm"), 0.0);
  if (!wall.preset && !wall.damping_N_s_per_mm) {
    wall.damping_N_s_per_mm = 0.0;
  }
  using Override = std::optional<double> WallConfig::*;
  const std::pair<const char*, Override> styrofoam_keys[] = {
      {"crush_force_N", &WallConfig::crush_force_N},
      {"elastic_stiffness_N_per_mm", &WallConfig::elastic_stiffness_N_per_mm}};
  for (const auto& [key, member] : styrofoam_keys) {
    const YamlField styrofoam = field(node, "wall", key);
    // A misspelt preset is reported on its own; it says nothing about these keys.
    const bool preset_misspelt = preset.present() && !preset_index;
    if (styrofoam.present() && !preset_misspelt && wall.preset != sim::WallPreset::kStyrofoam) {
      r.error(styrofoam.node, styrofoam.path, "only with wall.preset: styrofoam");
    } else {
      wall.*member = r.above(styrofoam, 0.0);
    }
  }
  const YamlField distance = field(node, "wall", "distance_mm");
  if (r.require(node, distance)) {
    if (const auto distance_mm = r.at_least(distance, 0.0)) wall.distance_mm = *distance_mm;
  }
  const YamlField direction = field(node, "wall", "direction");
  if (const auto direction_tcp = r.vector3(direction)) {
    if (direction_tcp->norm() == 0.0) {
      r.error(direction.node, direction.path, "must not be the zero vector");
    } else {
      wall.direction_tcp = direction_tcp->normalized();
    }
  }
  *out = wall;
}

// The controller's own defaults, overridden by `params` (the mapping at `path`, maybe absent),
// with its sample time taken from timing.Ts.
template <class Params>
Params read_controller_params(YamlReader& r, const YAML::Node& controller_node,
                              const YAML::Node& params, double Ts_s, const std::string& path = "controller.params") {
  Params result;
  result.Ts = Ts_s;
  const Names names = controller::parameter_names<Params>();
  if (params.IsDefined() && r.mapping(params, path, &names)) {
    for (const auto& entry : params) {
      if (!entry.first.IsScalar()) continue;
      const std::string& name = entry.first.Scalar();
      const std::string key_path = join_key_path(path, name);
      if (name == "Ts") {
        r.error(entry.first, key_path, "the controller runs at timing.Ts; set it there");
      } else if (std::find(names.begin(), names.end(), name) != names.end()) {
        if (const auto value = r.number(entry.second, key_path)) {
          controller::set_parameter(result, name, *value);
        }
      }
    }
  }
  // validate() returns "<name>: <message>", or "" when every value is usable.
  if (const std::string problem = result.validate(); !problem.empty()) {
    const std::size_t colon = problem.find(": ");
    const std::string name = problem.substr(0, colon);
    if (colon != std::string::npos &&
        std::find(names.begin(), names.end(), name) != names.end()) {
      const bool given = params.IsMap() && params[name].IsDefined();
      r.error(given ? params[name] : params.IsDefined() ? params : controller_node,
              join_key_path(path, name), problem.substr(colon + 2));
    } else {
      r.error(params.IsDefined() ? params : controller_node, path, problem);
    }
  }
  return result;
}

// controller.rotational: a mapping of RotationalFmodParams (empty: the defaults). The rigid model
// holds the start orientation and its wall is a spring along one normal, with no geometry a
// twist could meet: rotation there would be a command without an effect, so it is refused.
void read_rotational(YamlReader& r, const YAML::Node& node, double Ts_s, RobotModel model, ControllerConfig* out) {
  const YamlField rotational = field(node, "controller", "rotational");
  if (!rotational.present()) return;
  if (model == RobotModel::kRigid) {
    r.error(rotational.node, rotational.path,
            "needs robot.model: mujoco; the rigid model holds the start orientation (thesis Fig 4.6) and its "
            "spring wall has no geometry a twist could meet");
    return;
  }
  if (!rotational.node.IsMap()) {
    r.error(rotational.node, rotational.path,
            "expected a mapping of rotational parameters ({} for the defaults), e.g. {damping_Nmm_s_per_rad: 1000}");
    return;
  }
  out->rotational =
      read_controller_params<controller::RotationalFmodParams>(r, node, rotational.node, Ts_s, rotational.path);
}

void read_controller(YamlReader& r, const YAML::Node& node, double Ts_s, RobotModel model, ControllerConfig* out) {
  if (!r.mapping(node, "controller", &kControllerKeys)) return;
  read_rotational(r, node, Ts_s, model, out);
  ControllerType type = ControllerType::kFmod;
  const YamlField type_field = field(node, "controller", "type");
  if (type_field.present()) {
    const auto index = r.choice(type_field, "controller type", controller_type_names());
    // The parameter names depend on the type: without one, they cannot be checked.
    if (!index) return;
    type = controller_types()[*index].type;
  }
  const YAML::Node params = node["params"];
  switch (type) {
    case ControllerType::kFmod:
      out->params = read_controller_params<controller::FmodParams>(r, node, params, Ts_s);
      break;
    case ControllerType::kImpedance:
      out->params = read_controller_params<controller::ImpedanceParams>(r, node, params, Ts_s);
      break;
    case ControllerType::kBorderImpedance:
      out->params =
          read_controller_params<controller::BorderImpedanceParams>(r, node, params, Ts_s);
      break;
    case ControllerType::kContactFrameFmod:
      out->params = read_controller_params<controller::ContactFrameFmodParams>(r, node, params, Ts_s);
      break;
  }
}

// Normals are normalised here; the controller checks the rest (controller::zone_plane_error).
void read_zone_planes(YamlReader& r, const YamlField& f, double hyst_mm, std::vector<controller::ZonePlane>* planes) {
  if (!f.node.IsSequence() || f.node.size() == 0) {
    r.error(f.node, f.path, "expected a non-empty list of planes, e.g. [{point_mm: [0, 0, 50], normal: [0, 0, 1]}]");
    return;
  }
  if (f.node.size() > controller::kMaxZonePlanes) {
    r.error(f.node, f.path,
            "at most " + std::to_string(controller::kMaxZonePlanes) + " planes (got " +
                std::to_string(f.node.size()) + ")");
    return;
  }
  for (std::size_t i = 0; i < f.node.size(); ++i) {
    const YAML::Node plane_node = f.node[i];
    const std::string plane_path = indexed(f.path, i);
    if (!r.mapping(plane_node, plane_path, &kZonePlaneKeys)) continue;
    const YamlField point_field = field(plane_node, plane_path, "point_mm");
    const YamlField normal_field = field(plane_node, plane_path, "normal");
    // & rather than &&: both missing keys are reported.
    const bool given = r.require(plane_node, point_field) & r.require(plane_node, normal_field);
    const std::optional<Eigen::Vector3d> point_mm = given ? r.vector3(point_field) : std::nullopt;
    const std::optional<Eigen::Vector3d> normal = given ? r.vector3(normal_field) : std::nullopt;
    if (!point_mm || !normal) continue;
    if (!(normal->norm() > 0.0)) {
      r.error(normal_field.node, normal_field.path, "must not be zero: it gives the plane's orientation");
      continue;
    }
    const controller::ZonePlane plane{*point_mm, *normal / normal->norm()};
    if (const std::string problem = controller::zone_plane_error(plane, hyst_mm); !problem.empty()) {
      r.error(plane_node, plane_path, problem);
      continue;
    }
    planes->push_back(plane);
  }
}

void read_safety_zone(YamlReader& r, const YAML::Node& node, SafetyZoneConfig* zone) {
  if (!r.mapping(node, "safety_zone", &kSafetyZoneKeys)) return;
  const YamlField planes = field(node, "safety_zone", "planes");
  // The planes replace the cube: its size and rotation would be silently unused.
  for (const char* cube_key : {"limit_mm", "rotation_deg"}) {
    const YamlField cube_field = field(node, "safety_zone", cube_key);
    if (planes.present() && cube_field.present()) {
      r.error(cube_field.node, cube_field.path, "does not apply with safety_zone.planes, which replace the cube");
    }
  }
  if (const auto limit = r.above(field(node, "safety_zone", "limit_mm"), 0.0)) {
    zone->limit_mm = *limit;
  }
  const double limit_mm = planes.present() ? std::numeric_limits<double>::infinity() : zone->limit_mm;
  if (const auto hyst = r.number(
          field(node, "safety_zone", "hyst_mm"), [limit_mm](double v) { return v >= 0.0 && v < limit_mm; },
          planes.present() ? "must be >= 0"
                           : "must be >= 0 and < safety_zone.limit_mm (" + format_number(limit_mm) + ")")) {
    zone->hyst_mm = *hyst;
  }
  if (planes.present()) read_zone_planes(r, planes, zone->hyst_mm, &zone->planes);
  const YamlField ctrldir = field(node, "safety_zone", "ctrldir");
  if (const auto directions = r.vector3(ctrldir)) {
    bool flags = true;
    for (int i = 0; i < 3; ++i) {
      zone->ctrldir[i] = (*directions)[i] == 1.0;
      if ((*directions)[i] != 0.0 && (*directions)[i] != 1.0) {
        r.error(ctrldir.node[i], indexed(ctrldir.path, i),
                "must be 0 or 1 (got " + ctrldir.node[i].Scalar() + ")");
        flags = false;
      }
    }
    if (flags && directions->sum() == 0.0) {
      r.error(ctrldir.node, ctrldir.path, "at least one direction must be controlled (1)");
    }
  }
  if (const auto rotation = r.vector3(field(node, "safety_zone", "rotation_deg"))) {
    zone->rotation_deg = *rotation;
  }
}

void read_sensors(YamlReader& r, const YAML::Node& node, sim::ForceSensorSettings* sensors) {
  if (!r.mapping(node, "sensors", &kSensorKeys)) return;
  if (const auto noise = r.at_least(field(node, "sensors", "noise_N"), 0.0)) {
    sensors->noise_N = *noise;
  }
  if (const auto deadband = r.at_least(field(node, "sensors", "deadband_N"), 0.0)) {
    sensors->deadband_N = *deadband;
  }
  if (const auto noise = r.at_least(field(node, "sensors", "torque_noise_Nmm"), 0.0)) {
    sensors->torque_noise_Nmm = *noise;
  }
  if (const auto deadband = r.at_least(field(node, "sensors", "torque_deadband_Nmm"), 0.0)) {
    sensors->torque_deadband_Nmm = *deadband;
  }
}

// A list of points {t: ..., <value keys>}, times in [0, duration] and non-decreasing.
// read_value(point_node, point_path, &point) reads the keys other than t.
template <class Point, class ReadValue>
std::vector<Point> read_profile(YamlReader& r, const YamlField& f, const Names& keys,
                                std::optional<double> duration_s, ReadValue read_value) {
  std::vector<Point> points;
  if (!f.node.IsSequence()) {
    r.error(f.node, f.path, "expected a list of points, e.g. [{t: 0.5, ...}]");
    return points;
  }
  std::optional<double> previous_t_s;
  for (std::size_t i = 0; i < f.node.size(); ++i) {
    const YAML::Node point_node = f.node[i];
    const std::string point_path = indexed(f.path, i);
    if (!r.mapping(point_node, point_path, &keys)) continue;
    Point point;
    const YamlField t = field(point_node, point_path, "t");
    if (r.require(point_node, t)) {
      const double end_s = duration_s.value_or(std::numeric_limits<double>::infinity());
      const std::optional<double> t_s = r.number(
          t, [end_s](double v) { return v >= 0.0 && v <= end_s; },
          duration_s ? "must be in [0, duration] = [0, " + format_number(*duration_s) + "]"
                     : std::string("must be >= 0"));
      if (t_s && previous_t_s && *t_s < *previous_t_s) {
        r.error(t.node, t.path,
                "must not be before the previous point's t (" + format_number(*previous_t_s) +
                    "): times are non-decreasing");
      } else if (t_s) {
        point.t_s = *t_s;
        previous_t_s = t_s;
      }
    }
    read_value(point_node, point_path, &point);
    points.push_back(point);
  }
  return points;
}

// Points {t, <value_key>: [x, y, z], ramp}: hand target points.
template <class Point>
std::vector<Point> read_vector_profile(YamlReader& r, const YamlField& f, const Names& keys, const char* value_key,
                                       Eigen::Vector3d Point::*value, std::optional<double> duration_s) {
  return read_profile<Point>(
      r, f, keys, duration_s,
      [&r, value_key, value](const YAML::Node& node, const std::string& path, Point* point) {
        const YamlField vector = field(node, path, value_key);
        if (r.require(node, vector)) {
          if (const auto v = r.vector3(vector)) point->*value = *v;
        }
        point->ramp = r.boolean(field(node, path, "ramp")).value_or(false);
      });
}

// Force points {t, force, torque_Nmm, ramp}: a point needs its force, or its torque with
// controller.rotational (then a missing force is zero); a torque without rotation is refused.
ForceProfile read_force_profile(YamlReader& r, const YamlField& f, std::optional<double> duration_s, bool rotational) {
  return read_profile<ForcePoint>(
      r, f, kForcePointKeys, duration_s,
      [&r, rotational](const YAML::Node& node, const std::string& path, ForcePoint* point) {
        const YamlField force = field(node, path, "force");
        const YamlField torque = field(node, path, "torque_Nmm");
        if (torque.present() && !rotational) {
          r.error(torque.node, torque.path, "needs controller.rotational: without it the orientation is held");
        } else if (torque.present()) {
          if (const auto v = r.vector3(torque)) point->torque_Nmm = *v;
        }
        // A torque alone leaves the point's force zero.
        if ((force.present() || !torque.present()) && r.require(node, force)) {
          if (const auto v = r.vector3(force)) point->force_N = *v;
        }
        point->ramp = r.boolean(field(node, path, "ramp")).value_or(false);
      });
}

// operator: {F1: [...], F1_scale: s} and disturbance: {F2: [...], F2_scale: s}.
void read_scaled_profile(YamlReader& r, const YAML::Node& node, const std::string& section,
                         const Names& keys, std::optional<double> duration_s, bool rotational,
                         ScaledForceProfile* out) {
  if (!r.mapping(node, section, &keys)) return;
  const YamlField profile = field(node, section, keys[0]);
  if (profile.present()) out->points = read_force_profile(r, profile, duration_s, rotational);
  if (const auto scale = r.any_number(field(node, section, keys[1]))) out->scale = *scale;
}

// operator.hand: {preset | stiffness_N_per_mm and damping_N_s_per_mm, target: [...]}, instead of
// operator.F1 (and its F1_scale).
void read_hand(YamlReader& r, const YAML::Node& operator_node, std::optional<double> duration_s,
               std::optional<HandConfig>* out) {
  // operator[] of a scalar throws: only a mapping can hold a hand (read_operator reports the rest).
  if (!operator_node.IsMap()) return;
  const YamlField hand = field(operator_node, "operator", "hand");
  if (!hand.present()) return;
  for (const char* key : {"F1", "F1_scale"}) {
    const YamlField force = field(operator_node, "operator", key);
    if (force.present()) {
      r.error(force.node, force.path, "give either operator.F1 (with F1_scale) or operator.hand, not both");
    }
  }
  if (!r.mapping(hand.node, hand.path, &kHandKeys)) return;
  HandConfig config;
  const YamlField preset = field(hand.node, hand.path, "preset");
  if (preset.present()) {
    if (const auto index = r.choice(preset, "hand preset", sim::hand_preset_names())) {
      config.preset = sim::hand_presets()[*index].preset;
      config.impedance = sim::hand_presets()[*index].impedance;
    }
  }
  using Value = double sim::HandImpedance::*;
  const std::pair<const char*, Value> values[] = {
      {"stiffness_N_per_mm", &sim::HandImpedance::stiffness_N_per_mm},
      {"damping_N_s_per_mm", &sim::HandImpedance::damping_N_s_per_mm}};
  for (const auto& [key, member] : values) {
    const YamlField value = field(hand.node, hand.path, key);
    if (!preset.present() && !value.present()) {
      r.error(hand.node, value.path, std::string("missing required key '") + key + "' (or 'preset')");
      continue;
    }
    if (const auto number = r.any_number(value)) {
      sim::HandImpedance checked = config.impedance;
      checked.*member = *number;
      // validate() names the key: "<key> must be ...".
      const std::string problem = checked.validate();
      if (problem.rfind(key, 0) == 0) {
        r.error(value.node, value.path, problem.substr(std::string(key).size() + 1) + " (got " + value.node.Scalar() + ")");
      } else {
        config.impedance.*member = *number;
      }
    }
  }
  const YamlField target = field(hand.node, hand.path, "target");
  if (r.require(hand.node, target)) {
    config.target = read_vector_profile(r, target, kTargetPointKeys, "position_mm", &HandTargetPoint::position_mm,
                                        duration_s);
  }
  *out = std::move(config);
}

void read_f_switch(YamlReader& r, const YamlField& f, std::optional<double> duration_s,
                   SwitchProfile* out) {
  *out = read_profile<SwitchPoint>(
      r, f, kSwitchPointKeys, duration_s,
      [&r](const YAML::Node& node, const std::string& path, SwitchPoint* point) {
        const YamlField on = field(node, path, "on");
        if (r.require(node, on)) point->on = r.boolean(on).value_or(false);
      });
}

void read_expect(YamlReader& r, const YAML::Node& node, bool rotational, std::vector<ExpectBound>* out) {
  const Names figures = run_figure_names(true);
  const Names rotational_figures = rotational_summary_figure_names();
  if (!r.mapping(node, "expect", &figures)) return;
  for (const auto& entry : node) {
    if (!entry.first.IsScalar()) continue;
    const std::string& figure = entry.first.Scalar();
    if (std::find(figures.begin(), figures.end(), figure) == figures.end()) continue;
    const std::string path = join_key_path("expect", figure);
    if (!rotational && std::find(rotational_figures.begin(), rotational_figures.end(), figure) != rotational_figures.end()) {
      r.error(entry.first, path, "is a rotational figure: it needs controller.rotational");
      continue;
    }
    if (!r.mapping(entry.second, path, &kBoundKeys)) continue;
    const YamlField min = field(entry.second, path, "min");
    const YamlField max = field(entry.second, path, "max");
    const ExpectBound bound{figure, r.any_number(min), r.any_number(max)};
    if (!min.present() && !max.present()) {
      r.error(entry.second, path, "give min, max or both");
    } else if (bound.min && bound.max && *bound.min > *bound.max) {
      r.error(max.node, max.path, "must be >= min (" + format_number(*bound.min) + ")");
    }
    out->push_back(bound);
  }
}

bool is_key_path(const std::string& path) {
  if (path.empty() || path.front() == '.' || path.back() == '.') return false;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const char c = path[i];
    const bool key_char = std::isalnum(static_cast<unsigned char>(c)) || c == '_';
    if (!key_char && !(c == '.' && path[i - 1] != '.')) return false;
  }
  return true;
}

// Sweep values go into variant folder names as written.
bool is_sweep_value(const std::string& value) {
  return !value.empty() && std::all_of(value.begin(), value.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-';
  });
}

void read_sweep(YamlReader& r, const YAML::Node& node, std::vector<SweepAxis>* out) {
  if (!r.mapping(node, "sweep", nullptr)) return;
  for (const auto& entry : node) {
    if (!entry.first.IsScalar()) continue;
    const std::string& key_path = entry.first.Scalar();
    const std::string path = join_key_path("sweep", key_path);
    if (!is_key_path(key_path)) {
      r.error(entry.first, path, "expected a key path such as wall.stiffness_N_per_mm");
      continue;
    }
    if (key_path == "name" || key_path == "sweep" || key_path.rfind("sweep.", 0) == 0) {
      r.error(entry.first, path, "'" + key_path + "' cannot be swept");
      continue;
    }
    if (!entry.second.IsSequence() || entry.second.size() == 0) {
      r.error(entry.second, path, "expected a non-empty list of values, e.g. [10, 100, 500]");
      continue;
    }
    SweepAxis axis{key_path, {}};
    bool ok = true;
    for (std::size_t i = 0; i < entry.second.size(); ++i) {
      const YAML::Node value = entry.second[i];
      const std::string value_path = indexed(path, i);
      if (!value.IsScalar() || !is_sweep_value(value.Scalar())) {
        r.error(value, value_path,
                "expected a number or a word of letters, digits and _ . - (it becomes part of "
                "the variant's folder name)");
        ok = false;
      } else if (std::find(axis.values.begin(), axis.values.end(), value.Scalar()) !=
                 axis.values.end()) {
        r.error(value, value_path, "duplicate value '" + value.Scalar() + "'");
        ok = false;
      } else {
        axis.values.push_back(value.Scalar());
      }
    }
    if (ok) out->push_back(std::move(axis));
  }
}

// An even side within bounds: H.264 (yuv420p) needs even frame sizes.
std::optional<int> read_video_side(YamlReader& r, const YamlField& f, int min) {
  const std::optional<long long> side = r.integer_within(f, min, kMaxVideoSide);
  if (!side) return std::nullopt;
  if (*side % 2 != 0) {
    r.error(f.node, f.path, "must be even: H.264 video (yuv420p) needs an even width and height (got " +
                                f.node.Scalar() + ")");
    return std::nullopt;
  }
  return static_cast<int>(*side);
}

void read_video_window(YamlReader& r, const YamlField& f, double duration_s, VideoSpec* spec) {
  if (f.node.IsScalar() && f.node.Scalar() == "impact") {
    spec->window = TimeWindow{true, {0.0, 0.0}};
    return;
  }
  if (!f.node.IsSequence()) {
    r.error(f.node, f.path, "expected impact or a list [t0, t1] of two times in s");
    return;
  }
  const std::optional<std::vector<double>> window = r.numbers(f, 2);
  if (!window) return;
  const double t0_s = (*window)[0];
  const double t1_s = (*window)[1];
  // duration_s is 0 when the file's duration is invalid (reported already).
  if (!(t0_s >= 0.0 && t0_s < t1_s && (t1_s <= duration_s || duration_s == 0.0))) {
    r.error(f.node, f.path,
            "needs 0 <= t0 < t1 <= duration = " + format_number(duration_s) + " s (got [" + format_number(t0_s) +
                ", " + format_number(t1_s) + "])");
    return;
  }
  spec->window = TimeWindow{false, {t0_s, t1_s}};
}

VideoSpec video_at(const YAML::Node& node) {
  VideoSpec spec;
  const SourcePosition position = position_of(node);
  spec.line = position.line;
  spec.column = position.column;
  return spec;
}

VideoSpec read_video(YamlReader& r, const YAML::Node& node, const std::string& path, double duration_s) {
  VideoSpec spec = video_at(node);
  if (!r.mapping(node, path, &kVideoKeys)) return spec;
  const YamlField name = field(node, path, "name");
  if (const auto text = r.text(name)) {
    if (is_folder_safe_name(*text) && text->size() <= kMaxNameLength) {
      spec.name = *text;
    } else {
      r.error(name.node, name.path, "'" + *text + "' is not a file-safe name: use letters, digits and _ . = - only");
    }
  }
  if (const auto camera = r.text(field(node, path, "camera"))) spec.camera = *camera;
  if (const auto width = read_video_side(r, field(node, path, "width"), kMinVideoWidth)) spec.width = *width;
  if (const auto height = read_video_side(r, field(node, path, "height"), kMinVideoHeight)) spec.height = *height;
  const auto in_open_closed = [&r](const YamlField& f, double max) {
    return r.number(f, [max](double v) { return v > 0.0 && v <= max; }, "must be in (0, " + format_number(max) + "]");
  };
  if (const auto fps = in_open_closed(field(node, path, "fps"), kMaxVideoFps)) spec.fps = *fps;
  if (const auto slowmo = in_open_closed(field(node, path, "slowmo"), kMaxSlowmo)) spec.slowmo = *slowmo;
  const YamlField window = field(node, path, "window");
  if (window.present()) read_video_window(r, window, duration_s, &spec);
  if (const auto variants = r.choice(field(node, path, "variants"), "variants", kVideoVariants)) {
    spec.first_variant_only = *variants == 1;
  }
  return spec;
}

// video: true | false | {settings} | [{settings}, ...].
void read_videos(YamlReader& r, const YamlField& f, const Scenario& s, std::vector<VideoSpec>* out) {
  std::vector<VideoSpec> videos;
  bool on = false;
  if (f.node.IsScalar()) {
    const std::optional<bool> render = r.boolean(f);
    if (!render) return;
    on = *render;
    if (on) videos.push_back(video_at(f.node));
  } else if (f.node.IsMap()) {
    on = true;
    videos.push_back(read_video(r, f.node, f.path, s.duration_s));
  } else if (f.node.IsSequence() && f.node.size() > 0) {
    on = true;
    for (std::size_t i = 0; i < f.node.size(); ++i) {
      videos.push_back(read_video(r, f.node[i], indexed(f.path, i), s.duration_s));
      for (std::size_t j = 0; j < i; ++j) {
        if (videos[j].name == videos[i].name) {
          r.error(f.node[i], indexed(f.path, i) + ".name",
                  "'" + videos[i].name + "' is the name of video[" + std::to_string(j) +
                      "] too: each video needs its own name (its file NAME.mp4)");
        }
      }
    }
  } else {
    r.error(f.node, f.path, "expected true, false, a mapping of video settings or a list of them");
    return;
  }
  if (on && s.robot.model == RobotModel::kRigid) {
    r.error(f.node, f.path, std::string(f.node.IsScalar() ? "true" : "a video") +
                                " needs robot.model: mujoco; the rigid model has no physics scene to render");
    return;
  }
  *out = std::move(videos);
}

void read_scenario(YamlReader& r, const YAML::Node& root, Scenario* s) {
  if (!root.IsMap()) {
    r.error(root, "", root.IsNull() ? "empty file: expected a scenario mapping (name, duration, ...)"
                                    : "expected a scenario mapping (name, duration, ...)");
    return;
  }
  r.mapping(root, "", &kScenarioKeys);
  read_name(r, root, s);
  if (const auto description = r.text(field(root, "", "description"))) {
    s->description = *description;
  }
  const YAML::Node timing = root["timing"];
  if (timing.IsDefined()) read_timing(r, timing, &s->timing);
  read_duration(r, root, s);
  // Profile times are checked against the duration only when it is valid.
  const std::optional<double> duration_s =
      s->duration_s > 0.0 ? std::optional<double>(s->duration_s) : std::nullopt;
  if (const auto seed = r.integer_within(field(root, "", "seed"), 0, kMaxSeed)) {
    s->sensors.seed = static_cast<std::uint64_t>(*seed);
  }
  const YAML::Node robot = root["robot"];
  if (robot.IsDefined()) read_robot(r, robot, &s->robot);
  const YAML::Node wall = root["wall"];
  if (wall.IsDefined()) read_wall(r, wall, &s->wall);
  const YAML::Node controller = root["controller"];
  if (controller.IsDefined()) read_controller(r, controller, s->timing.Ts_s, s->robot.model, &s->controller);
  const YAML::Node safety_zone = root["safety_zone"];
  if (safety_zone.IsDefined()) read_safety_zone(r, safety_zone, &s->safety_zone);
  const YAML::Node sensors = root["sensors"];
  if (sensors.IsDefined()) read_sensors(r, sensors, &s->sensors);
  const YAML::Node operator_node = root["operator"];
  if (operator_node.IsDefined()) {
    read_scaled_profile(r, operator_node, "operator", kOperatorKeys, duration_s, s->controller.rotational.has_value(),
                        &s->operator_F1);
    read_hand(r, operator_node, duration_s, &s->operator_hand);
  }
  const YAML::Node disturbance = root["disturbance"];
  if (disturbance.IsDefined()) {
    read_scaled_profile(r, disturbance, "disturbance", kDisturbanceKeys, duration_s,
                        s->controller.rotational.has_value(), &s->disturbance_F2);
  }
  const YamlField f_switch = field(root, "", "f_switch");
  if (f_switch.present()) read_f_switch(r, f_switch, duration_s, &s->f_switch);
  const YAML::Node expect = root["expect"];
  if (expect.IsDefined()) read_expect(r, expect, s->controller.rotational.has_value(), &s->expect);
  const YamlField video = field(root, "", "video");
  if (video.present()) read_videos(r, video, *s, &s->videos);
  const YAML::Node sweep = root["sweep"];
  if (sweep.IsDefined()) read_sweep(r, sweep, &s->sweep);
}

}  // namespace

bool is_folder_safe_name(const std::string& name) {
  if (name.empty() || name == "." || name == "..") return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '=' ||
           c == '-';
  });
}

Loaded<YAML::Node> parse_yaml_text(const std::string& yaml_text, const std::string& file) {
  try {
    return {parse_one_yaml_document(yaml_text, file), {}};
  } catch (const InputErrorException& e) {
    return {std::nullopt, {e.error()}};
  }
}

Loaded<Scenario> load_scenario_document(const YAML::Node& root, const std::string& file,
                                        std::string source_yaml) {
  YamlReader reader(file);
  Scenario scenario;
  scenario.robot.scene_path = sim::default_scene_path();
  scenario.source_file = file;
  scenario.source_yaml = std::move(source_yaml);
  read_scenario(reader, root, &scenario);
  std::vector<InputError> errors = reader.take_errors();
  if (!errors.empty()) return {std::nullopt, std::move(errors)};
  return {std::move(scenario), {}};
}

Loaded<Scenario> load_scenario_text(const std::string& yaml_text, const std::string& file) {
  Loaded<YAML::Node> root = parse_yaml_text(yaml_text, file);
  if (!root.ok()) return {std::nullopt, std::move(root.errors)};
  Loaded<Scenario> scenario = load_scenario_document(*root.value, file, yaml_text);
  if (scenario.ok()) scenario.value->source_sha256 = sha256_hex(yaml_text);
  return scenario;
}

Loaded<Scenario> load_scenario_file(const std::string& path) {
  InputError error;
  const std::optional<std::string> text = read_input_file(path, kMaxYamlFileBytes, &error);
  if (!text) return {std::nullopt, {error}};
  return load_scenario_text(*text, path);
}

}  // namespace ltsim::tools
