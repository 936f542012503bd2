// ltsim run / batch / merge: scenario files in, result folders and a table out.

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <thread>

#include "sim/robot_model.h"
#include "tools/batch.h"
#include "tools/batch_review.h"
#include "tools/commands.h"
#include "tools/input_file.h"
#include "tools/merge.h"
#include "tools/output_folder.h"
#include "tools/plot_command.h"
#include "tools/preflight.h"
#include "tools/report.h"
#include "tools/results.h"
#include "tools/sweep.h"

namespace ltsim::tools {
namespace {

namespace fs = std::filesystem;

// Files and folders of *.yaml (sorted, not recursive), expanded over their sweeps: the whole
// batch before sharding. Bad files are reported on stderr and left out; *had_bad_input tells.
std::vector<Scenario> collect_scenarios(const std::vector<std::string>& paths, bool* had_bad_input) {
  std::vector<std::string> files;
  for (const std::string& path : paths) {
    std::error_code error;
    if (fs::is_directory(path, error)) {
      try {
        const std::vector<std::string> in_folder = input_files_in_folder(path, {".yaml", ".yml"});
        files.insert(files.end(), in_folder.begin(), in_folder.end());
      } catch (const InputErrorException& e) {
        std::cerr << e.what() << '\n';
        *had_bad_input = true;
      }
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
  return scenarios;
}

// DIR/NAME's result when its summary.json records this scenario's resolved configuration (and
// log.csv is there when logs are kept): what --resume keeps instead of running it again.
std::optional<RunResult> kept_result(const fs::path& output_dir, const Scenario& scenario, bool need_log) {
  const fs::path folder = output_dir / scenario.name;
  std::error_code error;
  if (need_log && !fs::is_regular_file(folder / "log.csv", error)) return std::nullopt;
  std::optional<SummaryFile> summary;
  try {
    summary = parse_summary_json(read_input_file((folder / "summary.json").string(), kMaxYamlFileBytes));
  } catch (const InputErrorException&) {
    return std::nullopt;  // no summary (or not a readable one): not complete
  }
  RunResult kept = result_of(scenario);
  if (!summary || summary->configuration_sha256 != configuration_sha256(kept.configuration)) return std::nullopt;
  // What the run gave, from its summary; who it was, from the scenario.
  RunResult& outcome = summary->result;
  kept.failed = outcome.failed;
  kept.failure_reason = std::move(outcome.failure_reason);
  kept.figures = std::move(outcome.figures);
  kept.expectations = std::move(outcome.expectations);
  kept.mujoco_warnings = std::move(outcome.mujoco_warnings);
  return kept;
}

struct BatchCommandOptions {
  std::vector<std::string> paths;
  std::string output_dir = "results";
  int jobs = 0;
  std::string shard;
  bool no_log = false;
  int log_every = 1;
  bool resume = false;
  BatchReview review;  // batch only
  bool list = false;   // batch only: print the variants, run nothing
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
  const std::vector<Scenario> batch = collect_scenarios(o.paths, &had_bad_input);
  // Nothing left to run: the output folder is not touched.
  if (had_bad_input && batch.empty()) return kExitBadInput;
  std::vector<Scenario> scenarios = shard ? select_shard(batch, *shard) : batch;
  const std::optional<std::map<std::string, sim::ModelPtr>> scenes = load_scenes_reporting(scenarios, std::cerr);
  if (!scenes) return kExitBadInput;
  scenarios = preflight_passed(scenarios, *scenes, std::cerr, &had_bad_input);
  if (had_bad_input && scenarios.empty()) return kExitBadInput;  // as above: nothing to run
  if (o.list) {
    std::cout << variants_table(scenarios);
    return had_bad_input ? kExitBadInput : kExitOk;
  }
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
  try {
    check_output_folder(options.output_dir);
  } catch (const InputErrorException& e) {
    std::cerr << e.what() << '\n';
    return kExitBadInput;
  }
  remove_stale_staging(options.output_dir, std::cerr);
  std::vector<std::optional<RunResult>> kept(scenarios.size());
  std::vector<Scenario> to_run;
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    if (o.resume) kept[i] = kept_result(options.output_dir, scenarios[i], options.run.keep_log);
    if (!kept[i]) to_run.push_back(scenarios[i]);
  }
  if (o.resume) {
    std::cerr << "ltsim: --resume: " << scenarios.size() - to_run.size() << " kept, " << to_run.size() << " to run\n";
  }
  std::vector<RunResult> ran = run_batch(to_run, *scenes, options, std::cerr, ::isatty(STDERR_FILENO) != 0);
  // In the order of a full run, so that results.csv is the same as its.
  std::vector<RunResult> results;
  auto next_ran = ran.begin();
  for (std::optional<RunResult>& k : kept) results.push_back(k ? std::move(*k) : std::move(*next_ran++));
  bool wrote_results = true;
  try {
    // batch.json first: a results.csv without it is an unfinished shard to `ltsim merge`.
    const std::string shard_text = shard ? o.shard : "1/1";
    write_file_atomically(options.output_dir / "batch.json", batch_json(batch_manifest(batch, shard_text)));
    write_file_atomically(options.output_dir / "results.csv", results_csv(results, swept_keys(batch)));
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    wrote_results = false;
  }
  std::cout << results_table(results);  // with each run's own failure, e.g. its write error
  if (!wrote_results) return kExitFailed;
  if (o.report) {
    const int report_exit = write_report(options.output_dir, std::cerr);
    if (report_exit != kExitOk) return report_exit;
  }
  if (had_bad_input) return kExitBadInput;
  const bool all_pass = std::all_of(results.begin(), results.end(),
                                    [](const RunResult& r) { return run_status(r) == "ok"; });
  return all_pass ? kExitOk : kExitFailed;
}

void add_output_options(CLI::App* command, BatchCommandOptions* o) {
  command->add_option("-o,--output", o->output_dir, "results folder")->capture_default_str();
  command->add_flag("--no-log", o->no_log, "write summary.json only, no log.csv");
  command->add_option("--log-every", o->log_every, "keep every Nth control sample in log.csv")->capture_default_str();
  command->add_flag("--resume", o->resume,
                    "run only the variants without a complete result (DIR/NAME/summary.json of the same "
                    "configuration)");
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
  batch->add_flag("--list,--dry-run", options->list,
                  "expand and check every variant (of the shard) and list them; run and write nothing");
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
  auto allow_partial = std::make_shared<bool>(false);
  CLI::App* merge = app.add_subcommand(
      "merge", "join the results.csv files of a batch's shards into one, checking that each variant is there once");
  merge->add_option("CSV", *inputs, "results.csv files, each with its batch.json beside it")->required();
  merge->add_option("-o,--output", *output, "merged results.csv")->required();
  merge->add_flag("--allow-partial", *allow_partial,
                  "merge an incomplete or overlapping set (warning on stderr; a duplicate's first row is kept)");
  merge->callback([inputs, output, allow_partial, exit_code]() {
    std::vector<MergeInput> shards;
    std::vector<InputError> errors;
    for (const std::string& input : *inputs) {
      const fs::path manifest_path = fs::path(input).parent_path() / "batch.json";
      Loaded<BatchManifest> manifest = load_batch_json(manifest_path.string());
      if (manifest.ok()) {
        shards.push_back({input, std::move(*manifest.value)});
      } else {
        errors.insert(errors.end(), manifest.errors.begin(), manifest.errors.end());
      }
    }
    MergeResult merged;
    if (errors.empty()) {
      merged = merge_results(shards, *allow_partial);
      errors = merged.errors;
    }
    for (const InputError& gap : merged.gaps) {
      std::cerr << gap.file << (*allow_partial ? ": warning: " : ": error: ") << gap.message << '\n';
    }
    if (!merged.csv) {
      for (const InputError& error : errors) std::cerr << error.format() << '\n';
      std::cerr << "nothing written";
      if (errors.empty()) std::cerr << "; --allow-partial merges an incomplete or overlapping set";
      std::cerr << '\n';
      *exit_code = kExitBadInput;
      return;
    }
    try {
      write_file_atomically(*output, *merged.csv);
    } catch (const std::exception& e) {
      std::cerr << "error: " << e.what() << '\n';
      *exit_code = kExitFailed;
      return;
    }
    *exit_code = kExitOk;
  });
}

}  // namespace ltsim::tools
