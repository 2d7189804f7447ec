#include "aar/yaml_reader.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace aar {
namespace {

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

// Parses a YAML scalar as a number. yaml-cpp would also accept "1e3x" loosely in some versions; we
// use strtod on the whole text.
std::optional<double> parse_number(const YAML::Node& n) {
  if (!n.IsScalar()) {
    return std::nullopt;
  }
  const std::string& t = n.Scalar();
  if (t.empty()) {
    return std::nullopt;
  }
  if (t == ".inf" || t == "-.inf" || t == ".nan" || t == ".NaN") {
    return std::nullopt;  // non-finite numbers are never valid input here
  }
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (end != t.c_str() + t.size() || !std::isfinite(v)) {
    return std::nullopt;
  }
  return v;
}

}  // namespace

bool Range::contains(double v) const {
  const bool lo_ok = lo_open ? v > lo : v >= lo;
  const bool hi_ok = hi_open ? v < hi : v <= hi;
  return lo_ok && hi_ok;
}

std::string Range::describe() const {
  const bool no_lo = lo <= -1e299, no_hi = hi >= 1e299;
  if (no_lo && no_hi) {
    return "a number";
  }
  if (no_hi) {
    return std::string("a number ") + (lo_open ? "> " : ">= ") + fmt(lo);
  }
  if (no_lo) {
    return std::string("a number ") + (hi_open ? "< " : "<= ") + fmt(hi);
  }
  return std::string("a number in ") + (lo_open ? "(" : "[") + fmt(lo) + ", " + fmt(hi) +
         (hi_open ? ")" : "]");
}

std::string describe_node(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) {
    return "nothing (null)";
  }
  if (n.IsScalar()) {
    return "'" + n.Scalar() + "'";
  }
  if (n.IsSequence()) {
    return "a sequence of " + std::to_string(n.size());
  }
  return "a mapping";
}

// ---- YamlFile ----------------------------------------------------------------------------------

YamlFile YamlFile::parse(const std::string& text, const std::string& name) {
  YamlFile f;
  f.path_ = name;
  try {
    f.root_ = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError({name, e.mark.line + 1, e.mark.column + 1}, "YAML syntax error: " + e.msg);
  }
  if (!f.root_.IsMap()) {
    throw InputError({name, 1, 1}, "(top level)", describe_node(f.root_), "a mapping of sections");
  }
  return f;
}

YamlFile YamlFile::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw InputError({path, 0, 0}, "cannot open the file (does it exist, is it readable?)");
  }
  std::stringstream ss;
  ss << in.rdbuf();
  return parse(ss.str(), path);
}

YamlMap YamlFile::root() const {
  const std::string p = path_;
  return YamlMap(root_, "", [p](const YAML::Node& n) { return mark_location(p, n); });
}

SourceLocation mark_location(const std::string& file, const YAML::Node& n) {
  SourceLocation l{file, 0, 0};
  const YAML::Mark m = n.Mark();
  if (m.line >= 0) {
    l.line = m.line + 1;
    l.column = m.column + 1;
  }
  return l;
}

// ---- YamlMap -----------------------------------------------------------------------------------

YamlMap::YamlMap(YAML::Node node, std::string path, SourceOf source_of)
    : node_(std::move(node)),
      path_(std::move(path)),
      source_of_(std::move(source_of)),
      read_(std::make_shared<std::set<std::string>>()),
      children_(std::make_shared<std::vector<YamlMap>>()) {}

SourceLocation YamlMap::loc(const YAML::Node& n, const SourceOf& source_of) {
  return source_of(n);
}

SourceLocation YamlMap::location() const {
  return loc(node_, source_of_);
}

SourceLocation YamlMap::location_of(const std::string& key) const {
  if (!key.empty() && node_.IsMap()) {
    for (const auto& kv : node_) {
      if (kv.first.Scalar() == key) {
        return loc(kv.second.IsNull() ? kv.first : kv.second, source_of_);
      }
    }
  }
  return location();
}

