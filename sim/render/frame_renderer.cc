#include "sim/render/frame_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace ltsim::sim {

namespace {

// Room for the model's geoms plus MuJoCo's decorations (contacts, sites) and ours.
constexpr int kSceneExtraGeoms = 1000;
// A convex polytope of F faces has at most 3F - 6 edges: 60 for a zone's 16 planes and the
// outline's box.
constexpr int kMaxOutlineEdges = 64;
constexpr int kOverlayGeoms = 2 + kMaxOutlineEdges;  // the safety zone, the force arrow, an outline
constexpr int kMaxStripTimeIntervals = 5;
constexpr double kShortestDrawnArrow_m = 1e-6;
// Lit only from above, a horizontal arrow would be dark on its visible side.
constexpr float kArrowEmission = 0.5f;

std::string camera_names(const mjModel* model) {
  if (model->ncam == 0) return "the model has no cameras";
  std::string names = "cameras:";
  for (int i = 0; i < model->ncam; ++i) {
    const char* name = mj_id2name(model, mjOBJ_CAMERA, i);
    names += std::string(" '") + (name != nullptr ? name : "") + "'";
  }
  return names;
}

mjvGeom* append_decor_geom(mjvScene* scene) {
  mjvGeom* geom = scene->geoms + scene->ngeom++;
  *geom = mjvGeom{};
  mjv_initGeom(geom, mjGEOM_NONE, nullptr, nullptr, nullptr, nullptr);
  geom->objtype = mjOBJ_UNKNOWN;
  geom->objid = -1;
  geom->category = mjCAT_DECOR;
  geom->segid = -1;
  return geom;
}

void copy_rgba(const Rgba& rgba, mjvGeom* geom) {
  for (int i = 0; i < 4; ++i) geom->rgba[i] = rgba[i];
  geom->transparent = rgba[3] < 1.f ? 1 : 0;
}

// The text block: labels in the first column, values in the second.
void draw_status_text(const FrameOverlay& overlay, mjrRect viewport, const mjrContext* context) {
  char values[200];
  std::snprintf(values, sizeof(values), "%.3f s\n%.1f N\n%s", overlay.t_s, overlay.peak_F2_N,
                overlay.branch.c_str());
  mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, "time\npeak |F2|\nbranch", values, context);
}

// A texture's mean colour, 0..1 per channel.
std::array<float, 3> texture_mean_rgb(const mjModel* model, int texture) {
  const std::size_t pixels = static_cast<std::size_t>(model->tex_width[texture]) * model->tex_height[texture];
  const mjtByte* rgb = model->tex_rgb + model->tex_adr[texture];
  std::array<double, 3> sum{0.0, 0.0, 0.0};
  for (std::size_t p = 0; p < pixels; ++p) {
    for (int c = 0; c < 3; ++c) sum[c] += rgb[3 * p + c];
  }
  std::array<float, 3> mean{1.f, 1.f, 1.f};
  for (int c = 0; c < 3 && pixels > 0; ++c) mean[c] = static_cast<float>(sum[c] / (255.0 * pixels));
  return mean;
}

}  // namespace

mjvCamera make_camera(const mjModel* model, const CameraView& view) {
  mjvCamera camera;
  mjv_defaultCamera(&camera);
  if (const auto* name = std::get_if<std::string>(&view)) {
    const int id = mj_name2id(model, mjOBJ_CAMERA, name->c_str());
    if (id < 0) {
      throw std::invalid_argument("unknown camera '" + *name + "'; " + camera_names(model));
    }
    camera.type = mjCAMERA_FIXED;
    camera.fixedcamid = id;
    return camera;
  }
  const FreeCamera& free = std::get<FreeCamera>(view);
  camera.type = mjCAMERA_FREE;
  for (int i = 0; i < 3; ++i) camera.lookat[i] = free.lookat_world_m[i];
  camera.distance = free.distance_m;
  camera.azimuth = free.azimuth_deg;
  camera.elevation = free.elevation_deg;
  return camera;
}

FreeCamera default_free_camera(const mjModel* model) {
  mjvCamera camera;
  mjv_defaultFreeCamera(model, &camera);
  FreeCamera free;
  free.lookat_world_m = Eigen::Vector3d(camera.lookat[0], camera.lookat[1], camera.lookat[2]);
  free.distance_m = camera.distance;
  free.azimuth_deg = camera.azimuth;
  free.elevation_deg = camera.elevation;
  return free;
}

FrameRenderer::FrameRenderer(const mjModel* model, int width, int height,
                             const RenderQuality& quality)
    : model_(model),
      scratch_data_(mj_makeData(model)),
      context_(model, width, height, font_scale_for_height(height), quality.multisamples) {
  mjv_defaultScene(&scene_);
  mjv_makeScene(model, &scene_, model->ngeom + kSceneExtraGeoms);
  scene_.flags[mjRND_SHADOW] = quality.shadows ? 1 : 0;
  scene_.flags[mjRND_REFLECTION] = quality.reflections ? 1 : 0;
  scene_.flags[mjRND_SKYBOX] = quality.skybox ? 1 : 0;
  mjv_defaultOption(&option_);
  if (!quality.textures) {
    for (int t = 0; t < model->ntex; ++t) texture_mean_rgb_.push_back(texture_mean_rgb(model, t));
  }
}

FrameRenderer::~FrameRenderer() { mjv_freeScene(&scene_); }

