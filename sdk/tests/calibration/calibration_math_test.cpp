// calibration_math_test.cpp — the least squares, the laser tool's orientation, focus, normal and
// position fits, and the hand-eye solution (thesis eq. 4.15–4.46, 4.63–4.69), each against an
// independent construction of what the camera or the robot would see.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "../support/random_geometry.hpp"
#include "rlw/calibration/focus_normal_fit.hpp"
#include "rlw/calibration/hand_eye.hpp"
#include "rlw/calibration/least_squares.hpp"
#include "rlw/calibration/pilot_orientation.hpp"
#include "rlw/calibration/pilot_position.hpp"
#include "rlw/calibration/sensorward_laser_frame.hpp"
#include "rlw/core/random.hpp"
#include "rlw/core/units.hpp"
#include "rlw/geometry/rotation.hpp"

namespace rlw {
namespace {

TEST(LeastSquares, EqualsTheNormalEquationsSolution) {
  Random rng(11);
  Eigen::MatrixXd A(40, 4);
  Eigen::VectorXd b(40);
  for (int i = 0; i < 40; ++i) {
    for (int j = 0; j < 4; ++j) A(i, j) = rng.uniform(-3, 3);
    b(i) = rng.uniform(-10, 10);
  }
  const Result<LeastSquaresSolution> ls = solveLeastSquares(A, b);
  ASSERT_TRUE(ls.ok());
  const Eigen::VectorXd normal = (A.transpose() * A).inverse() * A.transpose() * b;  // eq. 4.24
  EXPECT_LT((ls->x - normal).norm(), 1e-10);
  EXPECT_NEAR(ls->residual_rms, std::sqrt((A * normal - b).squaredNorm() / 40.0), 1e-12);
}

TEST(LeastSquares, RefusesAnUndeterminedUnknown) {
  Eigen::MatrixXd A(6, 3);
  A << 1, 2, 0, 2, 4, 0, 3, 6, 0, 1, 2, 0, 5, 10, 0, 1, 2, 0;  // column 2 = 2 · column 1, column 3 zero
  const Result<LeastSquaresSolution> ls = solveLeastSquares(A, Eigen::VectorXd::Ones(6));
  ASSERT_FALSE(ls.ok());
  EXPECT_EQ(ls.error().kind(), ErrorKind::kSingular);
  EXPECT_FALSE(solveLeastSquares(Eigen::MatrixXd::Ones(2, 3), Eigen::VectorXd::Ones(2)).ok());
}

TEST(LeastSquares, PolynomialFitRecoversACubic) {
  std::vector<double> x;
  std::vector<double> y;
  for (double t = -2.0; t <= 2.0; t += 0.25) {
    x.push_back(t);
    y.push_back(3.0 - 2.0 * t + 0.5 * t * t + 0.25 * t * t * t);
  }
  const Result<LeastSquaresSolution> fit = polynomialFit(x, y, 3);
  ASSERT_TRUE(fit.ok());
  EXPECT_NEAR(fit->x(0), 3.0, 1e-12);
  EXPECT_NEAR(fit->x(1), -2.0, 1e-12);
  EXPECT_NEAR(fit->x(2), 0.5, 1e-12);
  EXPECT_NEAR(fit->x(3), 0.25, 1e-12);
  EXPECT_NEAR(polynomialValue(fit->x, 1.5), 3.0 - 3.0 + 1.125 + 0.84375, 1e-12);
}

// A world for the laser tool's steps: the flange N, the nominal pilot frame P^n, the actual one
// P^a = P^n · T_Pn_Pa, the camera C = P^a · rot(z, φ), a pinhole fixed in B. The camera image is
// made here from these frames, independently of the fits' algebra.
struct LaserWorld {
  Pose T_N_Pn = Pose::fromXyzEulerDeg(-257, 12, 163, 0, 90, -90);
  Pose T_Pn_Pa;
  double phi = degToRad(-90.5);
  double c_x = 59.8;
  double c_y = 59.6;
  double v_sign = 1.0;
  Eigen::Vector2d axis_px{331.7, 236.4};
  Eigen::Vector3d pinhole_B{650.0, -250.0, -400.0};

