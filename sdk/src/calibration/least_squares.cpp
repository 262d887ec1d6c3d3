// least_squares.cpp — linear least squares by column-pivoting Householder QR and polynomial fits
// (rlw/calibration/least_squares.hpp). The one place the calibration instantiates a dynamic-size
// decomposition.
#include "rlw/calibration/least_squares.hpp"

#include <cmath>

#include <Eigen/QR>

namespace rlw {

Result<LeastSquaresSolution> solveLeastSquares(const Eigen::MatrixXd& A, const Eigen::VectorXd& b) {
  if (A.rows() != b.rows()) {
    return Error::format(ErrorKind::kInvalidArgument, "least squares: A has {} rows and b {}", A.rows(), b.rows());
  }
  if (A.cols() == 0 || A.rows() < A.cols()) {
    return Error::format(ErrorKind::kInvalidArgument,
                         "least squares: {} equations for {} unknowns; at least as many equations are needed",
                         A.rows(), A.cols());
  }
  if (!A.allFinite() || !b.allFinite()) {
    return Error(ErrorKind::kInvalidArgument, "least squares: the system holds a value that is not finite");
  }
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
  // Rank relative to the largest pivot: measurements that leave an unknown undetermined show as a
  // pivot many orders below it.
  qr.setThreshold(1e-10);
  if (qr.rank() < A.cols()) {
    return Error::format(ErrorKind::kSingular, "least squares: the {} unknowns are determined only to rank {}",
                         A.cols(), qr.rank());
  }
  LeastSquaresSolution out;
  out.x = qr.solve(b);
  out.residual_rms = std::sqrt((A * out.x - b).squaredNorm() / static_cast<double>(A.rows()));
  return out;
}

Result<LeastSquaresSolution> polynomialFit(std::span<const double> x, std::span<const double> y, int degree) {
  if (degree < 0 || degree > 5) {
    return Error::format(ErrorKind::kInvalidArgument, "polynomial fit: degree {}; allowed 0 to 5", degree);
  }
  if (x.size() != y.size() || x.size() < static_cast<std::size_t>(degree) + 1) {
    return Error::format(ErrorKind::kInvalidArgument,
                         "polynomial fit: {} x and {} y values for degree {}; give at least {} pairs", x.size(),
                         y.size(), degree, degree + 1);
  }
  const auto rows = static_cast<Eigen::Index>(x.size());
  Eigen::MatrixXd A(rows, degree + 1);
  Eigen::VectorXd b(rows);
  for (Eigen::Index i = 0; i < rows; ++i) {
    double power = 1.0;
    for (int k = 0; k <= degree; ++k) {
      A(i, k) = power;
      power *= x[static_cast<std::size_t>(i)];
    }
    b(i) = y[static_cast<std::size_t>(i)];
  }
  return solveLeastSquares(A, b);
}

double polynomialValue(const Eigen::VectorXd& coefficients, double x) noexcept {
  double value = 0.0;
  for (Eigen::Index k = coefficients.size() - 1; k >= 0; --k) value = value * x + coefficients(k);
  return value;
}

}  // namespace rlw
