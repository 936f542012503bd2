// The review video's logic: the plotted axis, frame timing, layout, overlays built from a real
// run, and that a video changes nothing about the run.

#include "tools/harness/review_video.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <iterator>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "sim/units.h"
#include "tests/support/ffmpeg_image.h"
#include "tests/support/ltsim_process.h"
#include "tools/harness/batch.h"
#include "tools/harness/runner.h"
#include "tools/scenario/scenario_loader.h"

namespace ltsim::tools {
namespace {

namespace fs = std::filesystem;
using testing::read_text;
using testing::TemporaryFolder;

Scenario scenario_from(const std::string& yaml) {
  Loaded<Scenario> loaded = load_scenario_text(yaml, std::string(LTSIM_SOURCE_DIR) + "/scenarios/test.yaml");
  EXPECT_TRUE(loaded.ok()) << (loaded.ok() ? "" : loaded.errors.front().format());
  return *loaded.value;
}

// 30 N on the handle from 0.1 s drives the tool along its z axis into a 500 N/mm wall 20 mm
// ahead; f_switch is on from the start, so the zone is centred where the TCP starts.
const char kCrashYaml[] = R"(name: crash
duration: 0.6
wall: {preset: stiff500, distance_mm: 20, direction: [0, 0, 1]}
controller: {type: fmod}
safety_zone: {ctrldir: [0, 0, 1], limit_mm: 150}
operator:
  F1: [{t: 0.1, force: [0, 0, 30]}]
)";

Scenario with_ctrldir(bool x, bool y, bool z) {
  Scenario scenario;
  scenario.safety_zone.ctrldir = {x, y, z};
  return scenario;
}

TEST(ControlledAxis, TheOneControlledDirectionWinsOverTheWall) {
  Scenario scenario = with_ctrldir(false, false, true);
  scenario.wall = WallConfig{};
  scenario.wall->direction_tcp = Eigen::Vector3d::UnitX();
  EXPECT_EQ(controlled_axis(scenario), 2);
}

TEST(ControlledAxis, AmongSeveralTheWallDirectionsLargestComponent) {
  Scenario scenario = with_ctrldir(true, true, true);
  scenario.wall = WallConfig{};
  scenario.wall->direction_tcp = Eigen::Vector3d(0.6, 0.0, -0.8);
  EXPECT_EQ(controlled_axis(scenario), 2);  // |-0.8| > 0.6
  // z not controlled: of x and y, x has 0.6.
  scenario.safety_zone.ctrldir = {true, true, false};
  EXPECT_EQ(controlled_axis(scenario), 0);
  // A wall straight along the uncontrolled z says nothing about x and y: the operator's force does.
  scenario.wall->direction_tcp = Eigen::Vector3d::UnitZ();
  scenario.operator_F1.points = {{0.0, Eigen::Vector3d(1, -2, 9), false}};
  EXPECT_EQ(controlled_axis(scenario), 1);
  scenario.operator_F1.points.clear();
  EXPECT_EQ(controlled_axis(scenario), 0);  // nothing at all: the first
  scenario.wall->direction_tcp = Eigen::Vector3d(0.6, 0.0, -0.8);
  // None controlled counts as all three.
  scenario.safety_zone.ctrldir = {false, false, false};
  EXPECT_EQ(controlled_axis(scenario), 2);
}

TEST(ControlledAxis, WithoutWallTheOperatorsLargestForceThenTheDisturbance) {
  Scenario scenario = with_ctrldir(true, true, true);
  scenario.operator_F1.points = {{0.0, Eigen::Vector3d(4, 1, 0), false}, {1.0, Eigen::Vector3d(0, -12, 5), false}};
  EXPECT_EQ(controlled_axis(scenario), 1);  // |-12| beats 4 and 5
  scenario.operator_F1.points.clear();
  scenario.disturbance_F2.points = {{0.5, Eigen::Vector3d(-3, 0, 2), false}};
  EXPECT_EQ(controlled_axis(scenario), 0);
  // Equal components: the earlier axis.
  scenario.disturbance_F2.points = {{0.5, Eigen::Vector3d(0, 2, -2), false}};
  EXPECT_EQ(controlled_axis(scenario), 1);
}

TEST(FrameClock, OneSecondAtThirtyFpsIsThirtyFramesThirtiethsOfASecondApart) {
  const FrameClock clock{30.0, 1.0, 0.0, 1.0};
  EXPECT_EQ(clock.frame_count(), 30);
  EXPECT_NEAR(clock.frame_time_s(29), 29.0 / 30.0, 1e-12);
  // The 4 ms samples: frame 1 (1/30 = 0.0333 s) is due at the sample 0.036 s, not at 0.032 s.
  EXPECT_EQ(clock.frames_due_by(0.032), 1);
  EXPECT_EQ(clock.frames_due_by(0.036), 2);
  // Never more than the video has, even at the last sample (1.0 s is past frame 29).
  EXPECT_EQ(clock.frames_due_by(1.0), 30);
}

TEST(FrameClock, SlowMotionStretchesTheWindowAndRepeatsSamples) {
  // The demo's crash: 3 s four times slower is 12 s of video, 360 frames at 30 fps.
  EXPECT_EQ((FrameClock{30.0, 4.0, 0.0, 3.0}.frame_count()), 360);
  // 10x at 30 fps: a frame every 1/300 s, closer than the 4 ms samples. By 0.016 s frames at
  // 0, 1/300, ..., 4/300 = 0.0133 are due (5); 5/300 = 0.0167 and 6/300 = 0.020 both wait for
  // the sample at 0.020 s, which therefore shows two frames.
  const FrameClock slow{30.0, 10.0, 0.0, 0.1};
  EXPECT_EQ(slow.frames_due_by(0.016), 5);
  EXPECT_EQ(slow.frames_due_by(0.020), 7);
}

TEST(FrameClock, AWindowLaterInTheRunStartsAtFrom) {
  // 0.5 .. 0.8 s at 2x: (0.8 - 0.5) * 30 * 2 = 18 frames, 1/60 s of simulated time apart.
  const FrameClock clock{30.0, 2.0, 0.5, 0.8};
  EXPECT_EQ(clock.frame_count(), 18);
  EXPECT_EQ(clock.frames_due_by(0.496), 0);
  EXPECT_EQ(clock.frames_due_by(0.5), 1);
  EXPECT_NEAR(clock.frame_time_s(6), 0.6, 1e-12);
  EXPECT_EQ(clock.frames_due_by(0.6), 7);
  // A span that is not a whole number of frames: 1.01 s at 30 fps has frames up to 30/30 = 1.0 s.
  EXPECT_EQ((FrameClock{30.0, 1.0, 0.0, 1.01}.frame_count()), 31);
}

TEST(StripPanelCount, PanelsThatFitTheFrame) {
  // 1280x720 has MuJoCo's font at scale 150, 28 px lines and 12 px digits: 720 / (8 * 28) = 3.2,
  // and the 512 px column holds 26 digits (312 px).
  EXPECT_EQ(strip_panel_count(1280, 720, 28, 12), 3);
  // 640x480 with 18 px lines: 480 / 144 = 3.3; 640 x 300: 2.1; 1280 x 200: 1.4.
  EXPECT_EQ(strip_panel_count(640, 480, 18, 8), 3);
  EXPECT_EQ(strip_panel_count(640, 300, 18, 8), 2);
  EXPECT_EQ(strip_panel_count(1280, 200, 18, 8), 1);
  // 320 px wide: the 128 px column is narrower than 26 digits of 8 px (208 px).
  EXPECT_EQ(strip_panel_count(320, 240, 18, 8), 0);
  EXPECT_EQ(strip_panel_count(520, 480, 18, 8), 3);  // 208 px: just enough
}

TEST(BranchLabel, NamesTheControllersBranch) {
  EXPECT_EQ(branch_label(1.0), "normal impedance");
  EXPECT_EQ(branch_label(2.0), "restrictive");
  EXPECT_EQ(branch_label(3.0), "braking");
  EXPECT_EQ(branch_label(4.0), "stopping");
  EXPECT_EQ(branch_label(7.0), "?");
  EXPECT_EQ(branch_label(1.5), "?");
}

// A zone of planes is drawn as its outline around the zone centre, not as the cube's box: the
// single plane z <= 50 mm, cut to the box 1.5·50 mm around the centre, is the square of side
// 150 mm at 50 mm above the TCP's start.
// Runs the scenario with `composer` taking every sample; `check` sees each sample's overlay.
RunResult run_composing(const Scenario& scenario, ReviewFrameComposer* composer,
                        const std::function<void(const sim::World&, const LogSample&, const sim::FrameOverlay&)>& check) {
  const auto scenes = load_scenes({scenario});
  RunOptions options;
  options.keep_log = false;
  options.on_sample = [&](const sim::World& world, const LogSample& sample) {
    composer->add_sample(sample);
    check(world, sample, composer->overlay(world));
  };
  return run_scenario(scenario, scenes.begin()->second.get(), options);
}

TEST(ReviewFrameComposer, AZoneOfPlanesIsItsOutline) {
  const Scenario scenario = scenario_from(R"(name: planes
duration: 0.02
safety_zone: {planes: [{point_mm: [0, 0, 50], normal: [0, 0, 1]}]}
)");
  const auto scenes = load_scenes({scenario});
  ReviewFrameComposer composer(scenario, 3, 0.5);
  int frames = 0;
  RunOptions options;
  options.keep_log = false;
  options.on_sample = [&](const sim::World& world, const LogSample& sample) {
    composer.add_sample(sample);
    const sim::FrameOverlay& overlay = composer.overlay(world);
    EXPECT_FALSE(overlay.safety_zone);
    ASSERT_TRUE(overlay.zone_outline);
    ASSERT_EQ(overlay.zone_outline->edges_world_m.size(), 4u);
    const Eigen::Vector3d centre_m = sim::m_from_mm(world.tcp_position_world_mm() - sample.output.p_zone_tcp_base_mm);
    for (const sim::OutlineEdge& edge : overlay.zone_outline->edges_world_m) {
      EXPECT_NEAR((edge[1] - edge[0]).norm(), 0.150, 1e-9);
      for (const Eigen::Vector3d& end : edge) EXPECT_NEAR(end.z() - centre_m.z(), 0.050, 1e-9);
    }
    ++frames;
  };
  const RunResult result = run_scenario(scenario, scenes.begin()->second.get(), options);
  ASSERT_FALSE(result.failed) << result.failure_reason;
  EXPECT_EQ(frames, 6);  // 0.02 s / 4 ms + 1
}

// The overlay at every sample of a real crash, against what the sample and the world say.
TEST(ReviewFrameComposer, OverlayFollowsTheRun) {
  const Scenario scenario = scenario_from(kCrashYaml);
  ReviewFrameComposer composer(scenario, 3, 0.5);
  std::size_t samples = 0;
  double peak_F2_N = 0.0;
  int arrows = 0;
  Eigen::Vector3d zone_centre_m = Eigen::Vector3d::Constant(NAN);
  const RunResult result = run_composing(scenario, &composer, [&](const sim::World& world, const LogSample& sample,
                                                                  const sim::FrameOverlay& overlay) {
    ++samples;
    peak_F2_N = std::max(peak_F2_N, sample.input.F2_tcp_N.norm());
    EXPECT_EQ(overlay.t_s, sample.t_s);
    EXPECT_EQ(overlay.peak_F2_N, peak_F2_N);
    const controller::LeadThroughOutput& out = sample.output;
    EXPECT_EQ(overlay.branch, branch_label(static_cast<double>(out.controller.branch[2])));
    // Three panels along z: F1 and F2, dv and v after the zone, beta; one point per sample.
    ASSERT_EQ(overlay.plots.size(), 3u);
    EXPECT_EQ(overlay.plots[0].series[1].value.back(), sample.input.F2_tcp_N.z());
    EXPECT_EQ(overlay.plots[1].series[1].value.back(), out.zone.dv_tcp_mm_s.z());
    EXPECT_EQ(overlay.plots[2].series[0].value.back(), out.controller.beta.z());
    for (const sim::PlotPanel& panel : overlay.plots) EXPECT_EQ(panel.series[0].t_s.size(), samples);
    // The zone stays where the TCP was when f_switch went on (t = 0): the first centre.
    ASSERT_TRUE(overlay.safety_zone);
    if (samples == 1) {
      zone_centre_m = sim::m_from_mm(world.tcp_position_world_mm());
      EXPECT_EQ(overlay.safety_zone->half_size_m, Eigen::Vector3d::Constant(0.150));
    }
    EXPECT_LT((overlay.safety_zone->center_world_m - zone_centre_m).norm(), 1e-9);
    // The arrow exactly while there is contact force: the tool's push on the wall, into the wall
    // (against its outward normal), from the contact, which is within the tip sphere's radius
    // (10 mm) of the TCP.
    const double contact_N = sample.state.contact_force_N;
    EXPECT_EQ(overlay.contact_force.has_value(), contact_N > 0.0);
    if (overlay.contact_force) {
      ++arrows;
      EXPECT_LT((overlay.contact_force->force_world_N + contact_N * world.wall().normal_world()).norm(), 1e-9);
      EXPECT_LT((overlay.contact_force->point_world_m - sim::m_from_mm(world.tcp_position_world_mm())).norm(), 0.010);
    }
    ASSERT_EQ(overlay.body_colours.size(), 1u);
    EXPECT_EQ(overlay.body_colours[0].body_id, world.index().wall_body);
    EXPECT_EQ(overlay.body_colours[0].rgba, sim::wall_preset_spec(sim::WallPreset::kStiff500).rgba);
  });
  ASSERT_FALSE(result.failed) << result.failure_reason;
  EXPECT_EQ(samples, 151u);  // 0.6 s / 4 ms + 1
  EXPECT_GT(arrows, 0);      // the crash happened
  EXPECT_EQ(peak_F2_N, result.figures.at("peak_F2_N"));
}

TEST(ReviewFrameComposer, WithoutWallTheWallIsHiddenAndFewerPanelsKeepTheFirst) {
  Scenario scenario = scenario_from(kCrashYaml);
  scenario.wall.reset();
  ReviewFrameComposer composer(scenario, 1, 0.5);
  bool checked = false;
  run_composing(scenario, &composer, [&](const sim::World&, const LogSample&, const sim::FrameOverlay& overlay) {
    ASSERT_EQ(overlay.plots.size(), 1u);
    EXPECT_EQ(overlay.plots[0].title, "force z");
    EXPECT_EQ(overlay.body_colours.at(0).rgba[3], 0.f);
    EXPECT_FALSE(overlay.contact_force);
    checked = true;
  });
  EXPECT_TRUE(checked);
}

// A rotating run (controller.rotational) twisting the tool about y into a wall's edge, with bounds
// on T2 and betarot: its strips show the torques and betarot.
const char kTwistYaml[] = R"(name: twist
duration: 0.4
controller: {type: fmod, rotational: {}}
wall: {preset: stiff500, distance_mm: 11, direction: [1, 0, 0]}
safety_zone: {ctrldir: [0, 1, 0]}
operator:
  F1: [{t: 0.05, force: [0, 4, 0], torque_Nmm: [0, -600, 0]}]
expect:
  peak_T2_Nmm: {max: 6344}
  max_betarot: {min: 0.5}
  max_beta: {max: 1}
)";

