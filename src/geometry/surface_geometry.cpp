#include "geometry/surface_geometry.hpp"

#include <cmath>

#include "common/error.hpp"

namespace vesicle {

namespace {

// The first-order part of MODEL.md 1 at one point, from the P2 map's values and first
// derivatives. Returns false if the element is degenerate there (zero area element).
bool compute_first_order(const ElementNodes& X, const Eigen::Matrix<double, 6, 1>& values,
                         const Eigen::Matrix<double, 6, 2>& p2_grad, Real weight,
                         SurfacePoint& g) {
  g.x = X * values;
  g.J = X * p2_grad;
  const Mat2 metric = g.J.transpose() * g.J;
  const Real det = metric.determinant();
  const Vec3 cross = g.J.col(0).cross(g.J.col(1));
  const Real norm = cross.norm();
  if (!(det > 0.0) || !(norm > 0.0) || !std::isfinite(det)) return false;
  g.area_element = norm;
  g.JxW = norm * weight;
  g.nu = cross / norm;
  g.g_inv = metric.inverse();
  return true;
}

// The rest of MODEL.md 1 on top of the first order: curvature from the (per element constant)
// second derivatives of the P2 map, and the shape function surface gradients.
void compute_second_order(const ElementNodes& X, const Eigen::Matrix<double, 6, 2>& p2_grad,
                          const Eigen::Matrix<double, 3, 2>& p1_grad,
                          const Eigen::Matrix<double, 6, 3>& hessians,
                          QuadraturePointGeometry& g) {
  const Vec3 d11 = X * hessians.col(0);
  const Vec3 d12 = X * hessians.col(1);
  const Vec3 d22 = X * hessians.col(2);
  g.II << d11.dot(g.nu), d12.dot(g.nu), d12.dot(g.nu), d22.dot(g.nu);
  const Mat32 Jg = g.J * g.g_inv;  // J g^{-1}: maps reference gradients to surface gradients
  g.B = Jg * g.II * Jg.transpose();
  g.H = g.B.trace();
  g.K = 0.5 * (g.H * g.H - g.B.squaredNorm());
  g.grad_p2 = surface_gradients<6>(g, p2_grad.transpose());
  g.grad_p1 = surface_gradients<3>(g, p1_grad.transpose());
}

}  // namespace

SurfaceGeometry::SurfaceGeometry(const TriangleMesh& mesh, Points nodes,
                                 const QuadratureRule& rule, GeometryCache cache)
    : mesh_(&mesh),
      cache_mode_(cache),
      nodes_(std::move(nodes)),
      tables_(std::make_shared<ReferenceTables>(rule)) {
  VESICLE_CHECK(nodes_.rows() == mesh.n_p2_nodes(),
                "surface geometry needs " << mesh.n_p2_nodes() << " P2 node positions, got "
                                          << nodes_.rows());
  update();
}

void SurfaceGeometry::set_nodes(Points nodes) {
  VESICLE_CHECK(nodes.rows() == nodes_.rows(), "set_nodes: expected " << nodes_.rows()
                                                                      << " positions, got "
                                                                      << nodes.rows());
  nodes_ = std::move(nodes);
  update();
}

void SurfaceGeometry::move_nodes(const Points& Y) {
  VESICLE_CHECK(Y.rows() == nodes_.rows(), "move_nodes: expected " << nodes_.rows()
                                                                   << " displacements, got "
                                                                   << Y.rows());
  nodes_ += Y;
  update();
}

ElementNodes SurfaceGeometry::element_nodes(Index t) const {
  ElementNodes X;
  const auto dofs = mesh_->p2_nodes(t);
  for (int a = 0; a < 6; ++a) X.col(a) = nodes_.row(dofs[a]).transpose();
  return X;
}

SurfacePoint SurfaceGeometry::surface_point(const ElementNodes& X, Index q) const {
  const ReferenceTables& ref = *tables_;
  SurfacePoint g;
  // The constructor and set_nodes() have checked every element at every point.
  [[maybe_unused]] const bool ok =
      compute_first_order(X, ref.p2_values[q], ref.p2_gradients[q], ref.rule->weights[q], g);
  VESICLE_ASSERT(ok);
  return g;
}

void SurfaceGeometry::update() {
  VESICLE_CHECK(nodes_.allFinite(), "surface node positions contain NaN or Inf");
  const Index nq = n_quadrature_points();
  const bool full = cache_mode_ == GeometryCache::full;
  if (full) cache_.resize(static_cast<std::size_t>(n_elements()) * nq);
  const ReferenceTables& ref = *tables_;
  Index bad_element = -1;
#pragma omp parallel for schedule(static)
  for (Index t = 0; t < n_elements(); ++t) {
    const ElementNodes X = element_nodes(t);
    for (Index q = 0; q < nq; ++q) {
      QuadraturePointGeometry point;
      auto& g = full ? cache_[static_cast<std::size_t>(t) * nq + q] : point;
      if (!compute_first_order(X, ref.p2_values[q], ref.p2_gradients[q], ref.rule->weights[q],
                               g)) {
#pragma omp critical(vesicle_degenerate_element)
        if (bad_element < 0 || t < bad_element) bad_element = t;
      } else if (full) {
        compute_second_order(X, ref.p2_gradients[q], ref.p1_gradients[q], ref.p2_hessians, g);
      }
    }
  }
  VESICLE_CHECK(bad_element < 0, "degenerate or inverted curved element "
                                     << bad_element << ": zero area element at a quadrature point");
}

QuadraturePointGeometry SurfaceGeometry::evaluate(Index t, const Vec2& xi) const {
  QuadraturePointGeometry g;
  const ElementNodes X = element_nodes(t);
  const Eigen::Matrix<double, 6, 2> p2_grad = lagrange_gradients(LagrangeOrder::P2, xi);
  const bool ok = compute_first_order(X, lagrange_values(LagrangeOrder::P2, xi), p2_grad, 0.0, g);
  VESICLE_CHECK(ok, "degenerate curved element " << t << " at (" << xi.x() << ", " << xi.y()
                                                 << ")");
  compute_second_order(X, p2_grad, lagrange_gradients(LagrangeOrder::P1, xi), tables_->p2_hessians,
                       g);
  return g;
}

Real SurfaceGeometry::area() const {
  Real sum = 0.0;
  for (Index t = 0; t < n_elements(); ++t) {
    const ElementNodes X = element_nodes(t);
    for (Index q = 0; q < n_quadrature_points(); ++q) sum += surface_point(X, q).JxW;
  }
  return sum;
}

Real SurfaceGeometry::volume() const {
  Real sum = 0.0;
  for (Index t = 0; t < n_elements(); ++t) {
    const ElementNodes X = element_nodes(t);
    for (Index q = 0; q < n_quadrature_points(); ++q) {
      const SurfacePoint g = surface_point(X, q);
      sum += g.x.dot(g.nu) * g.JxW;
    }
  }
  return sum / 3.0;
}

}  // namespace vesicle
