#pragma once
// Reading a YAML configuration as a whole, with one message per problem that
// names the file, the key and the limit ("scenario.yaml: faults[2].end_s:
// must be >= start_s (200), got 100"). Unknown keys are errors too: a typo
// must not silently leave a default in force.

#include <yaml-cpp/yaml.h>

#include "windpitch/config/config_error.hpp"

#include <cstdint>
#include <limits>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace windpitch::config {

struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;  // true: value must be > min
};
inline Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true}; }
inline Range at_least(double min) { return {min, std::numeric_limits<double>::infinity(), false}; }
inline Range between(double min, double max) { return {min, max, false}; }

// One mapping of a YAML file. Read every key you expect, then call
// finish(), which reports any key that was not read.
class YamlMap {
 public:
  // A top-level `inherits: OTHER.yaml` (relative to the file) takes every key
  // from OTHER that this file does not set; maps merge key by key. Relative
  // paths in either resolve against this file (the one that inherits).
  static YamlMap load_file(const std::string& path);
  YamlMap(YAML::Node node, std::string file, std::string path);

  double number(const std::string& key, Range range = {}) const;
  double number_or(const std::string& key, double fallback, Range range = {}) const;
  std::int64_t integer(const std::string& key, Range range = {}) const;
  std::int64_t integer_or(const std::string& key, std::int64_t fallback, Range range = {}) const;
  bool boolean_or(const std::string& key, bool fallback) const;
  std::string text(const std::string& key) const;
  std::string text_or(const std::string& key, const std::string& fallback) const;
  // One of `choices`.
  std::string choice(const std::string& key, const std::vector<std::string>& choices) const;
  std::string choice_or(const std::string& key, const std::string& fallback, const std::vector<std::string>& choices) const;
  bool has(const std::string& key) const;
  YamlMap map(const std::string& key) const;
  std::vector<YamlMap> list_of_maps(const std::string& key) const;
  void finish() const;

  // The file the text at `key` names: absolute, or relative to this file's
  // folder, or else (a file kept outside config/ naming shipped ones) found
  // in config/ or one of its folders; fails naming every place tried. A
  // non-empty fallback is the text when the key is not there.
  std::string path(const std::string& key, const std::string& fallback = "") const;
  // Throws ConfigError "FILE:LINE: KEY: PROBLEM".
  [[noreturn]] void fail(const std::string& key, const std::string& problem) const;
  const std::string& file() const { return file_; }

 private:
  [[noreturn]] void fail_at(const std::string& key, const std::string& problem, int line) const;
  YAML::Node get(const std::string& key) const;
  double checked(const std::string& key, double value, Range range) const;

  YAML::Node node_;
  std::string file_, path_;
  mutable std::set<std::string> read_;
};

}  // namespace windpitch::config
