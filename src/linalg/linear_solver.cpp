#include "linalg/linear_solver.hpp"

#include <map>
#include <mutex>
#include <utility>

namespace vesicle {

void LinearSolver::apply_inverse(const VecX& r, VecX& z) {
  VecX x;  // size 0: zero initial guess; a separate vector so that r and z may alias
  solve(r, x);
  z = std::move(x);
}

namespace {
std::mutex count_mutex;
std::map<Index, FactorizationCount>& counts() {
  static std::map<Index, FactorizationCount> by_rows;
  return by_rows;
}
}  // namespace

void count_factorization(Index rows, double seconds) {
  const std::lock_guard<std::mutex> lock(count_mutex);
  FactorizationCount& c = counts()[rows];
  ++c.count;
  c.seconds += seconds;
}

FactorizationCount factorization_count(Index rows) {
  const std::lock_guard<std::mutex> lock(count_mutex);
  const auto it = counts().find(rows);
  return it == counts().end() ? FactorizationCount{} : it->second;
}

}  // namespace vesicle
