#pragma once
// Test matrices for the linear solver tests: a random sparse nonsymmetric diagonally dominant
// matrix, the 2D five-point Poisson matrix, and an Oseen-like saddle-point matrix.
#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/error.hpp"
#include "common/types.hpp"

namespace vesicle::test {

using Triplets = std::vector<Eigen::Triplet<double, Index>>;

inline SparseMatrix from_triplets(Index rows, Index cols, const Triplets& triplets) {
  SparseMatrix A(rows, cols);
  A.setFromTriplets(triplets.begin(), triplets.end());
  A.makeCompressed();
  return A;
}

/// n x n, `per_row` random off-diagonal entries in [-1, 1] per row, diagonal = 1 + sum of |row|:
/// strictly diagonally dominant, hence nonsingular and well conditioned (cond_inf < 2 per_row + 1).
inline SparseMatrix random_nonsymmetric(Index n, int per_row, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<Index> column(0, n - 1);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  Triplets triplets;
  for (Index i = 0; i < n; ++i) {
    double row_sum = 0.0;
    for (int k = 0; k < per_row; ++k) {
      const Index j = column(rng);
      if (j == i) continue;
      const double a = value(rng);
      triplets.emplace_back(i, j, a);
      row_sum += std::abs(a);  // duplicates add up, |a + b| <= |a| + |b| keeps the dominance
    }
    triplets.emplace_back(i, i, 1.0 + row_sum);
  }
  return from_triplets(n, n, triplets);
}

/// Five-point -Laplacian on an N x N interior grid (homogeneous Dirichlet, unit spacing), plus
/// the first-order upwind convection `convection * (u_i - u_left)`; N^2 x N^2. The convection
/// entries are stored even when convection = 0, so the pattern does not depend on it.
/// SPD for convection = 0; otherwise nonsymmetric with positive definite symmetric part.
inline Triplets convection_diffusion_triplets(Index N, double convection, Index offset = 0) {
  Triplets t;
  const auto id = [N](Index ix, Index iy) { return ix + N * iy; };
  for (Index iy = 0; iy < N; ++iy) {
    for (Index ix = 0; ix < N; ++ix) {
      const Index i = id(ix, iy);
      t.emplace_back(offset + i, offset + i, 4.0 + convection);
      if (ix > 0) t.emplace_back(offset + i, offset + id(ix - 1, iy), -1.0 - convection);
      if (ix + 1 < N) t.emplace_back(offset + i, offset + id(ix + 1, iy), -1.0);
      if (iy > 0) t.emplace_back(offset + i, offset + id(ix, iy - 1), -1.0);
      if (iy + 1 < N) t.emplace_back(offset + i, offset + id(ix, iy + 1), -1.0);
    }
  }
  return t;
}

inline SparseMatrix poisson_2d(Index N) {
  return from_triplets(N * N, N * N, convection_diffusion_triplets(N, 0.0));
}

/// Oseen-like saddle point [[A, B^T], [B, 0]] of size 3 N^2: A = blockdiag(L, L) with L the
/// convection-diffusion matrix above (velocity components x, y), B the N^2 x 2N^2 forward
/// difference "divergence" (p_i: +u_x(i) - u_x(right of i) + u_y(i) - u_y(above i)), which has
/// full row rank, so the Schur complement B A^{-1} B^T is nonsingular. Indefinite, zero diagonal
/// in the pressure block: LU needs off-diagonal pivots.
inline SparseMatrix oseen_saddle_point(Index N, double convection) {
  const Index n_scalar = N * N;
  const Index n_velocity = 2 * n_scalar;
  Triplets t = convection_diffusion_triplets(N, convection, 0);
  const Triplets second = convection_diffusion_triplets(N, convection, n_scalar);
  t.insert(t.end(), second.begin(), second.end());
  const auto id = [N](Index ix, Index iy) { return ix + N * iy; };
  for (Index iy = 0; iy < N; ++iy) {
    for (Index ix = 0; ix < N; ++ix) {
      const Index p = n_velocity + id(ix, iy);
      const auto couple = [&t, p](Index u, double b) {
        t.emplace_back(p, u, b);  // B
        t.emplace_back(u, p, b);  // B^T
      };
      couple(id(ix, iy), 1.0);
      if (ix + 1 < N) couple(id(ix + 1, iy), -1.0);
      couple(n_scalar + id(ix, iy), 1.0);
      if (iy + 1 < N) couple(n_scalar + id(ix, iy + 1), -1.0);
    }
  }
  return from_triplets(n_velocity + n_scalar, n_velocity + n_scalar, t);
}

/// Same pattern, every stored value multiplied by (1 + relative * u), u uniform in [-1, 1].
inline SparseMatrix perturbed(const SparseMatrix& A, double relative, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  SparseMatrix B = A;
  for (Index k = 0; k < B.nonZeros(); ++k) B.valuePtr()[k] *= 1.0 + relative * u(rng);
  return B;
}

inline VecX random_vector(Index n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  VecX v(n);
  for (Index i = 0; i < n; ++i) v(i) = u(rng);
  return v;
}

inline double relative_residual(const SparseMatrix& A, const VecX& x, const VecX& b) {
  return (b - A * x).norm() / b.norm();
}

/// Expects `action` to throw vesicle::Error whose message contains every one of `parts`.
inline void expect_error_containing(const std::function<void()>& action,
                                    const std::vector<std::string>& parts) {
  try {
    action();
  } catch (const Error& error) {
    const std::string message = error.what();
    for (const auto& part : parts) {
      EXPECT_NE(message.find(part), std::string::npos)
          << "message \"" << message << "\" lacks \"" << part << "\"";
    }
    return;
  }
  ADD_FAILURE() << "expected vesicle::Error";
}

}  // namespace vesicle::test
