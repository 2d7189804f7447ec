#include "aar/wake/wake_table.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string_view>
#include <system_error>

#include "aar/assets/asset_cache.hpp"
#include "aar/io/input_error.hpp"
#include "aar/io/input_file.hpp"
#include "aar/io/number_text.hpp"

namespace aar {
namespace {

constexpr const char* kMagic = "boomsim-wake-table";
constexpr int kVersion = 1;

// Splits a line into whitespace-separated tokens, remembering each token's 1-based column.
struct Token {
  std::string text;
  int column = 0;
};
bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r';
}

std::vector<Token> tokens_of(std::string_view line) {
  std::vector<Token> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_space(line[i])) ++i;
    if (i >= line.size()) break;
    const std::size_t start = i;
    while (i < line.size() && !is_space(line[i])) ++i;
    out.push_back({std::string(line.substr(start, i - start)), static_cast<int>(start) + 1});
  }
  return out;
}

// A finite number spanning [first, last), in std::from_chars's syntax (a decimal in fixed or
// exponent form, an optional leading '-'), or false.
bool read_number(const char* first, const char* last, double* v) {
  const auto r = std::from_chars(first, last, *v);
  return first != last && r.ec == std::errc() && r.ptr == last && std::isfinite(*v);
}

// The same for a whole token, or nullopt.
std::optional<double> to_number(const std::string& t) {
  double v = 0.0;
  if (!read_number(t.data(), t.data() + t.size(), &v)) return std::nullopt;
  return v;
}

class Parser {
 public:
  Parser(std::string_view text, std::string name) : text_(text), name_(std::move(name)) {}

  WakeTable parse() {
    WakeTable t;
    auto first = next_line();
    if (!first || first->size() != 2 || (*first)[0].text != kMagic ||
        (*first)[1].text != std::to_string(kVersion)) {
      fail(line_, "the first line", first ? join(*first) : "an empty file",
           std::string("'") + kMagic + " " + std::to_string(kVersion) + "'");
    }
    std::vector<double>* axes[3] = {&t.x_m, &t.y_m, &t.z_m};
    const char* axis_names[3] = {"x_m", "y_m", "z_m"};
    int axes_read = 0;
    while (true) {
      auto toks = next_line();
      if (!toks) fail(line_, "the header", "the end of the file", "a 'data' line");
      const std::string& kw = (*toks)[0].text;
      if (kw == "param") {
        if (toks->size() < 2) fail(line_, "param", "no key", "'param <key> <value>'");
        std::string value;
        for (std::size_t i = 2; i < toks->size(); ++i)
          value += (i > 2 ? " " : "") + (*toks)[i].text;
        t.params.emplace_back((*toks)[1].text, value);
      } else if (kw == "axis") {
        if (axes_read == 3) fail(line_, "axis", "a fourth axis line", "exactly 3 (x_m, y_m, z_m)");
        read_axis(*toks, axis_names[axes_read], axes[axes_read]);
        ++axes_read;
      } else if (kw == "data") {
        if (axes_read != 3) {
          fail(line_, "data", "'data' after " + std::to_string(axes_read) + " axis lines",
               "the axis lines x_m, y_m and z_m first");
        }
        read_data(*toks, &t);
        break;
      } else {
        fail(line_, "the header", "'" + kw + "' at column " + std::to_string((*toks)[0].column),
             "'param', 'axis' or 'data'");
      }
    }
    auto end = next_line();
    if (!end || end->size() != 1 || (*end)[0].text != "end") {
      fail(line_, "the end of the data",
           end ? "'" + join(*end) + "' (more data lines than declared?)" : "the end of the file",
           "'end' after the " + std::to_string(t.node_count()) + " data lines");
    }
    if (auto extra = next_line()) fail(line_, "after 'end'", "'" + join(*extra) + "'", "nothing");
    return t;
  }

