#pragma once
// Whole-file atomic output: a result file is either the old one or the complete new one, never
// a truncated mix, whatever happens to the process in between (crash, kill, disk full).
#include <filesystem>
#include <string>
#include <string_view>

namespace vesicle {

/// Writes one file atomically.
///
/// The bytes go to a temporary file `<path>.tmp.<pid>` in the same folder (so the final rename
/// never crosses a file system); commit() flushes, fsyncs and closes it, then renames it over
/// `path` and fsyncs the folder. Until commit() returns, `path` still holds its old contents
/// (or does not exist). If the writer is destroyed without a successful commit() (an exception
/// on the way, or a failed commit), the temporary file is removed.
///
/// Errors (cannot create the temporary file, short write or disk full, failed fsync / close /
/// rename) throw vesicle::Error naming the path and the system's reason (strerror).
///
/// \note Bytes are buffered in memory and written in large chunks; a write error may therefore
///       surface in a later write() or only in commit(). Not thread-safe; two writers of the
///       same path in one process would share the temporary name and must not overlap.
class AtomicFileWriter {
 public:
  /// Creates the temporary file next to `path`. Throws if it cannot be created (for example
  /// the folder does not exist or is not writable).
  explicit AtomicFileWriter(std::filesystem::path path);
  ~AtomicFileWriter();
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

  /// Appends bytes to the file. Throws on a write error; the writer is then unusable (only
  /// destruction is left, which removes the temporary file).
  void write(std::string_view bytes);
  /// Makes the file visible under its final name. Throws on failure (and removes the temporary
  /// file). Calling write() or commit() after a commit is an error.
  void commit();

  /// The final path.
  const std::filesystem::path& path() const { return path_; }
  /// The temporary path the bytes go to before commit().
  const std::filesystem::path& temporary_path() const { return temporary_path_; }

 private:
  void flush_buffer();
  void discard() noexcept;

  std::filesystem::path path_;
  std::filesystem::path temporary_path_;
  int fd_ = -1;
  bool committed_ = false;
  std::string buffer_;
};

/// Writes `contents` to `path` atomically (AtomicFileWriter + commit). Throws vesicle::Error
/// naming the path on failure; `path` is then untouched and no temporary file is left.
void write_file_atomically(const std::filesystem::path& path, std::string_view contents);

namespace detail {
/// write(2) until all of `bytes` is written (retrying on EINTR and short writes). Throws
/// vesicle::Error "<what> '<path>': <strerror>" on failure. Shared by the io writers.
void write_all(int fd, std::string_view bytes, const std::filesystem::path& path);
/// "<what> '<path>': <strerror(error_number)>", the message of every io system error.
std::string system_error_message(std::string_view what, const std::filesystem::path& path,
                                 int error_number);
}  // namespace detail

}  // namespace vesicle
