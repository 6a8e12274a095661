#include "io/record_file.hpp"

#include <zlib.h>

#include <bit>
#include <cstring>
#include <fstream>
#include <iterator>

#include "common/error.hpp"
#include "io/atomic_file.hpp"

namespace vesicle {

static_assert(std::endian::native == std::endian::little,
              "record files are little-endian; a big-endian host needs byte swapping here");

namespace {

constexpr char magic[8] = {'v', 'e', 's', 'i', 'c', 'l', 'e', '\0'};
constexpr std::uint8_t kind_text = 0, kind_reals = 1, kind_integers = 2;
constexpr std::size_t header_bytes = 8 + 4 + 4 + 8;

const char* kind_name(std::uint8_t kind) {
  return kind == kind_text ? "text" : kind == kind_reals ? "real matrix" : "integer list";
}

template <typename T>
void append(std::string& out, T value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out.append(bytes, sizeof(T));
}

std::uint32_t crc32_of(const char* data, std::size_t size) {
  uLong crc = crc32(0L, Z_NULL, 0);
  // zlib takes uInt lengths: feed large buffers in pieces.
  constexpr std::size_t chunk = 1u << 30;
  for (std::size_t done = 0; done < size; done += chunk) {
    crc = crc32(crc, reinterpret_cast<const Bytef*>(data + done),
                static_cast<uInt>(std::min(chunk, size - done)));
  }
  return static_cast<std::uint32_t>(crc);
}

// Sequential reads from the verified byte string; every read is bounds-checked.
class Cursor {
 public:
  Cursor(const std::string& bytes, std::size_t begin, std::size_t end,
         const std::filesystem::path& path)
      : bytes_(bytes), position_(begin), end_(end), path_(path) {}
  template <typename T>
  T read() {
    T value;
    std::memcpy(&value, take(sizeof(T)), sizeof(T));
    return value;
  }
  const char* take(std::size_t n) {
    VESICLE_CHECK(n <= end_ - position_, "checkpoint '" << path_.string()
                                                        << "': a record runs past the payload");
    const char* p = bytes_.data() + position_;
    position_ += n;
    return p;
  }
  bool done() const { return position_ == end_; }

