#pragma once
// A run's review video, made while the run goes (RunOptions::on_sample), for `ltsim render` and
// `ltsim batch --video`: when frames are due (video time against simulated time), which of the
// log's values a frame shows and how (strip plots, text, the contact-force arrow, the safety-zone box,
// the wall in its preset's colour), and the rendering and encoding. The video only reads the
// world: a run with a video has the same results as one without.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sim/render/frame_renderer.h"
#include "sim/render/video_encoder.h"
#include "sim/world.h"
#include "tools/harness/run_log.h"
#include "tools/scenario/scenario.h"

namespace ltsim::tools {

// The TCP axis (0, 1, 2 for x, y, z) the strip plots show, "the controlled direction": the one
// axis safety_zone.ctrldir controls. Among several controlled axes (or all three when none is):
// the one with the largest |component| of wall.direction_tcp (the way into the wall); where that
// is zero on all of them (no wall), the largest |force| in the operator's F1 profile, then in the
// F2 disturbance; else the first. Ties go to the earlier axis.
int controlled_axis(const Scenario& scenario);

// The TCP axis of rotation a rotating run's strips show (controller.rotational): the largest
// |torque| in the operator's F1 profile, then in the F2 disturbance; without torques,
// controlled_axis(). Ties go to the earlier axis.
int twisted_axis(const Scenario& scenario);

// Frame n plays at video time tau = n / fps and shows simulated time from + tau / slowmo; frames
// run while that time is before `to`. A frame is rendered at the first control sample at or
// after its time, so with slowmo > 1 / (fps * Ts) several frames show the same sample.
struct FrameClock {
  double fps = 30.0;
  double slowmo = 1.0;
  double from_s = 0.0;
  double to_s = 0.0;

  double frame_time_s(long frame) const;
  // Frames with frame_time_s(n) < to_s.
  long frame_count() const;
  // How many frames are due once the run has reached t_s: those with frame_time_s(n) <= t_s,
  // at most frame_count().
  long frames_due_by(double t_s) const;
};

// Strip-plot panels (force, velocity, beta, in that order of priority; a rotating run's force,
// torque, and beta with betarot) that fit a frame: each
// needs kTextLinesPerStripPanel text lines of height (title, tick labels and padding take about
// 4.5 of them), and the plot column (sim::kPlotColumnFraction of the width) needs
// kCharactersPerStripColumn digits of width (7 for the value labels, 3 of padding, and two time
// intervals of 8, the fewest the strip plots draw, whose labels would overlap in less). 0 when
// the column is too narrow: then frames show the scene and the text only.
constexpr int kTextLinesPerStripPanel = 8;
constexpr int kCharactersPerStripColumn = 26;
constexpr int kMaxStripPanels = 3;
int strip_panel_count(int frame_width_px, int frame_height_px, int text_line_px, int character_px);

// "normal impedance" for the log's branch code (controller::Branch); "?" for an unknown code.
std::string branch_label(double branch_code);

// The contact-force arrow (the tool's push on the wall, from the contact into the wall): length
// per newton of contact force.
constexpr double kForceArrowLength_m_per_N = 0.5e-3;

// Builds each frame's overlay from the log samples seen so far; no rendering, no GL.
class ReviewFrameComposer {
 public:
  // plot_window_s: the strip plots' time span, whose axis starts no earlier than plot_from_s
  // (the video's first time); strip_panels: how many of them (0..3). The scenario's expect
  // bounds on F2 and beta (and T2 and betarot) are drawn as lines on their panels.
  ReviewFrameComposer(const Scenario& scenario, int strip_panels, double plot_window_s, double plot_from_s = 0.0);

  // Records one sample into the strip plots and the peak |F2|.
  void add_sample(const LogSample& sample);
  // The overlay of the last sample added, with the world in the state it was logged in.
  const sim::FrameOverlay& overlay(const sim::World& world);

  int axis() const { return axis_; }
  const std::vector<sim::PlotPanel>& plots() const { return overlay_.plots; }  // the strips so far
  double t_s() const { return overlay_.t_s; }  // of the last sample added

 private:
  const Scenario& scenario_;
  int axis_;
  int twist_axis_;
  bool rotational_;
  sim::FrameOverlay overlay_;
  LogSample last_sample_;
};

struct ReviewVideoSettings {
  std::string output_path;  // the .mp4 file, or the folder of PNG frames
  sim::VideoFormat format = sim::VideoFormat::kMp4H264;
  std::string camera = "overview";
  int width = 1280;
  int height = 720;
  double fps = 30.0;
  double slowmo = 1.0;
  double from_s = 0.0;
  std::optional<double> to_s;  // none: the scenario's duration
};

// The frame size, fps and slowmo bounds are the scenario's (kMinVideoWidth etc., scenario.h).
// The strip plots span this much video time (less when the video is shorter).
constexpr double kStripWindowVideo_s = 3.0;

// One of the scenario's videos (VideoSpec) as settings: the window as from_s / to_s, an impact
// window around t_peak_s (std::logic_error when the spec asks for it and t_peak_s is none).
ReviewVideoSettings review_video_settings(const VideoSpec& spec, const Scenario& scenario,
                                          std::optional<double> t_peak_s);

// Everything that would stop the video, checked before anything is simulated: frame size (even
// for H.264, within the scene's offscreen buffer), fps, slowmo, the time window, the camera, the
// output (ffmpeg with libx264 on PATH, a folder to write in). std::invalid_argument whose message
// starts with the `ltsim render` option to fix (--size, --fps, --slowmo, --from, --to, --camera,
// -o or --frames).
void validate_review_video(const ReviewVideoSettings& settings, const Scenario& scenario, const mjModel* model);

class ReviewVideo {
 public:
  // Validates, makes the off-screen renderer (an OSMesa context current on this thread: use the
  // object on the thread that made it) and starts the encoder. The scenario and model must
  // outlive the object.
  ReviewVideo(const Scenario& scenario, const mjModel* model, const ReviewVideoSettings& settings);

  // As RunOptions::on_sample: records the sample and writes the frames due by its time, rendered
  // once for all of them.
  void add_sample(const sim::World& world, const LogSample& sample);
  // Moves the finished video into place (sim::VideoEncoder::finish).
  void finish();

  const FrameClock& clock() const { return clock_; }
  int frames_written() const { return encoder_.frames_written(); }

 private:
  ReviewVideoSettings settings_;
  FrameClock clock_;
  ReviewFrameComposer composer_;
  sim::FrameRenderer renderer_;
  sim::VideoEncoder encoder_;
  std::vector<std::uint8_t> rgb_;
};

}  // namespace ltsim::tools
