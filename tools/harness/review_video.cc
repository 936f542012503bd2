#include "tools/harness/review_video.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "controller/force_controller.h"
#include "sim/robot_model.h"
#include "sim/wall.h"
#include "sim/units.h"
#include "tools/harness/plot.h"

namespace ltsim::tools {

namespace {

constexpr const char* kAxisNames[3] = {"x", "y", "z"};
const sim::Rgb kF1Rgb{0.1f, 0.3f, 0.9f};
const sim::Rgb kF2Rgb{0.85f, 0.1f, 0.1f};
const sim::Rgb kDvRgb{0.1f, 0.6f, 0.1f};
const sim::Rgb kZoneVelocityRgb{0.6f, 0.2f, 0.7f};
const sim::Rgb kBetaRgb{0.2f, 0.2f, 0.2f};
const sim::Rgb kBetarotRgb{0.f, 0.65f, 0.75f};
const sim::Rgba kSafetyZoneRgba{0.2f, 0.6f, 1.f, 0.15f};
const sim::Rgba kForceArrowRgba{1.f, 0.5f, 0.f, 1.f};
const sim::Rgba kZoneOutlineRgba{0.2f, 0.6f, 1.f, 0.8f};
// A zone of planes is drawn cut to a box this much larger than its farthest plane is from the
// centre: every plane shows, with some of its extent beyond where it meets the others.
constexpr double kOutlineBoxPerPlaneDistance = 1.5;
// No wall in the scenario: the scene's wall body is parked out of reach with contacts off, so it
// is not drawn at all rather than shown where nothing would stop the tool.
const sim::Rgba kHiddenRgba{0.f, 0.f, 0.f, 0.f};
// Frame and sample times are sums of rounded decimals: this much earlier still counts as reached.
constexpr double kFrameTolerance = 1e-6;  // in frames

int largest_component(const std::vector<int>& axes, const Eigen::Vector3d& magnitude) {
  int best = axes.front();
  for (const int axis : axes) {
    if (magnitude[axis] > magnitude[best]) best = axis;
  }
  return best;
}

// The largest |component| of a profile's forces (or, with &ForcePoint::torque_Nmm, torques).
Eigen::Vector3d peak_of(const ScaledForceProfile& profile, Eigen::Vector3d ForcePoint::*value = &ForcePoint::force_N) {
  Eigen::Vector3d peak = Eigen::Vector3d::Zero();
  for (const ForcePoint& point : profile.points) peak = peak.cwiseMax((profile.scale * (point.*value)).cwiseAbs());
  return peak;
}

// The last control sample's time: the run stops there, so no frame can be due later.
double last_sample_s(const Scenario& scenario) {
  return std::lround(scenario.duration_s / scenario.timing.Ts_s) * scenario.timing.Ts_s;
}

FrameClock clock_for(const ReviewVideoSettings& settings, const Scenario& scenario) {
  return {settings.fps, settings.slowmo, settings.from_s,
          std::min(settings.to_s.value_or(scenario.duration_s), last_sample_s(scenario))};
}

// The text line and digit width of the font the renderer picks for this frame height, measured
// on a context of a model with nothing to upload.
int strip_panels_for(int width, int height) {
  const sim::ModelPtr bare = sim::load_model_xml("<mujoco/>", "font");
  const sim::OffscreenContext context(bare.get(), 1, 1, sim::font_scale_for_height(height));
  return strip_panel_count(width, height, context.mjr()->charHeight, context.mjr()->charWidth[static_cast<int>('0')]);
}

double plot_window_s(const FrameClock& clock) {
  return std::min(clock.to_s - clock.from_s, kStripWindowVideo_s / clock.slowmo);
}

sim::VideoSettings video_settings(const ReviewVideoSettings& settings) {
  sim::VideoSettings video;
  video.output_path = settings.output_path;
  video.format = settings.format;
  video.width = settings.width;
  video.height = settings.height;
  video.fps = settings.fps;
  return video;
}

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%g", value);
  return text;
}

const ReviewVideoSettings& validated(const ReviewVideoSettings& settings, const Scenario& scenario,
                                     const mjModel* model) {
  validate_review_video(settings, scenario, model);
  return settings;
}

}  // namespace

