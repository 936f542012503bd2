// ltsim render: one scenario run closed loop, as `ltsim run` runs it, with its review video
// rendered off-screen on the way (tools/review_video.h).

#include <iostream>
#include <memory>
#include <optional>
#include <regex>

#include "tools/batch.h"
#include "tools/commands.h"
#include "tools/preflight.h"
#include "tools/results.h"
#include "tools/review_video.h"
#include "tools/sweep.h"

namespace ltsim::tools {
namespace {

struct RenderCommandOptions {
  std::string file;
  std::string output_path;
  std::string frames_folder;
  std::string size = "1280x720";
  ReviewVideoSettings settings;  // all but the output and the size, straight from the options
};

// The settings, or a message naming the option that is wrong.
std::optional<ReviewVideoSettings> parse_settings(const RenderCommandOptions& o, std::string* message) {
  if (o.output_path.empty() == o.frames_folder.empty()) {
    *message = "give either -o FILE.mp4 or --frames DIR";
    return std::nullopt;
  }
  std::smatch match;
  if (!std::regex_match(o.size, match, std::regex(R"((\d{1,5})x(\d{1,5}))"))) {
    *message = "--size: expected WIDTHxHEIGHT like 1280x720, got '" + o.size + "'";
    return std::nullopt;
  }
  ReviewVideoSettings settings = o.settings;
  settings.width = std::stoi(match[1]);
  settings.height = std::stoi(match[2]);
  settings.output_path = o.output_path.empty() ? o.frames_folder : o.output_path;
  settings.format = o.output_path.empty() ? sim::VideoFormat::kPngFolder : sim::VideoFormat::kMp4H264;
  return settings;
}

// The file's one scenario; a sweep of several variants is refused (batch --video renders those).
std::optional<Scenario> load_one_scenario(const std::string& file) {
  Loaded<std::vector<Scenario>> loaded = load_scenario_variants(file);
  if (!loaded.ok()) {
    for (const InputError& error : loaded.errors) std::cerr << error.format() << '\n';
    return std::nullopt;
  }
  if (loaded.value->size() != 1) {
    std::cerr << file << ": error: a sweep of " << loaded.value->size()
              << " variants; render takes one scenario (ltsim batch --video renders every variant "
                 "marked video: true)\n";
    return std::nullopt;
  }
  return loaded.value->front();
}

int render(const RenderCommandOptions& o) {
  std::string message;
  const std::optional<ReviewVideoSettings> settings = parse_settings(o, &message);
  if (!settings) {
    std::cerr << "error: " << message << '\n';
    return kExitBadInput;
  }
  const std::optional<Scenario> scenario = load_one_scenario(o.file);
  if (!scenario) return kExitBadInput;
  if (scenario->robot.model != RobotModel::kMujoco) {
    std::cerr << o.file << ": error: robot.model: " << robot_model_name(scenario->robot.model)
              << ": nothing to render; a review video needs robot.model: mujoco (the physics scene)\n";
    return kExitBadInput;
  }
  std::map<std::string, sim::ModelPtr> scenes;
  std::unique_ptr<ReviewVideo> video;
  try {
    scenes = load_scenes({*scenario});
    bool refused = false;
    preflight_passed({*scenario}, scenes, std::cerr, &refused);
    if (refused) return kExitBadInput;
    video = std::make_unique<ReviewVideo>(*scenario, scenes.begin()->second.get(), *settings);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return kExitBadInput;
  }
  RunOptions run;
  run.keep_log = false;
  run.on_sample = [&video](const sim::World& world, const std::vector<double>& row) { video->add_sample(world, row); };
  RunResult result;
  try {
    result = run_scenario(*scenario, scenes.begin()->second.get(), run);
    video->finish();
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return kExitFailed;
  }
  std::cout << results_table({result});
  std::cout << "video: " << settings->output_path << " (" << video->frames_written() << " frames at " << settings->fps
            << " fps, camera " << settings->camera << ")\n";
  return run_status(result) == "ok" ? kExitOk : kExitFailed;
}

}  // namespace

void add_render_command(CLI::App& app, int* exit_code) {
  auto o = std::make_shared<RenderCommandOptions>();
  CLI::App* command = app.add_subcommand(
      "render", "run one scenario as `ltsim run` does and render its review video (H.264 MP4 or PNG frames)");
  command->add_option("FILE", o->file, "scenario YAML")->required();
  command->add_option("-o,--output", o->output_path, "the MP4 file to write (H.264, yuv420p; needs ffmpeg)");
  command->add_option("--frames", o->frames_folder, "write PNG frames frame_000000.png, ... to this folder instead");
  command->add_option("--camera", o->settings.camera, "a camera of the scene (an unknown name lists them)")
      ->capture_default_str();
  command->add_option("--size", o->size, "frame size in pixels, WIDTHxHEIGHT")->capture_default_str();
  command->add_option("--fps", o->settings.fps, "video frames per second")->capture_default_str();
  command->add_option("--slowmo", o->settings.slowmo, "simulated time runs this many times slower than the video")
      ->capture_default_str();
  command->add_option("--from", o->settings.from_s, "first simulated time shown, s (the run always starts at 0)")
      ->capture_default_str();
  command->add_option("--to", o->settings.to_s, "simulated time the video ends at, s (default: the duration)");
  command->callback([o, exit_code]() { *exit_code = render(*o); });
}

}  // namespace ltsim::tools
