// The element kernels of the flow step (models/flow_terms.hpp), each against an independent
// quadrature of its weak form on single curved elements of a P2 ellipsoid: the test and trial
// functions v = phi_a e_i are formed as 3-vectors and their gradients as 3 x 3 tensors
// grad_C v = e_i grad_S phi_a^T (MODEL.md 1), and the integrand is evaluated from the
// definitions, not from the kernels' scalar blocks. Plus properties: the viscous null space of
// rigid motions, the surface gradient of v.nu by finite differences of the P2 map, the mesh
// equations' identity (grad_C X, grad_C Z) = -r, and the cancelling powers of the overdamped
// limit's phase-field couplings.
#include "models/flow_terms.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "fe/lagrange.hpp"
#include "fe/quadrature.hpp"
#include "mesh/ellipsoid.hpp"
#include "models/material_functions.hpp"

namespace vesicle {
namespace {

// The element numbering of the moving flow system u (P2 x 3), p (P1), H (P2), Y (P2 x 3).
constexpr int kU = 0, kP = 18, kH = 21, kY = 27, kSize = 45;

struct Ellipsoid {
  Ellipsoid()
      : data(make_ellipsoid(2, 1.0, 0.8, 0.6)),
        geometry(data.mesh, data.nodes, triangle_quadrature(8)) {}
  SurfaceMeshData data;
  SurfaceGeometry geometry;
};

const Ellipsoid& ellipsoid() {
  static const Ellipsoid e;
  return e;
}

// Elements the tests integrate over: curved, at different places of the ellipsoid.
const std::vector<Index> kElements{0, 37, 101, 250};

// Vector test function v = phi_a e_i: value and grad_C v.
struct VectorBasis {
  Vec3 value;
  Mat3 grad_C;
};
VectorBasis vector_basis(const BasisAtPoint& x, int i, int a) {
  VectorBasis v;
  v.value = x.N[a] * Vec3::Unit(i);
  v.grad_C = Vec3::Unit(i) * x.G.col(a).transpose();
  return v;
}

// Integrates kernel(L, r, x) over element t: the element matrix and vector.
using Kernel = std::function<void(ElementMatrix&, ElementVector&, const BasisAtPoint&)>;
std::pair<ElementMatrix, ElementVector> integrate(Index t, const Kernel& kernel) {
  const SurfaceGeometry& geometry = ellipsoid().geometry;
  ElementMatrix L = ElementMatrix::Zero(kSize, kSize);
  ElementVector r = ElementVector::Zero(kSize);
  for (Index q = 0; q < geometry.n_quadrature_points(); ++q) {
    kernel(L, r, BasisAtPoint(geometry.at(t, q), geometry.tables(), q));
  }
  return {L, r};
}

// Largest |A - B| relative to the largest |B| (B not zero).
Real relative_difference(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
  EXPECT_GT(B.cwiseAbs().maxCoeff(), 0.0);
  return (A - B).cwiseAbs().maxCoeff() / B.cwiseAbs().maxCoeff();
}

// A shape operator different from the P2 map's (as the projected-normal B_h is), so that a
// kernel using the wrong one fails.
Mat3 other_shape_operator(const QuadraturePointGeometry& g) {
  Mat3 S;
  S << 0.3, 0.1, -0.2, 0.1, -0.4, 0.05, -0.2, 0.05, 0.2;
  return 1.1 * g.B + g.P() * S * g.P();
}

PhaseAtPoint some_phase(const BasisAtPoint& x) {
  PhaseAtPoint ph;
  ph.phi = 0.3 + 0.2 * x.g.x[0];
  ph.grad_phi = x.g.P() * Vec3(0.2, 0.4, -0.1);
  ph.k = 0.02 + 0.01 * x.g.x[1];
  ph.dk = 0.1;
  ph.H0 = -0.5;
  ph.dH0 = 0.3 * x.g.x[2];
  return ph;
}

// The reference of a coupling of the velocity with n scalar functions at `column`, on both sides:
// L(v_{i,a}, s_c) = L(s_c, v_{i,a}) = sum_q JxW scalar(x_q, c) functional(x_q, v_{i,a}).
template <typename Scalar, typename Functional>
ElementMatrix symmetric_velocity_coupling(Index t, int column, int n, const Scalar& scalar,
                                          const Functional& functional) {
  const SurfaceGeometry& geometry = ellipsoid().geometry;
  ElementMatrix L = ElementMatrix::Zero(kSize, kSize);
  for (Index q = 0; q < geometry.n_quadrature_points(); ++q) {
    const BasisAtPoint x(geometry.at(t, q), geometry.tables(), q);
    for (int i = 0; i < 3; ++i) {
      for (int a = 0; a < 6; ++a) {
        const Real f = functional(x, vector_basis(x, i, a));
        for (int c = 0; c < n; ++c) {
          const Real w = x.JxW * scalar(x, c) * f;
          L(kU + 6 * i + a, column + c) += w;
          L(column + c, kU + 6 * i + a) += w;
        }
      }
    }
  }
  return L;
}

TEST(FlowTerms, MomentumIsTheMaterialDerivativeWithFriction) {
  const Real tau = 1e-2, gamma = 0.7;
  const Vec3 w(0.3, -0.2, 0.5);
  const Vec3 u_old(-0.1, 0.4, 0.25);
  for (Index t : kElements) {
    const auto [L, r] = integrate(t, [&](ElementMatrix& L, ElementVector& r, const BasisAtPoint& x) {
      add_material_derivative(L, r, x, kU, tau, w, u_old);
      add_friction(L, x, kU, gamma);
    });
    ElementMatrix L_ref = ElementMatrix::Zero(kSize, kSize);
    ElementVector r_ref = ElementVector::Zero(kSize);
    const SurfaceGeometry& geometry = ellipsoid().geometry;
    for (Index q = 0; q < geometry.n_quadrature_points(); ++q) {
      const BasisAtPoint x(geometry.at(t, q), geometry.tables(), q);
      for (int i = 0; i < 3; ++i) {
        for (int a = 0; a < 6; ++a) {
          const VectorBasis v = vector_basis(x, i, a);
          r_ref[kU + 6 * i + a] += x.JxW * u_old.dot(v.value) / tau;
          for (int j = 0; j < 3; ++j) {
            for (int b = 0; b < 6; ++b) {
              const VectorBasis u = vector_basis(x, j, b);
              const Vec3 grad_w_u = u.grad_C * w;
              L_ref(kU + 6 * i + a, kU + 6 * j + b) +=
                  x.JxW * ((1.0 / tau + gamma) * u.value.dot(v.value) + grad_w_u.dot(v.value));
            }
          }
        }
      }
    }
    EXPECT_LT(relative_difference(L, L_ref), 1e-13) << "element " << t;
    EXPECT_LT(relative_difference(r, r_ref), 1e-13) << "element " << t;
  }
}

TEST(FlowTerms, ViscousIsTheRateOfDeformationForm) {
  const Real Re = 3.0;
  const SurfaceGeometry& geometry = ellipsoid().geometry;
  for (Index t : kElements) {
    const auto [L, r] = integrate(t, [&](ElementMatrix& L, ElementVector&, const BasisAtPoint& x) {
      add_viscous(L, x, kU, Re);
    });
    EXPECT_EQ(r.cwiseAbs().maxCoeff(), 0.0);
    ElementMatrix L_ref = ElementMatrix::Zero(kSize, kSize);
    for (Index q = 0; q < geometry.n_quadrature_points(); ++q) {
      const BasisAtPoint x(geometry.at(t, q), geometry.tables(), q);
      const Mat3 P = x.g.P();
      for (int i = 0; i < 3; ++i) {
        for (int a = 0; a < 6; ++a) {
          const Mat3 grad_P_v = P * vector_basis(x, i, a).grad_C;
          for (int j = 0; j < 3; ++j) {
            for (int b = 0; b < 6; ++b) {
              const Mat3 grad_P_u = P * vector_basis(x, j, b).grad_C;
              const Mat3 sigma = 0.5 * (grad_P_u + grad_P_u.transpose());
              L_ref(kU + 6 * i + a, kU + 6 * j + b) +=
                  x.JxW * (2.0 / Re) * (sigma.array() * grad_P_v.array()).sum();
            }
          }
        }
      }
    }
    EXPECT_LT(relative_difference(L, L_ref), 1e-13) << "element " << t;
  }
}

TEST(FlowTerms, ViscousVanishesOnRigidMotions) {
  // Translations and rotations omega x X of the discrete surface have grad_P u = P [omega]_x P
  // (grad_C X = P), which is antisymmetric: sigma = 0 exactly, element by element.
  const SurfaceGeometry& geometry = ellipsoid().geometry;
  for (Index t : kElements) {
    const ElementMatrix L = integrate(t, [&](ElementMatrix& L, ElementVector&, const BasisAtPoint& x) {
      add_viscous(L, x, kU, 1.0);
    }).first;
    const Eigen::MatrixXd A = L.block(kU, kU, 18, 18);
    const ElementNodes X = geometry.element_nodes(t);
    for (int k = 0; k < 6; ++k) {
      Eigen::Matrix<double, 18, 1> motion;  // nodal values, component-blocked like the rows
      for (int a = 0; a < 6; ++a) {
        const Vec3 node = X.col(a);
        const Vec3 value = k < 3 ? Vec3(Vec3::Unit(k)) : Vec3(Vec3::Unit(k - 3).cross(node));
        for (int i = 0; i < 3; ++i) motion[6 * i + a] = value[i];
      }
      EXPECT_LT((A * motion).norm(), 1e-12 * A.norm() * motion.norm())
          << "element " << t << ", rigid motion " << k;
    }
    // A deformation is not in the null space (the check above can fail).
    Eigen::Matrix<double, 18, 1> stretch = Eigen::Matrix<double, 18, 1>::Zero();
    for (int a = 0; a < 6; ++a) stretch[a] = X(0, a);  // u = x e_x
    EXPECT_GT((A * stretch).norm(), 1e-3 * A.norm() * stretch.norm());
  }
}

TEST(FlowTerms, PressureIsMinusTheDivergenceOnBothSides) {
  for (Index t : kElements) {
    const ElementMatrix L = integrate(t, [&](ElementMatrix& L, ElementVector&, const BasisAtPoint& x) {
      add_pressure(L, x, kU, kP);
    }).first;
    const ElementMatrix L_ref = symmetric_velocity_coupling(
        t, kP, 3, [](const BasisAtPoint& x, int c) { return -x.N1[c]; },
        [](const BasisAtPoint& x, const VectorBasis& v) { return (x.g.P() * v.grad_C).trace(); });
    EXPECT_LT(relative_difference(L, L_ref), 1e-13) << "element " << t;
  }
}

TEST(FlowTerms, PhaseFieldForceIsMuGradPhi) {
  const SurfaceGeometry& geometry = ellipsoid().geometry;
  for (Index t : kElements) {
    const ElementVector r = integrate(t, [&](ElementMatrix&, ElementVector& r, const BasisAtPoint& x) {
      add_phase_field_force(r, x, kU, 0.7 * x.g.x[1], some_phase(x).grad_phi);
    }).second;
    ElementVector r_ref = ElementVector::Zero(kSize);
    for (Index q = 0; q < geometry.n_quadrature_points(); ++q) {
      const BasisAtPoint x(geometry.at(t, q), geometry.tables(), q);
      const Vec3 b_T = 0.7 * x.g.x[1] * some_phase(x).grad_phi;
      for (int i = 0; i < 3; ++i) {
        for (int a = 0; a < 6; ++a) {
          r_ref[kU + 6 * i + a] += x.JxW * b_T.dot(vector_basis(x, i, a).value);
        }
      }
    }
    EXPECT_LT(relative_difference(r, r_ref), 1e-13) << "element " << t;
  }
}

// The overdamped limit's coupled step: b_T with mu the unknown, and the transport of phi by
// u - Y/tau in the Cahn-Hilliard rows (the H slot of this numbering stands in for the rows and
// columns of phi and of mu). Tested with psi = mu and v = u, the two powers cancel.
TEST(FlowTerms, PhaseFieldCouplingsAreTransportAndForceWhosePowersCancel) {
  const SurfaceGeometry& geometry = ellipsoid().geometry;
  const Real tau = 0.03;
  for (Index t : kElements) {
    const ElementMatrix force =
        integrate(t, [&](ElementMatrix& L, ElementVector&, const BasisAtPoint& x) {
          add_phase_field_force_coupling(L, x, kU, kH, some_phase(x).grad_phi);
        }).first;
    const ElementMatrix transport =
        integrate(t, [&](ElementMatrix& L, ElementVector&, const BasisAtPoint& x) {
          add_transport_coupling(L, x, kH, kU, kY, tau, some_phase(x).grad_phi);
        }).first;
    ElementMatrix force_ref = ElementMatrix::Zero(kSize, kSize);
    ElementMatrix transport_ref = ElementMatrix::Zero(kSize, kSize);
    for (Index q = 0; q < geometry.n_quadrature_points(); ++q) {
      const BasisAtPoint x(geometry.at(t, q), geometry.tables(), q);
      const Vec3 grad_phi = some_phase(x).grad_phi;
      for (int i = 0; i < 3; ++i) {
        for (int a = 0; a < 6; ++a) {
          const Vec3 v = vector_basis(x, i, a).value;
          for (int c = 0; c < 6; ++c) {
            // -(mu grad phi, v) for mu = phi_c; (w . grad phi, psi) for psi = phi_c, w = v
            force_ref(kU + 6 * i + a, kH + c) -= x.JxW * x.N[c] * grad_phi.dot(v);
            transport_ref(kH + c, kU + 6 * i + a) += tau * x.JxW * v.dot(grad_phi) * x.N[c];
            transport_ref(kH + c, kY + 6 * i + a) -= x.JxW * v.dot(grad_phi) * x.N[c];
          }
        }
      }
    }
    EXPECT_LT(relative_difference(force, force_ref), 1e-13) << "element " << t;
    EXPECT_LT(relative_difference(transport, transport_ref), 1e-13) << "element " << t;
    const VecX u = VecX::LinSpaced(18, -0.4, 0.9);
    const VecX mu = VecX::LinSpaced(6, 0.3, -0.7);
    const Real transport_power = mu.dot(transport.block(kH, kU, 6, 18) * u) / tau;
    const Real force_power = u.dot(force.block(kU, kH, 18, 6) * mu);
    EXPECT_GT(std::abs(force_power), 1e-6) << "element " << t;
    EXPECT_NEAR(transport_power + force_power, 0.0, 1e-14) << "element " << t;
  }
}

TEST(FlowTerms, NormalComponentGradientsAreThoseOfTheP2Map) {
  // grad_S (v . nu_h) by central differences of v . nu_h over the reference element, mapped by
  // J g^{-1}: checks the formula nu_i grad phi_a - phi_a B e_i, the sign of B included.
  const SurfaceGeometry& geometry = ellipsoid().geometry;
  const Real h = 1e-5;
  for (Index t : kElements) {
    for (Index q = 0; q < geometry.n_quadrature_points(); q += 5) {
      const BasisAtPoint x(geometry.at(t, q), geometry.tables(), q);
      const Eigen::Matrix<double, 3, 18> grad_vn = normal_component_gradients(x);
      const Vec2 xi = geometry.rule().points[q];
      for (int i = 0; i < 3; ++i) {
        for (int a = 0; a < 6; ++a) {
          auto v_dot_nu = [&](const Vec2& p) {
            return lagrange_values(LagrangeOrder::P2, p)[a] * geometry.evaluate(t, p).nu[i];
          };
          Vec2 d;
          for (int k = 0; k < 2; ++k) {
            d[k] = (v_dot_nu(xi + h * Vec2::Unit(k)) - v_dot_nu(xi - h * Vec2::Unit(k))) / (2 * h);
          }
          const Vec3 expected = x.g.J * x.g.g_inv * d;
          EXPECT_LT((grad_vn.col(6 * i + a) - expected).norm(), 1e-7 * (1 + expected.norm()))
              << "element " << t << ", point " << q << ", v = phi_" << a << " e_" << i;
        }
      }
    }
  }
}

TEST(FlowTerms, BendingIsTheHelfrichNormalForce) {
  const SurfaceGeometry& geometry = ellipsoid().geometry;
  for (Index t : kElements) {
    const auto [L, r] = integrate(t, [&](ElementMatrix& L, ElementVector& r, const BasisAtPoint& x) {
      add_bending(L, r, x, kU, kH, some_phase(x), other_shape_operator(x.g));
    });
    ElementMatrix L_ref = ElementMatrix::Zero(kSize, kSize);
    ElementVector r_ref = ElementVector::Zero(kSize);
    for (Index q = 0; q < geometry.n_quadrature_points(); ++q) {
      const BasisAtPoint x(geometry.at(t, q), geometry.tables(), q);
      const PhaseAtPoint ph = some_phase(x);
      const Mat3 B = other_shape_operator(x.g);
      const Real beta = B.squaredNorm() - 0.5 * B.trace() * (B.trace() - ph.H0);
      const Real f0 = -ph.k * ph.H0;
      const Vec3 grad_f0 = -(ph.dk * ph.H0 + ph.k * ph.dH0) * ph.grad_phi;
      for (int i = 0; i < 3; ++i) {
        for (int a = 0; a < 6; ++a) {
          const VectorBasis v = vector_basis(x, i, a);
          // grad_S (v.nu) = (grad_C v)^T nu - B v with the geometric B of the P2 map (MODEL.md 1)
          const Vec3 grad_vn = v.grad_C.transpose() * x.g.nu - x.g.B * v.value;
          const Real vn = v.value.dot(x.g.nu);
          const int row = kU + 6 * i + a;
          r_ref[row] += x.JxW * (grad_f0.dot(grad_vn) - f0 * beta * vn);
          for (int b = 0; b < 6; ++b) {
            // f = k H for H = phi_b: grad f = k grad phi_b + phi_b k' grad phi
            const Vec3 grad_f = ph.k * x.G.col(b) + x.N[b] * ph.dk * ph.grad_phi;
            L_ref(row, kH + b) += x.JxW * (-grad_f.dot(grad_vn) + ph.k * x.N[b] * beta * vn);
          }
        }
      }
    }
    EXPECT_LT(relative_difference(L, L_ref), 1e-13) << "element " << t;
    EXPECT_LT(relative_difference(r, r_ref), 1e-13) << "element " << t;
  }
}

TEST(FlowTerms, GinzburgLandauNormalForce) {
  const Real s = 1.0607, eps = 0.05;
  const SurfaceGeometry& geometry = ellipsoid().geometry;
  for (Index t : kElements) {
    const auto [L, r] = integrate(t, [&](ElementMatrix& L, ElementVector& r, const BasisAtPoint& x) {
      add_gl_normal_force(L, r, x, kU, kH, s, eps, some_phase(x), other_shape_operator(x.g));
    });
    ElementMatrix L_ref = ElementMatrix::Zero(kSize, kSize);
    ElementVector r_ref = ElementVector::Zero(kSize);
    for (Index q = 0; q < geometry.n_quadrature_points(); ++q) {
      const BasisAtPoint x(geometry.at(t, q), geometry.tables(), q);
      const PhaseAtPoint ph = some_phase(x);
      const Mat3 B = other_shape_operator(x.g);
      const Real energy_density =
          eps / 2 * ph.grad_phi.squaredNorm() + std::pow(ph.phi * ph.phi - 1, 2) / (4 * eps);
      for (int i = 0; i < 3; ++i) {
        for (int a = 0; a < 6; ++a) {
          const Real vn = vector_basis(x, i, a).value.dot(x.g.nu);
          r_ref[kU + 6 * i + a] -= x.JxW * s * eps * ph.grad_phi.dot(B * ph.grad_phi) * vn;
          for (int b = 0; b < 6; ++b) {
            L_ref(kU + 6 * i + a, kH + b) -= x.JxW * s * energy_density * x.N[b] * vn;
          }
        }
      }
    }
    EXPECT_LT(relative_difference(L, L_ref), 1e-13) << "element " << t;
    EXPECT_LT(relative_difference(r, r_ref), 1e-13) << "element " << t;
  }
}

TEST(FlowTerms, NormalVelocityAndMeshRedistribution) {
  const Real tau = 2e-3;
  const SurfaceGeometry& geometry = ellipsoid().geometry;
  for (Index t : kElements) {
    const auto [L, r] = integrate(t, [&](ElementMatrix& L, ElementVector& r, const BasisAtPoint& x) {
      add_normal_velocity(L, x, kH, kU, tau);
      add_mesh_redistribution(L, r, x, kH, kY);
    });
    ElementMatrix L_ref = ElementMatrix::Zero(kSize, kSize);
    ElementVector r_ref = ElementVector::Zero(kSize);
    const ElementNodes X = geometry.element_nodes(t);
    for (Index q = 0; q < geometry.n_quadrature_points(); ++q) {
      const BasisAtPoint x(geometry.at(t, q), geometry.tables(), q);
      const Mat3 grad_C_X = X * x.G.transpose();  // sum_b X_b grad phi_b^T, from the nodes
      for (int i = 0; i < 3; ++i) {
        for (int a = 0; a < 6; ++a) {
          const VectorBasis Z = vector_basis(x, i, a);
          r_ref[kY + 6 * i + a] -= x.JxW * (grad_C_X.array() * Z.grad_C.array()).sum();
          for (int b = 0; b < 6; ++b) {
            const Real s_a = x.N[a], H_b = x.N[b];
            const VectorBasis u = vector_basis(x, i, b);  // also Y = phi_b e_i
            // rows s: (Y.nu, s) - tau (u.nu, s)
            L_ref(kH + a, kU + 6 * i + b) -= tau * x.JxW * u.value.dot(x.g.nu) * s_a;
            L_ref(kH + a, kY + 6 * i + b) += x.JxW * u.value.dot(x.g.nu) * s_a;
            // rows Z: (H nu, Z) + (grad_C Y, grad_C Z) (zero between different components)
            L_ref(kY + 6 * i + a, kH + b) += x.JxW * H_b * x.g.nu.dot(Z.value);
            for (int j = 0; j < 3; ++j) {
              const VectorBasis Y = vector_basis(x, j, b);
              L_ref(kY + 6 * i + a, kY + 6 * j + b) +=
                  x.JxW * (Y.grad_C.array() * Z.grad_C.array()).sum();
            }
          }
        }
      }
    }
    EXPECT_LT(relative_difference(L, L_ref), 1e-13) << "element " << t;
    EXPECT_LT(relative_difference(r, r_ref), 1e-13) << "element " << t;
    // The identity behind the right side: the Y stiffness applied to X itself is -r.
    Eigen::Matrix<double, 18, 1> X_blocked;
    for (int i = 0; i < 3; ++i) X_blocked.segment<6>(6 * i) = X.row(i).transpose();
    EXPECT_LT((L.block(kY, kY, 18, 18) * X_blocked + r.segment(kY, 18)).norm(),
              1e-12 * r.segment(kY, 18).norm());
  }
}

TEST(FlowTerms, NormalMultiplierCouplesLambdaAndTheNormalVelocity) {
  // Stationary layout u (P2 x 3), p (P1), lambda (P2): lambda at the rows of H.
  for (Index t : kElements) {
    const ElementMatrix L = integrate(t, [&](ElementMatrix& L, ElementVector&, const BasisAtPoint& x) {
      add_normal_multiplier(L, x, kU, kH);
    }).first;
    const ElementMatrix L_ref = symmetric_velocity_coupling(
        t, kH, 6, [](const BasisAtPoint& x, int b) { return x.N[b]; },
        [](const BasisAtPoint& x, const VectorBasis& v) { return v.value.dot(x.g.nu); });
    EXPECT_LT(relative_difference(L, L_ref), 1e-13) << "element " << t;
  }
}

}  // namespace
}  // namespace vesicle
