#pragma once
// Shared test fixtures: the mesh set every conformance check runs over.
#include <string>

#include "mesh/icosphere.hpp"

namespace vesicle::testing {

/// Directory with the committed test inputs (meshes, configs, fuzz regressions).
inline std::string data_dir() { return VESICLE_TEST_DATA_DIR; }

}  // namespace vesicle::testing
