// pilot_position.cpp — step 3 of the laser tool calibration, eq. 4.39–4.46
// (rlw/calibration/pilot_position.hpp).
#include "rlw/calibration/pilot_position.hpp"

#include "rlw/calibration/least_squares.hpp"

namespace rlw {

Result<PilotPositionFit> fitPilotPosition(std::span<const Pose> motions, std::span<const Eigen::Vector2d> pinhole_mm,
                                          double pinhole_height_mm) {
  if (pinhole_mm.size() != motions.size() + 1) {
    return Error::format(ErrorKind::kInvalidArgument,
                         "pilot position: {} rotations need {} pinhole positions (the base pose first), not {}",
                         motions.size(), motions.size() + 1, pinhole_mm.size());
  }
  if (motions.size() < 2) {
    return Error::format(ErrorKind::kInvalidArgument,
                         "pilot position: {} rotations; at least 2 about different axes are needed", motions.size());
  }
  const Eigen::Vector3d q(pinhole_mm[0].x(), pinhole_mm[0].y(), pinhole_height_mm);
  const auto n = static_cast<Eigen::Index>(motions.size());
  Eigen::MatrixXd A(2 * n, 3);
  Eigen::VectorXd b(2 * n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Pose& M = motions[static_cast<std::size_t>(i)];
    const Eigen::Matrix3d Rt = M.rotationMatrix().transpose();
    // (R_iᵀ − I) p = m_i − R_iᵀ (q − t_i), rows x and y.
    const Eigen::Matrix3d lhs = Rt - Eigen::Matrix3d::Identity();
    const Eigen::Vector3d rhs_q = Rt * (q - M.position());
    const Eigen::Vector2d& m = pinhole_mm[static_cast<std::size_t>(i) + 1];
    A.row(2 * i) = lhs.row(0);
    A.row(2 * i + 1) = lhs.row(1);
    b(2 * i) = m.x() - rhs_q.x();
    b(2 * i + 1) = m.y() - rhs_q.y();
  }
  const Result<LeastSquaresSolution> ls = solveLeastSquares(A, b);
  if (!ls.ok()) return ls.error();
  PilotPositionFit out;
  out.p_mm = ls->x;
  out.residual_rms_mm = ls->residual_rms;
  return out;
}

}  // namespace rlw