 private:
  [[noreturn]] void fail(int line, const std::string& what, const std::string& found,
                         const std::string& expected, int column = 1) const {
    throw InputError({name_, line, column}, what, found, expected);
  }
  static std::string join(const std::vector<Token>& toks) {
    std::string s;
    for (std::size_t i = 0; i < toks.size(); ++i) s += (i ? " " : "") + toks[i].text;
    return s;
  }
  // The next line of the text (without its '\n'); false at the end.
  bool raw_line(std::string_view* line) {
    if (pos_ >= text_.size()) return false;
    const std::size_t nl = text_.find('\n', pos_);
    const std::size_t end = nl == std::string_view::npos ? text_.size() : nl;
    *line = text_.substr(pos_, end - pos_);
    pos_ = nl == std::string_view::npos ? text_.size() : nl + 1;
    return true;
  }
  // The next line that is neither blank nor a comment, as text; false at the end (line_ counts
  // every line, and one more at the end, as next_line).
  bool significant_line(std::string_view* line) {
    while (raw_line(line)) {
      ++line_;
      std::size_t i = 0;
      while (i < line->size() && is_space((*line)[i])) ++i;
      if (i < line->size() && (*line)[i] != '#') return true;
    }
    ++line_;
    return false;
  }
  // The next line that is neither blank nor a comment, split into tokens; nullopt at the end.
  std::optional<std::vector<Token>> next_line() {
    std::string_view line;
    if (!significant_line(&line)) return std::nullopt;
    return tokens_of(line);
  }
  // A data line as exactly three finite numbers separated by blanks, without allocating; false
  // if it is anything else (the caller then reads it token by token and says what is wrong).
  static bool fast_data_line(std::string_view line, Vec3* v) {
    const char* p = line.data();
    const char* const end = p + line.size();
    for (int c = 0; c < 3; ++c) {
      while (p < end && is_space(*p)) ++p;
      const char* const start = p;
      while (p < end && !is_space(*p)) ++p;
      if (!read_number(start, p, &(*v)[c])) return false;
    }
    while (p < end && is_space(*p)) ++p;
    return p == end;
  }

  void read_axis(const std::vector<Token>& toks, const char* expected_name,
                 std::vector<double>* axis) {
    const std::string what = std::string("axis ") + expected_name;
    if (toks.size() < 2 || toks[1].text != expected_name) {
      fail(line_, what, toks.size() < 2 ? "no axis name" : "axis '" + toks[1].text + "'",
           std::string("axis '") + expected_name + "' (axes in the order x_m, y_m, z_m)",
           toks.size() < 2 ? 1 : toks[1].column);
    }
    const auto n = toks.size() >= 3 ? to_number(toks[2].text) : std::nullopt;
    if (!n || *n < 2 || *n != std::floor(*n) || *n > 1e6) {
      fail(line_, what, toks.size() >= 3 ? "count '" + toks[2].text + "'" : "no count",
           "a whole number of points >= 2", toks.size() >= 3 ? toks[2].column : 1);
    }
    const auto count = static_cast<std::size_t>(*n);
    if (toks.size() - 3 != count) {
      fail(line_, what, std::to_string(toks.size() - 3) + " values",
           std::to_string(count) + " values, as declared");
    }
    for (std::size_t i = 0; i < count; ++i) {
      const Token& tk = toks[3 + i];
      const auto v = to_number(tk.text);
      if (!v) {
        fail(line_, what + "[" + std::to_string(i) + "]", "'" + tk.text + "'", "a finite number",
             tk.column);
      }
      if (!(std::abs(*v) <= kMaxWakeCoordinate_m)) {
        fail(line_, what + "[" + std::to_string(i) + "]", format_double(*v),
             "a coordinate within +-" + format_double(kMaxWakeCoordinate_m) + " m", tk.column);
      }
      if (i > 0 && !(*v > axis->back())) {
        fail(line_, what + "[" + std::to_string(i) + "]",
             format_double(*v) + " after " + format_double(axis->back()),
             "strictly increasing values (a value > " + format_double(axis->back()) + ")",
             tk.column);
      }
      if (i > 0 && !(*v - axis->back() >= kMinWakeStep_m)) {
        fail(line_, what + "[" + std::to_string(i) + "]",
             format_double(*v) + " after " + format_double(axis->back()),
             "values at least " + format_double(kMinWakeStep_m) + " m apart", tk.column);
      }
      axis->push_back(*v);
    }
  }