int controlled_axis(const Scenario& scenario) {
  std::vector<int> axes;
  for (int axis = 0; axis < 3; ++axis) {
    if (scenario.safety_zone.ctrldir[axis]) axes.push_back(axis);
  }
  if (axes.size() == 1) return axes.front();
  if (axes.empty()) axes = {0, 1, 2};
  const Eigen::Vector3d none = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& magnitude : {scenario.wall ? scenario.wall->direction_tcp.cwiseAbs() : none,
                                           peak_of(scenario.operator_F1), peak_of(scenario.disturbance_F2)}) {
    const int axis = largest_component(axes, magnitude);
    if (magnitude[axis] > 0.0) return axis;
  }
  return axes.front();
}

int twisted_axis(const Scenario& scenario) {
  const std::vector<int> axes = {0, 1, 2};
  for (const ScaledForceProfile* profile : {&scenario.operator_F1, &scenario.disturbance_F2}) {
    const Eigen::Vector3d peak = peak_of(*profile, &ForcePoint::torque_Nmm);
    const int axis = largest_component(axes, peak);
    if (peak[axis] > 0.0) return axis;
  }
  return controlled_axis(scenario);
}

double FrameClock::frame_time_s(long frame) const { return from_s + frame / (fps * slowmo); }

long FrameClock::frame_count() const {
  const double frames = (to_s - from_s) * fps * slowmo;
  return std::max(0L, static_cast<long>(std::ceil(frames - kFrameTolerance)));
}

long FrameClock::frames_due_by(double t_s) const {
  const double frames = (t_s - from_s) * fps * slowmo;
  if (frames < -kFrameTolerance) return 0;
  return std::min(frame_count(), static_cast<long>(std::floor(frames + kFrameTolerance)) + 1);
}

int strip_panel_count(int frame_width_px, int frame_height_px, int text_line_px, int character_px) {
  const double column_px = frame_width_px * sim::kPlotColumnFraction;
  if (column_px < kCharactersPerStripColumn * character_px) return 0;
  return std::min(kMaxStripPanels, frame_height_px / (kTextLinesPerStripPanel * text_line_px));
}

std::string branch_label(double branch_code) {
  const long code = std::lround(branch_code);
  if (code < static_cast<long>(controller::Branch::kOff) || code > static_cast<long>(controller::Branch::kStopping) ||
      code != branch_code) {
    return "?";
  }
  std::string label = controller::branch_name(static_cast<controller::Branch>(code));
  std::replace(label.begin(), label.end(), '_', ' ');
  return label;
}

ReviewFrameComposer::ReviewFrameComposer(const Scenario& scenario, int strip_panels, double plot_window_s,
                                         double plot_from_s)
    : scenario_(scenario),
      axis_(controlled_axis(scenario)),
      twist_axis_(twisted_axis(scenario)),
      rotational_(scenario.controller.rotational.has_value()) {
  const std::string a = kAxisNames[axis_];
  const std::string r = kAxisNames[twist_axis_];
  // The expect bounds on a signal as levels; a magnitude follows `series` (empty: every series).
  const auto levels_of = [&scenario](const std::string& signal, const std::string& series) {
    std::vector<sim::PlotLevel> levels = expect_levels(scenario.expect, signal);
    for (sim::PlotLevel& level : levels) level.series = series;
    return levels;
  };
  std::vector<sim::PlotPanel> panels = {
      {"force " + a, "N", {{"F1", kF1Rgb, {}, {}}, {"F2", kF2Rgb, {}, {}}}, levels_of("F2", "F2")},
      {"velocity " + a, "mm/s", {{"dv", kDvRgb, {}, {}}, {"v zone", kZoneVelocityRgb, {}, {}}}, {}},
      {"beta " + a, "", {{"", kBetaRgb, {}, {}}}, levels_of("beta", "")}};
  if (rotational_) {
    // A twist's review: the torques take the velocity's place, betarot joins beta.
    panels[1] = {"torque " + r, "N*mm", {{"T1", kF1Rgb, {}, {}}, {"T2", kF2Rgb, {}, {}}}, levels_of("T2", "T2")};
    panels[2] = {"beta " + a + ", betarot " + r, "", {{"beta", kBetaRgb, {}, {}}, {"betarot", kBetarotRgb, {}, {}}},
                 levels_of("beta", "beta")};
    for (const sim::PlotLevel& level : levels_of("betarot", "betarot")) panels[2].levels.push_back(level);
  }
  // A strip's title line has room for one name: the colour says the rest (README).
  for (sim::PlotPanel& panel : panels) {
    for (std::size_t i = 0; i < panel.levels.size(); ++i) panel.levels[i].name = i == 0 ? "expect" : "";
  }
  panels.resize(std::min(panels.size(), static_cast<std::size_t>(std::clamp(strip_panels, 0, kMaxStripPanels))));
  overlay_.plots = std::move(panels);
  overlay_.plot_window_s = plot_window_s;
  overlay_.plot_from_s = plot_from_s;
}

