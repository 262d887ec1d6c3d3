// sensor_tool_calibration.cpp — the sensor tool calibration of thesis 4.3
// (rlw/calibration/sensor_tool_calibration.hpp).
#include "rlw/calibration/sensor_tool_calibration.hpp"

#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "calibration_session.hpp"
#include "edge_profile_measurement.hpp"

namespace rlw {
namespace {

using calibration_detail::deviceFailure;
using calibration_detail::Session;
using calibration_detail::StepStatus;

}  // namespace

std::vector<EulerXyz> defaultSensorCalibrationRotations() {
  const auto r = [](double x_deg, double y_deg, double z_deg) {
    return EulerXyz{degToRad(x_deg), degToRad(y_deg), degToRad(z_deg)};
  };
  return {r(0, 0, 0),   r(10, 0, 0), r(-10, 0, 0), r(0, 8, 0),  r(0, -8, 0), r(0, 0, 15),  r(0, 0, -15),
          r(7, 6, 0),   r(-7, 6, 0), r(7, -6, 0),  r(-7, -6, 0), r(5, 0, 10), r(-5, 0, -10)};
}

std::vector<Eigen::Vector3d> defaultSensorSearchOffsets() {
  return {{0.0, 1.5, 0.0},  {0.0, -1.5, 0.0}, {0.0, 3.0, 0.0},  {0.0, -3.0, 0.0}, {0.0, 4.5, 0.0},
          {0.0, -4.5, 0.0}, {1.5, 0.0, 0.0},  {-1.5, 0.0, 0.0}, {0.0, 0.0, 1.5},  {0.0, 0.0, -1.5}};
}

Status SensorToolCalibrationConfig::validate() const noexcept {
  if (Status s = motion.validate(); !s) return s;
  if (rotations.size() < 3 || rotations.size() > 100) {
    return Error::format(ErrorKind::kInvalidArgument, "rotations: {} poses; allowed 3 to 100", rotations.size());
  }
  if (profiles_per_pose < 1 || profiles_per_pose > 100) {
    return Error::format(ErrorKind::kInvalidArgument, "profiles_per_pose {} is out of range; allowed 1 to 100",
                         profiles_per_pose);
  }
  if (max_iterations < 1 || max_iterations > 20) {
    return Error::format(ErrorKind::kInvalidArgument, "max_iterations {} is out of range; allowed 1 to 20",
                         max_iterations);
  }
  if (!(threshold_mm > 0.0 && threshold_mm <= 1.0)) {
    return Error::format(ErrorKind::kInvalidArgument, "threshold_mm {} is out of range; allowed (0, 1] mm",
                         threshold_mm);
  }
  if (!(threshold_rad > 0.0 && threshold_rad <= 0.1)) {
    return Error::format(ErrorKind::kInvalidArgument, "threshold_rad {} is out of range; allowed (0, 0.1] rad",
                         threshold_rad);
  }
  if (!(kink_margin_mm >= 0.0 && kink_margin_mm <= 2.0)) {
    return Error::format(ErrorKind::kInvalidArgument, "kink_margin_mm {} is out of range; allowed [0, 2] mm",
                         kink_margin_mm);
  }
  if (search_offsets_mm.size() > 20) {
    return Error::format(ErrorKind::kInvalidArgument, "search_offsets_mm: {} offsets; allowed at most 20",
                         search_offsets_mm.size());
  }
  for (const Eigen::Vector3d& o : search_offsets_mm) {
    if (!(o.allFinite() && o.norm() <= 7.0)) {
      return Error(ErrorKind::kInvalidArgument,
                   "search_offsets_mm: each offset is at most 7 mm, half the laser line, from the first pose");
    }
  }
  for (const EulerXyz& e : rotations) {
    if (!(std::abs(e.rx) <= degToRad(30.0) && std::abs(e.ry) <= degToRad(30.0) && std::abs(e.rz) <= degToRad(45.0))) {
      return Error(ErrorKind::kInvalidArgument,
                   "rotations: each pose turns at most 30 deg about x and y and 45 deg about z, or the object "
                   "leaves the sensor's view");
    }
  }
  return {};
}

Result<std::unique_ptr<SensorToolCalibration>> SensorToolCalibration::create(const SensorToolCalibrationConfig& config) {
  if (Status valid = config.validate(); !valid) return valid.error();
  return std::unique_ptr<SensorToolCalibration>(new SensorToolCalibration(config));
}

CalibrationResult SensorToolCalibration::run(const CalibrationCell& cell, const CalibrationControl& control) {
  CalibrationResult result;
  result.procedure = CalibrationProcedure::kSensorTool;
  result.implementation = std::string(implementation());
  result.nominal = config_.T_N_S_nominal;
  result.estimate = config_.T_N_S_nominal;
  Session session(cell, control, config_.motion, result);
  const auto finish = [&](const StepStatus& status) {
    result.error = status;
    result.converged = !status.has_value();
    return result;
  };
  if (StepStatus s = session.start(CalibrationStep::kSetup)) return finish(s);
  if (cell.sensor == nullptr) {
    return finish(Session::failure(CalibrationStep::kSetup, CalibrationFailure::kInvalidConfig,
                                   Error(ErrorKind::kInvalidArgument, "the sensor tool calibration needs the sensor")));
  }
  const Result<SensorInfo> info = cell.sensor->info();
  if (!info.ok()) return finish(deviceFailure(CalibrationStep::kSetup, "ISensor::info", info.error()));
  const double alpha = info->spec.diode_angle_rad;

  Tool sensor_tool{"sensor", config_.T_N_S_nominal};
  // Where the object is, as the robot sees it through the sensor tool: the host's placement, then
  // corrected at every iteration's first pose, so that the poses stay centred on the object.
  Pose T_B_E = config_.T_B_E;
  double pose_spread_mm = 0.0;
  double fit_rms_mm = 0.0;
  double translation_residual_mm = 0.0;
  double rotation_residual_rad = 0.0;
  for (int iteration = 1; iteration <= config_.max_iterations; ++iteration) {
    std::vector<Pose> flange;
    std::vector<Pose> T_E_S;
    result.poses.clear();
    pose_spread_mm = 0.0;
    fit_rms_mm = 0.0;
    for (std::size_t j = 0; j < config_.rotations.size(); ++j) {
      const Pose T_E_S_target = config_.T_E_S_centre * Pose::fromXyzEuler(Eigen::Vector3d::Zero(), config_.rotations[j]);
      const Pose target = T_B_E * T_E_S_target;
      const StepStatus moved = (iteration == 1 && j == 0)
                                   ? session.approach(CalibrationStep::kSensorPoses, sensor_tool, target)
                                   : session.moveTo(CalibrationStep::kSensorPoses, sensor_tool, target);
      if (moved) return finish(moved);
      calibration_detail::EdgeMeasurement measured;
      if (StepStatus s = calibration_detail::measureEdgeObject(session, CalibrationStep::kSensorPoses,
                                                               config_.profiles_per_pose, config_.object, alpha,
                                                               T_E_S_target, config_.kink_margin_mm,
                                                               fmt::format("pose {}", j), measured)) {
        if (!(iteration == 1 && j == 0 && s->failure == CalibrationFailure::kObjectNotInView)) return finish(s);
        // The first pose misses the object: look for it around there, correct its place from where
        // it is seen, and make the first pose again.
        bool found = false;
        for (std::size_t k = 0; k < config_.search_offsets_mm.size() && !found; ++k) {
          const Pose T_E_S_search = T_E_S_target * Pose::translation(config_.search_offsets_mm[k]);
          if (StepStatus m = session.moveTo(CalibrationStep::kSensorPoses, sensor_tool, T_B_E * T_E_S_search)) {
            return finish(m);
          }
          calibration_detail::EdgeMeasurement seen;
          if (StepStatus e = calibration_detail::measureEdgeObject(
                  session, CalibrationStep::kSensorPoses, config_.profiles_per_pose, config_.object, alpha,
                  T_E_S_search, config_.kink_margin_mm, fmt::format("search {}", k + 1), seen)) {
            if (e->failure != CalibrationFailure::kObjectNotInView) return finish(e);
            continue;
          }
          Pose T_B_N_seen;
          if (StepStatus h = session.here(CalibrationStep::kSensorPoses, Tool{"flange", Pose()}, T_B_N_seen)) {
            return finish(h);
          }
          T_B_E = T_B_N_seen * sensor_tool.T_N_T * seen.T_E_S.inverse();
          found = true;
        }
        if (!found) {
          s->detail = Error::format(s->detail.kind(), "{}; nor at any of the {} search offsets around it",
                                    s->detail.message(), config_.search_offsets_mm.size());
          return finish(s);
        }
        if (StepStatus m = session.moveTo(CalibrationStep::kSensorPoses, sensor_tool, T_B_E * T_E_S_target)) {
          return finish(m);
        }
        if (StepStatus again = calibration_detail::measureEdgeObject(session, CalibrationStep::kSensorPoses,
                                                                     config_.profiles_per_pose, config_.object, alpha,
                                                                     T_E_S_target, config_.kink_margin_mm,
                                                                     "pose 0, after the search", measured)) {
          return finish(again);
        }
      }
      Pose T_B_N;
      if (StepStatus s = session.here(CalibrationStep::kSensorPoses, Tool{"flange", Pose()}, T_B_N)) return finish(s);
      if (j == 0) T_B_E = T_B_N * sensor_tool.T_N_T * measured.T_E_S.inverse();
      flange.push_back(T_B_N);
      T_E_S.push_back(measured.T_E_S);
      result.poses.push_back({T_B_N, measured.T_E_S.inverse()});
      pose_spread_mm = std::max(pose_spread_mm, measured.spread_mm);
      fit_rms_mm = std::max(fit_rms_mm, measured.fit_rms_mm);
    }
    // A_j = T_Nj_Nj+1 (4.48), B_j = T_Sj_Sj+1 = T_Sj_E · T_Sj+1_E⁻¹ (4.49).
    std::vector<Pose> A;
    std::vector<Pose> B;
    for (std::size_t j = 0; j + 1 < flange.size(); ++j) {
      A.push_back(flange[j].inverse() * flange[j + 1]);
      B.push_back(T_E_S[j].inverse() * T_E_S[j + 1]);
    }
    const Result<HandEyeSolution> solution =
        solveHandEye(A, B, config_.solver, config_.T_N_S_nominal.rotationMatrix());
    if (!solution.ok()) {
      return finish(Session::failure(CalibrationStep::kHandEye, CalibrationFailure::kDegenerate, solution.error()));
    }
    CalibrationIteration record;
    record.step = CalibrationStep::kHandEye;
    record.iteration = iteration;
    record.correction_mm = sensor_tool.T_N_T.distanceTo(solution->X);
    record.correction_rad = sensor_tool.T_N_T.angleTo(solution->X);
    record.residual = solution->translation_residual_rms_mm;
    record.residual_unit = "mm";
    sensor_tool.T_N_T = solution->X;
    result.estimate = solution->X;
    translation_residual_mm = solution->translation_residual_rms_mm;
    rotation_residual_rad = solution->rotation_residual_rms_rad;
    session.report(record);
    if (iteration > 1 && record.correction_mm < config_.threshold_mm && record.correction_rad < config_.threshold_rad) {
      result.residuals.push_back({"hand_eye_translation_rms_mm", translation_residual_mm, 0.05});
      if (config_.solver == HandEyeSolver::kFull) {
        result.residuals.push_back({"hand_eye_rotation_rms_deg", radToDeg(rotation_residual_rad), 0.1});
      }
      result.residuals.push_back({"profile_fit_rms_mm", fit_rms_mm, 0.02});
      result.residuals.push_back({"pose_profile_spread_mm", pose_spread_mm, 0.05});
      return finish(std::nullopt);
    }
  }
  result.residuals.push_back({"hand_eye_translation_rms_mm", translation_residual_mm, 0.05});
  return finish(Session::failure(
      CalibrationStep::kHandEye, CalibrationFailure::kNoConvergence,
      Error::format(ErrorKind::kTimeout, "the sensor tool still moved by {} mm or {} deg or more after {} iterations",
                    config_.threshold_mm, radToDeg(config_.threshold_rad), config_.max_iterations)));
}

}  // namespace rlw
