#include "tools/sweep.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <optional>
#include <tuple>
#include <utility>

#include <yaml-cpp/yaml.h>

namespace ltsim::tools {
namespace {

std::vector<std::string> split_key_path(const std::string& key_path) {
  std::vector<std::string> keys;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = key_path.find('.', start);
    keys.push_back(key_path.substr(start, dot - start));
    if (dot == std::string::npos) return keys;
    start = dot + 1;
  }
}

// Writes `value` at `key_path` under `root`, creating the mappings on the way that the file
// leaves out. Returns why it cannot, or "".
std::string set_at_key_path(const YAML::Node& root, const std::string& key_path,
                            const YAML::Node& value) {
  const std::vector<std::string> keys = split_key_path(key_path);
  YAML::Node node = root;
  std::string walked;
  for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
    walked = join_key_path(walked, keys[i]);
    if (!node[keys[i]].IsDefined() || node[keys[i]].IsNull()) {
      node[keys[i]] = YAML::Node(YAML::NodeType::Map);
    } else if (!node[keys[i]].IsMap()) {
      return "cannot be swept: '" + walked + "' is not a mapping of keys";
    }
    // reset() rebinds; operator= would overwrite the node we came from.
    node.reset(node[keys[i]]);
  }
  node[keys.back()] = value;
  return "";
}

std::size_t common_prefix_keys(const std::string& a, const std::string& b) {
  const std::vector<std::string> a_keys = split_key_path(a);
  const std::vector<std::string> b_keys = split_key_path(b);
  std::size_t count = 0;
  while (count < a_keys.size() && count < b_keys.size() && a_keys[count] == b_keys[count]) {
    ++count;
  }
  return count;
}

struct SweepEntry {
  std::string key_path;
  YAML::Node key;     // the `key.path:` node, where errors it causes are reported
  YAML::Node values;  // its list
};

// The variant errors in nodes the sweep created have no position in the file: they are put at
// the sweep key that created them. The others name the variant they occur in.
InputError attribute(InputError error, const std::vector<SweepEntry>& entries,
                     const std::string& variant) {
  if (error.line != 0) {
    error.message += " (in sweep variant " + variant + ")";
    return error;
  }
  const SweepEntry* cause = &entries.front();
  for (const SweepEntry& entry : entries) {
    if (common_prefix_keys(entry.key_path, error.key_path) >
        common_prefix_keys(cause->key_path, error.key_path)) {
      cause = &entry;
    }
  }
  const SourcePosition position = position_of(cause->key);
  error.line = position.line;
  error.column = position.column;
  error.message += " (set by sweep key '" + cause->key_path + "')";
  return error;
}

// The same problem usually shows in many variants: keep the first report of each.
void append_unique(std::vector<InputError>* errors, InputError error,
                   std::vector<std::string>* seen, const std::string& identity) {
  if (std::find(seen->begin(), seen->end(), identity) != seen->end()) return;
  seen->push_back(identity);
  errors->push_back(std::move(error));
}

}  // namespace

std::string variant_name(const std::string& base_name, const SweepPoint& point) {
  std::string name = base_name;
  for (const auto& [key_path, value] : point) name += "__" + key_path + "=" + value;
  return name;
}

namespace {

// The variant with value digits[a] on each axis a, number `index` of `count`: appended to
// *variants, or its errors to *errors. False when the scenario's own text no longer parses (its
// errors replace *errors).
bool load_variant(const Scenario& scenario, const std::vector<std::size_t>& digits, std::size_t index,
                  std::size_t count, std::vector<Scenario>* variants, std::vector<InputError>* errors,
                  std::vector<std::string>* seen_errors) {
  // A fresh parse per variant: YAML::Clone drops the marks that errors are reported at.
  Loaded<YAML::Node> parsed = parse_yaml_text(scenario.source_yaml, scenario.source_file);
  if (!parsed.ok()) {
    *errors = std::move(parsed.errors);
    return false;
  }
  const YAML::Node root = *parsed.value;
  // In scenario.sweep's order, which the loader took from this same document.
  std::vector<SweepEntry> entries;
  for (const SweepAxis& axis : scenario.sweep) {
    for (const auto& entry : root["sweep"]) {
      if (entry.first.Scalar() == axis.key_path) {
        entries.push_back({axis.key_path, entry.first, entry.second});
      }
    }
  }
  SweepPoint point(scenario.sweep.size());
  std::vector<YAML::Node> values(scenario.sweep.size());
  for (std::size_t a = 0; a < scenario.sweep.size(); ++a) {
    point[a] = {scenario.sweep[a].key_path, scenario.sweep[a].values[digits[a]]};
    values[a] = entries[a].values[digits[a]];
  }
  const std::string name = variant_name(scenario.name, point);

  YAML::Node document = root;
  document.remove("sweep");
  document["name"] = name;
  bool applied = true;
  for (std::size_t a = 0; a < entries.size(); ++a) {
    const std::string problem = set_at_key_path(document, entries[a].key_path, values[a]);
    if (problem.empty()) continue;
    InputError error = error_at(scenario.source_file, entries[a].key,
                                join_key_path("sweep", entries[a].key_path), problem);
    append_unique(errors, error, seen_errors, error.format());
    applied = false;
  }
  if (!applied) return true;

  YAML::Emitter emitter;
  emitter << document;
  Loaded<Scenario> variant = load_scenario_document(document, scenario.source_file,
                                                    std::string(emitter.c_str()) + "\n");
  for (const InputError& error : variant.errors) {
    // One report per place and key: a problem such as a too long variant name shows in every
    // variant with another text.
    const std::string place = std::to_string(error.line) + ":" + std::to_string(error.column) + ":" + error.key_path;
    append_unique(errors, attribute(error, entries, name), seen_errors, place);
  }
  if (!variant.ok()) return true;
  variant.value->base_name = scenario.name;
  variant.value->source_sha256 = scenario.source_sha256;
  variant.value->sweep_point = std::move(point);
  variant.value->variant_index = index;
  variant.value->variant_count = count;
  // The first variant takes every axis's first value: the file's nominal case.
  std::vector<VideoSpec>& videos = variant.value->videos;
  if (index > 0) {
    videos.erase(std::remove_if(videos.begin(), videos.end(), [](const VideoSpec& v) { return v.first_variant_only; }),
                 videos.end());
  }
  variants->push_back(std::move(*variant.value));
  return true;
}

// The grid's size, or nothing once it passes kMaxSweepVariants (64 keys of 2 values would
// overflow a size_t to 0).
std::optional<std::size_t> variant_count(const std::vector<SweepAxis>& sweep) {
  std::size_t count = 1;
  for (const SweepAxis& axis : sweep) {
    if (axis.values.size() > kMaxSweepVariants / count) return std::nullopt;
    count *= axis.values.size();
  }
  return count;
}

}  // namespace

