#pragma once
// Eigen type aliases shared by every layer of poise.

#include <Eigen/Core>

namespace poise {

// 6-D wrench: (force; moment), force first, as in the report's eq. 2.
using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;
// Row-major dynamic matrix: the memory layout MuJoCo writes Jacobians in.
using MatrixXdR = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
// A (6 x n) wrench map, e.g. the contact map G of the report's eq. 9.
using Matrix6Xd = Eigen::Matrix<double, 6, Eigen::Dynamic>;

}  // namespace poise
