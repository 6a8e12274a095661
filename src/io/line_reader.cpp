#include "io/line_reader.hpp"

#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <utility>

#include "common/error.hpp"

namespace vesicle {

LineReader::LineReader(const std::string& path, char comment)
    : path_(path), comment_(comment), stream_(&file_) {
  std::error_code ec;
  VESICLE_CHECK(!std::filesystem::is_directory(path, ec),
                "cannot open mesh file '" << path << "': Is a directory");
  errno = 0;
  file_.open(path);
  VESICLE_CHECK(file_.is_open(),
                "cannot open mesh file '"
                    << path << "': " << (errno != 0 ? std::strerror(errno) : "unknown error"));
}

LineReader::LineReader(std::istream& stream, std::string source, char comment)
    : path_(std::move(source)), comment_(comment), stream_(&stream) {}

bool LineReader::next() {
  std::string raw;
  while (std::getline(*stream_, raw)) {
    ++line_number_;
    if (comment_ != '\0') {
      const auto hash = raw.find(comment_);
      if (hash != std::string::npos) raw.erase(hash);
    }
    const auto is_blank = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
    std::size_t begin = 0;
    std::size_t end = raw.size();
    while (begin < end && is_blank(raw[begin])) ++begin;
    while (end > begin && is_blank(raw[end - 1])) --end;
    if (begin == end) continue;
    line_ = raw.substr(begin, end - begin);
    tokens_.clear();
    std::size_t i = 0;
    while (i < line_.size()) {
      while (i < line_.size() && is_blank(line_[i])) ++i;
      const std::size_t start = i;
      while (i < line_.size() && !is_blank(line_[i])) ++i;
      if (i > start) tokens_.emplace_back(line_.data() + start, i - start);
    }
    return true;
  }
  line_.clear();
  tokens_.clear();
  return false;
}

void LineReader::expect_line(std::string_view what) {
  VESICLE_CHECK(next(), path_ << ":" << line_number_
                              << ": unexpected end of file (truncated?): expected " << what);
}

std::string LineReader::location() const { return path_ + ":" + std::to_string(line_number_); }

void LineReader::expect_tokens(std::size_t n, std::string_view what) const {
  VESICLE_CHECK(size() == n, location() << ": expected " << n << " " << what << ", got " << size()
                                        << " ('" << line_ << "')");
}

Real LineReader::real(std::size_t i, std::string_view what) const {
  VESICLE_CHECK(i < size(), location() << ": missing " << what << " ('" << line_ << "')");
  return parse_real(tokens_[i], what);
}

Real LineReader::coordinate(std::size_t i, std::string_view what) const {
  const Real value = real(i, what);
  VESICLE_CHECK(std::isfinite(value),
                location() << ": non-finite coordinate '" << tokens_[i] << "' for " << what);
  return value;
}

long long LineReader::integer(std::size_t i, std::string_view what) const {
  VESICLE_CHECK(i < size(), location() << ": missing " << what << " ('" << line_ << "')");
  return parse_integer(tokens_[i], what);
}

namespace {
// from_chars rejects a leading '+', which some writers emit.
std::string_view strip_plus(std::string_view t) {
  if (t.size() > 1 && t[0] == '+' && t[1] != '-' && t[1] != '+') t.remove_prefix(1);
  return t;
}
}  // namespace

Real LineReader::parse_real(std::string_view text, std::string_view what) const {
  const std::string_view t = strip_plus(text);
  Real value = 0.0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
  VESICLE_CHECK(!t.empty() && ec != std::errc::invalid_argument && end == t.data() + t.size(),
                location() << ": malformed number '" << text << "' for " << what);
  VESICLE_CHECK(ec != std::errc::result_out_of_range,
                location() << ": number '" << text << "' for " << what << " is out of range");
  return value;
}

long long LineReader::parse_integer(std::string_view text, std::string_view what) const {
  const std::string_view t = strip_plus(text);
  long long value = 0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
  VESICLE_CHECK(!t.empty() && ec != std::errc::invalid_argument && end == t.data() + t.size(),
                location() << ": malformed integer '" << text << "' for " << what);
  VESICLE_CHECK(ec != std::errc::result_out_of_range,
                location() << ": integer '" << text << "' for " << what << " is out of range");
  return value;
}

}  // namespace vesicle
