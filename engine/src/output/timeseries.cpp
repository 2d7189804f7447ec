#include "aar/output/timeseries.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string_view>

#include "aar/io/number_text.hpp"
#include "aar/io/output_file.hpp"

namespace aar {
namespace {

// Rows are handed to the sink in chunks of about this many bytes.
constexpr std::size_t kStreamChunkBytes = 256 * 1024;

constexpr std::uint64_t kFnvPrime = 1099511628211ull;

std::uint64_t digest_add(std::uint64_t h, std::uint64_t word) {
  return (h ^ word) * kFnvPrime;
}

std::uint64_t digest_add(std::uint64_t h, const std::string& text) {
  for (const char ch : text) {
    h = digest_add(h, static_cast<unsigned char>(ch));
  }
  return digest_add(h, 0x100);  // the end of the text: "ab","c" differs from "a","bc"
}

// A number's 64 bits into the digest.
std::uint64_t digest_number(std::uint64_t h, double v) {
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  return digest_add(h, bits);
}

void update(TimeSeries::ColumnStats& s, double v) {
  if (std::isnan(v)) {
    return;
  }
  // With v not NaN, !(v >= min) is "min is NaN (none yet) or v < min", in one comparison.
  if (!(v >= s.min)) {
    s.min = v;  // the first smallest
  }
  if (!(v < s.max)) {
    s.max = v;  // the last largest (as std::minmax_element)
  }
  if (std::isfinite(v)) {
    s.max_abs = std::max(s.max_abs, std::abs(v));
    s.any_finite = true;
  }
}

}  // namespace

void TimeSeries::add_name(std::string name) {
  if (rows_ != 0) {
    throw std::logic_error("TimeSeries: columns must be added before the first sample");
  }
  names_.push_back(std::move(name));
  numeric_.emplace_back();
  text_.emplace_back();
  columns_.emplace_back();
}

void TimeSeries::add_column(std::string name, std::function<double()> source) {
  add_name(std::move(name));
  columns_.back().numeric = std::move(source);
  ++numeric_columns_;
}

void TimeSeries::add_column(std::string name, const double* field) {
  if (!field) {
    throw std::invalid_argument("TimeSeries::add_column: null field for column '" + name + "'");
  }
  add_name(std::move(name));
  columns_.back().field = field;
  ++numeric_columns_;
}

void TimeSeries::add_text_column(std::string name, std::function<std::string()> source,
                                 std::vector<std::string> codes) {
  add_name(std::move(name));
  columns_.back().text = std::move(source);
  columns_.back().is_text = true;
  columns_.back().codes = std::move(codes);
}

void TimeSeries::set_digits(int significant_digits) {
  if (rows_ != 0) {
    throw std::logic_error("TimeSeries: set_digits must come before the first sample");
  }
  if (significant_digits < 0 || significant_digits > 17) {
    throw std::invalid_argument("TimeSeries::set_digits: " + std::to_string(significant_digits) +
                                " is not 0 (shortest) or 1 to 17 significant digits");
  }
  digits_ = significant_digits;
}

void TimeSeries::stream_to(OutputFile* sink) {
  if (rows_ != 0) {
    throw std::logic_error("TimeSeries: stream_to must come before the first sample");
  }
  sink_ = sink;
  binary_ = false;
  stream_used_ = 0;
  if (sink_) {
    std::string header;
    append_header(header);
    std::memcpy(stream_room(header.size()), header.data(), header.size());
    stream_used_ += header.size();
  }
}

void TimeSeries::stream_binary_to(OutputFile* sink) {
  static_assert(std::endian::native == std::endian::little,
                "the binary time history is little-endian: add a byte swap for this host");
  static_assert(std::numeric_limits<double>::is_iec559, "the binary time history is IEEE-754");
  if (rows_ != 0) {
    throw std::logic_error("TimeSeries: stream_binary_to must come before the first sample");
  }
  sink_ = sink;
  binary_ = sink != nullptr;
  stream_used_ = 0;
}

double TimeSeries::code_of(Column& col, const std::string& text) {
  for (std::size_t i = 0; i < col.codes.size(); ++i) {
    if (col.codes[i] == text) {
      return static_cast<double>(i);
    }
  }
  col.codes.push_back(text);
  return static_cast<double>(col.codes.size() - 1);
}

void TimeSeries::sample_binary(std::uint64_t* digest) {
  const std::size_t n = columns_.size();
  std::uint64_t h = *digest;
  char* p = stream_room(n * sizeof(double));
  for (std::size_t c = 0; c < n; ++c) {
    Column& col = columns_[c];
    double v;
    if (col.is_text) {
      const std::string s = col.text();
      h = digest_add(h, s);
      v = code_of(col, s);
    } else {
      v = value_of(col);
      update(col.stats, v);
      h = digest_number(h, v);
    }
    std::memcpy(p, &v, sizeof v);
    p += sizeof v;
  }
  stream_used_ = static_cast<std::size_t>(p - stream_buf_.get());
  if (stream_used_ >= kStreamChunkBytes) {
    flush_stream();
  }
  *digest = h;
}

void TimeSeries::flush_stream() {
  if (stream_used_ != 0) {
    sink_->write(std::string_view(stream_buf_.get(), stream_used_));
    stream_used_ = 0;
  }
}

char* TimeSeries::stream_room(std::size_t bytes) {
  if (stream_capacity_ - stream_used_ < bytes) {
    flush_stream();
    if (stream_capacity_ < bytes) {
      stream_capacity_ = std::max(bytes, kStreamChunkBytes + 64 * 1024);
      stream_buf_.reset(new char[stream_capacity_]);
    }
  }
  return stream_buf_.get() + stream_used_;
}

void TimeSeries::finish_stream() {
  if (sink_) {
    flush_stream();
  }
}

[[gnu::always_inline]] inline char* TimeSeries::write_number(char* p, double v, int digits,
                                                             LastText* last) {
  static_assert(sizeof(last->text) >= kNumberTextMaxChars, "room for any number");
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  if (last->bits != bits) {  // a new value: formatted, not kept
    last->bits = bits;
    last->valid = false;
    return aar::write_number(p, v, digits);
  }
  if (last->valid) {
    std::memcpy(p, last->text, kNumberTextMaxChars);  // fixed size: no length-driven copy
    return p + last->size;
  }
  // The same value twice running: from now on its text is copied. Only then is the text read
  // back: a copy of the bytes just written is a load that waits for their stores to land (a
  // store-forwarding stall), which a value that changes every row should not pay.
  char* const end = aar::write_number(p, v, digits);
  std::memcpy(last->text, p, kNumberTextMaxChars);
  last->size = static_cast<unsigned char>(end - p);
  last->valid = true;
  return end;
}

void TimeSeries::sample() {
  if (before_sample_) {
    before_sample_();
  }
  const std::size_t n = columns_.size();
  const int digits = digits_;
  std::uint64_t h = digest_;
  if (binary_) {
    sample_binary(&h);
  } else if (sink_) {
    // Room for every number and its separator; a text column asks for its own.
    const std::size_t row_bytes = numeric_columns_ * (kNumberTextMaxChars + 1) + 1;
    char* p = stream_room(row_bytes);
    for (std::size_t c = 0; c < n; ++c) {
      Column& col = columns_[c];
      if (col.is_text) {
        const std::string s = col.text();
        h = digest_add(h, s);
        stream_used_ = static_cast<std::size_t>(p - stream_buf_.get());
        p = stream_room(s.size() + 1 + row_bytes);
        std::memcpy(p, s.data(), s.size());
        p += s.size();
      } else {
        const double v = value_of(col);
        update(col.stats, v);
        h = digest_number(h, v);
        p = write_number(p, v, digits, &col.last);
      }
      *p++ = ',';
    }
    if (n == 0) {
      ++p;
    }
    p[-1] = '\n';  // the last separator becomes the end of the line
    stream_used_ = static_cast<std::size_t>(p - stream_buf_.get());
    if (stream_used_ >= kStreamChunkBytes) {
      flush_stream();
    }
  } else {
    for (std::size_t c = 0; c < n; ++c) {
      Column& col = columns_[c];
      if (col.is_text) {
        text_[c].push_back(col.text());
        h = digest_add(h, text_[c].back());
        numeric_[c].push_back(std::numeric_limits<double>::quiet_NaN());
      } else {
        const double v = value_of(col);
        update(col.stats, v);
        h = digest_number(h, v);
        numeric_[c].push_back(v);
      }
    }
  }
  digest_ = h;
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

const std::vector<std::string>& TimeSeries::texts(int column) const {
  if (!keeps_history()) {
    throw std::logic_error("TimeSeries::texts: the rows were streamed, not kept");
  }
  return text_[column];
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

std::string TimeSeries::to_csv() const {
  if (!keeps_history()) {
    throw std::logic_error("TimeSeries::to_csv: the rows were streamed, not kept");
  }
  std::string out;
  out.reserve((rows_ + 1) * names_.size() * 20);
  append_header(out);
  std::vector<LastText> last(names_.size());
  char buf[kNumberTextMaxChars];
  for (std::size_t r = 0; r < rows_; ++r) {
    for (std::size_t c = 0; c < names_.size(); ++c) {
      if (c) {
        out += ',';
      }
      if (columns_[c].is_text) {
        out += text_[c][r];
      } else {
        out.append(buf, static_cast<std::size_t>(
                            write_number(buf, numeric_[c][r], digits_, &last[c]) - buf));
      }
    }
    out += '\n';
  }
  return out;
}

}  // namespace aar