TEST(TwistedAxis, TheOperatorsLargestTorqueThenTheDisturbancesThenTheControlledAxis) {
  Scenario scenario = scenario_from(kTwistYaml);
  EXPECT_EQ(twisted_axis(scenario), 1);
  scenario.operator_F1.points = {};
  scenario.disturbance_F2.points = {ForcePoint{}};
  scenario.disturbance_F2.points[0].torque_Nmm = {30, 0, -40};
  EXPECT_EQ(twisted_axis(scenario), 2);
  scenario.disturbance_F2.points = {};
  EXPECT_EQ(twisted_axis(scenario), controlled_axis(scenario));
  EXPECT_EQ(twisted_axis(scenario), 1);  // ctrldir y
}

TEST(ReviewFrameComposer, ARotatingRunShowsForceTorqueAndBothBetas) {
  const Scenario scenario = scenario_from(kTwistYaml);
  ReviewFrameComposer composer(scenario, 3, 0.5);
  std::size_t samples = 0;
  double max_betarot = 0.0;
  const RunResult result = run_composing(scenario, &composer, [&](const sim::World&, const LogSample& sample,
                                                                  const sim::FrameOverlay& overlay) {
    ++samples;
    ASSERT_EQ(overlay.plots.size(), 3u);
    // The force along the controlled y, the torques about the twist's y, beta and betarot.
    EXPECT_EQ(overlay.plots[0].title, "force y");
    EXPECT_EQ(overlay.plots[1].title, "torque y");
    EXPECT_EQ(overlay.plots[1].unit, "N*mm");
    EXPECT_EQ(overlay.plots[2].title, "beta y, betarot y");
    EXPECT_EQ(overlay.plots[0].series[1].value.back(), sample.input.F2_tcp_N.y());
    EXPECT_EQ(overlay.plots[1].series[0].value.back(), sample.input.T1_tcp_Nmm.y());
    EXPECT_EQ(overlay.plots[1].series[1].value.back(), sample.input.T2_tcp_Nmm.y());
    EXPECT_EQ(overlay.plots[2].series[0].value.back(), sample.output.controller.beta.y());
    EXPECT_EQ(overlay.plots[2].series[1].value.back(), sample.output.rotational.beta.y());
    for (const sim::PlotPanel& panel : overlay.plots) EXPECT_EQ(panel.series[1].t_s.size(), samples);
    max_betarot = std::max(max_betarot, sample.output.rotational.beta.y());
  });
  ASSERT_FALSE(result.failed) << result.failure_reason;
  EXPECT_GT(max_betarot, 0.0);  // the torques were in play
  // Each bound on its signal's panel, following its series; the first of a panel's named.
  const std::vector<sim::PlotPanel>& plots = composer.plots();
  ASSERT_EQ(plots[1].levels.size(), 1u);
  EXPECT_EQ(plots[1].levels[0].value, 6344.0);
  EXPECT_EQ(plots[1].levels[0].series, "T2");
  EXPECT_EQ(plots[1].levels[0].name, "expect");
  ASSERT_EQ(plots[2].levels.size(), 2u);
  EXPECT_EQ(plots[2].levels[0].series, "beta");
  EXPECT_EQ(plots[2].levels[0].value, 1.0);
  EXPECT_EQ(plots[2].levels[1].series, "betarot");
  EXPECT_EQ(plots[2].levels[1].value, 0.5);
  EXPECT_EQ(plots[2].levels[1].name, "");
}

