#pragma once
// Which parts of S_h to refine, coarsen and swap (MODEL.md 8 "Marking"): fine where the diffuse
// interface is and where the curvature needs it, coarse elsewhere, and no thin triangles.
#include <vector>

#include "models/discrete_surface.hpp"

namespace vesicle {

/// The marking rule's parameters. Element size h_T: the longest edge of the flat vertex triangle
/// of T (the P2 node spacing is h_T / 2).
struct MarkingParameters {
  /// An element is in the interface band if one of its P2 nodes has |phi| < 1 - delta.
  Real delta = 0.1;
  /// Element layers added around the band, so that the interface stays inside it until the next
  /// adaptation: layer k + 1 is every element sharing a vertex with layer k.
  int buffer_layers = 1;
  /// Band elements with h_T above this are refined.
  Real interface_h = 0;
  /// Elements with h_T |B|_T above this are refined (|B|_T: the largest Frobenius norm of the P2
  /// map's shape operator at the quadrature points of T; 2^{1/2} / R on a sphere of radius R).
  Real curvature_bound = 0;
  /// No element of this generation (number of bisections from the base mesh; two per uniform
  /// level) or below is coarsened; pass it to NewestVertexBisection::coarsen as min_generation,
  /// so that its cascade stops there too.
  int base_generation = 0;
  /// No element of this generation or above is refined, by either rule (the finest level:
  /// 2 (adapt_max_level - level) for an icosphere).
  int max_generation = 1000;
  /// Edges whose two triangles have an angle below this (degrees) are swapped, if the swap is
  /// possible and raises the smaller angle ...
  Real min_angle_degrees = 20;
  /// ... and the pair bends by at most this (degrees, SwapQuality::bend_degrees): at a neck the
  /// swaps of bent pairs move the P2 surface's curvature, and they can fold the mesh in the next
  /// step (docs/results/adaptive_meshes.md).
  Real max_swap_bend_degrees = 10;
};

/// The sets of one marking, all in the numbering of the marked mesh. Refining, coarsening and
/// swapping renumber the mesh, so a driver applies one set and marks the new mesh again.
struct AdaptationMarks {
  /// Triangles below max_generation in the band (with buffer) coarser than interface_h, or with
  /// h_T |B|_T above curvature_bound; increasing.
  std::vector<Index> refine;
  /// Triangles outside the band with buffer, above base_generation, whose parents would not be
  /// refined for curvature (one level: coarsen's cascade may go further, and the next marking
  /// refines back what it must); increasing.
  std::vector<Index> coarsen;
  /// Edges for swap_edges (no two share a triangle), the smallest angle first.
  std::vector<Index> swap;
};

/// Marks the surface for phi (P2, one value per node) and the generation of every triangle
/// (NewestVertexBisection::generation). Throws vesicle::Error if phi or generation has the wrong
/// size or a parameter is out of range (delta outside (0, 1), negative buffer_layers,
/// interface_h or curvature_bound not positive, max_generation not above base_generation).
AdaptationMarks mark_adaptation(const DiscreteSurface& surface, const VecX& phi,
                                const std::vector<int>& generation,
                                const MarkingParameters& parameters);

/// The band of MarkingParameters: triangles with a P2 node where |phi| < 1 - delta, grown by
/// buffer_layers vertex-neighbour layers (flag per triangle).
std::vector<bool> interface_band(const TriangleMesh& mesh, const VecX& phi, Real delta,
                                 int buffer_layers);

/// h_T of every triangle (longest flat vertex edge).
std::vector<Real> element_sizes(const TriangleMesh& mesh, const Points& nodes);

}  // namespace vesicle