void FrameRenderer::replace_textures() {
  for (int i = 0; i < scene_.ngeom; ++i) {
    mjvGeom& geom = scene_.geoms[i];
    if (geom.texid < 0 || geom.texid >= static_cast<int>(texture_mean_rgb_.size())) continue;
    for (int c = 0; c < 3; ++c) geom.rgba[c] *= texture_mean_rgb_[geom.texid][c];
    geom.texid = -1;
  }
}

void FrameRenderer::add_overlay_geoms(const FrameOverlay& overlay) {
  for (const BodyColour& colour : overlay.body_colours) {
    if (colour.body_id < 0 || colour.body_id >= model_->nbody) {
      throw std::invalid_argument("body id " + std::to_string(colour.body_id) +
                                  " is not in the model (" + std::to_string(model_->nbody) +
                                  " bodies)");
    }
    for (int i = 0; i < scene_.ngeom; ++i) {
      mjvGeom& geom = scene_.geoms[i];
      if (geom.objtype == mjOBJ_GEOM && model_->geom_bodyid[geom.objid] == colour.body_id) {
        copy_rgba(colour.rgba, &geom);
      }
    }
  }
  // mjv_updateScene leaves the room reserved for these: it stops kOverlayGeoms short.
  if (overlay.safety_zone) {
    const TranslucentBox& box = *overlay.safety_zone;
    mjvGeom* geom = append_decor_geom(&scene_);
    const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> R_world_box = box.R_world_box;
    mjv_initGeom(geom, mjGEOM_BOX, box.half_size_m.data(), box.center_world_m.data(),
                 R_world_box.data(), nullptr);
    copy_rgba(box.rgba, geom);
  }
  if (overlay.zone_outline) {
    const ZoneOutline& outline = *overlay.zone_outline;
    if (outline.edges_world_m.size() > static_cast<std::size_t>(kMaxOutlineEdges)) {
      throw std::invalid_argument("a zone outline of " + std::to_string(outline.edges_world_m.size()) +
                                  " edges, more than the " + std::to_string(kMaxOutlineEdges) + " reserved");
    }
    for (const OutlineEdge& edge : outline.edges_world_m) {
      mjvGeom* geom = append_decor_geom(&scene_);
      mjv_makeConnector(geom, mjGEOM_CAPSULE, outline.width_m, edge[0].x(), edge[0].y(), edge[0].z(), edge[1].x(),
                        edge[1].y(), edge[1].z());
      copy_rgba(outline.rgba, geom);
    }
  }
  if (overlay.contact_force) {
    const ForceArrow& arrow = *overlay.contact_force;
    const Eigen::Vector3d tip_world_m =
        arrow.point_world_m + arrow.force_world_N * arrow.length_m_per_N;
    if ((tip_world_m - arrow.point_world_m).norm() > kShortestDrawnArrow_m) {
      mjvGeom* geom = append_decor_geom(&scene_);
      // MuJoCo's own contact-force arrows are this thick.
      const double width_m = model_->vis.scale.forcewidth * model_->stat.meansize;
      // MuJoCo 2.2.2 draws a connector arrow to half the distance given (measured: a 0.1 m
      // arrow ends at 0.05 m), so it is given twice the length to end at the tip.
      const Eigen::Vector3d far_world_m = arrow.point_world_m + 2.0 * (tip_world_m - arrow.point_world_m);
      mjv_makeConnector(geom, mjGEOM_ARROW, width_m, arrow.point_world_m.x(),
                        arrow.point_world_m.y(), arrow.point_world_m.z(), far_world_m.x(),
                        far_world_m.y(), far_world_m.z());
      copy_rgba(arrow.rgba, geom);
      geom->emission = kArrowEmission;
    }
  }
}

void FrameRenderer::render(const mjData* data, const CameraView& camera_view,
                           const FrameOverlay& overlay, std::vector<std::uint8_t>* rgb) {
  mjvCamera camera = make_camera(model_, camera_view);
  if (!overlay.plots.empty() && !(overlay.plot_window_s > 0.0)) {
    throw std::invalid_argument("plot window must be positive, got " +
                                std::to_string(overlay.plot_window_s) + " s");
  }
  context_.make_current();

  scene_.maxgeom -= kOverlayGeoms;
  mj_copyData(scratch_data_.get(), model_, data);
  mjv_updateScene(model_, scratch_data_.get(), &option_, nullptr, &camera, mjCAT_ALL, &scene_);
  scene_.maxgeom += kOverlayGeoms;
  replace_textures();
  add_overlay_geoms(overlay);

  const mjrRect frame = context_.viewport();
  mjrRect scene_area = frame;
  mjrRect plot_area{frame.left, frame.bottom, 0, frame.height};
  if (!overlay.plots.empty()) {
    plot_area.width = static_cast<int>(std::lround(frame.width * kPlotColumnFraction));
    scene_area.width = frame.width - plot_area.width;
    plot_area.left = frame.left + scene_area.width;
  }
  mjr_render(scene_area, &scene_, context_.mjr());
  draw_status_text(overlay, scene_area, context_.mjr());

  const int count = static_cast<int>(overlay.plots.size());
  const std::vector<mjrRect> cells = grid_cells(count, 1, plot_area);
  const int intervals = count > 0
                            ? std::min(kMaxStripTimeIntervals,
                                       time_intervals_for_width(plot_area.width, context_.mjr()))
                            : 0;
  const AxisTicks time =
      strip_time_axis(overlay.t_s, overlay.plot_window_s, overlay.plot_from_s, intervals);
  for (int i = 0; i < count; ++i) {
    painter_.draw(overlay.plots[i], time, i + 1 == count, cells[i], context_.mjr());
  }
  context_.read_rgb(rgb);
}

}  // namespace ltsim::sim