std::string YamlMap::key_path(const std::string& key) const {
  if (key.empty()) {
    return path_.empty() ? "(top level)" : path_;
  }
  return path_.empty() ? key : path_ + "." + key;
}

InputError YamlMap::error(const std::string& key, const std::string& found,
                          const std::string& expected) const {
  return InputError(location_of(key), key_path(key), found, expected);
}

InputError YamlMap::error_here(const std::string& message) const {
  return InputError(location(), key_path("") + ": " + message);
}

bool YamlMap::has(const std::string& key) const {
  return node_.IsMap() && node_[key].IsDefined() && !node_[key].IsNull();
}

YAML::Node YamlMap::get(const std::string& key) const {
  read_->insert(key);
  const YAML::Node n = node_[key];
  if (!n.IsDefined()) {
    throw InputError(location(), key_path(key), "no such key", "a required key '" + key + "'");
  }
  return n;
}

double YamlMap::number(const std::string& key, const Range& range) const {
  const YAML::Node n = get(key);
  const auto v = parse_number(n);
  if (!v) {
    throw error(key, describe_node(n), range.describe());
  }
  if (!range.contains(*v)) {
    throw error(key, fmt(*v), range.describe());
  }
  return *v;
}

double YamlMap::number_or(const std::string& key, double fallback, const Range& range) const {
  read_->insert(key);
  return has(key) ? number(key, range) : fallback;
}

std::optional<double> YamlMap::optional_number(const std::string& key, const Range& range) const {
  read_->insert(key);
  if (!has(key)) {
    return std::nullopt;
  }
  return number(key, range);
}

long long YamlMap::integer(const std::string& key, const Range& range) const {
  const double v = number(key, range);
  if (std::floor(v) != v || std::abs(v) > 9e15) {
    throw error(key, fmt(v), "a whole number");
  }
  return static_cast<long long>(v);
}

long long YamlMap::integer_or(const std::string& key, long long fallback,
                              const Range& range) const {
  read_->insert(key);
  return has(key) ? integer(key, range) : fallback;
}

bool YamlMap::boolean(const std::string& key) const {
  const YAML::Node n = get(key);
  if (n.IsScalar()) {
    const std::string& t = n.Scalar();
    if (t == "true") {
      return true;
    }
    if (t == "false") {
      return false;
    }
  }
  throw error(key, describe_node(n), "true or false");
}

bool YamlMap::boolean_or(const std::string& key, bool fallback) const {
  read_->insert(key);
  return has(key) ? boolean(key) : fallback;
}

std::string YamlMap::string(const std::string& key) const {
  const YAML::Node n = get(key);
  if (!n.IsScalar()) {
    throw error(key, describe_node(n), "a string");
  }
  return n.Scalar();
}

std::string YamlMap::string_or(const std::string& key, const std::string& fallback) const {
  read_->insert(key);
  return has(key) ? string(key) : fallback;
}

std::string YamlMap::path_value(const std::string& key) const {
  const std::string v = string(key);
  if (v.empty()) {
    throw error(key, "an empty string", "a file path");
  }
  const std::filesystem::path p(v);
  if (p.is_absolute()) {
    return v;
  }
  const std::filesystem::path base = std::filesystem::path(location_of(key).file).parent_path();
  return (base / p).lexically_normal().string();
}

std::string YamlMap::existing_file(const std::string& key) const {
  const std::string p = path_value(key);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(p, ec)) {
    throw error(key, "'" + string(key) + "' (" + p + " does not exist)",
                "an existing file (relative paths are taken from the folder of the file that "
                "sets the key)");
  }
  return p;
}

std::string YamlMap::choice(const std::string& key, const std::vector<std::string>& choices) const {
  const std::string v = string(key);
  for (const auto& c : choices) {
    if (c == v) {
      return v;
    }
  }
  std::string list;
  for (std::size_t i = 0; i < choices.size(); ++i) {
    list += (i ? (i + 1 == choices.size() ? " or " : ", ") : "") + ("'" + choices[i] + "'");
  }
  throw error(key, "'" + v + "'", "one of " + list);
}

