// rlw/geometry/polynomial_fit.hpp — the least-squares polynomial through a window of 3D points,
// evaluated with its first derivative at one parameter value: the polyfit teaching algorithm
// (thesis 5.3.2, eq. 5.7–5.10) and the central position-domain filter of real-time tracking
// (6.6.4, eq. 6.43–6.46).
//
// The coefficients of P(t) = a_n t^n + … + a_1 t + a_0 minimise Σ_j |P(t_j) − p_j|² (eq. 5.8 and
// 6.44, read as the sum of squares, which is what "in a least squares sense" minimises). They are
// the least-squares solution of the Vandermonde system A x = b of eq. 6.45, found by a Householder
// QR of A — the same solution as the pseudo-inverse (AᵀA)⁻¹Aᵀb of eq. 6.46 without forming AᵀA,
// whose condition number is the square of A's. The parameter is shifted to the evaluation point
// and scaled by the window's half-width first (τ = (t − t_eval) / h), so that A is well
// conditioned whatever the units of t and the value at t_eval is just a_0. Fixed-capacity
// matrices: no allocation; at most kMaxPolynomialFitPoints points and order kMaxPolynomialOrder.
#pragma once

#include <cstddef>
#include <span>

#include <Eigen/Core>

#include "rlw/core/result.hpp"

namespace rlw {

inline constexpr std::size_t kMaxPolynomialFitPoints = 129;
inline constexpr int kMaxPolynomialOrder = 5;

struct PolynomialFitValue {
  Eigen::Vector3d value = Eigen::Vector3d::Zero();       ///< P(t_eval)
  Eigen::Vector3d derivative = Eigen::Vector3d::Zero();  ///< dP/dt at t_eval
};

/// The least-squares polynomial of `order` through `points` at the parameters `t` (same length,
/// at least order + 1 distinct values), at `t_eval`. kInvalidArgument for mismatched or too few
/// points, an order outside [0, kMaxPolynomialOrder], more than kMaxPolynomialFitPoints points,
/// a non-finite value, or parameters that do not determine the polynomial (too few distinct ones).
/// Never allocates.
Result<PolynomialFitValue> fitPolynomial(std::span<const Eigen::Vector3d> points, std::span<const double> t,
                                         int order, double t_eval) noexcept;

}  // namespace rlw
