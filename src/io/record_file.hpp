#pragma once
// A small self-checking binary container of named records (texts, real and integer matrices):
// the on-disk format of checkpoints (docs/checkpoints.md).
//
// Layout, all little-endian:
//   magic "vesicle\0" (8 bytes) | u32 format version (1) | u32 record count | u64 payload bytes
//   payload: per record  u16 name length | name | u8 kind (0 text, 1 f64, 2 i64)
//                        | u64 rows | u64 cols | rows * cols values (text: rows bytes, cols 1)
//   u32 CRC-32 (zlib) of everything before it
// A reader accepts a file only if magic, version, payload size, total size and checksum agree,
// so a truncated or corrupted file is always rejected, never half-read.
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace vesicle {

class RecordFile {
 public:
  static constexpr std::uint32_t format_version = 1;

  void set_text(const std::string& name, std::string text);
  void set_reals(const std::string& name, const Eigen::MatrixXd& values);
  void set_integers(const std::string& name, std::vector<std::int64_t> values);

  bool has(const std::string& name) const { return records_.count(name) > 0; }
  /// Each getter throws vesicle::Error naming the file and the record if it is missing or of
  /// another kind; reals() also if its size differs from the expected rows x cols (-1 = any).
  const std::string& text(const std::string& name) const;
  Eigen::MatrixXd reals(const std::string& name, Eigen::Index rows = -1,
                        Eigen::Index cols = -1) const;
  const std::vector<std::int64_t>& integers(const std::string& name) const;
  std::int64_t integer(const std::string& name) const;
  double real(const std::string& name) const;

  /// Writes the file atomically (temporary file, fsync, rename).
  void write(const std::filesystem::path& path) const;
  /// Reads and verifies a file; throws vesicle::Error naming the path and the defect.
  static RecordFile read(const std::filesystem::path& path);

 private:
  struct Record {
    std::uint8_t kind = 0;
    std::uint64_t rows = 0, cols = 0;
    std::string text;
    Eigen::MatrixXd reals;  // column-major in memory, written row by row
    std::vector<std::int64_t> integers;
  };
  const Record& find(const std::string& name, std::uint8_t kind) const;

  std::filesystem::path source_;  // the file read, for messages ("" when built in memory)
  std::map<std::string, Record> records_;
};

}  // namespace vesicle
