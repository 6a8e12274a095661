#pragma once
// Deterministic sums over the elements of a surface: per-element values are computed in
// parallel and added in element order, so the result does not depend on the thread count.
#include <type_traits>
#include <vector>

#include "geometry/surface_geometry.hpp"

namespace vesicle {

/// sum_t element_value(t) for a Real or fixed-size Eigen value.
template <class ElementValue>
auto sum_over_elements(const SurfaceGeometry& geometry, ElementValue&& element_value) {
  using Value = std::decay_t<decltype(element_value(Index{0}))>;
  Value zero;
  if constexpr (std::is_arithmetic_v<Value>) {
    zero = 0;
  } else {
    zero = Value::Zero();
  }
  const Index ne = geometry.n_elements();
  std::vector<Value> partial(static_cast<std::size_t>(ne), zero);
#pragma omp parallel for schedule(static)
  for (Index t = 0; t < ne; ++t) partial[static_cast<std::size_t>(t)] = element_value(t);
  Value total = zero;
  for (const Value& p : partial) total += p;
  return total;
}

}  // namespace vesicle
