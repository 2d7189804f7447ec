#pragma once
/// @file timeseries.hpp
/// The recorded time history: named columns (each name carries its unit, e.g. `p_W_x_m`), one row
/// per output sample. Numbers are written with a chosen number of significant digits, as printf's
/// "%.*g" writes them (set_digits), or in the shortest form that reads back to the same double
/// (set_digits(0)); the same run gives the same bytes either way. digest() fingerprints the exact
/// bits of every sample, whatever the text shows of them.
///
/// Two ways to record: by default every row is kept in memory (values(), to_csv()); a run instead
/// streams each row to a file as it is sampled, so that the history never has to be held, and
/// keeps only running statistics of each column (stats()). The stream is CSV text (stream_to(),
/// the same bytes as to_csv()) or the binary time history (stream_binary_to(): each row as its
/// columns' float64 values, little-endian, a text column as the code of its text, codes()).

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace aar {

class OutputFile;

class TimeSeries {
 public:
  /// Running statistics of a numeric column over every sample so far (kept in both modes).
  struct ColumnStats {
    double min = std::numeric_limits<double>::quiet_NaN();  ///< smallest value (NaNs skipped)
    double max = std::numeric_limits<double>::quiet_NaN();  ///< largest value (NaNs skipped)
    double max_abs = 0.0;     ///< largest |value| over the finite values, 0 if none
    bool any_finite = false;  ///< whether any sample was finite
  };

  /// A numeric column, sampled by calling `source` at each output sample.
  void add_column(std::string name, std::function<double()> source);
  /// A numeric column that reads the double at `field` at each output sample, without a call:
  /// for a value the run keeps at a fixed address (a field of a state it updates in place).
  /// `field` must stay valid as long as the series samples.
  void add_column(std::string name, const double* field);
  /// A text column (e.g. the latch state), sampled likewise. `codes` fixes the codes of its texts
  /// in the binary time history (codes[i] is code i, the same in every run); a text not among them
  /// gets the next code when it first appears, as every text of a column without them does.
  void add_text_column(std::string name, std::function<std::string()> source,
                       std::vector<std::string> codes = {});
  /// Called at the start of every sample(), before any column's source: lets several columns
  /// share what they would each work out (one Euler-angle evaluation for three angle columns).
  void set_before_sample(std::function<void()> hook) { before_sample_ = std::move(hook); }
  /// Significant digits of the numbers in the CSV text, 1 to 17, or 0 for the shortest text that
  /// reads back to the same double (the default). Before the first sample.
  void set_digits(int significant_digits);
  int digits() const { return digits_; }
  /// A fingerprint of every value sampled so far, bit for bit (each numeric value's 64 bits and
  /// each text's bytes, in order): FNV-1a over 64-bit words. Any single changed value changes it,
  /// whatever the number of digits written.
  std::uint64_t digest() const { return digest_; }
  /// From now on, writes the CSV text (the header, then every row as it is sampled) to `sink`
  /// instead of keeping the rows in memory. Before the first sample; `sink` must outlive the
  /// series or the call to finish_stream(), which writes out what is still buffered.
  void stream_to(OutputFile* sink);
  /// The same, as the binary time history: per row, every column's value as a little-endian
  /// IEEE-754 double, in column order, nothing between rows and no header (names(), codes() and
  /// rows() describe it). A text column's value is the index of its text in codes(column): the
  /// column's fixed codes (add_text_column), then any other text in the order it first appears.
  /// Before the first sample.
  void stream_binary_to(OutputFile* sink);
  /// Whether rows are streamed as binary (stream_binary_to).
  bool streams_binary() const { return binary_; }
  /// The texts of a text column in the order of their codes: its fixed codes, then, while
  /// streaming binary, the texts that appeared besides (empty for a numeric column).
  const std::vector<std::string>& codes(int column) const { return columns_[column].codes; }
  /// Whether a column holds text (add_text_column).
  bool is_text(int column) const { return columns_[column].is_text; }
  /// Writes the rows still buffered to the sink of stream_to() (nothing without one).
  void finish_stream();
  /// Samples every column now and records (or streams) a row.
  void sample();

  std::size_t rows() const { return rows_; }
  const std::vector<std::string>& names() const { return names_; }
  /// Index of a column by name, or -1.
  int index_of(const std::string& name) const;
  /// Whether the rows are kept in memory (not streamed).
  bool keeps_history() const { return sink_ == nullptr; }
  /// The recorded values of a numeric column (NaN rows for text columns). Only while
  /// keeps_history() (throws std::logic_error otherwise).
  const std::vector<double>& values(int column) const;
  /// The recorded texts of a text column (empty for a numeric column). Only while
  /// keeps_history() (throws std::logic_error otherwise).
  const std::vector<std::string>& texts(int column) const;
  /// Running statistics of a column (all NaN / zero for text columns).
  const ColumnStats& stats(int column) const { return columns_[column].stats; }
  /// CSV text: a header line of names and one line per row. Only while keeps_history().
  std::string to_csv() const;

 private:
  // The previous value of a numeric column and, once it has repeated, its text: an unchanged
  // value (a constant channel) is copied instead of formatted again.
  struct LastText {
    std::uint64_t bits = 0;
    bool valid = false;  // whether `text` is the text of `bits`
    unsigned char size = 0;
    char text[32];
  };
  // Everything sample() touches for one column, side by side.
  struct Column {
    std::function<double()> numeric;    // empty for a text column or a field column
    const double* field = nullptr;      // a field column's value
    std::function<std::string()> text;  // empty for a numeric column
    bool is_text = false;
    ColumnStats stats;
    LastText last;
    std::vector<std::string> codes;  // a text column's fixed codes, then its other texts as seen
  };
  // A numeric column's value now.
  static double value_of(const Column& col) { return col.field ? *col.field : col.numeric(); }
  // The code of `text` in a text column (a new code if it is new).
  static double code_of(Column& col, const std::string& text);
  void sample_binary(std::uint64_t* digest);
  void add_name(std::string name);
  void append_header(std::string& out) const;
  // Makes room for `bytes` more characters in the stream buffer (writing out what it holds if
  // needed); returns where they go.
  char* stream_room(std::size_t bytes);
  void flush_stream();
  // Writes v at p (room for kNumberTextMaxChars bytes) with `digits` significant digits (0:
  // shortest), reusing the column's previous text when the bits are the same; returns one past the
  // end.
  static char* write_number(char* p, double v, int digits, LastText* last);

  std::vector<std::string> names_;
  std::vector<Column> columns_;
  std::size_t numeric_columns_ = 0;
  std::function<void()> before_sample_;
  std::vector<std::vector<double>> numeric_;
  std::vector<std::vector<std::string>> text_;
  std::size_t rows_ = 0;
  int digits_ = 0;
  std::uint64_t digest_ = 14695981039346656037ull;  // the FNV-1a offset basis
  // Streaming (stream_to): CSV text not yet handed to the sink, in a plain buffer that numbers
  // are formatted straight into (one room check per row, not per number).
  OutputFile* sink_ = nullptr;
  bool binary_ = false;
  std::unique_ptr<char[]> stream_buf_;
  std::size_t stream_capacity_ = 0;
  std::size_t stream_used_ = 0;
};

}  // namespace aar
