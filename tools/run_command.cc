// ltsim run / batch / merge: scenario files in, result folders and a table out.

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include "sim/robot_model.h"
#include "tools/batch.h"
#include "tools/batch_review.h"
#include "tools/commands.h"
#include "tools/plot_command.h"
#include "tools/report.h"
#include "tools/results.h"
#include "tools/sweep.h"

namespace ltsim::tools {
namespace {

namespace fs = std::filesystem;

// Files and folders of *.yaml (sorted, not recursive), expanded over their sweeps and sharded.
// Bad files are reported on stderr and left out; *had_bad_input tells.
std::vector<Scenario> collect_scenarios(const std::vector<std::string>& paths, const std::optional<Shard>& shard,
                                        bool* had_bad_input) {
  std::vector<std::string> files;
  for (const std::string& path : paths) {
    if (fs::is_directory(path)) {
      std::vector<std::string> in_folder;
      for (const auto& entry : fs::directory_iterator(path)) {
        const std::string extension = entry.path().extension().string();
        if (entry.is_regular_file() && (extension == ".yaml" || extension == ".yml")) {
          in_folder.push_back(entry.path().string());
        }
      }
      std::sort(in_folder.begin(), in_folder.end());
      files.insert(files.end(), in_folder.begin(), in_folder.end());
    } else {
      files.push_back(path);
    }
  }
  std::vector<Scenario> scenarios;
  for (const std::string& file : files) {
    Loaded<std::vector<Scenario>> loaded = load_scenario_variants(file);
    if (!loaded.ok()) {
      for (const InputError& error : loaded.errors) std::cerr << error.format() << '\n';
      *had_bad_input = true;
      continue;
    }
    scenarios.insert(scenarios.end(), loaded.value->begin(), loaded.value->end());
  }
  const std::vector<InputError> duplicates = duplicate_names(scenarios);
  if (!duplicates.empty()) {
    for (const InputError& error : duplicates) std::cerr << error.format() << '\n';
    *had_bad_input = true;
    std::vector<Scenario> unique;
    for (const Scenario& s : scenarios) {
      const bool seen = std::any_of(unique.begin(), unique.end(), [&s](const Scenario& u) { return u.name == s.name; });
      if (!seen) unique.push_back(s);
    }
    scenarios = std::move(unique);
  }
  if (shard) scenarios = select_shard(scenarios, *shard);
  return scenarios;
}

struct BatchCommandOptions {
  std::vector<std::string> paths;
  std::string output_dir = "results";
  int jobs = 0;
  std::string shard;
  bool no_log = false;
  int log_every = 1;
  BatchReview review;  // batch only
  std::string video_size;
  std::string video_window;
  bool report = false;
};

int run_scenarios(const BatchCommandOptions& o) {
  std::optional<Shard> shard;
  if (!o.shard.empty()) {
    std::string error;
    shard = parse_shard(o.shard, &error);
    if (!shard) {
      std::cerr << "error: --shard " << o.shard << ": " << error << '\n';
      return kExitBadInput;
    }
  }
  if (o.log_every < 1) {
    std::cerr << "error: --log-every must be >= 1\n";
    return kExitBadInput;
  }
  BatchReview review = o.review;
  std::string message;
  if (!parse_size_and_window(o.video_size, "--video-size", o.video_window, "--video-window", &review.overrides,
                             &message)) {
    std::cerr << "error: " << message << '\n';
    return kExitBadInput;
  }
  bool had_bad_input = false;
  const std::vector<Scenario> scenarios = collect_scenarios(o.paths, shard, &had_bad_input);
  const std::optional<std::map<std::string, sim::ModelPtr>> scenes = load_scenes_reporting(scenarios, std::cerr);
  if (!scenes) return kExitBadInput;
  BatchOptions options;
  options.jobs = jobs_or_default(o.jobs);
  options.output_dir = o.output_dir;
  options.run.keep_log = !o.no_log;
  options.run.log_every = o.log_every;
  if (review.video || review.plots) {
    try {
      validate_batch_review(scenarios, *scenes, options.output_dir, review);
    } catch (const std::exception& e) {
      std::cerr << "error: " << e.what() << '\n';
      return kExitBadInput;
    }
    options.run_one = [&options, &review](const Scenario& scenario, const mjModel* model) {
      return run_with_review(scenario, model, options.run, options.output_dir, review);
    };
  }
  const std::vector<RunResult> results =
      run_batch(scenarios, *scenes, options, std::cerr, ::isatty(STDERR_FILENO) != 0);
  try {
    fs::create_directories(options.output_dir);
    write_file_atomically(options.output_dir / "results.csv", results_csv(results));
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return kExitBadInput;
  }
  std::cout << results_table(results);
  if (o.report && write_report(options.output_dir, std::cerr) != kExitOk) return kExitBadInput;
  if (had_bad_input) return kExitBadInput;
  const bool all_pass = std::all_of(results.begin(), results.end(),
                                    [](const RunResult& r) { return run_status(r) == "ok"; });
  return all_pass ? kExitOk : kExitFailed;
}

void add_output_options(CLI::App* command, BatchCommandOptions* o) {
  command->add_option("-o,--output", o->output_dir, "results folder")->capture_default_str();
  command->add_flag("--no-log", o->no_log, "write summary.json only, no log.csv");
  command->add_option("--log-every", o->log_every, "keep every Nth control sample in log.csv")->capture_default_str();
}

}  // namespace

void add_run_command(CLI::App& app, int* exit_code) {
  auto options = std::make_shared<BatchCommandOptions>();
  auto file = std::make_shared<std::string>();
  CLI::App* run = app.add_subcommand("run", "run one scenario file (all its sweep variants)");
  run->add_option("FILE", *file, "scenario YAML")->required();
  add_output_options(run, options.get());
  run->callback([options, file, exit_code]() {
    options->paths = {*file};
    options->jobs = 1;
    *exit_code = run_scenarios(*options);
  });
}

void add_batch_command(CLI::App& app, int* exit_code) {
  auto options = std::make_shared<BatchCommandOptions>();
  CLI::App* batch = app.add_subcommand("batch", "run scenario files and folders in parallel");
  batch->add_option("PATH", options->paths, "scenario files or folders of them")->required();
  batch->add_option("-j,--jobs", options->jobs, "parallel workers (default: the core count)");
  batch->add_option("--shard", options->shard, "run only share K of N of the expanded list, as K/N");
  add_output_options(batch, options.get());
  batch->add_flag("--video", options->review.video,
                  "also render DIR/NAME/video.mp4 for each scenario marked video: true (like ltsim render)");
  batch->add_flag("--plots", options->review.plots,
                  "also draw DIR/NAME/main.png and control.png for each scenario (like ltsim plot)");
  batch->add_option("--video-camera", options->review.overrides.camera, "every video from this camera of the scene");
  batch->add_option("--video-size", options->video_size, "every video's frame size, WIDTHxHEIGHT");
  batch->add_option("--video-fps", options->review.overrides.fps, "every video's frames per second");
  batch->add_option("--video-slowmo", options->review.overrides.slowmo, "every video this many times slower");
  batch->add_option("--video-window", options->video_window,
                    "every video over T0,T1 (s), or impact: peak F2 +- 0.1 s");
  batch->add_flag("--report", options->report, "also write DIR/index.html (like ltsim report DIR)");
  batch->callback([options, exit_code]() { *exit_code = run_scenarios(*options); });
}

void add_merge_command(CLI::App& app, int* exit_code) {
  auto inputs = std::make_shared<std::vector<std::string>>();
  auto output = std::make_shared<std::string>();
  CLI::App* merge = app.add_subcommand("merge", "join the results.csv files of shards into one");
  merge->add_option("CSV", *inputs, "results.csv files")->required();
  merge->add_option("-o,--output", *output, "merged results.csv")->required();
  merge->callback([inputs, output, exit_code]() {
    std::string header, body;
    for (const std::string& input : *inputs) {
      std::ifstream in(input);
      if (!in) {
        std::cerr << input << ": cannot read\n";
        *exit_code = kExitBadInput;
        return;
      }
      std::string line;
      std::getline(in, line);
      if (header.empty()) {
        header = line;
      } else if (line != header) {
        std::cerr << input << ":1:1: error: header differs from " << inputs->front() << "'s\n";
        *exit_code = kExitBadInput;
        return;
      }
      while (std::getline(in, line)) {
        if (!line.empty()) body += line + "\n";
      }
    }
    try {
      write_file_atomically(*output, header + "\n" + body);
    } catch (const std::exception& e) {
      std::cerr << "error: " << e.what() << '\n';
      *exit_code = kExitBadInput;
      return;
    }
    *exit_code = kExitOk;
  });
}

}  // namespace ltsim::tools
