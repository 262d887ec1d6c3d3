// polynomial_fit.cpp — least-squares polynomial of a window of points by Householder QR
// (rlw/geometry/polynomial_fit.hpp; thesis eq. 5.7–5.10, 6.43–6.46).
#include "rlw/geometry/polynomial_fit.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/QR>

namespace rlw {
namespace {

constexpr int kMaxRows = static_cast<int>(kMaxPolynomialFitPoints);
constexpr int kMaxCols = kMaxPolynomialOrder + 1;
using Vandermonde = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxRows, kMaxCols>;
using Values = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::ColMajor, kMaxRows, 3>;
using Coefficients = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::ColMajor, kMaxCols, 3>;

}  // namespace

Result<PolynomialFitValue> fitPolynomial(std::span<const Eigen::Vector3d> points, std::span<const double> t,
                                         int order, double t_eval) noexcept {
  if (order < 0 || order > kMaxPolynomialOrder) {
    return Error::format(ErrorKind::kInvalidArgument, "polynomial order {}: allowed 0 to {}", order,
                         kMaxPolynomialOrder);
  }
  const std::size_t rows = points.size();
  const auto cols = static_cast<std::size_t>(order) + 1;
  if (t.size() != rows) {
    return Error::format(ErrorKind::kInvalidArgument, "{} points but {} parameters: give one parameter per point",
                         rows, t.size());
  }
  if (rows < cols || rows > kMaxPolynomialFitPoints) {
    return Error::format(ErrorKind::kInvalidArgument,
                         "{} points for a polynomial of order {}: give {} to {} points", rows, order, cols,
                         kMaxPolynomialFitPoints);
  }
  double h = 0.0;
  for (std::size_t j = 0; j < rows; ++j) {
    if (!std::isfinite(t[j]) || !points[j].allFinite()) {
      return Error::format(ErrorKind::kInvalidArgument, "point {} of the fit is not finite", j);
    }
    h = std::max(h, std::abs(t[j] - t_eval));
  }
  if (!std::isfinite(t_eval)) return Error(ErrorKind::kInvalidArgument, "the fit's evaluation parameter is not finite");
  if (h == 0.0) h = 1.0;  // a single distinct parameter: only order 0 is determined (checked below)

  Vandermonde a(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
  Values b(static_cast<Eigen::Index>(rows), 3);
  for (std::size_t j = 0; j < rows; ++j) {
    const double tau = (t[j] - t_eval) / h;
    double power = 1.0;
    // Column k holds τ^k, so x = [a_0 … a_n] (eq. 6.45 lists the same columns in reverse order).
    for (std::size_t k = 0; k < cols; ++k, power *= tau) a(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(k)) = power;
    b.row(static_cast<Eigen::Index>(j)) = points[j].transpose();
  }
  const Eigen::HouseholderQR<Vandermonde> qr(a);
  // A rank-deficient A (too few distinct parameters) shows as a negligible diagonal element of R.
  const auto r = qr.matrixQR().diagonal().cwiseAbs();
  if (r.minCoeff() <= 1e-12 * std::max(1.0, r.maxCoeff())) {
    return Error::format(ErrorKind::kInvalidArgument,
                         "the parameters of the fit do not determine a polynomial of order {}: give at least {} "
                         "distinct ones",
                         order, cols);
  }
  const Coefficients x = qr.solve(b);
  PolynomialFitValue out;
  out.value = x.row(0).transpose();
  out.derivative = cols > 1 ? Eigen::Vector3d(x.row(1).transpose() / h) : Eigen::Vector3d::Zero();
  return out;
}

}  // namespace rlw