  void read_data(const std::vector<Token>& toks, WakeTable* t) {
    const std::size_t nodes = t->node_count();
    const std::string dims = std::to_string(t->x_m.size()) + " x " + std::to_string(t->y_m.size()) +
                             " x " + std::to_string(t->z_m.size());
    if (toks.size() != 5 || toks[1].text != "u_mps" || toks[2].text != "v_mps" ||
        toks[3].text != "w_mps") {
      fail(line_, "data", "'" + join(toks) + "'",
           "'data u_mps v_mps w_mps " + std::to_string(nodes) + "'");
    }
    const auto n = to_number(toks[4].text);
    if (!n || *n != static_cast<double>(nodes)) {
      fail(line_, "data", "a count of '" + toks[4].text + "'",
           std::to_string(nodes) + " (= " + dims + " nodes)", toks[4].column);
    }
    // The counts are the file's word only: before anything is allocated for the data, the text
    // left must be able to hold it (a data line is at least "0 0 0\n").
    const std::size_t left = text_.size() - pos_;
    if (nodes > kMaxWakeNodes || nodes > left / 6) {
      fail(line_, "data",
           std::to_string(nodes) + " nodes (= " + dims + ") in " + std::to_string(left) +
               " bytes of data",
           "at most " + std::to_string(kMaxWakeNodes) + " nodes, each a data line of the file");
    }
    t->v_TB_mps.reserve(nodes);
    const std::size_t ny = t->y_m.size(), nz = t->z_m.size();
    for (std::size_t k = 0; k < nodes; ++k) {
      std::string_view line;
      const bool have = significant_line(&line);
      Vec3 v;
      if (have && fast_data_line(line, &v)) {
        t->v_TB_mps.push_back(v);
        continue;
      }
      // Not three plain numbers: read the line again token by token, as the header lines are.
      const std::size_t ix = k / (ny * nz), iy = (k / nz) % ny, iz = k % nz;
      const std::string node =
          "data line " + std::to_string(k + 1) + " (node x_m=" + format_double(t->x_m[ix]) +
          ", y_m=" + format_double(t->y_m[iy]) + ", z_m=" + format_double(t->z_m[iz]) + ")";
      std::optional<std::vector<Token>> row;
      if (have) row = tokens_of(line);
      if (!row || (row->size() == 1 && (*row)[0].text == "end")) {
        fail(line_, "data", std::to_string(k) + " data lines",
             std::to_string(nodes) + " data lines (= " + dims + " nodes)");
      }
      if (row->size() != 3) {
        fail(line_, node, std::to_string(row->size()) + " values", "3 values (u_mps v_mps w_mps)");
      }
      for (int c = 0; c < 3; ++c) {
        const auto x = to_number((*row)[c].text);
        if (!x) {
          fail(line_, node, "'" + (*row)[c].text + "'", "a finite number", (*row)[c].column);
        }
        v[c] = *x;
      }
      t->v_TB_mps.push_back(v);
    }
  }

  std::string_view text_;
  std::size_t pos_ = 0;
  std::string name_;
  int line_ = 0;
};

}  // namespace

std::optional<std::string> WakeTable::param(const std::string& key) const {
  for (const auto& kv : params) {
    if (kv.first == key) return kv.second;
  }
  return std::nullopt;
}

std::optional<double> WakeTable::param_number(const std::string& key) const {
  const auto v = param(key);
  return v ? to_number(*v) : std::nullopt;
}

WakeTable parse_wake_table(const std::string& text, const std::string& name) {
  return Parser(text, name).parse();
}

WakeTable read_wake_table(const std::string& path) {
  return parse_wake_table(read_input_file(path, kMaxWakeTableFileBytes, "a wake table"), path);
}

std::shared_ptr<const WakeTable> shared_wake_table(const std::string& path) {
  return AssetCache::process().get<WakeTable>("wake_table", path, "", [&] {
    return std::make_shared<const WakeTable>(read_wake_table(path));
  });
}

std::string format_wake_table(const WakeTable& t) {
  if (t.v_TB_mps.size() != t.node_count()) {
    throw std::invalid_argument("format_wake_table: data size does not match the axes");
  }
  std::string out;
  out.reserve(t.node_count() * 32 + 4096);
  out += std::string(kMagic) + " " + std::to_string(kVersion) + "\n";
  out +=
      "# Induced air velocity of a tanker wake in tanker body axes TB (x forward, y right, z "
      "down,\n"
      "# origin at the tanker CG); w > 0 is downwash. Format: docs/wake.md.\n"
      "# Data: one node per line, z fastest, then y, then x.\n";
  for (const auto& kv : t.params) out += "param " + kv.first + " " + kv.second + "\n";
  const std::vector<double>* axes[3] = {&t.x_m, &t.y_m, &t.z_m};
  const char* names[3] = {"x_m", "y_m", "z_m"};
  for (int a = 0; a < 3; ++a) {
    out += std::string("axis ") + names[a] + " " + std::to_string(axes[a]->size());
    for (double v : *axes[a]) out += " " + format_double(v);
    out += "\n";
  }
  out += "data u_mps v_mps w_mps " + std::to_string(t.node_count()) + "\n";
  char buf[128];
  for (const Vec3& v : t.v_TB_mps) {
    std::snprintf(buf, sizeof(buf), "%.7g %.7g %.7g\n", v.x(), v.y(), v.z());
    out += buf;
  }
  out += "end\n";
  return out;
}

void write_wake_table(const WakeTable& t, const std::string& path) {
  const std::string text = format_wake_table(t);
  const std::string tmp = path + ".partial";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw std::runtime_error("cannot write " + tmp);
    f << text;
    if (!f.flush()) throw std::runtime_error("cannot write " + tmp);
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace aar
