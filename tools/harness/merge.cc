#include "tools/harness/merge.h"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string_view>

#include <yaml-cpp/yaml.h>

#include "tools/scenario/csv_table.h"
#include "tools/scenario/input_file.h"
#include "tools/scenario/sweep.h"
#include "tools/scenario/yaml_reader.h"
#include "tools/harness/results.h"

namespace ltsim::tools {

BatchManifest batch_manifest(const std::vector<Scenario>& scenarios, const std::string& shard) {
  BatchManifest manifest;
  manifest.shard = shard;
  for (const Scenario& scenario : scenarios) {
    if (manifest.files.empty() || manifest.files.back().scenario_file != scenario.source_file) {
      manifest.files.push_back({scenario.source_file, scenario.variant_count});
    }
  }
  return manifest;
}

std::string batch_json(const BatchManifest& manifest) {
  std::string out = "{\n  \"shard\": " + json_string(manifest.shard) + ",\n  \"files\": [";
  for (std::size_t i = 0; i < manifest.files.size(); ++i) {
    out += i ? ",\n    " : "\n    ";
    out += "{\"scenario_file\": " + json_string(manifest.files[i].scenario_file) +
           ", \"variant_count\": " + std::to_string(manifest.files[i].variant_count) + "}";
  }
  out += manifest.files.empty() ? "]\n}\n" : "\n  ]\n}\n";
  return out;
}

Loaded<BatchManifest> load_batch_json(const std::string& path) {
  InputError error;
  const std::optional<std::string> text = read_input_file(path, kMaxYamlFileBytes, &error);
  if (!text) {
    error.message += " (ltsim batch writes batch.json beside results.csv)";
    return {std::nullopt, {error}};
  }
  Loaded<YAML::Node> parsed = parse_yaml_text(*text, path);
  if (!parsed.ok()) return {std::nullopt, std::move(parsed.errors)};
  static const std::vector<std::string> kKeys{"shard", "files"};
  static const std::vector<std::string> kFileKeys{"scenario_file", "variant_count"};
  const YAML::Node& root = *parsed.value;
  YamlReader r(path);
  BatchManifest manifest;
  if (r.mapping(root, "", &kKeys, "an object {\"shard\": \"K/N\", \"files\": [...]}")) {
    const YamlField shard = field(root, "", "shard");
    if (r.require(root, shard)) {
      std::string why;
      const std::optional<std::string> value = r.text(shard);
      if (value && !parse_shard(*value, &why)) r.error(shard.node, shard.path, why + ", got '" + *value + "'");
      if (value) manifest.shard = *value;
    }
    const YamlField files = field(root, "", "files");
    if (r.require(root, files) && !files.node.IsSequence()) {
      r.error(files.node, files.path, "expected a list of {\"scenario_file\": ..., \"variant_count\": N}");
    } else if (files.present()) {
      for (std::size_t i = 0; i < files.node.size(); ++i) {
        const YAML::Node file = files.node[i];
        const std::string key = indexed(files.path, i);
        if (!r.mapping(file, key, &kFileKeys, "an object {\"scenario_file\": ..., \"variant_count\": N}")) continue;
        BatchFile entry;
        const YamlField scenario_file = field(file, key, "scenario_file");
        if (r.require(file, scenario_file)) entry.scenario_file = r.text(scenario_file).value_or("");
        const YamlField count = field(file, key, "variant_count");
        if (r.require(file, count)) {
          entry.variant_count = r.integer_within(count, 1, static_cast<long long>(kMaxSweepVariants)).value_or(1);
        }
        manifest.files.push_back(std::move(entry));
      }
    }
  }
  std::vector<InputError> errors = r.take_errors();
  if (!errors.empty()) return {std::nullopt, std::move(errors)};
  return {std::move(manifest), {}};
}

std::string index_ranges(const std::vector<std::size_t>& sorted_indices, std::size_t max_ranges) {
  std::string out;
  std::size_t ranges = 0;
  for (std::size_t i = 0; i < sorted_indices.size();) {
    if (ranges == max_ranges) {
      return out + ", ... (" + std::to_string(sorted_indices.size()) + " in all, from " +
             std::to_string(sorted_indices.front()) + " to " + std::to_string(sorted_indices.back()) + ")";
    }
    std::size_t j = i;
    while (j + 1 < sorted_indices.size() && sorted_indices[j + 1] == sorted_indices[j] + 1) ++j;
    out += (out.empty() ? "" : ", ") + std::to_string(sorted_indices[i]);
    if (j > i) out += "-" + std::to_string(sorted_indices[j]);
    ++ranges;
    i = j + 1;
  }
  return out;
}

namespace {

bool same_files(const BatchManifest& a, const BatchManifest& b) {
  return std::equal(a.files.begin(), a.files.end(), b.files.begin(), b.files.end(),
                    [](const BatchFile& x, const BatchFile& y) {
                      return x.scenario_file == y.scenario_file && x.variant_count == y.variant_count;
                    });
}

std::string csv_record(const std::vector<std::string>& fields) {
  std::string out;
  for (std::size_t i = 0; i < fields.size(); ++i) out += (i ? "," : "") + csv_field(fields[i]);
  return out + "\n";
}

// A header without the rotational figures, which a shard has only when one of its runs rotates.
std::vector<std::string> without_rotational_figures(const std::vector<std::string>& names) {
  const std::vector<std::string> rotational = rotational_summary_figure_names();
  std::vector<std::string> kept;
  for (const std::string& name : names) {
    if (std::find(rotational.begin(), rotational.end(), name) == rotational.end()) kept.push_back(name);
  }
  return kept;
}

}  // namespace

MergeResult merge_results(const std::vector<MergeInput>& inputs, bool allow_partial,
                          const std::function<void(std::string_view)>& write) {
  MergeResult result;
  const auto failed = [&result](InputError error) {
    result.errors.push_back(std::move(error));
    return result;
  };
  if (inputs.empty()) return failed({"merge", 0, 0, "", "no results.csv files"});
  const BatchManifest& batch = inputs.front().manifest;
  std::map<std::string, std::size_t> file_index;
  for (std::size_t f = 0; f < batch.files.size(); ++f) file_index.emplace(batch.files[f].scenario_file, f);
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> input_names;
  std::vector<std::size_t> name_columns;
  // The shards' texts are held and each row is a place in them: parsed into fields, a sweep's rows
  // would cost ten times their text.
  std::vector<std::string> texts(inputs.size());
  struct Entry {
    std::size_t file = 0;
    std::size_t variant = 0;
    std::size_t input = 0;
    int line = 0;
    std::string_view record;
  };
  std::vector<Entry> entries;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const MergeInput& input = inputs[i];
    if (!same_files(input.manifest, batch)) {
      return failed({input.csv_path, 0, 0, "",
                     "a shard of another batch than " + inputs.front().csv_path +
                         ": their batch.json files list other scenario files or variant counts"});
    }
    std::size_t file_column = 0, index_column = 0;
    const auto on_header = [&](const std::vector<std::string>& names) {
      // Shards of one batch differ only in whether their runs' rotational figures are there; the
      // merged table has them if any shard has, empty for the rows without, as ltsim batch writes.
      if (header.empty()) {
        header = names;
      } else if (names != header) {
        const bool header_rotates = without_rotational_figures(header).size() != header.size();
        const bool input_rotates = without_rotational_figures(names).size() != names.size();
        if (header_rotates == input_rotates ||
            without_rotational_figures(names) != without_rotational_figures(header)) {
          throw InputErrorException(
              {input.csv_path, 1, 1, "", "header differs from " + inputs.front().csv_path + "'s"});
        }
        if (input_rotates) header = names;
      }
      input_names.push_back(names);
      const auto column_of = [&names](const char* name) {
        return static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
      };
      name_columns.push_back(column_of("name"));
      file_column = column_of("scenario_file");
      index_column = column_of("variant_index");
      if (name_columns.back() == names.size() || file_column == names.size() || index_column == names.size()) {
        throw InputErrorException(
            {input.csv_path, 1, 1, "", "no scenario_file and variant_index columns: not a results.csv of this ltsim version"});
      }
    };
    const auto on_row = [&](const CsvRow& row, std::string_view record) {
      const CsvField& file = row.fields[file_column];
      const CsvField& index_text = row.fields[index_column];
      const auto f = file_index.find(file.text);
      if (f == file_index.end()) {
        throw InputErrorException({input.csv_path, row.line, file.column, "scenario_file",
                                   "'" + file.text + "' is not a scenario file of the batch (batch.json)"});
      }
      std::size_t index = 0;
      const auto [end, error] =
          std::from_chars(index_text.text.data(), index_text.text.data() + index_text.text.size(), index);
      if (error != std::errc() || end != index_text.text.data() + index_text.text.size() ||
          index >= batch.files[f->second].variant_count) {
        throw InputErrorException({input.csv_path, row.line, index_text.column, "variant_index",
                                   "expected a variant index in 0.." +
                                       std::to_string(batch.files[f->second].variant_count - 1) + ", got '" +
                                       index_text.text + "'"});
      }
      entries.push_back({f->second, index, i, row.line, record});
    };
    try {
      texts[i] = read_input_file(input.csv_path, kMaxCsvFileBytes);
      read_csv_rows(texts[i], input.csv_path, on_header, on_row);
    } catch (const InputErrorException& e) {
      return failed(e.error());
    }
  }
  // Sweep order; among rows of one variant, input order (the first is kept).
  std::stable_sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    return a.file != b.file ? a.file < b.file : a.variant < b.variant;
  });
  // Per input, the column of each merged column, or none (its field is empty).
  std::vector<std::vector<std::size_t>> column_in_input;
  for (const std::vector<std::string>& names : input_names) {
    std::vector<std::size_t>& columns = column_in_input.emplace_back();
    for (const std::string& name : header) {
      columns.push_back(static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin()));
    }
  }
  const auto write_row = [&](const Entry& entry) {
    const std::vector<CsvField> fields = split_csv_line(entry.record, inputs[entry.input].csv_path, entry.line);
    std::vector<std::string> merged;
    for (const std::size_t column : column_in_input[entry.input]) {
      merged.push_back(column < fields.size() ? fields[column].text : std::string());
    }
    write(csv_record(merged));
    result.names.push_back(fields[name_columns[entry.input]].text);
  };
  const auto where = [&inputs](const Entry& entry) {
    return inputs[entry.input].csv_path + ":" + std::to_string(entry.line);
  };
  write(csv_record(header));
  std::size_t next = 0;
  for (std::size_t f = 0; f < batch.files.size(); ++f) {
    std::vector<std::size_t> missing, duplicate;
    std::string duplicate_example;
    for (std::size_t v = 0; v < batch.files[f].variant_count; ++v) {
      if (next == entries.size() || entries[next].file != f || entries[next].variant != v) {
        missing.push_back(v);
        continue;
      }
      write_row(entries[next]);
      std::size_t same = next + 1;
      while (same < entries.size() && entries[same].file == f && entries[same].variant == v) ++same;
      if (same > next + 1) {
        if (duplicate.empty()) duplicate_example = where(entries[next]) + " and " + where(entries[next + 1]);
        duplicate.push_back(v);
      }
      next = same;
    }
    const std::string& file = batch.files[f].scenario_file;
    const std::string of = " of " + std::to_string(batch.files[f].variant_count);
    if (!missing.empty()) {
      result.gaps.push_back({file, 0, 0, "",
                             "missing variant indices " + index_ranges(missing) + of +
                                 ": no shard has them (a shard not given, or not finished)"});
    }
    if (!duplicate.empty()) {
      result.gaps.push_back({file, 0, 0, "",
                             "duplicate variant indices " + index_ranges(duplicate) + of +
                                 ": more than one shard has them (e.g. " + duplicate_example + ")"});
    }
  }
  result.complete = result.gaps.empty() || allow_partial;
  return result;
}

