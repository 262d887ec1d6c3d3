// rlw/calibration/least_squares.hpp — the linear least squares of the calibration procedures
// (thesis eq. 4.23–4.24, 4.44, 4.67, and the polynomial fits of 4.33–4.36), solved by a
// column-pivoting Householder QR rather than by forming (AᵀA)⁻¹Aᵀ: the same least-squares
// solution, without squaring the condition number (docs/calibration.md, "Errata").
#pragma once

#include <span>

#include <Eigen/Core>

#include "rlw/core/result.hpp"

namespace rlw {

struct LeastSquaresSolution {
  Eigen::VectorXd x;
  /// sqrt(|A x − b|² / rows): the root mean square residual.
  double residual_rms = 0.0;
};

/// x minimising |A x − b|. kInvalidArgument when the sizes disagree or there are fewer rows than
/// columns; kSingular when A does not have full column rank (the measurements do not determine
/// every unknown), naming the rank.
Result<LeastSquaresSolution> solveLeastSquares(const Eigen::MatrixXd& A, const Eigen::VectorXd& b);

/// The coefficients c_0 … c_degree of the polynomial Σ c_k x^k nearest to the points in the least
/// squares sense, and its residual. kInvalidArgument for mismatched or too few points (at least
/// degree + 1) and a degree outside [0, 5]; kSingular when the x do not hold degree + 1 distinct
/// values.
Result<LeastSquaresSolution> polynomialFit(std::span<const double> x, std::span<const double> y, int degree);

/// The value of Σ c_k x^k.
double polynomialValue(const Eigen::VectorXd& coefficients, double x) noexcept;

}  // namespace rlw
