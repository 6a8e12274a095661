#include "io/pvd_writer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>
#include <string_view>

#include "common/error.hpp"
#include "io/atomic_file.hpp"

namespace vesicle {

namespace {

std::string escape_xml(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

/// Appends the UTF-8 encoding of a code point.
void append_utf8(std::string& out, unsigned long code) {
  if (code < 0x80) {
    out += static_cast<char>(code);
  } else if (code < 0x800) {
    out += static_cast<char>(0xC0 | (code >> 6));
    out += static_cast<char>(0x80 | (code & 0x3F));
  } else if (code < 0x10000) {
    out += static_cast<char>(0xE0 | (code >> 12));
    out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (code & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (code >> 18));
    out += static_cast<char>(0x80 | ((code >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (code & 0x3F));
  }
}

/// Parser of the small XML subset of .pvd files; errors name the file and line.
class PvdParser {
 public:
  PvdParser(std::string text, const std::filesystem::path& path)
      : text_(std::move(text)), path_(path) {}

  std::vector<PvdEntry> parse() {
    const std::size_t root = find_tag("VTKFile", 0);
    if (root == std::string::npos) fail(0, "no <VTKFile> element");
    const auto root_attributes = attributes(root);
    auto type = root_attributes.find("type");
    if (type == root_attributes.end() || type->second != "Collection") {
      fail(root, "<VTKFile> is not of type=\"Collection\"");
    }
    const std::size_t collection = find_tag("Collection", root);
    if (collection == std::string::npos) fail(root, "no <Collection> element");
    const std::size_t end = text_.find("</Collection>", collection);
    if (end == std::string::npos) fail(collection, "<Collection> is not closed");

    std::vector<PvdEntry> entries;
    for (std::size_t at = find_tag("DataSet", collection); at != std::string::npos && at < end;
         at = find_tag("DataSet", at + 1)) {
      const auto values = attributes(at);
      auto timestep = values.find("timestep");
      auto file = values.find("file");
      if (timestep == values.end()) fail(at, "<DataSet> without a timestep attribute");
      if (file == values.end()) fail(at, "<DataSet> without a file attribute");
      entries.push_back({parse_real(timestep->second, at), file->second});
    }
    return entries;
  }

 private:
  [[noreturn]] void fail(std::size_t at, std::string_view what) const {
    const auto line = 1 + std::count(text_.begin(), text_.begin() + std::min(at, text_.size()),
                                     '\n');
    VESICLE_THROW(path_.string() << ":" << line << ": " << what);
  }

  /// Position of the next "<name" followed by whitespace, '/' or '>', from `from`.
  std::size_t find_tag(std::string_view name, std::size_t from) const {
    std::string open(1, '<');  // (not "<" + name: GCC 12 warns falsely, -Wrestrict)
    open += name;
    for (std::size_t at = text_.find(open, from); at != std::string::npos;
         at = text_.find(open, at + 1)) {
      const std::size_t after = at + open.size();
      if (after < text_.size() && std::string_view(" \t\r\n/>").find(text_[after]) !=
                                      std::string_view::npos) {
        return at;
      }
    }
    return std::string::npos;
  }

  /// Attributes of the start tag at `at` (which points at '<').
  std::map<std::string, std::string> attributes(std::size_t at) const {
    std::map<std::string, std::string> result;
    std::size_t i = at + 1;
    while (i < text_.size() && !is_space(text_[i]) && text_[i] != '/' && text_[i] != '>') ++i;
    while (true) {
      while (i < text_.size() && is_space(text_[i])) ++i;
      if (i >= text_.size()) fail(at, "unterminated tag");
      if (text_[i] == '>' || text_[i] == '/') return result;
      const std::size_t name_begin = i;
      while (i < text_.size() && text_[i] != '=' && !is_space(text_[i]) && text_[i] != '>') ++i;
      const std::string name = text_.substr(name_begin, i - name_begin);
      while (i < text_.size() && is_space(text_[i])) ++i;
      if (i >= text_.size() || text_[i] != '=') fail(at, "attribute '" + name + "' has no value");
      ++i;
      while (i < text_.size() && is_space(text_[i])) ++i;
      if (i >= text_.size() || (text_[i] != '"' && text_[i] != '\'')) {
        fail(at, "attribute '" + name + "' is not quoted");
      }
      const char quote = text_[i++];
      const std::size_t value_end = text_.find(quote, i);
      if (value_end == std::string::npos) fail(at, "attribute '" + name + "' is not closed");
      result[name] = unescape(std::string_view(text_).substr(i, value_end - i), at);
      i = value_end + 1;
    }
  }

  std::string unescape(std::string_view text, std::size_t at) const {
    std::string out;
    for (std::size_t i = 0; i < text.size(); ++i) {
      if (text[i] != '&') {
        out += text[i];
        continue;
      }
      const std::size_t semicolon = text.find(';', i);
      if (semicolon == std::string_view::npos) fail(at, "unterminated '&' entity");
      const std::string_view entity = text.substr(i + 1, semicolon - i - 1);
      if (entity == "amp") out += '&';
      else if (entity == "lt") out += '<';
      else if (entity == "gt") out += '>';
      else if (entity == "quot") out += '"';
      else if (entity == "apos") out += '\'';
      else if (entity.size() > 1 && entity[0] == '#') {
        const bool hex = entity[1] == 'x' || entity[1] == 'X';
        const std::string digits(entity.substr(hex ? 2 : 1));
        char* end = nullptr;
        const unsigned long code = std::strtoul(digits.c_str(), &end, hex ? 16 : 10);
        if (digits.empty() || *end != '\0' || code > 0x10FFFF) {
          fail(at, "bad character reference '&" + std::string(entity) + ";'");
        }
        append_utf8(out, code);
      } else {
        fail(at, "unknown entity '&" + std::string(entity) + ";'");
      }
      i = semicolon;
    }
    return out;
  }

  Real parse_real(const std::string& text, std::size_t at) const {
    char* end = nullptr;
    errno = 0;
    const Real value = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || errno == ERANGE) {
      fail(at, "timestep '" + text + "' is not a number");
    }
    return value;
  }

  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

  std::string text_;
  const std::filesystem::path& path_;
};

void check_entry(const std::filesystem::path& path, const std::vector<PvdEntry>& entries,
                 Real time, const std::string& file) {
  VESICLE_CHECK(std::isfinite(time), path.string() << ": time must be finite, got " << time);
  VESICLE_CHECK(entries.empty() || time > entries.back().time,
                path.string() << ": time " << time << " of '" << file
                              << "' is not after the last entry's time " << entries.back().time);
  VESICLE_CHECK(!file.empty(), path.string() << ": empty file name for time " << time);
  VESICLE_CHECK(!std::filesystem::path(file).is_absolute(),
                path.string() << ": file name '" << file
                              << "' must be relative to the .pvd's folder");
  for (char c : file) {
    VESICLE_CHECK(static_cast<unsigned char>(c) >= 0x20 && c != 0x7f,
                  path.string() << ": file name '" << file << "' contains a control character");
  }
}

}  // namespace

std::vector<PvdEntry> read_pvd(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(detail::system_error_message("cannot open", path, errno));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw Error(detail::system_error_message("cannot read", path, errno));
  return PvdParser(std::move(text), path).parse();
}

PvdWriter::PvdWriter(std::filesystem::path path, std::vector<PvdEntry> entries)
    : path_(std::move(path)), entries_(std::move(entries)) {}

PvdWriter PvdWriter::create(std::filesystem::path path) {
  PvdWriter writer(std::move(path), {});
  writer.rewrite();
  return writer;
}

PvdWriter PvdWriter::reopen(std::filesystem::path path) {
  std::vector<PvdEntry> entries = read_pvd(path);
  // Re-check what we read with the same rules as add(), so later adds stay consistent.
  std::vector<PvdEntry> checked;
  for (PvdEntry& entry : entries) {
    check_entry(path, checked, entry.time, entry.file);
    checked.push_back(std::move(entry));
  }
  return PvdWriter(std::move(path), std::move(checked));
}

void PvdWriter::add(Real time, std::string file) {
  check_entry(path_, entries_, time, file);
  entries_.push_back({time, std::move(file)});
  try {
    rewrite();
  } catch (...) {
    entries_.pop_back();  // keep memory and file in agreement
    throw;
  }
}

void PvdWriter::remove_after(Real time) {
  std::erase_if(entries_, [time](const PvdEntry& entry) { return entry.time > time; });
  rewrite();
}

void PvdWriter::rewrite() const {
  std::string text = "<?xml version=\"1.0\"?>\n";
  text += fmt::format("<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"{}\">\n",
                      std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian");
  text += "  <Collection>\n";
  for (const PvdEntry& entry : entries_) {
    // "{}" is the shortest representation that reads back to the same double.
    text += fmt::format("    <DataSet timestep=\"{}\" group=\"\" part=\"0\" file=\"{}\"/>\n",
                        entry.time, escape_xml(entry.file));
  }
  text += "  </Collection>\n</VTKFile>\n";
  write_file_atomically(path_, text);
}

}  // namespace vesicle