TEST(ReviewFrameComposer, FewerPanelsForARotatingRunKeepForceThenTorque) {
  const Scenario scenario = scenario_from(kTwistYaml);
  const ReviewFrameComposer composer(scenario, 2, 0.5);
  ASSERT_EQ(composer.plots().size(), 2u);
  EXPECT_EQ(composer.plots()[0].title, "force y");
  EXPECT_EQ(composer.plots()[1].title, "torque y");
}

ReviewVideoSettings frames_into(const fs::path& folder) {
  ReviewVideoSettings settings;
  settings.output_path = folder.string();
  settings.format = sim::VideoFormat::kPngFolder;
  settings.width = kMinVideoWidth;
  settings.height = kMinVideoHeight;
  return settings;
}

// The scenario's run with the video made on the way, finished.
void run_with_video(const Scenario& scenario, const mjModel* model, ReviewVideo* video) {
  RunOptions options;
  options.on_sample = [video](const sim::World& world, const LogSample& sample) {
    video->add_sample(world, sample);
  };
  run_scenario(scenario, model, options);
  video->finish();
}

TEST(ReviewVideo, RunWithVideoHasTheSameLogAsWithout) {
  const Scenario scenario = scenario_from(kCrashYaml);
  const auto scenes = load_scenes({scenario});
  const mjModel* model = scenes.begin()->second.get();
  TemporaryFolder folder("review_same_log");
  ReviewVideo video(scenario, model, frames_into(folder.path() / "frames"));
  RunOptions options;
  options.on_sample = [&video](const sim::World& world, const LogSample& sample) {
    video.add_sample(world, sample);
  };
  const RunResult with_video = run_scenario(scenario, model, options);
  video.finish();
  const RunResult without = run_scenario(scenario, model);
  // Every value exactly, not only its ten digits in log.csv.
  const CsvTable with_table = log_table(with_video.log, "with video");
  const CsvTable without_table = log_table(without.log, "without");
  ASSERT_EQ(with_table.row_count(), without_table.row_count());
  for (const std::string& name : log_column_names()) EXPECT_EQ(with_table.column(name), without_table.column(name)) << name;
  // 0.6 s at 30 fps.
  EXPECT_EQ(video.frames_written(), 18);
  EXPECT_TRUE(fs::exists(folder.path() / "frames" / "frame_000017.png"));
}

