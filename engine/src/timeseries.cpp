#include "aar/timeseries.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "aar/output_file.hpp"
#include "aar/shortest_double.hpp"

namespace aar {
namespace {

// Rows are handed to the sink in chunks of about this many bytes.
constexpr std::size_t kStreamChunkBytes = 256 * 1024;

// format_double into buf (at least kShortestDoubleMaxChars bytes); returns the length.
std::size_t format_double_to(char* buf, double v) {
  if (std::isnan(v)) {
    std::memcpy(buf, "nan", 3);
    return 3;
  }
  if (std::isinf(v)) {
    if (v > 0) {
      std::memcpy(buf, "inf", 3);
      return 3;
    }
    std::memcpy(buf, "-inf", 4);
    return 4;
  }
  if (v == 0.0) {
    buf[0] = '0';  // also folds -0 into 0, so that signs of zero never change the bytes
    return 1;
  }
  return static_cast<std::size_t>(to_chars_shortest(buf, v) - buf);
}

void update(TimeSeries::ColumnStats& s, double v) {
  if (std::isnan(v)) {
    return;
  }
  if (std::isnan(s.min) || v < s.min) {
    s.min = v;  // the first smallest
  }
  if (std::isnan(s.max) || v >= s.max) {
    s.max = v;  // the last largest (as std::minmax_element)
  }
  if (std::isfinite(v)) {
    s.max_abs = std::max(s.max_abs, std::abs(v));
    s.any_finite = true;
  }
}

}  // namespace

std::string format_double(double v) {
  char buf[kShortestDoubleMaxChars];
  return std::string(buf, format_double_to(buf, v));
}

void TimeSeries::add_name(std::string name) {
  if (rows_ != 0) {
    throw std::logic_error("TimeSeries: columns must be added before the first sample");
  }
  names_.push_back(std::move(name));
  numeric_.emplace_back();
  text_.emplace_back();
  stats_.emplace_back();
  last_text_.emplace_back();
}

void TimeSeries::add_column(std::string name, std::function<double()> source) {
  add_name(std::move(name));
  numeric_sources_.push_back(std::move(source));
  text_sources_.emplace_back();
  is_text_.push_back(false);
}

void TimeSeries::add_text_column(std::string name, std::function<std::string()> source) {
  add_name(std::move(name));
  numeric_sources_.emplace_back();
  text_sources_.push_back(std::move(source));
  is_text_.push_back(true);
}

void TimeSeries::stream_to(OutputFile* sink) {
  if (rows_ != 0) {
    throw std::logic_error("TimeSeries: stream_to must come before the first sample");
  }
  sink_ = sink;
  pending_.clear();
  if (sink_) {
    pending_.reserve(kStreamChunkBytes + 4096);
    append_header(pending_);
  }
}

void TimeSeries::finish_stream() {
  if (sink_ && !pending_.empty()) {
    sink_->write(pending_);
    pending_.clear();
  }
}

void TimeSeries::sample() {
  if (before_sample_) {
    before_sample_();
  }
  const std::size_t n = names_.size();
  if (sink_) {
    for (std::size_t c = 0; c < n; ++c) {
      if (c) {
        pending_ += ',';
      }
      if (is_text_[c]) {
        pending_ += text_sources_[c]();
      } else {
        const double v = numeric_sources_[c]();
        update(stats_[c], v);
        append_number(pending_, v, &last_text_[c]);
      }
    }
    pending_ += '\n';
    if (pending_.size() >= kStreamChunkBytes) {
      sink_->write(pending_);
      pending_.clear();
    }
  } else {
    for (std::size_t c = 0; c < n; ++c) {
      if (is_text_[c]) {
        text_[c].push_back(text_sources_[c]());
        numeric_[c].push_back(std::numeric_limits<double>::quiet_NaN());
      } else {
        const double v = numeric_sources_[c]();
        update(stats_[c], v);
        numeric_[c].push_back(v);
      }
    }
  }
  ++rows_;
}

int TimeSeries::index_of(const std::string& name) const {
  for (std::size_t c = 0; c < names_.size(); ++c) {
    if (names_[c] == name) {
      return static_cast<int>(c);
    }
  }
  return -1;
}

const std::vector<double>& TimeSeries::values(int column) const {
  if (!keeps_history()) {
    throw std::logic_error("TimeSeries::values: the rows were streamed, not kept");
  }
  return numeric_[column];
}

void TimeSeries::append_header(std::string& out) const {
  for (std::size_t c = 0; c < names_.size(); ++c) {
    if (c) {
      out += ',';
    }
    out += names_[c];
  }
  out += '\n';
}

void TimeSeries::append_number(std::string& out, double v, LastText* last) {
  static_assert(sizeof(last->text) >= kShortestDoubleMaxChars, "room for any number");
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  if (!last->valid || last->bits != bits) {
    last->size = static_cast<unsigned char>(format_double_to(last->text, v));
    last->bits = bits;
    last->valid = true;
  }
  out.append(last->text, last->size);
}

std::string TimeSeries::to_csv() const {
  if (!keeps_history()) {
    throw std::logic_error("TimeSeries::to_csv: the rows were streamed, not kept");
  }
  std::string out;
  out.reserve((rows_ + 1) * names_.size() * 20);
  append_header(out);
  std::vector<LastText> last(names_.size());
  for (std::size_t r = 0; r < rows_; ++r) {
    for (std::size_t c = 0; c < names_.size(); ++c) {
      if (c) {
        out += ',';
      }
      if (is_text_[c]) {
        out += text_[c][r];
      } else {
        append_number(out, numeric_[c][r], &last[c]);
      }
    }
    out += '\n';
  }
  return out;
}

}  // namespace aar