  Pose T_N_Pa() const { return T_N_Pn * T_Pn_Pa; }
  // The pixel of the pinhole with the flange at T_B_N: telecentric, in C.
  Eigen::Vector2d pixel(const Pose& T_B_N) const {
    const Pose T_B_C = T_B_N * T_N_Pa() * Pose::rotZ(phi);
    const Eigen::Vector3d p_C = T_B_C.inverse().transformPoint(pinhole_B);
    return {axis_px.x() + c_x * p_C.x(), axis_px.y() + v_sign * c_y * p_C.y()};
  }
  // The flange pose that puts P^n at T_B_Pn.
  Pose flangeFor(const Pose& T_B_Pn) const { return T_B_Pn * T_N_Pn.inverse(); }
};

// The orientation rule of eq. 4.30–4.32 applied to an axis, built here from the rule's meaning: of
// all frames with z along z_a, the one whose x is nearest the nominal x.
Eigen::Matrix3d ruleFrame(const Eigen::Matrix3d& R_N_Pn, const Eigen::Vector3d& z_a) {
  const Eigen::Vector3d x_n = R_N_Pn.col(0);
  const Eigen::Vector3d x = (x_n - x_n.dot(z_a) * z_a).normalized();  // x_n projected onto the plane ⊥ z_a
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = z_a.cross(x);
  R.col(2) = z_a;
  return R;
}

void checkOrientationRecovered(double v_sign) {
  LaserWorld w;
  w.v_sign = v_sign;
  // The actual axis tilted 0.5° from the nominal, x by the rule.
  const Eigen::Matrix3d R_N_Pn = w.T_N_Pn.rotationMatrix();
  const Eigen::Vector3d z_a = R_N_Pn * rot(Eigen::Vector3d(0.6, 0.8, 0.0), degToRad(0.5)) * Eigen::Vector3d::UnitZ();
  const Eigen::Matrix3d R_N_Pa_true = ruleFrame(R_N_Pn, z_a);
  w.T_Pn_Pa = Pose(Eigen::Vector3d(0.4, -1.7, 0.9), Eigen::Matrix3d(R_N_Pn.transpose() * R_N_Pa_true));
  const Pose T_B_Pn0 = Pose::translation(w.pinhole_B + Eigen::Vector3d(0.3, 0.2, 0.0)) * Pose::rotZ(0.7);
  const Eigen::Vector2d px0 = w.pixel(w.flangeFor(T_B_Pn0));
  std::vector<Eigen::Vector3d> moves = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 3}, {0, 0, -3}};
  std::vector<Eigen::Vector2d> disp;
  for (const Eigen::Vector3d& m : moves) disp.push_back(w.pixel(w.flangeFor(T_B_Pn0 * Pose::translation(m))) - px0);
  const Result<PilotOrientationFit> fit = fitPilotOrientation(moves, disp);
  ASSERT_TRUE(fit.ok());
  EXPECT_NEAR(fit->c_x_px_per_mm, w.c_x, 1e-9);
  EXPECT_NEAR(fit->c_y_px_per_mm, w.c_y, 1e-9);
  EXPECT_EQ(fit->v_sign, v_sign);
  EXPECT_LT(fit->residual_rms_px, 1e-9);
  const Eigen::Matrix3d R_N_Pa = actualPilotOrientation(R_N_Pn, fit->R_C_Pn);
  EXPECT_LT((R_N_Pa - R_N_Pa_true).norm(), 1e-12);
  EXPECT_NEAR(cameraRotation(R_N_Pn, R_N_Pa, fit->R_C_Pn), w.phi, 1e-12);
  // R_C_Pn is R_C_Pa R_Pa_Pn.
  const Eigen::Matrix3d R_C_Pn = rotZ(-w.phi) * w.T_Pn_Pa.rotationMatrix().transpose();
  EXPECT_LT((fit->R_C_Pn - R_C_Pn).norm(), 1e-12);
}

TEST(PilotOrientation, RecoversTheAxisTheScalesAndTheCameraRotation) { checkOrientationRecovered(1.0); }

TEST(PilotOrientation, RecognisesADirectViewImage) { checkOrientationRecovered(-1.0); }

TEST(PilotOrientation, RefusesTranslationsInOnePlane) {
  const std::vector<Eigen::Vector3d> moves = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}};
  const std::vector<Eigen::Vector2d> disp = {{-60, 0}, {60, 0}, {0, -60}, {0, 60}};
  const Result<PilotOrientationFit> fit = fitPilotOrientation(moves, disp);
  ASSERT_FALSE(fit.ok());
  EXPECT_EQ(fit.error().kind(), ErrorKind::kSingular);
}

TEST(FocusFit, FindsTheMinimumOfACubicInsideTheScan) {
  std::vector<double> dz;
  std::vector<double> s;
  for (double z = -1.0; z <= 1.0 + 1e-9; z += 0.2) {
    dz.push_back(z);
    const double u = z - 0.137;
    s.push_back(20.0 + 100.0 * u * u + 8.0 * u * u * u);
  }
  const Result<FocusFit> fit = cubicFocusFit(dz, s);
  ASSERT_TRUE(fit.ok());
  EXPECT_NEAR(fit->dz_min_mm, 0.137, 1e-9);
  const Result<std::size_t> smallest = smallestSpot(s);
  ASSERT_TRUE(smallest.ok());
  EXPECT_NEAR(dz[*smallest], 0.2, 1e-12);
}