TEST(ReviewVideo, FramesDueAtTheSameSampleAreTheSameFrame) {
  Scenario scenario = scenario_from(kCrashYaml);
  scenario.duration_s = 0.1;
  const auto scenes = load_scenes({scenario});
  const mjModel* model = scenes.begin()->second.get();
  TemporaryFolder folder("review_repeats");
  ReviewVideoSettings settings = frames_into(folder.path() / "frames");
  settings.slowmo = 10.0;
  ReviewVideo video(scenario, model, settings);
  run_with_video(scenario, model, &video);
  // 0.1 s at 10x and 30 fps: 30 frames. As in FrameClock.SlowMotion...: frames 5 and 6 both show
  // the sample at 0.020 s; frame 4 shows 0.016 s (a different time in the text).
  EXPECT_EQ(video.frames_written(), 30);
  const auto frame = [&folder](int n) {
    char name[32];
    std::snprintf(name, sizeof(name), "frame_%06d.png", n);
    return read_text(folder.path() / "frames" / name);
  };
  EXPECT_EQ(frame(5), frame(6));
  EXPECT_NE(frame(4), frame(5));
}

// The encoder writes frames on its own thread while the next ones are drawn: the frames it writes
// are those the renderer draws one after the other on the run's thread, all of them, in order.
TEST(ReviewVideo, FramesWrittenAreTheFramesDrawnInTheirOrder) {
  const Scenario scenario = scenario_from(kCrashYaml);
  const auto scenes = load_scenes({scenario});
  const mjModel* model = scenes.begin()->second.get();
  TemporaryFolder folder("review_in_order");
  // Large enough for all three strip plots, so every overlay is drawn.
  ReviewVideoSettings settings = frames_into(folder.path() / "frames");
  settings.width = 640;
  settings.height = 480;
  ReviewVideo video(scenario, model, settings);
  ReviewFrameComposer composer(scenario, kMaxStripPanels, scenario.duration_s);
  sim::FrameRenderer renderer(model, settings.width, settings.height);
  std::vector<std::vector<std::uint8_t>> drawn;
  RunOptions options;
  options.on_sample = [&](const sim::World& world, const LogSample& sample) {
    video.add_sample(world, sample);
    composer.add_sample(sample);
    const long due = video.clock().frames_due_by(composer.t_s());
    if (static_cast<long>(drawn.size()) >= due) return;
    std::vector<std::uint8_t> rgb;
    renderer.render(world.data(), settings.camera, composer.overlay(world), &rgb);
    drawn.resize(due, rgb);
  };
  run_scenario(scenario, model, options);
  video.finish();
  ASSERT_EQ(drawn.size(), 18u);  // 0.6 s at 30 fps
  EXPECT_EQ(video.frames_written(), 18);
  EXPECT_EQ(std::distance(fs::directory_iterator(folder.path() / "frames"), fs::directory_iterator()), 18);
  EXPECT_NE(drawn.front(), drawn.back());
  for (std::size_t n = 0; n < drawn.size(); ++n) {
    char name[32];
    std::snprintf(name, sizeof(name), "frame_%06zu.png", n);
    EXPECT_EQ(test_support::decode_rgb_with_ffmpeg((folder.path() / "frames" / name).string()), drawn[n]) << name;
  }
}

