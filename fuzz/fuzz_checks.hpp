#pragma once
// What every fuzz target checks beyond "no crash": a mesh a reader accepts satisfies the
// guarantees read_mesh documents. A violation aborts, so libFuzzer keeps the input.
#include <cstdio>
#include <cstdlib>

#include "common/error.hpp"
#include "mesh/triangle_mesh.hpp"

namespace vesicle::fuzz {

[[noreturn]] inline void fail(const char* what) {
  std::fprintf(stderr, "fuzz check failed: %s\n", what);
  std::abort();
}

/// One P2 node row per vertex and edge, all finite, and the surface still passes the closed-
/// surface check the reader ran.
inline void check_loaded_mesh(const SurfaceMeshData& data) {
  if (data.nodes.rows() != data.mesh.n_p2_nodes() || data.nodes.cols() != 3) {
    fail("node array does not match the P2 numbering");
  }
  if (!data.nodes.allFinite()) fail("non-finite node coordinate accepted");
  try {
    data.mesh.check_closed_surface("accepted mesh");
  } catch (const Error&) {
    fail("accepted mesh fails check_closed_surface");
  }
}

}  // namespace vesicle::fuzz
