#include "linalg/make_linear_solver.hpp"

#include "common/error.hpp"
#include "linalg/bordered_solver.hpp"
#include "linalg/cholmod_solver.hpp"
#include "linalg/lagged_factorization_solver.hpp"
#include "linalg/mumps_solver.hpp"
#include "linalg/sparse_lu_solver.hpp"
#include "linalg/umfpack_solver.hpp"

namespace vesicle {

std::vector<std::string> linear_solver_names() {
  return {"umfpack",      "sparselu", "mumps",  "lagged_umfpack", "lagged_sparselu",
          "lagged_mumps", "lagged_mumps_single", "cholmod"};
}

namespace {

template <class Direct, class... Args>
std::unique_ptr<LinearSolver> direct_solver(int border, Args... args) {
  if (border > 0) {
    return std::make_unique<BorderedSolver>(std::make_shared<Direct>(args...), border);
  }
  return std::make_unique<Direct>(args...);
}

std::unique_ptr<LinearSolver> direct_solver(const std::string& name, int border) {
  if (name == "umfpack") return direct_solver<UmfpackSolver>(border);
  if (name == "sparselu") return direct_solver<SparseLuSolver>(border);
  if (name == "mumps") return direct_solver<MumpsSolver>(border);
  if (name == "mumps_single") {
    return direct_solver<MumpsSolver>(border, MumpsSolver::Ordering::pord,
                                      MumpsSolver::Precision::single);
  }
  if (name == "cholmod") return direct_solver<CholmodSolver>(border);
  return nullptr;
}

}  // namespace

std::unique_ptr<LinearSolver> make_linear_solver(const std::string& name, int border) {
  VESICLE_CHECK(border >= 0, "make_linear_solver: border must be >= 0, got " << border);
  const std::string lagged = "lagged_";
  const bool is_lagged = name.rfind(lagged, 0) == 0 && name != "lagged_cholmod";
  const std::string direct_name = is_lagged ? name.substr(lagged.size()) : name;
  // Single-precision factors are a preconditioner, not a direct solver.
  if (auto direct = is_lagged || direct_name != "mumps_single"
                        ? direct_solver(direct_name, border)
                        : nullptr) {
    if (!is_lagged) return direct;
    return std::make_unique<LaggedFactorizationSolver>(
        std::shared_ptr<LinearSolver>(std::move(direct)));
  }
  std::string valid;
  for (const auto& known : linear_solver_names()) valid += (valid.empty() ? "" : ", ") + known;
  VESICLE_THROW("make_linear_solver: unknown linear solver '" << name << "'; valid names: "
                                                              << valid);
}

}  // namespace vesicle