// The virtual image of the pilot's focus in a mirror, by the reflection x' = x − 2 ((x − m0) · m) m.
Eigen::Vector3d mirrored(const Eigen::Vector3d& x, const Eigen::Vector3d& m0, const Eigen::Vector3d& m) {
  return x - 2.0 * (x - m0).dot(m) * m;
}

TEST(MirrorNormal, TheDriftOfTheVirtualFocusGivesTheMirrorsNormal) {
  // P is the head's frame; the mirror is 1 mm below its focus, its normal tilted 0.4° and 0.25°.
  const Eigen::Vector3d m = (rotX(degToRad(0.4)) * rotY(degToRad(-0.25)) * Eigen::Vector3d::UnitZ()).normalized();
  std::vector<double> dz;
  std::vector<Eigen::Vector2d> seen;
  for (double h = -3.0; h <= 3.0 + 1e-9; h += 0.5) {
    // The head rises by h: in P the mirror point moves down by h.
    const Eigen::Vector3d image = mirrored(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, -1.0 - h), m);
    dz.push_back(h);
    seen.push_back(image.head<2>());  // a telecentric camera sees the lateral position
  }
  const Result<DriftFit> drift = driftFit(dz, seen);
  ASSERT_TRUE(drift.ok());
  EXPECT_LT(drift->residual_rms_mm, 1e-12);  // exactly linear
  const Eigen::Vector3d found = mirrorNormalFromDrift(drift->drift_mm_per_mm, -2.0);
  EXPECT_LT((found - m).norm(), 1e-12);
  // The other sign convention turns the normal the wrong way: twice the tilt off.
  const Eigen::Vector3d wrong = mirrorNormalFromDrift(drift->drift_mm_per_mm, 2.0);
  EXPECT_GT(std::acos(std::min(1.0, wrong.dot(m))), degToRad(0.9));
}

TEST(PilotPosition, RotationsAboutTheNominalOriginGiveTheFocusPosition) {
  LaserWorld w;
  w.T_Pn_Pa = Pose::translation(0.35, -2.2, 0.8);  // orientation known after steps 1–2
  // The actual focus at the pinhole's height, 0.1 mm beside it.
  const Pose T_B_Pa0 = Pose::translation(w.pinhole_B + Eigen::Vector3d(0.1, -0.05, 0.0)) * Pose::rotZ(0.3);
  const Pose T_B_Pn0 = T_B_Pa0 * w.T_Pn_Pa.inverse();
  const auto pinholeInPa = [&](const Pose& T_B_Pn) {
    return (T_B_Pn * w.T_Pn_Pa).inverse().transformPoint(w.pinhole_B).head<2>().eval();
  };
  std::vector<Pose> motions;
  std::vector<Eigen::Vector2d> seen = {pinholeInPa(T_B_Pn0)};
  for (int j = 0; j < 8; ++j) {
    const double dir = 2.0 * kPi * j / 8.0;
    // A robot that also moves 2 µm: the measured motion carries it.
    const Pose M = Pose::rotation(Eigen::Vector3d(std::cos(dir), std::sin(dir), 0.0), degToRad(20.0)) *
                   Pose::translation(0.002, -0.001, 0.0015);
    motions.push_back(M);
    seen.push_back(pinholeInPa(T_B_Pn0 * M));
  }
  const Result<PilotPositionFit> fit = fitPilotPosition(motions, seen, 0.0);
  ASSERT_TRUE(fit.ok());
  EXPECT_LT((fit->p_mm - w.T_Pn_Pa.position()).norm(), 1e-10);
  EXPECT_LT(fit->residual_rms_mm, 1e-10);
  // One axis only leaves the position along it undetermined.
  const std::vector<Pose> one_axis = {Pose::rotX(0.3), Pose::rotX(-0.3)};
  const std::vector<Eigen::Vector2d> two = {seen[0], seen[1], seen[2]};
  EXPECT_FALSE(fitPilotPosition(one_axis, two, 0.0).ok());
}