void ReviewFrameComposer::add_sample(const LogSample& sample) {
  const controller::LeadThroughOutput& out = sample.output;
  // Per panel, per series: the order of the panels and series made in the constructor.
  using Pair = std::array<double, 2>;
  const std::array<Pair, 3> values = {
      Pair{sample.input.F1_tcp_N[axis_], sample.input.F2_tcp_N[axis_]},
      rotational_ ? Pair{sample.input.T1_tcp_Nmm[twist_axis_], sample.input.T2_tcp_Nmm[twist_axis_]}
                  : Pair{out.controller.dv_mm_s[axis_], out.zone.dv_tcp_mm_s[axis_]},
      Pair{out.controller.beta[axis_], out.rotational.beta[twist_axis_]}};
  for (std::size_t panel = 0; panel < overlay_.plots.size(); ++panel) {
    std::vector<sim::PlotSeries>& series = overlay_.plots[panel].series;
    for (std::size_t s = 0; s < series.size(); ++s) {
      series[s].t_s.push_back(sample.t_s);
      series[s].value.push_back(values[panel][s]);
    }
  }
  overlay_.peak_F2_N = std::max(overlay_.peak_F2_N, sample.input.F2_tcp_N.norm());
  overlay_.t_s = sample.t_s;
  overlay_.branch = branch_label(static_cast<double>(out.controller.branch[axis_]));
  last_sample_ = sample;
}

const sim::FrameOverlay& ReviewFrameComposer::overlay(const sim::World& world) {
  const LogSample& sample = last_sample_;
  overlay_.safety_zone.reset();
  overlay_.zone_outline.reset();
  const std::vector<controller::ZonePlane>& planes = scenario_.safety_zone.planes;
  if (sample.input.f_switch && planes.empty()) {
    // pos is the TCP relative to the zone's centre, in the base frame, which is the world frame.
    overlay_.safety_zone = sim::TranslucentBox{
        sim::m_from_mm(world.tcp_position_world_mm() - sample.output.p_zone_tcp_base_mm),
        scenario_.safety_zone.R_base_zone(), Eigen::Vector3d::Constant(sim::m_from_mm(scenario_.safety_zone.limit_mm)),
        kSafetyZoneRgba};
  } else if (sample.input.f_switch) {
    const Eigen::Vector3d centre_world_mm = world.tcp_position_world_mm() - sample.output.p_zone_tcp_base_mm;
    std::vector<sim::OutlinePlane> outline_planes;
    double farthest_mm = 0.0;
    for (const controller::ZonePlane& plane : planes) {
      outline_planes.push_back({sim::m_from_mm(centre_world_mm + plane.point_mm), plane.normal});
      farthest_mm = std::max(farthest_mm, plane.normal.dot(plane.point_mm));
    }
    overlay_.zone_outline = sim::ZoneOutline{
        sim::zone_outline_edges(outline_planes, sim::m_from_mm(centre_world_mm),
                                sim::m_from_mm(kOutlineBoxPerPlaneDistance * farthest_mm)),
        sim::ZoneOutline{}.width_m, kZoneOutlineRgba};
  }
  overlay_.contact_force.reset();
  const mjData* data = world.data();
  const double contact_force_N = sample.state.contact_force_N;
  if (contact_force_N > 0.0 && data->ncon > 0) {
    // The tool-wall pair is the scene's only contact. The arrow is the tool's push on the wall,
    // against the wall's normal (which points out of the wall towards the robot), from the
    // contact into the translucent wall: the wall's push on the tool would cover the tip.
    Eigen::Vector3d contact_world_m = Eigen::Vector3d::Zero();
    for (int i = 0; i < data->ncon; ++i) contact_world_m += Eigen::Vector3d(data->contact[i].pos);
    contact_world_m /= data->ncon;
    overlay_.contact_force = sim::ForceArrow{contact_world_m, -world.wall().normal_world() * contact_force_N,
                                             kForceArrowLength_m_per_N, kForceArrowRgba};
  }
  const sim::Rgba wall_rgba = scenario_.wall ? sim::wall_rgba(world.wall().parameters()) : kHiddenRgba;
  overlay_.body_colours = {{world.index().wall_body, wall_rgba}};
  return overlay_;
}


