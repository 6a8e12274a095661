#pragma once
// Element colouring for race-free, deterministic parallel assembly: no two elements of one
// colour share a vertex (hence no P1 or P2 DoF), so a colour's elements scatter concurrently,
// and every matrix entry receives its contributions in colour order whatever the thread count.
#include <vector>

#include "mesh/triangle_mesh.hpp"

namespace vesicle {

/// Greedy vertex-conflict colouring of the triangles of a mesh, built once per mesh.
class ElementColoring {
 public:
  explicit ElementColoring(const TriangleMesh& mesh);
  const std::vector<std::vector<Index>>& colors() const { return colors_; }
  Index n_colors() const { return static_cast<Index>(colors_.size()); }

 private:
  std::vector<std::vector<Index>> colors_;
};

/// Calls f(t) for every element t: colours one after the other, elements of one colour in
/// parallel (OpenMP). f must only write to DoFs of element t.
template <class ElementFunction>
void for_each_element(const ElementColoring& coloring, ElementFunction&& f) {
  for (const std::vector<Index>& color : coloring.colors()) {
    const Index n = static_cast<Index>(color.size());
#pragma omp parallel for schedule(static)
    for (Index k = 0; k < n; ++k) f(color[k]);
  }
}

}  // namespace vesicle
