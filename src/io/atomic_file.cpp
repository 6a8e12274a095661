#include "io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "common/error.hpp"

namespace vesicle {

namespace {

/// Buffered bytes are handed to the kernel once this many have accumulated.
constexpr std::size_t flush_threshold = std::size_t{1} << 20;

/// fsync the folder holding `path` so that the rename itself is durable. Best effort: some file
/// systems refuse fsync on a folder (EINVAL); the file contents are already synced by then.
void sync_parent_folder(const std::filesystem::path& path) {
  std::filesystem::path folder = path.parent_path();
  if (folder.empty()) folder = ".";
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

namespace detail {

std::string system_error_message(std::string_view what, const std::filesystem::path& path,
                                 int error_number) {
  std::string message(what);
  message += " '";
  message += path.string();
  message += "': ";
  message += std::strerror(error_number);
  return message;
}

void write_all(int fd, std::string_view bytes, const std::filesystem::path& path) {
  while (!bytes.empty()) {
    const ::ssize_t written = ::write(fd, bytes.data(), bytes.size());
    if (written < 0) {
      if (errno == EINTR) continue;
      throw Error(system_error_message("cannot write", path, errno));
    }
    if (written == 0) throw Error(system_error_message("cannot write", path, ENOSPC));
    bytes.remove_prefix(static_cast<std::size_t>(written));
  }
}

}  // namespace detail

AtomicFileWriter::AtomicFileWriter(std::filesystem::path path) : path_(std::move(path)) {
  VESICLE_CHECK(!path_.empty(), "AtomicFileWriter: empty output path");
  VESICLE_CHECK(path_.has_filename(),
                "AtomicFileWriter: output path '" << path_.string() << "' names no file");
  temporary_path_ = path_;
  temporary_path_ += ".tmp." + std::to_string(::getpid());
  fd_ = ::open(temporary_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd_ < 0) {
    const int error_number = errno;
    throw Error(detail::system_error_message("cannot create", path_, error_number) +
                " (temporary file '" + temporary_path_.string() + "')");
  }
}

AtomicFileWriter::~AtomicFileWriter() {
  if (!committed_) discard();
}

void AtomicFileWriter::discard() noexcept {
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
  if (!temporary_path_.empty()) {
    std::error_code ignored;
    std::filesystem::remove(temporary_path_, ignored);
  }
}

void AtomicFileWriter::flush_buffer() {
  try {
    detail::write_all(fd_, buffer_, path_);
  } catch (...) {
    discard();
    throw;
  }
  buffer_.clear();
}

void AtomicFileWriter::write(std::string_view bytes) {
  VESICLE_CHECK(!committed_, "AtomicFileWriter: write to '" << path_.string()
                                                             << "' after commit()");
  VESICLE_CHECK(fd_ >= 0, "AtomicFileWriter: write to '" << path_.string()
                                                          << "' after a failed write");
  if (buffer_.size() + bytes.size() < flush_threshold) {
    buffer_.append(bytes);
    return;
  }
  flush_buffer();
  try {
    detail::write_all(fd_, bytes, path_);  // large blocks bypass the buffer
  } catch (...) {
    discard();
    throw;
  }
}

void AtomicFileWriter::commit() {
  VESICLE_CHECK(!committed_, "AtomicFileWriter: '" << path_.string() << "' committed twice");
  VESICLE_CHECK(fd_ >= 0, "AtomicFileWriter: commit of '" << path_.string()
                                                           << "' after a failed write");
  flush_buffer();
  auto fail = [this](std::string_view what) {
    const int error_number = errno;
    discard();
    throw Error(detail::system_error_message(what, path_, error_number));
  };
  if (::fsync(fd_) != 0) fail("cannot sync");
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) fail("cannot close");
  if (std::rename(temporary_path_.c_str(), path_.c_str()) != 0) fail("cannot rename onto");
  committed_ = true;
  sync_parent_folder(path_);
}

void write_file_atomically(const std::filesystem::path& path, std::string_view contents) {
  AtomicFileWriter writer(path);
  writer.write(contents);
  writer.commit();
}

}  // namespace vesicle