std::string YamlMap::choice_or(const std::string& key, const std::vector<std::string>& choices,
                               const std::string& fallback) const {
  read_->insert(key);
  return has(key) ? choice(key, choices) : fallback;
}

std::vector<double> YamlMap::numbers(const std::string& key, int size, const Range& each) const {
  const YAML::Node n = get(key);
  const std::string expected =
      size >= 0 ? "a sequence of " + std::to_string(size) + " numbers" : "a sequence of numbers";
  if (!n.IsSequence() || (size >= 0 && static_cast<int>(n.size()) != size)) {
    throw error(key, describe_node(n), expected);
  }
  std::vector<double> out;
  out.reserve(n.size());
  for (std::size_t i = 0; i < n.size(); ++i) {
    const auto v = parse_number(n[i]);
    const std::string item = key_path(key) + "[" + std::to_string(i) + "]";
    if (!v) {
      throw InputError(loc(n[i], source_of_), item, describe_node(n[i]), each.describe());
    }
    if (!each.contains(*v)) {
      throw InputError(loc(n[i], source_of_), item, fmt(*v), each.describe());
    }
    out.push_back(*v);
  }
  return out;
}

Vec3 YamlMap::vec3(const std::string& key, const Range& each) const {
  const auto v = numbers(key, 3, each);
  return Vec3(v[0], v[1], v[2]);
}

Vec3 YamlMap::vec3_or(const std::string& key, const Vec3& fallback, const Range& each) const {
  read_->insert(key);
  return has(key) ? vec3(key, each) : fallback;
}

YamlMap YamlMap::map(const std::string& key) const {
  const YAML::Node n = get(key);
  if (!n.IsMap()) {
    throw error(key, describe_node(n), "a mapping");
  }
  YamlMap child(n, key_path(key), source_of_);
  children_->push_back(child);
  return child;
}

std::optional<YamlMap> YamlMap::optional_map(const std::string& key) const {
  read_->insert(key);
  if (!has(key)) {
    return std::nullopt;
  }
  return map(key);
}

std::vector<YamlMap> YamlMap::maps(const std::string& key) const {
  const YAML::Node n = get(key);
  if (!n.IsSequence()) {
    throw error(key, describe_node(n), "a sequence of mappings");
  }
  std::vector<YamlMap> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string item = key_path(key) + "[" + std::to_string(i) + "]";
    if (!n[i].IsMap()) {
      throw InputError(loc(n[i], source_of_), item, describe_node(n[i]), "a mapping");
    }
    YamlMap child(n[i], item, source_of_);
    children_->push_back(child);
    out.push_back(child);
  }
  return out;
}

std::vector<std::string> YamlMap::keys() const {
  std::vector<std::string> out;
  if (node_.IsMap()) {
    for (const auto& kv : node_) {
      out.push_back(kv.first.Scalar());
    }
  }
  return out;
}

void YamlMap::finish(const std::vector<std::string>& known) const {
  if (!node_.IsMap()) {
    return;
  }
  for (const auto& kv : node_) {
    const std::string k = kv.first.Scalar();
    if (!read_->count(k)) {
      std::string expected = "no such key here";
      const auto& allowed =
          known.empty() ? std::vector<std::string>(read_->begin(), read_->end()) : known;
      if (!allowed.empty()) {
        expected = "one of the known keys:";
        for (const auto& a : allowed) {
          expected += " " + a;
        }
      }
      SourceLocation where = loc(kv.first, source_of_);
      if (where.line == 0) {  // a key made by --set has no mark; its value knows the source
        where = loc(kv.second, source_of_);
      }
      throw InputError(where, key_path(k), "unknown key '" + k + "'", expected);
    }
  }
}

void YamlMap::finish_all() const {
  finish();
  for (const auto& c : *children_) {
    c.finish_all();
  }
}

}  // namespace aar
