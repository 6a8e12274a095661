// Writes the sample output that check_vtu.py loads with the real VTK library:
//   <folder>/sample_0.vtu, <folder>/sample_1.vtu  icosphere(2), 320 quadratic triangles, fields
//       phi (point scalar = z of the node), u (point vector = node position) and
//       triangle_index (cell scalar), the second at radius 1.5;
//   <folder>/sample.pvd  the collection of both, at times 0 and 0.5.
// Usage: write_sample_vtu <folder>
#include <exception>
#include <filesystem>
#include <iostream>

#include "io/pvd_writer.hpp"
#include "io/vtk_writer.hpp"
#include "mesh/icosphere.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: write_sample_vtu <folder>\n";
    return 2;
  }
  try {
    const std::filesystem::path folder = argv[1];
    std::filesystem::create_directories(folder);
    vesicle::PvdWriter pvd = vesicle::PvdWriter::create(folder / "sample.pvd");
    const double radii[] = {1.0, 1.5};
    const double times[] = {0.0, 0.5};
    for (int step = 0; step < 2; ++step) {
      const vesicle::SurfaceMeshData sphere = vesicle::make_icosphere(2, radii[step]);
      const std::string file = "sample_" + std::to_string(step) + ".vtu";
      vesicle::VtkWriter(sphere.mesh, sphere.nodes)
          .add_point_scalar("phi", sphere.nodes.col(2))
          .add_point_vector("u", sphere.nodes)
          .add_cell_scalar("triangle_index",
                           vesicle::VecX::LinSpaced(sphere.mesh.n_triangles(), 0,
                                                    sphere.mesh.n_triangles() - 1))
          .set_time(times[step])
          .write(folder / file);
      pvd.add(times[step], file);
    }
  } catch (const std::exception& error) {
    std::cerr << "write_sample_vtu: " << error.what() << "\n";
    return 1;
  }
  return 0;
}
