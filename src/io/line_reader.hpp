#pragma once
// Line-by-line reading of a text mesh file, with "file:line: ..." errors (STYLE.md 5: every
// error names the input). Shared by the mesh readers in this folder.
#include <fstream>
#include <istream>
#include <string>
#include <string_view>
#include <vector>

#include "common/types.hpp"

namespace vesicle {

/// Reads a text file one logical line at a time: comments (from `comment` to the end of the
/// line) and surrounding blanks are removed, blank lines are skipped, '\r' of CRLF files is
/// dropped, and the line is split into whitespace-separated tokens.
///
/// Every parse helper throws vesicle::Error with a single-line message
/// "<path>:<line>: <what was expected>, got <what was found>".
class LineReader {
 public:
  /// Opens `path`; throws "cannot open mesh file '<path>': <reason>" (e.g. "No such file or
  /// directory"). `comment` = '\0' means the format has no comments.
  explicit LineReader(const std::string& path, char comment = '\0');
  /// Reads `stream` (not owned; it must outlive the reader); `source` names it in messages
  /// as a path would (e.g. "<string>" for text held in memory).
  LineReader(std::istream& stream, std::string source, char comment = '\0');
  LineReader(const LineReader&) = delete;
  LineReader& operator=(const LineReader&) = delete;

  /// The path, or the `source` name of a stream.
  const std::string& path() const { return path_; }

  /// Advances to the next non-blank line; returns false at end of file.
  bool next();
  /// Advances to the next non-blank line, or throws
  /// "<path>:<last line>: unexpected end of file (truncated?): expected <what>".
  void expect_line(std::string_view what);

  /// 1-based number of the current line (0 before the first next()).
  int line_number() const { return line_number_; }
  /// The current line without comment and surrounding blanks.
  const std::string& line() const { return line_; }
  const std::vector<std::string_view>& tokens() const { return tokens_; }
  std::size_t size() const { return tokens_.size(); }
  std::string_view token(std::size_t i) const { return tokens_.at(i); }

  /// "<path>:<line>", the prefix of every error about the current line.
  std::string location() const;

  /// Throws unless the current line has exactly n tokens:
  /// "<location>: expected <n> <what>, got <size>".
  void expect_tokens(std::size_t n, std::string_view what) const;
  /// Token i as a floating-point number (NaN and Inf are accepted here); throws
  /// "<location>: malformed number '<token>' for <what>" (or "missing <what>" if absent).
  Real real(std::size_t i, std::string_view what) const;
  /// Token i as a finite coordinate; also throws for NaN or Inf, naming the token.
  Real coordinate(std::size_t i, std::string_view what) const;
  /// Token i as a decimal integer; throws "<location>: malformed integer '<token>' for <what>".
  long long integer(std::size_t i, std::string_view what) const;
  /// The same for a piece of the current line (e.g. the 'a' of an OBJ corner 'a/t/n').
  Real parse_real(std::string_view text, std::string_view what) const;
  long long parse_integer(std::string_view text, std::string_view what) const;

 private:
  std::string path_;
  char comment_;
  std::ifstream file_;     // opened by the path constructor only
  std::istream* stream_;   // file_ or the caller's stream
  int line_number_ = 0;
  std::string line_;
  std::vector<std::string_view> tokens_;
};

}  // namespace vesicle
