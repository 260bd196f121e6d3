// Scalar and linear-algebra vocabulary shared by every ephyra component.
// One place decides the scalar (double) and the Eigen types built on it, so a
// component never spells `Eigen::Matrix<double, ...>` on its own.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace ephyra {

/// \brief The floating-point type of every physical quantity (SI units throughout).
using scalar_type = double;
/// \brief Simulation time in seconds.
using time_type = double;

using Vector = Eigen::VectorXd;
using Matrix = Eigen::MatrixXd;
using Vector2 = Eigen::Vector2d;
using Vector3 = Eigen::Vector3d;
using Matrix2 = Eigen::Matrix2d;
using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;
using Triplet = Eigen::Triplet<double, int>;

/// \brief Global index of a degree of freedom.
using index_type = Eigen::Index;

}  // namespace ephyra
