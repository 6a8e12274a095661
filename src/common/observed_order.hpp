#pragma once
// Observed convergence orders from errors on successively refined meshes.
#include <cmath>
#include <vector>

#include "common/error.hpp"
#include "common/types.hpp"

namespace vesicle {

/// Observed order between consecutive refinements: log(e_i / e_{i+1}) / log(h_i / h_{i+1}).
/// Returns one entry fewer than the inputs; throws unless sizes match and are >= 2.
inline std::vector<Real> observed_orders(const std::vector<Real>& h,
                                         const std::vector<Real>& errors) {
  VESICLE_CHECK(h.size() == errors.size() && h.size() >= 2,
                "observed_orders needs matching h and error lists of length >= 2");
  std::vector<Real> orders;
  for (std::size_t i = 0; i + 1 < h.size(); ++i) {
    orders.push_back(std::log(errors[i] / errors[i + 1]) / std::log(h[i] / h[i + 1]));
  }
  return orders;
}

}  // namespace vesicle
