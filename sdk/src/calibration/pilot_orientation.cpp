// pilot_orientation.cpp — step 1 of the laser tool calibration, eq. 4.15–4.32
// (rlw/calibration/pilot_orientation.hpp).
#include "rlw/calibration/pilot_orientation.hpp"

#include <cmath>

#include "rlw/calibration/least_squares.hpp"

namespace rlw {

Result<PilotOrientationFit> fitPilotOrientation(std::span<const Eigen::Vector3d> translations_mm,
                                                std::span<const Eigen::Vector2d> displacements_px) {
  if (translations_mm.size() != displacements_px.size()) {
    return Error::format(ErrorKind::kInvalidArgument,
                         "pilot orientation: {} translations and {} image displacements", translations_mm.size(),
                         displacements_px.size());
  }
  const auto n = static_cast<Eigen::Index>(translations_mm.size());
  if (n < 3) {
    return Error::format(ErrorKind::kInvalidArgument,
                         "pilot orientation: {} translations; at least 3 not in one plane are needed", n);
  }
  // δu_i = −c_x r_1 · Δ_i and δv_i = −s c_y r_2 · Δ_i (eq. 4.20): one system per image axis.
  Eigen::MatrixXd A(n, 3);
  Eigen::VectorXd bu(n);
  Eigen::VectorXd bv(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    A.row(i) = -translations_mm[static_cast<std::size_t>(i)].transpose();
    bu(i) = displacements_px[static_cast<std::size_t>(i)].x();
    bv(i) = displacements_px[static_cast<std::size_t>(i)].y();
  }
  const Result<LeastSquaresSolution> gu = solveLeastSquares(A, bu);
  if (!gu.ok()) return gu.error();
  const Result<LeastSquaresSolution> gv = solveLeastSquares(A, bv);
  if (!gv.ok()) return gv.error();
  const Eigen::Vector3d cx_r1 = gu->x;
  const Eigen::Vector3d cy_r2 = gv->x;
  PilotOrientationFit fit;
  fit.c_x_px_per_mm = cx_r1.norm();  // eq. 4.25
  fit.c_y_px_per_mm = cy_r2.norm();
  if (!(fit.c_x_px_per_mm > 0.0 && fit.c_y_px_per_mm > 0.0)) {
    return Error(ErrorKind::kSingular, "pilot orientation: the pinhole did not move in the image");
  }
  const Eigen::Vector3d r1 = cx_r1 / fit.c_x_px_per_mm;  // eq. 4.26
  Eigen::Vector3d r2 = cy_r2 / fit.c_y_px_per_mm;
  Eigen::Vector3d r3 = r1.cross(r2);
  if (r3.norm() < 1e-6) {
    return Error(ErrorKind::kSingular, "pilot orientation: the image axes came out parallel");
  }
  // The optical axis points away from the workpiece, along +z of P^n: otherwise the image is a direct
  // view and its rows run the other way.
  if (r3.z() < 0.0) {
    fit.v_sign = -1.0;
    r2 = -r2;
    r3 = -r3;
  }
  r3.normalize();                               // eq. 4.27
  const Eigen::Vector3d r1c = r2.cross(r3);     // eq. 4.28
  fit.R_C_Pn.row(0) = r1c.transpose();          // eq. 4.29
  fit.R_C_Pn.row(1) = r2.transpose();
  fit.R_C_Pn.row(2) = r3.transpose();
  fit.residual_rms_px = std::sqrt(0.5 * (gu->residual_rms * gu->residual_rms + gv->residual_rms * gv->residual_rms));
  return fit;
}

Eigen::Matrix3d frameWithAxis(const Eigen::Matrix3d& R_N_Pn, const Eigen::Vector3d& z_a) noexcept {
  const Eigen::Vector3d z = z_a.normalized();
  const Eigen::Vector3d y = z.cross(R_N_Pn.col(0)).normalized();  // eq. 4.31 (normalised)
  Eigen::Matrix3d R;
  R.col(0) = y.cross(z);                                             // eq. 4.32
  R.col(1) = y;
  R.col(2) = z;
  return R;
}

Eigen::Matrix3d actualPilotOrientation(const Eigen::Matrix3d& R_N_Pn, const Eigen::Matrix3d& R_C_Pn) noexcept {
  return frameWithAxis(R_N_Pn, R_N_Pn * R_C_Pn.row(2).transpose());  // eq. 4.30
}

double cameraRotation(const Eigen::Matrix3d& R_N_Pn, const Eigen::Matrix3d& R_N_Pa,
                      const Eigen::Matrix3d& R_C_Pn) noexcept {
  const Eigen::Matrix3d R_Pa_C = R_N_Pa.transpose() * R_N_Pn * R_C_Pn.transpose();
  return std::atan2(R_Pa_C(1, 0), R_Pa_C(0, 0));
}

}  // namespace rlw