// Review videos are compared by their bytes (a changed scenario shows as a changed file), so the
// same run gives the same MP4 however the encoder's thread and ffmpeg's were scheduled.
TEST(ReviewVideo, TheSameRunGivesTheSameMp4Bytes) {
  const Scenario scenario = scenario_from(kCrashYaml);
  const auto scenes = load_scenes({scenario});
  const mjModel* model = scenes.begin()->second.get();
  TemporaryFolder folder("review_same_bytes");
  const auto render = [&](const std::string& name) {
    ReviewVideoSettings settings;
    settings.output_path = (folder.path() / name).string();
    settings.width = 320;
    settings.height = 240;
    ReviewVideo video(scenario, model, settings);
    run_with_video(scenario, model, &video);
    return read_text(folder.path() / name);
  };
  const std::string first = render("first.mp4");
  EXPECT_FALSE(first.empty());
  EXPECT_EQ(first, render("second.mp4"));
}

TEST(ValidateReviewVideo, EachProblemNamesItsOption) {
  const Scenario scenario = scenario_from(kCrashYaml);
  const auto scenes = load_scenes({scenario});
  const mjModel* model = scenes.begin()->second.get();
  TemporaryFolder folder("review_validate");
  const auto message = [&](ReviewVideoSettings settings) -> std::string {
    try {
      validate_review_video(settings, scenario, model);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  ReviewVideoSettings good;
  good.output_path = (folder.path() / "v.mp4").string();
  EXPECT_EQ(message(good), "");
  const auto with = [&good](auto change) {
    ReviewVideoSettings s = good;
    change(s);
    return s;
  };
  EXPECT_EQ(message(with([](auto& s) { s.width = 641; })).rfind("--size: ", 0), 0u);
  EXPECT_EQ(message(with([](auto& s) { s.width = 100; })).rfind("--size: ", 0), 0u);
  EXPECT_EQ(message(with([](auto& s) { s.width = 2000; })).rfind("--size: ", 0), 0u);  // > offwidth 1920
  EXPECT_EQ(message(with([](auto& s) { s.fps = 0; })).rfind("--fps: ", 0), 0u);
  EXPECT_EQ(message(with([](auto& s) { s.slowmo = -1; })).rfind("--slowmo: ", 0), 0u);
  EXPECT_EQ(message(with([](auto& s) { s.from_s = 0.6; })).rfind("--from: ", 0), 0u);  // = duration
  EXPECT_EQ(message(with([](auto& s) { s.to_s = 0.7; })).rfind("--to: ", 0), 0u);
  EXPECT_EQ(message(with([](auto& s) { s.from_s = 0.3, s.to_s = 0.2; })).rfind("--to: ", 0), 0u);
  EXPECT_EQ(message(with([](auto& s) { s.camera = "top"; })).rfind("--camera: ", 0), 0u);
  EXPECT_EQ(message(with([&](auto& s) { s.output_path = (folder.path() / "no" / "v.mp4").string(); })).rfind("-o: ", 0),
            0u);
  // PNG frames take odd sizes.
  EXPECT_EQ(message(with([&](auto& s) {
              s.format = sim::VideoFormat::kPngFolder;
              s.output_path = (folder.path() / "frames").string();
              s.width = 641;
            })),
            "");
}

}  // namespace
}  // namespace ltsim::tools