Loaded<std::vector<Scenario>> expand_sweep(const Scenario& scenario) {
  if (scenario.sweep.empty()) return {std::vector<Scenario>{scenario}, {}};
  std::vector<Scenario> variants;
  std::vector<InputError> errors;
  std::vector<std::string> seen_errors;
  const std::size_t axes = scenario.sweep.size();
  const std::optional<std::size_t> count = variant_count(scenario.sweep);
  if (count) {
    for (std::size_t index = 0; index < *count; ++index) {
      // Mixed-radix digits of index, the last axis varying fastest.
      std::vector<std::size_t> digits(axes);
      std::size_t rest = index;
      for (std::size_t a = axes; a-- > 0;) {
        digits[a] = rest % scenario.sweep[a].values.size();
        rest /= scenario.sweep[a].values.size();
      }
      if (!load_variant(scenario, digits, index, *count, &variants, &errors, &seen_errors)) {
        return {std::nullopt, std::move(errors)};
      }
    }
  } else {
    Loaded<YAML::Node> parsed = parse_yaml_text(scenario.source_yaml, scenario.source_file);
    if (!parsed.ok()) return {std::nullopt, std::move(parsed.errors)};
    std::string sizes;
    for (const SweepAxis& axis : scenario.sweep) {
      sizes += (sizes.empty() ? "" : " x ") + std::to_string(axis.values.size());
    }
    errors.push_back(error_at(scenario.source_file, (*parsed.value)["sweep"], "sweep",
                              "more than " + std::to_string(kMaxSweepVariants) + " variants (" +
                                  sizes + "); split the sweep into several files"));
    // Still check every key and value: each value once, with the other axes at their first.
    for (std::size_t a = 0; a < axes; ++a) {
      for (std::size_t v = a == 0 ? 0 : 1; v < scenario.sweep[a].values.size(); ++v) {
        std::vector<std::size_t> digits(axes, 0);
        digits[a] = v;
        // Only for its errors: the grid is refused as a whole, so no index is ever used.
        if (!load_variant(scenario, digits, 0, 0, &variants, &errors, &seen_errors)) {
          return {std::nullopt, std::move(errors)};
        }
      }
    }
  }
  if (!errors.empty()) {
    std::stable_sort(errors.begin(), errors.end(), [](const InputError& a, const InputError& b) {
      return std::tie(a.line, a.column) < std::tie(b.line, b.column);
    });
    return {std::nullopt, std::move(errors)};
  }
  return {std::move(variants), {}};
}

Loaded<std::vector<Scenario>> load_scenario_variants(const std::string& path) {
  Loaded<Scenario> scenario = load_scenario_file(path);
  if (!scenario.ok()) return {std::nullopt, std::move(scenario.errors)};
  return expand_sweep(*scenario.value);
}

std::vector<InputError> duplicate_names(const std::vector<Scenario>& scenarios) {
  std::vector<InputError> errors;
  std::map<std::string, const Scenario*> first_by_name;
  for (const Scenario& scenario : scenarios) {
    const auto [first, inserted] = first_by_name.emplace(scenario.name, &scenario);
    if (inserted) continue;
    const Scenario& other = *first->second;
    errors.push_back({scenario.source_file, scenario.name_line, scenario.name_column, "name",
                      "'" + scenario.name + "' is also the name of a scenario in " +
                          other.source_file + ":" + std::to_string(other.name_line) +
                          ": names must be unique in a batch"});
  }
  return errors;
}

std::optional<Shard> parse_shard(std::string_view text, std::string* error) {
  const auto fail = [error](const char* why) -> std::optional<Shard> {
    *error = why;
    return std::nullopt;
  };
  // Whole numbers of at most 9 digits fit an int.
  const auto whole_number = [](std::string_view digits) -> std::optional<int> {
    if (digits.empty() || digits.size() > 9) return std::nullopt;
    int value = 0;
    for (char c : digits) {
      if (!std::isdigit(static_cast<unsigned char>(c))) return std::nullopt;
      value = 10 * value + (c - '0');
    }
    return value;
  };
  const std::size_t slash = text.find('/');
  if (slash == std::string_view::npos) return fail("expected K/N, e.g. 2/4");
  const std::optional<int> index = whole_number(text.substr(0, slash));
  const std::optional<int> count = whole_number(text.substr(slash + 1));
  if (!index || !count) return fail("expected K/N with K and N whole numbers, e.g. 2/4");
  if (*count < 1) return fail("N must be at least 1");
  if (*index < 1 || *index > *count) return fail("K must be in 1..N (K counts from 1)");
  return Shard{*index, *count};
}

}  // namespace ltsim::tools
