#include "fe/reference_tables.hpp"

namespace vesicle {

ReferenceTables::ReferenceTables(const QuadratureRule& r)
    : rule(&r), p2_hessians(lagrange_hessians(LagrangeOrder::P2)) {
  for (const Vec2& x : r.points) {
    p2_values.emplace_back(lagrange_values(LagrangeOrder::P2, x));
    p1_values.emplace_back(lagrange_values(LagrangeOrder::P1, x));
    p2_gradients.emplace_back(lagrange_gradients(LagrangeOrder::P2, x));
    p1_gradients.emplace_back(lagrange_gradients(LagrangeOrder::P1, x));
  }
}

}  // namespace vesicle
