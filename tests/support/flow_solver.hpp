#pragma once
// The solver the flow-step tests give SurfaceFlowStep: UMFPACK, eliminating the momentum
// constraints when the parameters have them (a plain factorization of their dense rows runs out
// of memory from icosphere level 4 on).
#include <memory>

#include "linalg/make_linear_solver.hpp"
#include "models/surface_flow_step.hpp"

namespace vesicle::testing {

inline std::unique_ptr<LinearSolver> flow_solver(const ModelParameters& parameters) {
  return make_linear_solver("umfpack", SurfaceFlowStep::eliminable_constraints(parameters));
}

}  // namespace vesicle::testing