std::vector<InputError> merge_summary_lines(const std::vector<std::string>& jsonl_paths,
                                            const std::vector<std::string>& names,
                                            const std::function<void(std::string_view)>& write) {
  // Where each name's line is (file, offset, length), not the line: the lines of a large sweep
  // (about 3 kB a variant) would not fit in memory. The first line of a name wins.
  struct Place {
    std::size_t file = 0;
    std::size_t offset = 0;
    std::size_t length = 0;
  };
  std::map<std::string, Place> places;
  for (std::size_t f = 0; f < jsonl_paths.size(); ++f) {
    InputError error;
    const std::optional<std::string> text = read_input_file(jsonl_paths[f], kMaxCsvFileBytes, &error);
    if (!text) {
      error.message += " (ltsim batch --summaries-jsonl writes summaries.jsonl beside results.csv)";
      return {error};
    }
    for_each_summary_line(*text, [&](std::string name, std::size_t offset, std::size_t length) {
      places.emplace(std::move(name), Place{f, offset, length});
    });
  }
  // The files are read again line by line in the merged order; a few are kept open at a time.
  constexpr std::size_t kMaxOpenFiles = 64;
  std::map<std::size_t, std::ifstream> open_files;
  std::string line;
  for (const std::string& name : names) {
    const auto place = places.find(name);
    if (place == places.end()) {
      return {{"merge", 0, 0, "", "no summaries.jsonl line for '" + name + "', which a results.csv has"}};
    }
    const Place& at = place->second;
    auto file = open_files.find(at.file);
    if (file == open_files.end()) {
      if (open_files.size() == kMaxOpenFiles) open_files.clear();
      file = open_files.emplace(at.file, std::ifstream(jsonl_paths[at.file], std::ios::binary)).first;
    }
    line.resize(at.length);
    file->second.seekg(static_cast<std::streamoff>(at.offset));
    if (!file->second.read(line.data(), static_cast<std::streamsize>(at.length))) {
      return {{jsonl_paths[at.file], 0, 0, "", "changed or became unreadable while it was merged"}};
    }
    write(line);
  }
  return {};
}

}  // namespace ltsim::tools
