#include "io/mesh_reader.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "common/error.hpp"
#include "io/gmsh_reader.hpp"
#include "io/obj_reader.hpp"
#include "io/off_reader.hpp"
#include "io/ply_reader.hpp"

namespace vesicle {

std::vector<std::string> supported_mesh_extensions() { return {".msh", ".obj", ".off", ".ply"}; }

SurfaceMeshData read_mesh(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == ".msh") return read_gmsh(path);
  if (extension == ".off") return read_off(path);
  if (extension == ".obj") return read_obj(path);
  if (extension == ".ply") return read_ply(path);
  VESICLE_THROW(path << ": "
                     << (extension.empty() ? std::string("no file extension")
                                           : "unknown mesh file extension '" + extension + "'")
                     << "; supported: .msh (Gmsh ASCII 2.2 or 4.1), .obj (Wavefront OBJ), "
                        ".off (ASCII OFF), .ply (ASCII PLY)");
}

}  // namespace vesicle
