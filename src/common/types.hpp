#pragma once
// Scalar, index and Eigen aliases used everywhere. We are always a 2-manifold in R^3, in double.
#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <cstdint>

namespace vesicle {

using Real = double;
/// Index of a vertex, edge, element or degree of freedom. 32-bit: Eigen's and UMFPACK's default
/// sparse index, and enough for the 1.2M unknowns of the finest meshes we run.
using Index = int;

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Mat2 = Eigen::Matrix2d;
using Mat3 = Eigen::Matrix3d;
using Mat32 = Eigen::Matrix<double, 3, 2>;
using VecX = Eigen::VectorXd;
/// Node coordinates, one row per node (n x 3).
using Points = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, Index>;

}  // namespace vesicle
