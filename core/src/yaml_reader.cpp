#include "windpitch/config/yaml_reader.hpp"

#include <cmath>
#include <filesystem>
#include <sstream>
#include <system_error>
#include <vector>

#include "windpitch/config_path.hpp"

namespace windpitch::config {
namespace {

std::string number_text(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

// `overrides` laid over `base`: maps merge key by key, anything else is
// replaced.
YAML::Node merged(const YAML::Node& base, const YAML::Node& overrides) {
  if (!base.IsMap() || !overrides.IsMap()) return YAML::Clone(overrides);
  YAML::Node out = YAML::Clone(base);
  for (const auto& kv : overrides) {
    const std::string key = kv.first.as<std::string>();
    out[key] = out[key].IsDefined() ? merged(out[key], kv.second) : YAML::Clone(kv.second);
  }
  return out;
}

// A file's mapping, with `inherits: OTHER` (relative to the file) resolved.
YAML::Node load_mapping(const std::string& path, int depth) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw ConfigError(path + ": cannot open");
  } catch (const YAML::Exception& e) {
    throw ConfigError(path + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
  if (!root.IsMap()) throw ConfigError(path + ": expected a mapping of keys at the top");
  if (!root["inherits"].IsDefined()) return root;
  if (!root["inherits"].IsScalar()) throw ConfigError(path + ": inherits: expected a file name");
  if (depth >= 8) throw ConfigError(path + ": inherits: more than 8 levels (a cycle?)");
  const std::filesystem::path parent = std::filesystem::path(path).parent_path() / root["inherits"].as<std::string>();
  YAML::Node own = YAML::Clone(root);
  own.remove("inherits");
  return merged(load_mapping(parent.string(), depth + 1), own);
}

}  // namespace

YamlMap YamlMap::load_file(const std::string& path) { return YamlMap(load_mapping(path, 0), path, ""); }

YamlMap::YamlMap(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {}

void YamlMap::fail(const std::string& key, const std::string& problem) const {
  const YAML::Node value = node_[key];
  fail_at(key, problem, value.IsDefined() ? value.Mark().line : node_.Mark().line);
}

void YamlMap::fail_at(const std::string& key, const std::string& problem, int line) const {
  const std::string where = path_.empty() ? key : path_ + "." + key;
  // yaml-cpp counts lines from 0, and -1 where it knows none (a merged node).
  const std::string at = line >= 0 ? ":" + std::to_string(line + 1) : "";
  throw ConfigError(file_ + at + ": " + where + ": " + problem);
}

bool YamlMap::has(const std::string& key) const {
  read_.insert(key);  // a key asked about is a known one, even when null (a child file unsetting its parent's)
  return node_[key].IsDefined() && !node_[key].IsNull();
}

YAML::Node YamlMap::get(const std::string& key) const {
  read_.insert(key);
  const YAML::Node n = node_[key];
  if (!n.IsDefined() || n.IsNull()) fail(key, "is required");
  return n;
}

double YamlMap::checked(const std::string& key, double v, Range r) const {
  if (!std::isfinite(v)) fail(key, "must be a finite number");
  const bool below = r.min_open ? !(v > r.min) : v < r.min;
  if (below) fail(key, std::string("must be ") + (r.min_open ? "> " : ">= ") + number_text(r.min) + ", got " + number_text(v));
  if (v > r.max) fail(key, "must be <= " + number_text(r.max) + ", got " + number_text(v));
  return v;
}

double YamlMap::number(const std::string& key, Range range) const {
  const YAML::Node n = get(key);
  double v = 0;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, v)) fail(key, "must be a number, got '" + YAML::Dump(n) + "'");
  return checked(key, v, range);
}

double YamlMap::number_or(const std::string& key, double fallback, Range range) const {
  read_.insert(key);
  return has(key) ? number(key, range) : fallback;
}

std::int64_t YamlMap::integer(const std::string& key, Range range) const {
  const YAML::Node n = get(key);
  std::int64_t v = 0;
  if (!n.IsScalar() || !YAML::convert<std::int64_t>::decode(n, v)) fail(key, "must be a whole number");
  checked(key, static_cast<double>(v), range);
  return v;
}

std::int64_t YamlMap::integer_or(const std::string& key, std::int64_t fallback, Range range) const {
  read_.insert(key);
  return has(key) ? integer(key, range) : fallback;
}

bool YamlMap::boolean_or(const std::string& key, bool fallback) const {
  read_.insert(key);
  if (!has(key)) return fallback;
  bool v = false;
  if (!YAML::convert<bool>::decode(node_[key], v)) fail(key, "must be true or false");
  return v;
}

std::string YamlMap::text(const std::string& key) const {
  const YAML::Node n = get(key);
  if (!n.IsScalar()) fail(key, "must be text");
  return n.as<std::string>();
}

std::string YamlMap::text_or(const std::string& key, const std::string& fallback) const {
  read_.insert(key);
  return has(key) ? text(key) : fallback;
}

std::string YamlMap::choice(const std::string& key, const std::vector<std::string>& choices) const {
  const std::string v = text(key);
  std::string all;
  for (const auto& c : choices) {
    if (v == c) return v;
    all += (all.empty() ? "" : ", ") + c;
  }
  fail(key, "must be one of " + all + ", got '" + v + "'");
}

std::string YamlMap::choice_or(const std::string& key, const std::string& fallback,
                               const std::vector<std::string>& choices) const {
  read_.insert(key);
  return has(key) ? choice(key, choices) : fallback;
}

YamlMap YamlMap::map(const std::string& key) const {
  const YAML::Node n = get(key);
  if (!n.IsMap()) fail(key, "must be a mapping of keys");
  return YamlMap(n, file_, path_.empty() ? key : path_ + "." + key);
}

std::vector<YamlMap> YamlMap::list_of_maps(const std::string& key) const {
  read_.insert(key);
  std::vector<YamlMap> out;
  if (!has(key)) return out;
  const YAML::Node n = node_[key];
  if (!n.IsSequence()) fail(key, "must be a list");
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string where = key + "[" + std::to_string(i) + "]";
    if (!n[i].IsMap()) fail(where, "must be a mapping of keys");
    out.emplace_back(n[i], file_, path_.empty() ? where : path_ + "." + where);
  }
  return out;
}