TEST(HandEye, TheFullSolutionRecoversXAndTheThesisKeepsTheNominalRotation) {
  Random rng(7);
  const Pose X = Pose::fromXyzEulerDeg(-257.3, -42.6, 163.4, 0.3, 89.6, -90.2);
  std::vector<Pose> A;
  std::vector<Pose> B;
  for (int i = 0; i < 12; ++i) {
    const Pose a = Pose::translation(rng.uniform(-30, 30), rng.uniform(-30, 30), rng.uniform(-30, 30)) *
                   Pose::rotation(Eigen::Vector3d(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)).normalized(),
                                  degToRad(rng.uniform(5, 20)));
    A.push_back(a);
    B.push_back(X.inverse() * a * X);  // A X = X B
  }
  const Result<HandEyeSolution> full = solveHandEye(A, B, HandEyeSolver::kFull, Eigen::Matrix3d::Identity());
  ASSERT_TRUE(full.ok());
  EXPECT_LT(full->X.distanceTo(X), 1e-9);
  EXPECT_LT(full->X.angleTo(X), 1e-12);
  EXPECT_LT(full->translation_residual_rms_mm, 1e-9);
  // With the true rotation given, the translation-only solve is exact too; with a rotation 0.5°
  // off it keeps that rotation and the residual shows it.
  const Result<HandEyeSolution> kept = solveHandEye(A, B, HandEyeSolver::kTranslation, X.rotationMatrix());
  ASSERT_TRUE(kept.ok());
  EXPECT_LT(kept->X.distanceTo(X), 1e-9);
  const Eigen::Matrix3d off = X.rotationMatrix() * rotX(degToRad(0.5));
  const Result<HandEyeSolution> nominal = solveHandEye(A, B, HandEyeSolver::kTranslation, off);
  ASSERT_TRUE(nominal.ok());
  EXPECT_NEAR(nominal->X.angleTo(X), degToRad(0.5), 1e-12);
  EXPECT_GT(nominal->rotation_residual_rms_rad, 1e-4);
}

TEST(HandEye, MotionsAboutOneAxisAreRefused) {
  const Pose X = Pose::translation(10, 20, 30);
  std::vector<Pose> A;
  std::vector<Pose> B;
  for (int i = 1; i <= 4; ++i) {
    const Pose a = Pose::translation(i, 0, 0) * Pose::rotZ(0.1 * i);
    A.push_back(a);
    B.push_back(X.inverse() * a * X);
  }
  const Result<HandEyeSolution> full = solveHandEye(A, B, HandEyeSolver::kFull, Eigen::Matrix3d::Identity());
  ASSERT_FALSE(full.ok());
  EXPECT_EQ(full.error().kind(), ErrorKind::kSingular);
  EXPECT_FALSE(solveHandEye(A, B, HandEyeSolver::kTranslation, Eigen::Matrix3d::Identity()).ok());
}

TEST(HandEye, TwoAxesAreEnoughForTheFullSolution) {
  const Pose X = Pose::fromXyzEulerDeg(5, -3, 40, 10, 20, 30);
  const std::vector<Pose> A = {Pose::translation(3, 1, 0) * Pose::rotX(0.3), Pose::translation(-1, 2, 4) * Pose::rotY(0.25)};
  std::vector<Pose> B;
  for (const Pose& a : A) B.push_back(X.inverse() * a * X);
  const Result<HandEyeSolution> full = solveHandEye(A, B, HandEyeSolver::kFull, Eigen::Matrix3d::Identity());
  ASSERT_TRUE(full.ok());
  EXPECT_LT(full->X.distanceTo(X), 1e-9);
  EXPECT_LT(full->X.angleTo(X), 1e-12);
}

TEST(SensorwardLaserFrame, PutsTheSensorOnPlusXAndKeepsWhatTheHeadDefines) {
  Random rng(7);
  for (int i = 0; i < 50; ++i) {
    const Pose T_L_S = test::randomPose(rng, 100.0);
    const Pose s = inSensorwardLaserFrame(T_L_S);
    EXPECT_NEAR(s.position().y(), 0.0, 1e-12);
    EXPECT_GT(s.position().x(), 0.0);
    EXPECT_NEAR(s.position().x(), T_L_S.position().head<2>().norm(), 1e-12);
    EXPECT_NEAR(s.position().z(), T_L_S.position().z(), 1e-12);
    // The laser tool turned with it: the pair composes to the same sensor tool.
    const Pose T_N_L = test::randomPose(rng, 300.0);
    EXPECT_LT((sensorwardLaserTool(T_N_L, T_L_S) * s).distanceTo(T_N_L * T_L_S), 1e-9);
    EXPECT_LT((sensorwardLaserTool(T_N_L, T_L_S) * s).angleTo(T_N_L * T_L_S), 1e-12);
    // Whatever turn about the beam the laser frame had, the sensor-ward T_L_S is the same: that turn
    // is what a robot error puts into the laser tool's x axis.
    const double turn = rng.uniform(-0.5, 0.5);
    const Pose turned = Pose::rotZ(-turn) * T_L_S;  // T_L2_S with L2 = L · Rz(turn)
    EXPECT_LT(inSensorwardLaserFrame(turned).distanceTo(s), 1e-9);
    EXPECT_LT(inSensorwardLaserFrame(turned).angleTo(s), 1e-12);
  }
  EXPECT_EQ(sensorwardTurn(Pose::translation(0, 0, 5)), 0.0);
  EXPECT_NEAR(sensorwardTurn(Pose::translation(0, 2, 0)), kPi / 2, 1e-15);
}

}  // namespace
}  // namespace rlw
