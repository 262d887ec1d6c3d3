// hand_eye.cpp — A X = X B by Park and Martin, eq. 4.63–4.69 (rlw/calibration/hand_eye.hpp).
#include "rlw/calibration/hand_eye.hpp"

#include <cmath>
#include <vector>

#include "rlw/calibration/least_squares.hpp"
#include "rlw/geometry/quaternion.hpp"
#include "rlw/geometry/rotation.hpp"

namespace rlw {

Result<HandEyeSolution> solveHandEye(std::span<const Pose> A, std::span<const Pose> B, HandEyeSolver solver,
                                     const Eigen::Matrix3d& R_X_nominal) {
  if (A.size() != B.size()) {
    return Error::format(ErrorKind::kInvalidArgument, "hand-eye: {} flange motions and {} sensor motions",
                         A.size(), B.size());
  }
  if (A.size() < 2) {
    return Error::format(ErrorKind::kInvalidArgument,
                         "hand-eye: {} motions; at least 2 with rotations about different axes are needed",
                         A.size());
  }
  Eigen::Matrix3d R_X = R_X_nominal;
  if (solver == HandEyeSolver::kFull) {
    // α_i = R_X β_i: R_X = (MᵀM)^(−1/2) Mᵀ, M = Σ β_i α_iᵀ — the rotation nearest to Mᵀ.
    Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
    std::vector<Eigen::Vector3d> alpha(A.size());
    std::vector<Eigen::Vector3d> beta(A.size());
    for (std::size_t i = 0; i < A.size(); ++i) {
      alpha[i] = rotationVector(A[i].orientation());
      beta[i] = rotationVector(B[i].orientation());
      M += beta[i] * alpha[i].transpose();
    }
    const auto degenerate = [](const Eigen::Matrix3d& m) {
      const double scale = (m.transpose() * m).diagonal().maxCoeff();
      return !(std::abs(m.determinant()) > 1e-9 * std::pow(scale, 1.5));
    };
    if (degenerate(M)) {
      // Rotations about two axes only leave M of rank 2; α_i × α_j = R_X (β_i × β_j) adds the third.
      for (std::size_t i = 0; i + 1 < A.size(); ++i) {
        M += beta[i].cross(beta[i + 1]) * alpha[i].cross(alpha[i + 1]).transpose();
      }
    }
    if (degenerate(M)) {
      return Error(ErrorKind::kSingular,
                   "hand-eye: the motions turn about too few axes to determine the rotation (at least two "
                   "axes that are not parallel)");
    }
    R_X = orthonormalize(M.transpose());
  }
  // C p_X = d (eq. 4.67–4.69): (R_A − I) p_X = R_X p_B − p_A for every motion.
  const auto n = static_cast<Eigen::Index>(A.size());
  Eigen::MatrixXd C(3 * n, 3);
  Eigen::VectorXd d(3 * n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Pose& a = A[static_cast<std::size_t>(i)];
    const Pose& b = B[static_cast<std::size_t>(i)];
    C.block<3, 3>(3 * i, 0) = a.rotationMatrix() - Eigen::Matrix3d::Identity();
    d.segment<3>(3 * i) = R_X * b.position() - a.position();
  }
  const Result<LeastSquaresSolution> ls = solveLeastSquares(C, d);
  if (!ls.ok()) {
    return Error::format(ErrorKind::kSingular,
                         "hand-eye: the motions do not determine the translation ({}); they must rotate "
                         "about at least two axes that are not parallel",
                         ls.error().message());
  }
  HandEyeSolution out;
  out.X = Pose(Eigen::Vector3d(ls->x), R_X);
  out.translation_residual_rms_mm = ls->residual_rms * std::sqrt(3.0);
  double sum = 0.0;
  for (std::size_t i = 0; i < A.size(); ++i) {
    const Pose lhs = A[i] * out.X;
    const Pose rhs = out.X * B[i];
    const double angle = lhs.angleTo(rhs);
    sum += angle * angle;
  }
  out.rotation_residual_rms_rad = std::sqrt(sum / static_cast<double>(A.size()));
  return out;
}

}  // namespace rlw