void YamlMap::finish() const {
  for (const auto& entry : node_) {
    const std::string key = entry.first.as<std::string>();
    if (read_.count(key) == 0) fail_at(key, "is not a known key here (a typo?)", entry.first.Mark().line);
  }
}

std::string YamlMap::path(const std::string& key, const std::string& fallback) const {
  namespace fs = std::filesystem;
  const std::string relative = fallback.empty() ? text(key) : text_or(key, fallback);
  const fs::path p(relative);
  if (p.is_absolute()) return p.string();
  std::error_code ec;
  const fs::path beside = (fs::path(file_).parent_path() / p).lexically_normal();
  if (fs::is_regular_file(beside, ec)) return beside.string();
  // A file kept outside config/ names the shipped files as they are named
  // from inside it: "../turbine/x.yaml" is config/turbine/x.yaml, and
  // "cq_table.csv" is in one of config/'s folders.
  fs::path within = p;
  while (!within.empty() && *within.begin() == "..") within = within.lexically_relative("..");
  std::vector<std::string> tried{beside.string()};
  for (const std::string& dir : config_dirs()) {
    std::vector<fs::path> candidates{fs::path(dir) / within};
    for (const fs::directory_entry& sub : fs::directory_iterator(dir, ec)) {
      if (sub.is_directory(ec)) candidates.push_back(sub.path() / within);
    }
    for (const fs::path& c : candidates) {
      if (fs::is_regular_file(c, ec)) return c.lexically_normal().string();
    }
    tried.push_back(dir);
  }
  std::string places = tried[0] + " (beside this file)";
  for (std::size_t i = 1; i < tried.size(); ++i) places += ", nor in " + tried[i] + " or its folders";
  fail(key, "'" + relative + "' is neither " + places);
}

}  // namespace windpitch::config
