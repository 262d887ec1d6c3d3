// edge_object_pose.cpp — the sensor's pose on the two-edge object, eq. 4.50–4.62
// (rlw/calibration/edge_object_pose.hpp).
#include "rlw/calibration/edge_object_pose.hpp"

#include <cmath>

#include "rlw/geometry/rotation.hpp"

namespace rlw {
namespace {

// J x = f by Cramer's rule; nullopt-like false when J is singular.
bool solveCramer3(const Eigen::Matrix3d& J, const Eigen::Vector3d& f, Eigen::Vector3d& x) {
  const double det = J.row(0).dot(J.row(1).cross(J.row(2)));
  const double scale = J.cwiseAbs().maxCoeff();
  if (!(std::abs(det) > 1e-12 * scale * scale * scale)) return false;
  for (int k = 0; k < 3; ++k) {
    Eigen::Matrix3d Jk = J;
    Jk.col(k) = f;
    x(k) = Jk.row(0).dot(Jk.row(1).cross(Jk.row(2))) / det;
  }
  return true;
}

constexpr int kPairs[3][2] = {{0, 1}, {0, 2}, {1, 2}};

}  // namespace

Result<Eigen::Vector3d> solveEdgeDistances(const std::array<Eigen::Vector3d, 3>& P_S,
                                           const std::array<Eigen::Vector3d, 3>& n_E, const Eigen::Vector3d& t0_mm,
                                           int max_iterations) {
  double cos_ij[3];
  double d2_ij[3];  // the squared distances of eq. 4.53 (docs/calibration.md: d_ij is the squared distance)
  for (int k = 0; k < 3; ++k) {
    const int i = kPairs[k][0];
    const int j = kPairs[k][1];
    cos_ij[k] = n_E[static_cast<std::size_t>(i)].dot(n_E[static_cast<std::size_t>(j)]);
    d2_ij[k] = (P_S[static_cast<std::size_t>(i)] - P_S[static_cast<std::size_t>(j)]).squaredNorm();
  }
  Eigen::Vector3d t = t0_mm;
  for (int iteration = 0; iteration < max_iterations; ++iteration) {
    Eigen::Vector3d f;
    Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
    for (int k = 0; k < 3; ++k) {
      const int i = kPairs[k][0];
      const int j = kPairs[k][1];
      f(k) = t(i) * t(i) + t(j) * t(j) - 2.0 * t(i) * t(j) * cos_ij[k] - d2_ij[k];  // eq. 4.53
      J(k, i) = 2.0 * t(i) - 2.0 * t(j) * cos_ij[k];
      J(k, j) = 2.0 * t(j) - 2.0 * t(i) * cos_ij[k];
    }
    Eigen::Vector3d step;
    if (!solveCramer3(J, -f, step)) {
      return Error(ErrorKind::kSingular,
                   "edge distances: the Newton iteration of eq. 4.53 met a singular Jacobian (the "
                   "intersections lie in a degenerate position)");
    }
    t += step;
    if (step.norm() < 1e-10) return t;
  }
  return Error::format(ErrorKind::kTimeout, "edge distances: eq. 4.53 did not converge in {} Newton iterations",
                       max_iterations);
}

Result<Pose> sensorPoseFromIntersections(const std::array<Eigen::Vector3d, 3>& P_S, const Eigen::Vector3d& t_mm,
                                         const std::array<Eigen::Vector3d, 3>& n_E, double diode_angle_rad) {
  // Frame Z (eq. 4.54): origin P1, R_S_Z = rot(y, α).
  const Eigen::Matrix3d R_S_Z = rotY(diode_angle_rad);
  const Pose T_S_Z(P_S[0], R_S_Z);
  const Pose T_Z_S = T_S_Z.inverse();
  const Eigen::Vector3d Z2 = T_Z_S.transformPoint(P_S[1]);  // (≈0, y_2, z_2), eq. 4.56
  const Eigen::Vector3d Z3 = T_Z_S.transformPoint(P_S[2]);
  const Eigen::Vector3d p_E_Z = t_mm(0) * n_E[0];           // eq. 4.57
  const Eigen::Vector3d b2 = t_mm(1) * n_E[1] - p_E_Z;      // eq. 4.58, i = 2
  const Eigen::Vector3d b3 = t_mm(2) * n_E[2] - p_E_Z;      // i = 3
  // Eq. 4.59: per row k of R_E_Z, [y_2 z_2; y_3 z_3] (r_yk, r_zk) = (b2_k, b3_k).
  const double det = Z2.y() * Z3.z() - Z2.z() * Z3.y();
  const double scale = Z2.squaredNorm() + Z3.squaredNorm();
  if (!(std::abs(det) > 1e-9 * scale)) {
    return Error(ErrorKind::kSingular, "sensor pose: the intersections P1, P2, P3 lie on one line");
  }
  Eigen::Vector3d r_y;
  Eigen::Vector3d r_z;
  for (int k = 0; k < 3; ++k) {
    r_y(k) = (b2(k) * Z3.z() - Z2.z() * b3(k)) / det;
    r_z(k) = (Z2.y() * b3(k) - b2(k) * Z3.y()) / det;
  }
  r_y.normalize();
  r_z.normalize();
  const Eigen::Vector3d r_x = r_y.cross(r_z).normalized();  // eq. 4.60
  r_z = r_x.cross(r_y);                                       // eq. 4.61
  Eigen::Matrix3d R_E_Z;
  R_E_Z.col(0) = r_x;
  R_E_Z.col(1) = r_y;
  R_E_Z.col(2) = r_z;
  return Pose(p_E_Z, R_E_Z) * T_Z_S;  // eq. 4.62
}

Result<Pose> sensorPoseOnObject(const std::array<Eigen::Vector3d, 3>& P_S, const TwoEdgeObject& object,
                                double diode_angle_rad, const Pose& T_E_S_guess) {
  const std::array<Eigen::Vector3d, 3> n_E = {object.edge(1), object.edge(2), object.edge(3)};
  // Where the guessed laser plane (through S, normal ^S r_x = (cos α, 0, −sin α)) cuts each edge.
  const Eigen::Vector3d o = T_E_S_guess.position();
  const Eigen::Vector3d r =
      T_E_S_guess.transformVector(Eigen::Vector3d(std::cos(diode_angle_rad), 0.0, -std::sin(diode_angle_rad)));
  Eigen::Vector3d t0;
  for (int i = 0; i < 3; ++i) {
    const double along = r.dot(n_E[static_cast<std::size_t>(i)]);
    if (std::abs(along) < 1e-6) {
      return Error::format(ErrorKind::kSingular, "sensor pose: the laser plane of the guess runs along edge {}",
                           i + 1);
    }
    t0(i) = r.dot(o) / along;
  }
  const Result<Eigen::Vector3d> t = solveEdgeDistances(P_S, n_E, t0);
  if (!t.ok()) return t.error();
  return sensorPoseFromIntersections(P_S, *t, n_E, diode_angle_rad);
}

}  // namespace rlw
