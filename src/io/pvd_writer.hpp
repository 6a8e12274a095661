#pragma once
// ParaView collection (.pvd): the time series of .vtu files of one run.
#include <filesystem>
#include <string>
#include <vector>

#include "common/types.hpp"

namespace vesicle {

/// One time step of a collection: the physical time and the data file, relative to the folder
/// of the .pvd file (as ParaView resolves it).
struct PvdEntry {
  Real time = 0.0;
  std::string file;
};

/// Maintains a .pvd collection of (time, .vtu file) entries.
///
/// The whole file is rewritten atomically (AtomicFileWriter) after every change, so it is valid
/// XML at every moment, also if the run is killed: it lists exactly the entries added so far.
/// Add an entry after its .vtu file has been written, so every listed file exists.
///
/// For a restart, reopen() reads the entries of an existing collection back, and
/// remove_after(t) drops the entries a crashed run wrote after the checkpoint time t.
///
/// Checks (vesicle::Error naming the .pvd path): times finite and strictly increasing; file
/// names non-empty, relative, without control characters. XML-special characters in file names
/// are escaped on writing and unescaped on reading.
class PvdWriter {
 public:
  /// Starts an empty collection at `path`, replacing any file there, and writes it at once.
  static PvdWriter create(std::filesystem::path path);
  /// Opens the existing collection at `path` and reads its entries; later add() calls append.
  /// Throws if the file cannot be read or is not a collection this class can parse.
  static PvdWriter reopen(std::filesystem::path path);

  /// Appends an entry and rewrites the file.
  void add(Real time, std::string file);
  /// Drops every entry with time > `time` and rewrites the file (restart from a checkpoint).
  void remove_after(Real time);

  const std::vector<PvdEntry>& entries() const { return entries_; }
  const std::filesystem::path& path() const { return path_; }

 private:
  PvdWriter(std::filesystem::path path, std::vector<PvdEntry> entries);
  void rewrite() const;

  std::filesystem::path path_;
  std::vector<PvdEntry> entries_;
};

/// Reads the DataSet entries (timestep, file) of a .pvd file, in file order. Throws
/// vesicle::Error naming the path (and line) if it cannot be read or parsed. Only the subset of
/// XML that .pvd files use is understood: attributes quoted with " or ', the five predefined
/// entities and decimal/hex character references; `part` and `group` attributes are ignored.
std::vector<PvdEntry> read_pvd(const std::filesystem::path& path);

}  // namespace vesicle
