#include "linalg/make_linear_solver.hpp"

#include "common/error.hpp"
#include "linalg/cholmod_solver.hpp"
#include "linalg/lagged_factorization_solver.hpp"
#include "linalg/mumps_solver.hpp"
#include "linalg/sparse_lu_solver.hpp"
#include "linalg/umfpack_solver.hpp"

namespace vesicle {

std::vector<std::string> linear_solver_names() {
  return {"umfpack",      "sparselu",       "mumps",  "lagged_umfpack", "lagged_sparselu",
          "lagged_mumps", "cholmod"};
}

std::unique_ptr<LinearSolver> make_linear_solver(const std::string& name) {
  if (name == "umfpack") return std::make_unique<UmfpackSolver>();
  if (name == "sparselu") return std::make_unique<SparseLuSolver>();
  if (name == "mumps") return std::make_unique<MumpsSolver>();
  if (name == "cholmod") return std::make_unique<CholmodSolver>();
  if (name == "lagged_umfpack") {
    return std::make_unique<LaggedFactorizationSolver>(std::make_shared<UmfpackSolver>());
  }
  if (name == "lagged_sparselu") {
    return std::make_unique<LaggedFactorizationSolver>(std::make_shared<SparseLuSolver>());
  }
  if (name == "lagged_mumps") {
    return std::make_unique<LaggedFactorizationSolver>(std::make_shared<MumpsSolver>());
  }
  std::string valid;
  for (const auto& known : linear_solver_names()) valid += (valid.empty() ? "" : ", ") + known;
  VESICLE_THROW("make_linear_solver: unknown linear solver '" << name << "'; valid names: "
                                                              << valid);
}

}  // namespace vesicle
