#include "io/csv_writer.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <fmt/format.h>

#include <cerrno>
#include <fstream>
#include <iterator>
#include <set>
#include <utility>

#include "common/error.hpp"
#include "io/atomic_file.hpp"

namespace vesicle {

namespace {

void check_columns(const std::filesystem::path& path, const std::vector<std::string>& columns) {
  VESICLE_CHECK(!columns.empty(), path.string() << ": a CSV table needs at least one column");
  std::set<std::string> seen;
  for (const std::string& name : columns) {
    VESICLE_CHECK(!name.empty(), path.string() << ": empty CSV column name");
    for (char c : name) {
      VESICLE_CHECK(static_cast<unsigned char>(c) >= 0x20 && c != 0x7f && c != ',' && c != '"',
                    path.string() << ": CSV column name '" << name
                                  << "' contains ',', '\"' or a control character");
    }
    VESICLE_CHECK(seen.insert(name).second,
                  path.string() << ": CSV column '" << name << "' appears twice");
  }
}

std::string header_line(const std::vector<std::string>& columns) {
  std::string line;
  for (std::size_t j = 0; j < columns.size(); ++j) {
    if (j > 0) line += ',';
    line += columns[j];
  }
  line += '\n';
  return line;
}

void append_value(std::string& out, const CsvValue& value) { value.append_to(out); }
void append_value(std::string& out, double value) { CsvValue(value).append_to(out); }

/// Appends one formatted row (with '\n') after checking its length.
template <typename Value>
void append_row(std::string& out, std::span<const Value> values,
                const std::filesystem::path& path, std::size_t n_columns) {
  VESICLE_CHECK(values.size() == n_columns,
                path.string() << ": CSV row has " << values.size() << " values, expected "
                              << n_columns << " (one per column)");
  for (std::size_t j = 0; j < values.size(); ++j) {
    if (j > 0) out += ',';
    append_value(out, values[j]);
  }
  out += '\n';
}

}  // namespace

void CsvValue::append_to(std::string& out) const {
  if (is_integer_) {
    fmt::format_to(std::back_inserter(out), "{}", integer_);
  } else {
    // Shortest round-trip representation: reads back to exactly the same double.
    fmt::format_to(std::back_inserter(out), "{}", real_);
  }
}

CsvWriter::CsvWriter(std::filesystem::path path, std::vector<std::string> columns)
    : path_(std::move(path)), columns_(std::move(columns)) {
  check_columns(path_, columns_);
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd_ < 0) throw Error(detail::system_error_message("cannot create", path_, errno));
  try {
    detail::write_all(fd_, header_line(columns_), path_);
  } catch (...) {
    ::close(fd_);
    throw;
  }
}

CsvWriter::~CsvWriter() {
  if (fd_ >= 0) ::close(fd_);  // every row is already with the kernel; nothing left to flush
}

CsvWriter CsvWriter::reopen(std::filesystem::path path, std::vector<std::string> columns,
                            std::size_t keep_rows) {
  check_columns(path, columns);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(detail::system_error_message("cannot open", path, errno));
  std::string header;
  std::getline(in, header);
  VESICLE_CHECK(header + "\n" == header_line(columns),
                "'" << path.string() << "' line 1: the columns differ from this run's ("
                    << header.substr(0, 60) << "...); it was not written by this vesicle");
  std::string kept = header_line(columns), line;
  std::size_t rows = 0;
  // A last line without '\n' was cut off by a crash: never kept.
  while (rows < keep_rows && std::getline(in, line) && !in.eof()) {
    kept += line + "\n";
    ++rows;
  }
  VESICLE_CHECK(rows == keep_rows, "'" << path.string() << "' has " << rows
                                       << " complete rows, the restart needs " << keep_rows);
  in.close();
  write_file_atomically(path, kept);
  CsvWriter writer;
  writer.path_ = std::move(path);
  writer.columns_ = std::move(columns);
  writer.fd_ = ::open(writer.path_.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (writer.fd_ < 0) throw Error(detail::system_error_message("cannot open", writer.path_, errno));
  return writer;
}

CsvWriter::CsvWriter(CsvWriter&& other) noexcept
    : path_(std::move(other.path_)),
      columns_(std::move(other.columns_)),
      fd_(std::exchange(other.fd_, -1)),
      line_(std::move(other.line_)) {}

CsvWriter& CsvWriter::operator=(CsvWriter&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    path_ = std::move(other.path_);
    columns_ = std::move(other.columns_);
    fd_ = std::exchange(other.fd_, -1);
    line_ = std::move(other.line_);
  }
  return *this;
}

template <typename Value>
void CsvWriter::write_values(std::span<const Value> values) {
  VESICLE_CHECK(fd_ >= 0, "CsvWriter: write to a moved-from writer");
  line_.clear();
  append_row(line_, values, path_, columns_.size());
  detail::write_all(fd_, line_, path_);
}

void CsvWriter::write_row(std::initializer_list<CsvValue> values) {
  write_values(std::span<const CsvValue>(values.begin(), values.size()));
}

void CsvWriter::write_row(std::span<const CsvValue> values) { write_values(values); }

void CsvWriter::write_row(std::span<const double> values) { write_values(values); }

void CsvWriter::sync() {
  VESICLE_CHECK(fd_ >= 0, "CsvWriter: sync of a moved-from writer");
  if (::fsync(fd_) != 0) throw Error(detail::system_error_message("cannot sync", path_, errno));
}

void write_csv_table(const std::filesystem::path& path, const std::vector<std::string>& columns,
                     const std::vector<std::vector<CsvValue>>& rows) {
  check_columns(path, columns);
  std::string text = header_line(columns);
  for (const std::vector<CsvValue>& row : rows) {
    append_row(text, std::span<const CsvValue>(row), path, columns.size());
  }
  write_file_atomically(path, text);
}

void write_csv_matrix(const std::filesystem::path& path, const std::vector<std::string>& columns,
                      const Eigen::MatrixXd& values) {
  check_columns(path, columns);
  VESICLE_CHECK(values.rows() == 0 || static_cast<std::size_t>(values.cols()) == columns.size(),
                path.string() << ": CSV matrix has " << values.cols()
                              << " columns of values, expected " << columns.size()
                              << " (one per column name)");
  std::string text = header_line(columns);
  std::vector<double> row(columns.size());
  for (Eigen::Index i = 0; i < values.rows(); ++i) {
    for (std::size_t j = 0; j < row.size(); ++j) row[j] = values(i, static_cast<Eigen::Index>(j));
    append_row(text, std::span<const double>(row), path, columns.size());
  }
  write_file_atomically(path, text);
}

}  // namespace vesicle
