#pragma once
// CSV tables of numbers: a streamed table written row by row (per-step diagnostics), and a
// whole table written at once, atomically.
#include <concepts>
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

namespace vesicle {

/// One CSV cell: an integer (written as such: step counts, iteration numbers) or a double
/// (written as the shortest decimal that reads back to the same double, e.g. "0.1", "1e-05",
/// "nan", "inf": a full-precision round trip, like %.17g but shorter).
class CsvValue {
 public:
  template <typename T>
    requires std::is_arithmetic_v<T>
  CsvValue(T value) {  // NOLINT(google-explicit-constructor): rows are written as {1, 2.5}
    if constexpr (std::is_integral_v<T>) {
      is_integer_ = true;
      integer_ = static_cast<std::int64_t>(value);
    } else {
      real_ = static_cast<double>(value);
    }
  }
  /// Appends the text of the value to `out`.
  void append_to(std::string& out) const;

 private:
  bool is_integer_ = false;
  std::int64_t integer_ = 0;
  double real_ = 0.0;
};

/// Streams a CSV table to a file, one row at a time.
///
/// Format: a header line of column names, then one line per row, values separated by ',',
/// lines ended by '\n', no quoting (names are checked to need none).
///
/// The constructor creates (truncates) the file and writes the header. Each write_row() formats
/// the row and hands it to the kernel in one write(2) before returning, so a crash of the
/// program loses at most the row being written (the last line may then be incomplete: a reader
/// should drop a last line that does not end in '\n'). Surviving a power failure additionally
/// needs sync(), which is not done per row (it costs a disk flush). The destructor closes the
/// file without reporting errors (there is nothing left to write); call sync() at the end of a
/// run to surface a late error.
///
/// Errors throw vesicle::Error naming the file: cannot create, write failed (disk full), a row
/// whose length differs from the number of columns; column names that are empty, repeated or
/// contain ',', '"', a line break or a control character.
class CsvWriter {
 public:
  CsvWriter(std::filesystem::path path, std::vector<std::string> columns);
  /// Continues an existing table (a restart): checks its header is `columns`, keeps the header
  /// and the first `keep_rows` rows (dropping rows a killed run wrote after its checkpoint, and
  /// an incomplete last line), rewrites it atomically and appends from there. Throws naming the
  /// file if the header differs or fewer complete rows exist.
  static CsvWriter reopen(std::filesystem::path path, std::vector<std::string> columns,
                          std::size_t keep_rows);
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;
  CsvWriter(CsvWriter&& other) noexcept;
  CsvWriter& operator=(CsvWriter&& other) noexcept;

  /// Writes one row; it must have exactly columns().size() values.
  void write_row(std::initializer_list<CsvValue> values);
  void write_row(std::span<const CsvValue> values);
  void write_row(std::span<const double> values);
  /// fsync: the rows written so far survive a power failure.
  void sync();

  const std::vector<std::string>& columns() const { return columns_; }
  const std::filesystem::path& path() const { return path_; }

 private:
  CsvWriter() = default;
  template <typename Value>
  void write_values(std::span<const Value> values);

  std::filesystem::path path_;
  std::vector<std::string> columns_;
  int fd_ = -1;
  std::string line_;
};

/// Writes a whole table atomically (AtomicFileWriter): `path` holds either its old contents or
/// the complete table. Same format and checks as CsvWriter; every row must have columns.size()
/// values.
void write_csv_table(const std::filesystem::path& path, const std::vector<std::string>& columns,
                     const std::vector<std::vector<CsvValue>>& rows);
/// write_csv_table for a matrix of doubles: `values` is #rows x columns.size(), one CSV row per
/// matrix row. (A separate name: Eigen's braced-list constructor would make an overload of
/// write_csv_table ambiguous for `{{1, 2}, {3, 4}}`.)
void write_csv_matrix(const std::filesystem::path& path, const std::vector<std::string>& columns,
                      const Eigen::MatrixXd& values);

}  // namespace vesicle