 private:
  const std::string& bytes_;
  std::size_t position_, end_;
  const std::filesystem::path& path_;
};

}  // namespace

void RecordFile::set_text(const std::string& name, std::string text) {
  Record r;
  r.kind = kind_text;
  r.rows = text.size();
  r.cols = 1;
  r.text = std::move(text);
  records_[name] = std::move(r);
}

void RecordFile::set_reals(const std::string& name, const Eigen::MatrixXd& values) {
  Record r;
  r.kind = kind_reals;
  r.rows = static_cast<std::uint64_t>(values.rows());
  r.cols = static_cast<std::uint64_t>(values.cols());
  r.reals = values;
  records_[name] = std::move(r);
}

void RecordFile::set_integers(const std::string& name, std::vector<std::int64_t> values) {
  Record r;
  r.kind = kind_integers;
  r.rows = values.size();
  r.cols = 1;
  r.integers = std::move(values);
  records_[name] = std::move(r);
}

const RecordFile::Record& RecordFile::find(const std::string& name, std::uint8_t kind) const {
  const auto it = records_.find(name);
  VESICLE_CHECK(it != records_.end(),
                "checkpoint '" << source_.string() << "' has no record '" << name << "'");
  VESICLE_CHECK(it->second.kind == kind, "checkpoint '" << source_.string() << "': record '"
                                                        << name << "' is a "
                                                        << kind_name(it->second.kind)
                                                        << ", expected a " << kind_name(kind));
  return it->second;
}

const std::string& RecordFile::text(const std::string& name) const {
  return find(name, kind_text).text;
}

Eigen::MatrixXd RecordFile::reals(const std::string& name, Eigen::Index rows,
                                  Eigen::Index cols) const {
  const Record& r = find(name, kind_reals);
  VESICLE_CHECK((rows < 0 || r.reals.rows() == rows) && (cols < 0 || r.reals.cols() == cols),
                "checkpoint '" << source_.string() << "': record '" << name << "' is "
                               << r.reals.rows() << " x " << r.reals.cols() << ", expected "
                               << rows << " x " << cols);
  return r.reals;
}

const std::vector<std::int64_t>& RecordFile::integers(const std::string& name) const {
  return find(name, kind_integers).integers;
}

std::int64_t RecordFile::integer(const std::string& name) const {
  const std::vector<std::int64_t>& v = integers(name);
  VESICLE_CHECK(v.size() == 1, "checkpoint '" << source_.string() << "': record '" << name
                                              << "' has " << v.size() << " values, expected 1");
  return v[0];
}

double RecordFile::real(const std::string& name) const {
  return reals(name, 1, 1)(0, 0);
}

void RecordFile::write(const std::filesystem::path& path) const {
  std::string payload;
  for (const auto& [name, r] : records_) {
    VESICLE_CHECK(name.size() < 65536, "record name too long: " << name.substr(0, 40) << "...");
    append(payload, static_cast<std::uint16_t>(name.size()));
    payload += name;
    append(payload, r.kind);
    append(payload, r.rows);
    append(payload, r.cols);
    if (r.kind == kind_text) {
      payload += r.text;
    } else if (r.kind == kind_reals) {
      for (Eigen::Index i = 0; i < r.reals.rows(); ++i) {
        for (Eigen::Index j = 0; j < r.reals.cols(); ++j) append(payload, r.reals(i, j));
      }
    } else {
      for (std::int64_t v : r.integers) append(payload, v);
    }
  }
  std::string bytes(magic, sizeof magic);
  append(bytes, format_version);
  append(bytes, static_cast<std::uint32_t>(records_.size()));
  append(bytes, static_cast<std::uint64_t>(payload.size()));
  bytes += payload;
  append(bytes, crc32_of(bytes.data(), bytes.size()));
  write_file_atomically(path, bytes);
}

RecordFile RecordFile::read(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  VESICLE_CHECK(in, "cannot open checkpoint '" << path.string() << "'");
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  const std::string where = "checkpoint '" + path.string() + "'";
  VESICLE_CHECK(bytes.size() >= header_bytes + 4 && std::memcmp(bytes.data(), magic, 8) == 0,
                where << " is not a vesicle checkpoint (no 'vesicle' header)");
  std::uint32_t version = 0, count = 0;
  std::uint64_t payload_size = 0;
  std::memcpy(&version, bytes.data() + 8, 4);
  std::memcpy(&count, bytes.data() + 12, 4);
  std::memcpy(&payload_size, bytes.data() + 16, 8);
  VESICLE_CHECK(version == format_version, where << " has format version " << version
                                                 << ", this vesicle reads version "
                                                 << format_version);
  VESICLE_CHECK(payload_size == bytes.size() - header_bytes - 4,
                where << " is truncated or padded: " << bytes.size() << " bytes, the header says "
                      << header_bytes + payload_size + 4);
  std::uint32_t stored_crc = 0;
  std::memcpy(&stored_crc, bytes.data() + bytes.size() - 4, 4);
  VESICLE_CHECK(crc32_of(bytes.data(), bytes.size() - 4) == stored_crc,
                where << " is corrupt (checksum mismatch)");

  RecordFile file;
  file.source_ = path;
  Cursor cursor(bytes, header_bytes, bytes.size() - 4, path);
  for (std::uint32_t k = 0; k < count; ++k) {
    const auto name_length = cursor.read<std::uint16_t>();
    std::string name(cursor.take(name_length), name_length);
    Record r;
    r.kind = cursor.read<std::uint8_t>();
    r.rows = cursor.read<std::uint64_t>();
    r.cols = cursor.read<std::uint64_t>();
    VESICLE_CHECK(r.kind <= kind_integers, where << ": record '" << name << "' has unknown kind "
                                                 << int(r.kind));
    const std::uint64_t value_size = r.kind == kind_text ? 1 : 8;
    VESICLE_CHECK(r.cols != 0 || r.rows == 0, where << ": record '" << name << "' has 0 columns");
    VESICLE_CHECK(r.cols == 0 || r.rows <= payload_size / value_size / r.cols,
                  where << ": record '" << name << "' claims more data than the file holds");
    const char* data = cursor.take(r.rows * r.cols * value_size);
    if (r.kind == kind_text) {
      r.text.assign(data, r.rows);
    } else if (r.kind == kind_reals) {
      r.reals.resize(static_cast<Eigen::Index>(r.rows), static_cast<Eigen::Index>(r.cols));
      for (std::uint64_t i = 0; i < r.rows; ++i) {
        for (std::uint64_t j = 0; j < r.cols; ++j) {
          std::memcpy(&r.reals(i, j), data + 8 * (i * r.cols + j), 8);
        }
      }
    } else {
      r.integers.resize(r.rows * r.cols);
      std::memcpy(r.integers.data(), data, 8 * r.integers.size());
    }
    file.records_[std::move(name)] = std::move(r);
  }
  VESICLE_CHECK(cursor.done(), where << ": " << count << " records leave bytes unread");
  return file;
}

}  // namespace vesicle
