// ltsim run / batch / merge: scenario files in, result folders and a table out.

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

#include "sim/files/atomic_file.h"
#include "sim/robot_model.h"
#include "tools/harness/batch.h"
#include "tools/harness/batch_review.h"
#include "tools/cli/commands.h"
#include "tools/scenario/input_file.h"
#include "tools/harness/merge.h"
#include "tools/harness/output_folder.h"
#include "tools/harness/plot.h"
#include "tools/harness/preflight.h"
#include "tools/harness/report.h"
#include "tools/harness/results.h"
#include "tools/scenario/sweep.h"

namespace ltsim::tools {
namespace {

namespace fs = std::filesystem;

// The batch: files and folders of *.yaml (sorted, not recursive), each file a grid of variants
// made from their indices, and their list, file after file in grid order, that --shard K/N
// splits by index. Nothing of a variant is held here.
struct BatchFiles {
  std::vector<std::unique_ptr<SweepGrid>> grids;
  std::vector<std::size_t> offsets;  // grids[f]'s first index in the list
  std::size_t size = 0;
  // Indices whose name an earlier scenario of the batch has (reported at load): never run.
  std::set<std::size_t> duplicates;

  std::pair<std::size_t, std::size_t> locate(std::size_t index) const {
    const std::size_t f = static_cast<std::size_t>(std::upper_bound(offsets.begin(), offsets.end(), index) -
                                                   offsets.begin()) - 1;
    return {f, index - offsets[f]};
  }
};

// Every variant of grid g is named prefix(g)...; of a file without a sweep, prefix(g) is its name.
std::string name_prefix(const SweepGrid& grid) {
  const Scenario& file = grid.file();
  return file.sweep.empty() ? file.name : file.name + "__" + file.sweep.front().key_path + "=";
}

// Names are result folders, so no two scenarios of a batch may share one. Two files can only
// share a name when one's name_prefix starts the other's; then the smaller grid's names are
// looked up in the other, so the check costs nothing for the usual batch, whatever its size. One
// error per repeat, at the later file's `name:`.
void find_duplicate_names(BatchFiles* batch, std::ostream& errors) {
  for (std::size_t g = 1; g < batch->grids.size(); ++g) {
    const SweepGrid& later = *batch->grids[g];
    for (std::size_t f = 0; f < g; ++f) {
      const SweepGrid& earlier = *batch->grids[f];
      const std::string a = name_prefix(earlier), b = name_prefix(later);
      if (a.compare(0, b.size(), b) != 0 && b.compare(0, a.size(), a) != 0) continue;
      const bool walk_later = *later.count() <= *earlier.count();
      const SweepGrid& walked = walk_later ? later : earlier;
      const SweepGrid& other = walk_later ? earlier : later;
      for (std::size_t i = 0; i < *walked.count(); ++i) {
        const std::string name = walked.name(i);
        const std::optional<std::size_t> j = other.index_of(name);
        if (!j) continue;
        const std::size_t repeat = walk_later ? i : *j;
        if (!batch->duplicates.insert(batch->offsets[g] + repeat).second) continue;
        const Scenario& first = earlier.file();
        errors << InputError{later.file().source_file, later.file().name_line, later.file().name_column, "name",
                             "'" + name + "' is also the name of a scenario in " + first.source_file + ":" +
                                 std::to_string(first.name_line) + ": names must be unique in a batch"}
                      .format()
               << '\n';
      }
    }
  }
}

// Each file loaded and its values checked (tools/scenario/sweep.h, SweepGrid::check_values); bad files are
// reported on stderr and left out; *had_bad_input tells.
BatchFiles collect_files(const std::vector<std::string>& paths, bool* had_bad_input) {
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
  BatchFiles batch;
  for (const std::string& file : files) {
    Loaded<Scenario> loaded = load_scenario_file(file);
    std::vector<InputError> errors = loaded.errors;
    std::unique_ptr<SweepGrid> grid;
    if (loaded.ok()) {
      grid = std::make_unique<SweepGrid>(std::move(*loaded.value));
      errors = grid->check_values();
    }
    if (!errors.empty()) {
      for (const InputError& error : errors) std::cerr << error.format() << '\n';
      *had_bad_input = true;
      continue;
    }
    batch.offsets.push_back(batch.size);
    batch.size += *grid->count();
    batch.grids.push_back(std::move(grid));
  }
  find_duplicate_names(&batch, std::cerr);
  if (!batch.duplicates.empty()) *had_bad_input = true;
  return batch;
}

// The result --resume keeps for `scenario` when `summary` records its resolved configuration.
std::optional<RunResult> kept_from(const Scenario& scenario, std::optional<SummaryFile> summary) {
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

// DIR/NAME's result when its summary.json records this scenario's resolved configuration (and
// log.csv is there when logs are kept): what --resume keeps instead of running it again.
std::optional<RunResult> kept_result(const fs::path& output_dir, const Scenario& scenario, bool need_log) {
  const fs::path folder = output_dir / scenario.name;
  std::error_code error;
  if (need_log && !fs::is_regular_file(folder / "log.csv", error)) return std::nullopt;
  try {
    return kept_from(scenario,
                     parse_summary_json(read_input_file((folder / "summary.json").string(), kMaxYamlFileBytes)));
  } catch (const InputErrorException&) {
    return std::nullopt;  // no summary (or not a readable one): not complete
  }
}

// DIR/summaries.jsonl's lines by name: what --resume keeps in a --no-log batch, which has no run
// folders. None when there is no such file.
std::map<std::string, std::string> summary_lines(const fs::path& path) {
  std::error_code error;
  if (!fs::is_regular_file(path, error)) return {};
  try {
    return summary_lines_by_name(read_input_file(path.string(), kMaxCsvFileBytes));
  } catch (const InputErrorException&) {
    return {};
  }
}

struct BatchCommandOptions {
  std::vector<std::string> paths;
  std::string output_dir = "results";
  int jobs = 0;
  std::string shard;
  bool no_log = false;
  bool summaries_jsonl = false;
  int log_every = 1;
  bool resume = false;
  BatchReview review;  // batch only
  bool list = false;   // batch only: print the variants, run nothing
  std::string video_size;
  std::string video_window;
  bool report = false;
};

// One variant of the process's share, checked before anything runs.
struct Planned {
  std::size_t index = 0;                // in the batch's list
  std::optional<RunResult> kept;        // --resume: its result is there already
  std::string kept_line;                // and its summaries.jsonl line, in a --no-log batch
  std::optional<Scenario> scenario;     // held for --list, --video and --plots only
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
  const BatchFiles batch = collect_files(o.paths, &had_bad_input);
  // Nothing left to run: the output folder is not touched.
  if (had_bad_input && batch.size == 0) return kExitBadInput;
  // The share: the indices i with i mod N = K - 1, and nothing else is made.
  const std::size_t first = shard ? static_cast<std::size_t>(shard->index - 1) : 0;
  const std::size_t step = shard ? static_cast<std::size_t>(shard->count) : 1;
  const std::size_t share = batch.size > first ? (batch.size - first + step - 1) / step : 0;
  if (share > kMaxHeldVariants) {
    const std::size_t shards = (batch.size + kMaxHeldVariants - 1) / kMaxHeldVariants;
    std::cerr << "error: " << share << " variants to run in one process (a batch of " << batch.size
              << "); one process runs at most " << kMaxHeldVariants
              << ", whose results it holds until results.csv is written: run the batch as shards, --shard K/N "
                 "with N >= "
              << shards << '\n';
    return kExitBadInput;
  }
  // Without a log nothing needs a folder per run, unless --plots or --video draw into it.
  const bool lean = o.no_log && !review.video && !review.plots;
  const fs::path output_dir = o.output_dir;
  const bool hold = o.list || review.video || review.plots;
  // summaries.jsonl is written whole at the end; the lines of runs finished since then are in
  // summaries.jsonl.partial, as they finished, so that a killed batch resumes from them too.
  const fs::path lines_path = output_dir / "summaries.jsonl";
  const fs::path partial_path = output_dir / "summaries.jsonl.partial";
  std::map<std::string, std::string> previous_lines;
  if (lean && o.resume && !o.list) {
    previous_lines = summary_lines(partial_path);  // newer than summaries.jsonl: emplace keeps them
    previous_lines.merge(summary_lines(lines_path));
  }
  std::map<std::string, sim::ModelPtr> scenes;
  auto preflight = std::make_unique<Preflight>();
  std::vector<Planned> planned;
  std::vector<SweepErrors> file_errors(batch.grids.size());
  std::string preflight_errors;
  for (std::size_t i = first; i < batch.size; i += step) {
    if (batch.duplicates.count(i)) continue;
    const auto [f, local] = batch.locate(i);
    Loaded<Scenario> variant = batch.grids[f]->variant(local);
    if (!variant.ok()) {
      // Still every variant of the share: each of the file's problems is reported.
      file_errors[f].add(variant.errors);
      continue;
    }
    if (!file_errors[f].empty()) continue;
    const Scenario& scenario = *variant.value;
    if (!scenes.count(scenario.robot.scene_path)) {
      std::optional<std::map<std::string, sim::ModelPtr>> loaded = load_scenes_reporting({scenario}, std::cerr);
      if (!loaded) return kExitBadInput;
      scenes.merge(*loaded);
    }
    const std::vector<InputError> refused = preflight->errors(scenario, scenes.at(scenario.robot.scene_path).get());
    if (!refused.empty()) {
      for (const InputError& problem : refused) preflight_errors += problem.format() + "\n";
      had_bad_input = true;
      continue;
    }
    Planned entry;
    entry.index = i;
    if (o.resume && !o.list) {
      if (lean) {
        const auto line = previous_lines.find(scenario.name);
        if (line != previous_lines.end()) {
          entry.kept = kept_from(scenario, parse_summary_json(line->second));
          if (entry.kept) entry.kept_line = line->second;
        }
      } else {
        entry.kept = kept_result(output_dir, scenario, !o.no_log);
      }
    }
    if (hold) entry.scenario = std::move(*variant.value);
    planned.push_back(std::move(entry));
  }
  // Its cells' memory, freed before any run, is what the runs' cells get (sim/mujoco_memory.h):
  // the process then holds one cell's pages, not two.
  preflight.reset();
  // A file with a variant that does not load is refused whole, as a file that does not load.
  for (std::size_t f = 0; f < file_errors.size(); ++f) {
    for (const InputError& error : file_errors[f].sorted()) std::cerr << error.format() << '\n';
    if (!file_errors[f].empty()) had_bad_input = true;
  }
  planned.erase(std::remove_if(planned.begin(), planned.end(),
                               [&](const Planned& p) { return !file_errors[batch.locate(p.index).first].empty(); }),
                planned.end());
  std::cerr << preflight_errors;
  if (had_bad_input && planned.empty()) return kExitBadInput;  // as above: nothing to run
  if (o.list) {
    std::vector<Scenario> listed;
    for (Planned& p : planned) listed.push_back(std::move(*p.scenario));
    std::cout << variants_table(listed);
    return had_bad_input ? kExitBadInput : kExitOk;
  }
  BatchOptions options;
  options.jobs = jobs_or_default(o.jobs);
  options.output_dir = output_dir;
  options.write_files = !lean;
  options.keep_logs_in_results = false;
  options.run.keep_log = !o.no_log;
  options.run.log_every = o.log_every;
  if (review.video || review.plots) {
    std::vector<Scenario> reviewed;
    for (const Planned& p : planned) reviewed.push_back(*p.scenario);
    try {
      validate_batch_review(reviewed, scenes, options.output_dir, review);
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
  std::vector<const Planned*> to_run;
  for (const Planned& p : planned) {
    if (!p.kept) to_run.push_back(&p);
  }
  if (o.resume) {
    std::cerr << "ltsim: --resume: " << planned.size() - to_run.size() << " kept, " << to_run.size() << " to run\n";
  }
  // A --no-log batch that may be resumed keeps its summaries: they hold the configuration hashes.
  const bool write_lines = o.summaries_jsonl || (lean && o.resume);
  std::vector<std::string> ran_lines(write_lines ? to_run.size() : 0);
  std::ofstream partial;
  std::mutex partial_mutex;
  if (write_lines) {
    // A resumed batch adds to the lines of the one it resumes, which may not have finished either.
    partial.open(partial_path, o.resume ? std::ios::app : std::ios::trunc);
    options.on_result = [&](std::size_t k, const RunResult& result) {
      ran_lines[k] = summary_json_line(result);
      std::lock_guard<std::mutex> lock(partial_mutex);
      partial << ran_lines[k] << std::flush;
    };
  }
  const auto scenario_at = [&](std::size_t k) -> Scenario {
    if (to_run[k]->scenario) return *to_run[k]->scenario;
    const auto [f, local] = batch.locate(to_run[k]->index);
    return std::move(*batch.grids[f]->variant(local).value);  // loaded once already
  };
  std::vector<RunResult> ran =
      run_batch(to_run.size(), scenario_at, scenes, options, std::cerr, ::isatty(STDERR_FILENO) != 0);
  // In the order of a full run, so that results.csv is the same as its.
  std::vector<RunResult> results;
  std::string lines;
  std::size_t next_ran = 0;
  for (Planned& p : planned) {
    if (p.kept) {
      results.push_back(std::move(*p.kept));
      if (write_lines) lines += p.kept_line;
    } else {
      if (write_lines) lines += ran_lines[next_ran];
      results.push_back(std::move(ran[next_ran++]));
    }
  }
  BatchManifest manifest;
  manifest.shard = shard ? o.shard : "1/1";
  std::vector<std::string> keys;
  for (const std::unique_ptr<SweepGrid>& grid : batch.grids) {
    const Scenario& file = grid->file();
    if (manifest.files.empty() || manifest.files.back().scenario_file != file.source_file) {
      manifest.files.push_back({file.source_file, *grid->count()});
    }
    for (const SweepAxis& axis : file.sweep) {
      if (std::find(keys.begin(), keys.end(), axis.key_path) == keys.end()) keys.push_back(axis.key_path);
    }
  }
  bool wrote_results = true;
  try {
    // batch.json first, results.csv last: a folder without results.csv is an unfinished shard to
    // `ltsim merge`.
    write_file_atomically(options.output_dir / "batch.json", batch_json(manifest));
    if (write_lines) write_file_atomically(lines_path, lines);
    write_file_atomically(options.output_dir / "results.csv", results_csv(results, keys));
    if (write_lines) {
      partial.close();
      fs::remove(partial_path);  // its lines are all in summaries.jsonl now
    }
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
  command->add_flag("--no-log", o->no_log,
                    "no log.csv and no folder per run (unless --plots or --video draw into it): results.csv only");
  command->add_flag("--summaries-jsonl", o->summaries_jsonl,
                    "also write DIR/summaries.jsonl, each run's summary.json as one line, in results.csv's order");
  command->add_option("--log-every", o->log_every, "keep every Nth control sample in log.csv")->capture_default_str();
  command->add_flag("--resume", o->resume,
                    "run only the variants without a complete result (DIR/NAME/summary.json, or with --no-log "
                    "DIR/summaries.jsonl, of the same configuration)");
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
  auto summaries = std::make_shared<std::string>();
  CLI::App* merge = app.add_subcommand(
      "merge", "join the results.csv files of a batch's shards into one, checking that each variant is there once");
  merge->add_option("CSV", *inputs, "results.csv files, each with its batch.json beside it")->required();
  merge->add_option("-o,--output", *output, "merged results.csv")->required();
  merge->add_flag("--allow-partial", *allow_partial,
                  "merge an incomplete or overlapping set (warning on stderr; a duplicate's first row is kept)");
  merge->add_option("--summaries-jsonl", *summaries,
                    "also join the summaries.jsonl beside each results.csv into this file, in the merged order");
  merge->callback([inputs, output, allow_partial, summaries, exit_code]() {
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
    try {
      // Written as merged, shown only when complete: a sweep's merged table is not held whole.
      std::optional<sim::AtomicFileWriter> csv_writer;
      MergeResult merged;
      if (errors.empty()) {
        // Made at the first write, after merge_results has read and checked every input, so bad
        // input is reported as such (exit 2) whatever the output.
        merged = merge_results(shards, *allow_partial, [&csv_writer, &output](std::string_view text) {
          if (!csv_writer) csv_writer.emplace(*output);
          csv_writer->write(text);
        });
        errors = merged.errors;
      }
      for (const InputError& gap : merged.gaps) {
        std::cerr << gap.file << (*allow_partial ? ": warning: " : ": error: ") << gap.message << '\n';
      }
      if (!errors.empty() || !merged.complete) {
        for (const InputError& error : errors) std::cerr << error.format() << '\n';
        std::cerr << "nothing written";
        if (errors.empty()) std::cerr << "; --allow-partial merges an incomplete or overlapping set";
        std::cerr << '\n';
        *exit_code = kExitBadInput;
        return;
      }
      if (!summaries->empty()) {
        std::vector<std::string> jsonl_paths;
        for (const std::string& input : *inputs) {
          jsonl_paths.push_back((fs::path(input).parent_path() / "summaries.jsonl").string());
        }
        // Streamed too: 10^6 variants' lines are about 3 GB.
        sim::AtomicFileWriter writer(*summaries);
        const std::vector<InputError> line_errors =
            merge_summary_lines(jsonl_paths, merged.names, [&writer](std::string_view line) { writer.write(line); });
        if (!line_errors.empty()) {
          for (const InputError& error : line_errors) std::cerr << error.format() << '\n';
          std::cerr << "nothing written\n";
          *exit_code = kExitBadInput;
          return;
        }
        writer.commit();
      }
      csv_writer->commit();
    } catch (const std::exception& e) {
      std::cerr << "error: " << e.what() << '\n';
      *exit_code = kExitFailed;
      return;
    }
    *exit_code = kExitOk;
  });
}

}  // namespace ltsim::tools
