#pragma once
// One frame of a run's review video, drawn off-screen with MuJoCo's own renderer: the scene from
// a named or a free camera with extra geoms (the contact force as an arrow at the contact, the
// safety zone as a translucent box or a zone of planes as its outline, bodies recoloured, e.g. the wall by its stiffness preset), text
// (time, peak |F2| so far, the controller's branch, via mjr_overlay) and synchronized strip plots
// (mjr_figure) in a column right of the scene. Same model, state and overlay give the same pixels.

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "sim/mujoco_ptr.h"
#include "sim/render/figure_plot.h"
#include "sim/render/offscreen_context.h"
#include "sim/render/zone_outline.h"

namespace ltsim::sim {

using Rgba = std::array<float, 4>;  // 0..1; alpha < 1 is drawn translucent

struct FreeCamera {
  Eigen::Vector3d lookat_world_m = Eigen::Vector3d::Zero();
  double distance_m = 2.0;
  double azimuth_deg = 90.0;
  double elevation_deg = -20.0;
};

// A camera of the model by name, or a free camera.
using CameraView = std::variant<std::string, FreeCamera>;

// std::invalid_argument for a camera name the model lacks, listing the names it has.
mjvCamera make_camera(const mjModel* model, const CameraView& view);

// MuJoCo's default free camera: looking at the model's centre from a distance fitting its extent.
FreeCamera default_free_camera(const mjModel* model);

struct ForceArrow {
  Eigen::Vector3d point_world_m = Eigen::Vector3d::Zero();  // the arrow starts here
  Eigen::Vector3d force_world_N = Eigen::Vector3d::Zero();
  double length_m_per_N = 1e-3;
  Rgba rgba{1.f, 0.5f, 0.f, 1.f};
};

// A safety zone of planes, drawn as thin rods along its edges (sim/render/zone_outline.h).
struct ZoneOutline {
  std::vector<OutlineEdge> edges_world_m;
  double width_m = 0.002;
  Rgba rgba{0.2f, 0.6f, 1.f, 0.8f};
};

struct TranslucentBox {
  Eigen::Vector3d center_world_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_world_box = Eigen::Matrix3d::Identity();
  Eigen::Vector3d half_size_m = Eigen::Vector3d::Constant(0.1);
  Rgba rgba{0.2f, 0.6f, 1.f, 0.2f};
};

// Every geom of the body takes this colour (e.g. the wall's surface and slab).
struct BodyColour {
  int body_id = -1;
  Rgba rgba{0.5f, 0.5f, 0.5f, 1.f};
};

struct FrameOverlay {
  double t_s = 0.0;
  double peak_F2_N = 0.0;  // peak |F2| so far
  std::string branch;      // the controller's current branch, e.g. "restrictive"
  // Stacked top to bottom, all over the time axis strip_time_axis(t_s, plot_window_s,
  // plot_from_s): at least plot_window_s wide with round ticks; points outside it are skipped,
  // so whole histories can be passed.
  std::vector<PlotPanel> plots;
  double plot_window_s = 3.0;
  double plot_from_s = 0.0;
  std::optional<ForceArrow> contact_force;
  std::optional<TranslucentBox> safety_zone;
  std::optional<ZoneOutline> zone_outline;  // a zone of planes, instead of safety_zone's cube
  std::vector<BodyColour> body_colours;
};

// llvmpipe renders in software, so a review frame draws only what it needs to be read
// (tests/benchmark/render_benchmark.cc measures each): 4x multisampling and shadow maps each cost
// half the frame rate or more; the floor's reflection draws the scene a second time, mirrored
// (a third of the frame's CPU time) and shows a ghost robot under the floor; the skybox and the
// floor's checker are textures sampled for every pixel they cover (on the crash at 1280x720,
// BM_CrashFrameQuality: 18.4 CPU ms a frame without both, 3.0 ms more with the skybox, 4.3 with the
// checker).
struct RenderQuality {
  int multisamples = 0;      // anti-aliasing samples, instead of the model's <quality offsamples>
  bool shadows = false;      // the model's lights that cast shadows do
  bool reflections = false;  // materials with reflectance mirror the scene
  // The model's skybox texture, a cube map sampled for every background pixel; without it the
  // background is black (mjr_render clears to black whatever the clear colour).
  bool skybox = false;
  // Geoms' material textures (the floor's checker); without them a textured geom is drawn in its
  // material colour times its texture's mean colour (the checker's mid grey).
  bool textures = false;
};

// Share of the frame width the plot column takes when there are plots.
constexpr double kPlotColumnFraction = 0.4;

class FrameRenderer {
 public:
  // The model must outlive the renderer; width x height must fit its offscreen buffer (see
  // OffscreenContext).
  FrameRenderer(const mjModel* model, int width, int height, const RenderQuality& quality = {});
  ~FrameRenderer();
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  // Renders the state in `data` as width * height * 3 RGB bytes, rows top first.
  // std::invalid_argument for an unknown camera name or body id.
  void render(const mjData* data, const CameraView& camera, const FrameOverlay& overlay,
              std::vector<std::uint8_t>* rgb);

  int width() const { return context_.width(); }
  int height() const { return context_.height(); }

 private:
  void add_overlay_geoms(const FrameOverlay& overlay);

  // Without textures: each textured geom's colour is multiplied by its texture's mean colour (with
  // them there are no mean colours, and the geoms keep their textures).
  void replace_textures();

  const mjModel* model_;
  std::vector<std::array<float, 3>> texture_mean_rgb_;  // per texture of the model; empty with textures
  // MuJoCo's scene update writes scratch into the mjData it is given: it gets this copy.
  DataPtr scratch_data_;
  OffscreenContext context_;
  mjvScene scene_;
  mjvOption option_;
  PanelPainter painter_;
};

}  // namespace ltsim::sim