ReviewVideoSettings review_video_settings(const VideoSpec& spec, const Scenario& scenario,
                                          std::optional<double> t_peak_s) {
  ReviewVideoSettings settings;
  settings.camera = spec.camera;
  settings.width = spec.width;
  settings.height = spec.height;
  settings.fps = spec.fps;
  settings.slowmo = spec.slowmo;
  if (spec.window) {
    const std::array<double, 2> span = resolved_window_s(*spec.window, t_peak_s, scenario.duration_s);
    settings.from_s = span[0];
    settings.to_s = span[1];
  }
  return settings;
}

void validate_review_video(const ReviewVideoSettings& settings, const Scenario& scenario, const mjModel* model) {
  const std::string size = std::to_string(settings.width) + "x" + std::to_string(settings.height);
  if (settings.width < kMinVideoWidth || settings.height < kMinVideoHeight) {
    throw std::invalid_argument("--size: frames must be at least " + std::to_string(kMinVideoWidth) + "x" +
                                std::to_string(kMinVideoHeight) + ", got " + size);
  }
  if (settings.width > model->vis.global.offwidth || settings.height > model->vis.global.offheight) {
    throw std::invalid_argument("--size: " + size + " is larger than the scene's offscreen buffer " +
                                std::to_string(model->vis.global.offwidth) + "x" +
                                std::to_string(model->vis.global.offheight) +
                                " (<visual><global offwidth offheight> in the MJCF)");
  }
  if (settings.format == sim::VideoFormat::kMp4H264 && (settings.width % 2 != 0 || settings.height % 2 != 0)) {
    throw std::invalid_argument("--size: H.264 video (yuv420p) needs an even width and height, got " + size +
                                " (PNG frames with --frames take any size)");
  }
  if (!(settings.fps > 0.0 && settings.fps <= kMaxVideoFps)) {
    throw std::invalid_argument("--fps: must be in (0, " + number(kMaxVideoFps) + "], got " + number(settings.fps));
  }
  if (!(settings.slowmo > 0.0 && settings.slowmo <= kMaxSlowmo)) {
    throw std::invalid_argument("--slowmo: must be in (0, " + number(kMaxSlowmo) + "], got " + number(settings.slowmo));
  }
  if (!(settings.from_s >= 0.0 && settings.from_s < scenario.duration_s)) {
    throw std::invalid_argument("--from: must be in [0, " + number(scenario.duration_s) +
                                ") s (the scenario's duration), got " + number(settings.from_s));
  }
  if (settings.to_s && !(*settings.to_s > settings.from_s && *settings.to_s <= scenario.duration_s)) {
    throw std::invalid_argument("--to: must be in (" + number(settings.from_s) + ", " + number(scenario.duration_s) +
                                "] s (after --from, within the duration), got " + number(*settings.to_s));
  }
  try {
    sim::make_camera(model, settings.camera);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("--camera: ") + e.what());
  }
  try {
    sim::validate_video_settings(video_settings(settings));
  } catch (const std::invalid_argument& e) {
    const char* option = settings.format == sim::VideoFormat::kMp4H264 ? "-o" : "--frames";
    throw std::invalid_argument(std::string(option) + ": " + e.what());
  }
}

ReviewVideo::ReviewVideo(const Scenario& scenario, const mjModel* model, const ReviewVideoSettings& settings)
    : settings_(validated(settings, scenario, model)),
      clock_(clock_for(settings_, scenario)),
      composer_(scenario, strip_panels_for(settings_.width, settings_.height), plot_window_s(clock_), clock_.from_s),
      renderer_(model, settings_.width, settings_.height),
      encoder_(video_settings(settings_)) {}

void ReviewVideo::add_sample(const sim::World& world, const LogSample& sample) {
  composer_.add_sample(sample);
  const long due = clock_.frames_due_by(composer_.t_s());
  if (frames_written() >= due) return;
  renderer_.render(world.data(), settings_.camera, composer_.overlay(world), &rgb_);
  while (frames_written() < due) encoder_.write_frame(rgb_);
}

void ReviewVideo::finish() { encoder_.finish(); }

}  // namespace ltsim::tools
