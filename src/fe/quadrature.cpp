#include "fe/quadrature.hpp"

#include "common/error.hpp"
#include "fe/triangle_quadrature_tables.hpp"

namespace vesicle {

namespace {

using detail::TriangleOrbit;
using detail::TriangleOrbitType;

/// Appends the points of one orbit, (xi, eta) = (l1, l2) for every distinct permutation of
/// the generator (l0, l1, l2).
void expand_orbit(const TriangleOrbit& orbit, QuadratureRule& rule) {
  const Real a = orbit.a;
  const Real b = orbit.b;
  const Real c = 1.0 - a - b;
  auto add = [&rule, &orbit](Real xi, Real eta) {
    rule.points.emplace_back(xi, eta);
    rule.weights.push_back(orbit.weight);
  };
  switch (orbit.type) {
    case TriangleOrbitType::centroid:
      add(1.0 / 3.0, 1.0 / 3.0);
      break;
    case TriangleOrbitType::s21:
      add(a, c);
      add(c, a);
      add(a, a);
      break;
    case TriangleOrbitType::s111:
      add(b, c);
      add(c, b);
      add(a, c);
      add(c, a);
      add(a, b);
      add(b, a);
      break;
  }
}

std::vector<QuadratureRule> build_rules() {
  std::vector<QuadratureRule> rules;
  for (const detail::TriangleRuleTable& table : detail::triangle_rule_tables()) {
    QuadratureRule rule;
    rule.degree = table.degree;
    for (const TriangleOrbit& orbit : table.orbits) expand_orbit(orbit, rule);
    rules.push_back(std::move(rule));
  }
  return rules;
}

const std::vector<QuadratureRule>& all_rules() {
  static const std::vector<QuadratureRule> rules = build_rules();
  return rules;
}

}  // namespace

const QuadratureRule& triangle_quadrature(int degree) {
  const int max_degree = max_triangle_quadrature_degree();
  VESICLE_CHECK(degree >= 0 && degree <= max_degree,
                "triangle_quadrature: no rule of degree " << degree
                                                          << " (available: 0 to " << max_degree
                                                          << ")");
  const QuadratureRule* best = nullptr;
  for (const QuadratureRule& rule : all_rules()) {
    if (rule.degree >= degree && (best == nullptr || rule.size() < best->size())) best = &rule;
  }
  VESICLE_ASSERT(best != nullptr);
  return *best;
}

int max_triangle_quadrature_degree() { return all_rules().back().degree; }

}  // namespace vesicle
