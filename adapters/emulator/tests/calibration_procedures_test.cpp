// calibration_procedures_test.cpp — the thesis' three tool calibrations (4.2–4.4) on the emulated
// cell against its truth: what they find, how they iterate, that robot errors do not enter the
// combined measurement, cancellation, progress and typed failures.
#include <algorithm>
#include <atomic>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "rlw/calibration/calibration_setup.hpp"
#include "rlw/calibration/sensorward_laser_frame.hpp"
#include "rlw/emulator/calibration_experiment.hpp"
#include "rlw/emulator/emulated_calibration_cell.hpp"

namespace rlw {
namespace {

// The iterations of one step.
std::vector<CalibrationIteration> iterationsOf(const CalibrationResult& r, CalibrationStep step) {
  std::vector<CalibrationIteration> out;
  for (const CalibrationIteration& it : r.iterations) {
    if (it.step == step) out.push_back(it);
  }
  return out;
}

// The laser tool calibration of the default cell (nominal robot, seed 1), made once for the tests
// that need it.
const CalibrationRun& nominalLaserRun() {
  static const CalibrationRun run = [] {
    Result<CalibrationRun> made = runReferenceCalibration(CalibrationProcedure::kLaserTool, {});
    EXPECT_TRUE(made.ok());
    return made.ok() ? *made : CalibrationRun{};
  }();
  return run;
}

TEST(LaserToolCalibration, FindsTheMountedToolTheCameraAndTheFocalOffset) {
  Result<std::unique_ptr<EmulatedCalibrationCell>> cell = EmulatedCalibrationCell::create({});
  ASSERT_TRUE(cell.ok()) << cell.error().message();
  Result<std::unique_ptr<ICalibration>> procedure =
      makeReferenceCalibration(CalibrationProcedure::kLaserTool, (*cell)->setup());
  ASSERT_TRUE(procedure.ok());
  std::vector<CalibrationIteration> reported;
  std::vector<std::string> labels;
  CalibrationControl control;
  control.on_iteration = [&](const CalibrationIteration& it) { reported.push_back(it); };
  control.on_image = [&](std::string_view label, const Image& image) {
    labels.emplace_back(label);
    EXPECT_EQ(image.width_px, 640);
  };
  const CalibrationResult r = (*procedure)->run((*cell)->devices(), control);
  ASSERT_TRUE(r.converged) << r.error->describe();
  const CalibrationTruth& truth = (*cell)->truth();
  // Thesis 4.2.5 asks for the laser spot within 0.1–0.2 mm; the profile's bound is 0.05 mm, 0.05°.
  EXPECT_LT(r.estimate.distanceTo(truth.tools.T_N_L), 0.02);
  EXPECT_LT(r.estimate.angleTo(truth.tools.T_N_L), degToRad(0.02));
  ASSERT_TRUE(r.camera && r.focal_offset_mm);
  EXPECT_NEAR(r.camera->c_x_px_per_mm, truth.camera.c_x_px_per_mm, 0.03);
  EXPECT_NEAR(r.camera->c_y_px_per_mm, truth.camera.c_y_px_per_mm, 0.03);
  EXPECT_NEAR(r.camera->phi_rad, truth.camera.phi_rad, degToRad(0.01));
  EXPECT_NEAR(r.camera->axis_u_px, truth.camera.axis_u_px, 0.1);
  EXPECT_NEAR(r.camera->axis_v_px, truth.camera.axis_v_px, 0.1);
  EXPECT_EQ(r.camera->v_sign, 1.0);
  EXPECT_NEAR(*r.focal_offset_mm, truth.tools.focal_offset_mm, 0.02);
  // How it iterated (thesis 4.2.4: one orientation iteration with a 0.5° correction, two position
  // iterations, the first of more than 2 mm; here the mounting's 0.5° and 1.5 mm).
  const auto orientation = iterationsOf(r, CalibrationStep::kOrientation);
  // The second iteration's correction is at the level of the encoders' and the camera's noise
  // (0.013° with seed 1), a third one ends it below the 0.01° threshold.
  ASSERT_GE(orientation.size(), 2U);
  ASSERT_LE(orientation.size(), 3U);
  EXPECT_NEAR(radToDeg(orientation[0].correction_rad), 0.5, 0.01);
  EXPECT_LT(radToDeg(orientation[1].correction_rad), 0.02);
  EXPECT_LT(radToDeg(orientation.back().correction_rad), 0.01);
  const auto position = iterationsOf(r, CalibrationStep::kPosition);
  ASSERT_GE(position.size(), 2U);
  EXPECT_NEAR(position[0].correction_mm, 1.5, 0.1);
  EXPECT_LT(position.back().correction_mm, 0.005);
  const auto focus = iterationsOf(r, CalibrationStep::kFocusNormal);
  ASSERT_GE(focus.size(), 2U);
  EXPECT_GT(radToDeg(focus[0].correction_rad), 0.1);  // the object's placement was tilted 0.3°
  EXPECT_LT(focus.back().correction_mm, 0.005);
  // The callback saw every iteration, in order, as the result keeps them; and every image.
  ASSERT_EQ(reported.size(), r.iterations.size());
  for (std::size_t i = 0; i < reported.size(); ++i) {
    EXPECT_EQ(reported[i].step, r.iterations[i].step);
    EXPECT_EQ(reported[i].correction_mm, r.iterations[i].correction_mm);
  }
  EXPECT_EQ(labels.size(), (*cell)->camera().captures());
  EXPECT_EQ(labels.front(), "laser-orientation-1-0");
  for (const CalibrationResidual& res : r.residuals) EXPECT_TRUE(res.withinThreshold()) << res.name << " " << res.value;
  // It leaves the robot at rest and the pilot off.
  EXPECT_FALSE((*cell)->cell().robot().status()->moving);
  EXPECT_FALSE((*cell)->cell().laser().status()->pilot_on);
}

TEST(SensorToolCalibration, TheThesisAndTheFullSolutionFindTheMountedSensor) {
  for (const HandEyeSolver solver : {HandEyeSolver::kTranslation, HandEyeSolver::kFull}) {
    const Result<CalibrationRun> run = runReferenceCalibration(CalibrationProcedure::kSensorTool, {}, solver);
    ASSERT_TRUE(run.ok());
    const CalibrationResult& r = run->result;
    ASSERT_TRUE(r.converged) << r.error->describe();
    // Thesis 4.3.5 with sensor noise only: a few µm; the profile's bound is 0.02 mm.
    EXPECT_LT(r.estimate.distanceTo(run->truth), 0.015) << toString(solver);
    if (solver == HandEyeSolver::kTranslation) {
      // The nominal rotation kept, 0.5° off the mounted one.
      EXPECT_LT(r.estimate.angleTo(r.nominal), 1e-12);
      EXPECT_NEAR(r.estimate.angleTo(run->truth), degToRad(0.5), 1e-9);
    } else {
      EXPECT_LT(r.estimate.angleTo(run->truth), degToRad(0.25));
    }
    const auto hand_eye = iterationsOf(r, CalibrationStep::kHandEye);
    ASSERT_EQ(hand_eye.size(), 2U);
    EXPECT_NEAR(hand_eye[0].correction_mm, 1.5, 0.05);  // the mounting's offset
    EXPECT_EQ(r.poses.size(), defaultSensorCalibrationRotations().size());
    for (const CalibrationResidual& res : r.residuals) EXPECT_TRUE(res.withinThreshold()) << res.name;
  }
}

TEST(SensorToolCalibration, RobotErrorsMoveTheResultWithTheObjectsPlace) {
  // Thesis 4.3.5, table 4.5: with encoder offsets the tool found is tenths of a millimetre off and
  // differs from place to place.
  std::vector<Pose> found;
  Pose truth;
  for (const Pose& place : {sensorObjectPlaces()[0], sensorObjectPlaces()[1]}) {
    EmulatedCalibrationCellConfig config;
    config.actual_model = ActualModelKind::kEncoderOffsets;
    config.scene.T_B_E_sensor = place;
    const Result<CalibrationRun> run = runReferenceCalibration(CalibrationProcedure::kSensorTool, config);
    ASSERT_TRUE(run.ok());
    ASSERT_TRUE(run->result.converged) << run->result.error->describe();
    EXPECT_GT(run->result.estimate.distanceTo(run->truth), 0.1);
    found.push_back(run->result.estimate);
    truth = run->truth;
  }
  EXPECT_GT(found[0].distanceTo(found[1]), 0.05);
}

TEST(CombinedCalibration, RobotErrorsDoNotEnterTheMeasurement) {
  const CalibrationRun& laser = nominalLaserRun();
  ASSERT_TRUE(laser.result.converged);
  const Result<LaserToolOutput> output = laserToolOutput(laser.result);
  ASSERT_TRUE(output.ok());
  std::vector<Pose> found;
  for (const ActualModelKind model : {ActualModelKind::kNominal, ActualModelKind::kEncoderOffsets}) {
    EmulatedCalibrationCellConfig config;
    config.actual_model = model;
    Result<std::unique_ptr<EmulatedCalibrationCell>> cell = EmulatedCalibrationCell::create(config);
    ASSERT_TRUE(cell.ok());
    Result<std::unique_ptr<ICalibration>> procedure = makeReferenceCalibration(
        CalibrationProcedure::kCombined, (*cell)->setup(), HandEyeSolver::kTranslation, *output);
    ASSERT_TRUE(procedure.ok());
    const CalibrationResult r = (*procedure)->run((*cell)->devices(), {});
    ASSERT_TRUE(r.converged) << r.error->describe();
    EXPECT_LT(r.estimate.distanceTo((*cell)->truth().T_L_S), 0.05) << toString(model);  // thesis 4.4.3: < 0.1 mm
    found.push_back(r.estimate);
  }
  EXPECT_LT(found[0].distanceTo(found[1]), 0.05);
  // The laser tool calibration on the same robot is not spared: its result moves by tenths.
  EmulatedCalibrationCellConfig with_errors;
  with_errors.actual_model = ActualModelKind::kEncoderOffsets;
  const Result<CalibrationRun> laser_with_errors = runReferenceCalibration(CalibrationProcedure::kLaserTool, with_errors);
  ASSERT_TRUE(laser_with_errors.ok());
  EXPECT_GT(laser_with_errors->result.estimate.distanceTo(laser_with_errors->truth), 0.2);
  // End to end on that robot: the laser tool's x axis (the flange's, turned by the wrist's offset)
  // moves T_L_S by about 0.12 mm in the laser tool's frame; in the sensor-ward frame that the head
  // defines (thesis 3.4) the combined result stays within 0.05 mm.
  const Result<LaserToolOutput> output_with_errors = laserToolOutput(laser_with_errors->result);
  ASSERT_TRUE(output_with_errors.ok());
  Result<std::unique_ptr<EmulatedCalibrationCell>> cell = EmulatedCalibrationCell::create(with_errors);
  ASSERT_TRUE(cell.ok());
  Result<std::unique_ptr<ICalibration>> combined = makeReferenceCalibration(
      CalibrationProcedure::kCombined, (*cell)->setup(), HandEyeSolver::kTranslation, *output_with_errors);
  ASSERT_TRUE(combined.ok());
  const CalibrationResult r = (*combined)->run((*cell)->devices(), {});
  ASSERT_TRUE(r.converged) << r.error->describe();
  const Pose& truth = (*cell)->truth().T_L_S;
  EXPECT_GT(r.estimate.distanceTo(truth), 0.08);
  EXPECT_LT(inSensorwardLaserFrame(r.estimate).distanceTo(inSensorwardLaserFrame(truth)), 0.05);
}

TEST(Calibration, CancelledBetweenMovesItReturnsWithTheRobotAtRest) {
  Result<std::unique_ptr<EmulatedCalibrationCell>> cell = EmulatedCalibrationCell::create({});
  ASSERT_TRUE(cell.ok());
  Result<std::unique_ptr<ICalibration>> procedure =
      makeReferenceCalibration(CalibrationProcedure::kLaserTool, (*cell)->setup());
  ASSERT_TRUE(procedure.ok());
  std::atomic<bool> cancel{false};
  int images_after_cancel = 0;
  CalibrationControl control;
  control.on_iteration = [&](const CalibrationIteration&) { cancel = true; };
  control.on_image = [&](std::string_view, const Image&) { images_after_cancel += cancel ? 1 : 0; };
  control.cancel_requested = [&] { return cancel.load(); };
  const CalibrationResult r = (*procedure)->run((*cell)->devices(), control);
  EXPECT_FALSE(r.converged);
  ASSERT_TRUE(r.error);
  EXPECT_EQ(r.error->failure, CalibrationFailure::kCancelled);
  EXPECT_EQ(r.error->step, CalibrationStep::kOrientation);
  EXPECT_EQ(r.iterations.size(), 1U);
  EXPECT_EQ(images_after_cancel, 0);  // cancelled at the next move: no further image
  const Result<RobotStatus> status = (*cell)->cell().robot().status();
  ASSERT_TRUE(status.ok());
  EXPECT_FALSE(status->moving);
  EXPECT_EQ(status->last_stop, StopReason::kCompleted);
}

TEST(SensorToolCalibration, AFirstPoseThatMissesTheObjectIsFoundBySearching) {
  // The object at the third place of table 4.5 on the robot with encoder offsets: the mounting, the
  // placement and the robot's errors together put the laser line off the object's roof face.
  EmulatedCalibrationCellConfig config;
  config.actual_model = ActualModelKind::kEncoderOffsets;
  config.scene.T_B_E_sensor = sensorObjectPlaces()[2];
  Result<std::unique_ptr<EmulatedCalibrationCell>> cell = EmulatedCalibrationCell::create(config);
  ASSERT_TRUE(cell.ok());
  SensorToolCalibrationConfig without_search = sensorToolConfig((*cell)->setup(), HandEyeSolver::kTranslation);
  without_search.search_offsets_mm.clear();
  const CalibrationResult missed = (*SensorToolCalibration::create(without_search))->run((*cell)->devices(), {});
  ASSERT_TRUE(missed.error);
  EXPECT_EQ(missed.error->failure, CalibrationFailure::kObjectNotInView);
  // With the search (the default) on a fresh cell: found, and calibrated as well as at the other
  // places (table 4.5: tenths of a millimetre off, from the robot's errors).
  const Result<CalibrationRun> run = runReferenceCalibration(CalibrationProcedure::kSensorTool, config);
  ASSERT_TRUE(run.ok());
  ASSERT_TRUE(run->result.converged) << run->result.error->describe();
  EXPECT_LT(run->result.estimate.distanceTo(run->truth), 1.5);
  EXPECT_EQ(run->result.poses.size(), defaultSensorCalibrationRotations().size());
  // A search that finds nothing says so.
  SensorToolCalibrationConfig far_off = sensorToolConfig((*cell)->setup(), HandEyeSolver::kTranslation);
  far_off.T_B_E = Pose::translation(0.0, 40.0, 0.0) * far_off.T_B_E;
  Result<std::unique_ptr<EmulatedCalibrationCell>> fresh = EmulatedCalibrationCell::create(config);
  ASSERT_TRUE(fresh.ok());
  const CalibrationResult lost = (*SensorToolCalibration::create(far_off))->run((*fresh)->devices(), {});
  ASSERT_TRUE(lost.error);
  EXPECT_EQ(lost.error->failure, CalibrationFailure::kObjectNotInView);
  EXPECT_NE(lost.error->describe().find("nor at any of the 10 search offsets"), std::string::npos)
      << lost.error->describe();
}

TEST(Calibration, AnObjectOutOfSightIsATypedErrorOfItsStep) {
  Result<std::unique_ptr<EmulatedCalibrationCell>> cell = EmulatedCalibrationCell::create({});
  ASSERT_TRUE(cell.ok());
  CalibrationSetup setup = (*cell)->setup();
  setup.T_B_E_sensor = Pose::translation(0.0, 40.0, 0.0) * setup.T_B_E_sensor;
  setup.T_B_R_laser = Pose::translation(30.0, 0.0, 0.0) * setup.T_B_R_laser;
  const CalibrationResult sensor =
      (*makeReferenceCalibration(CalibrationProcedure::kSensorTool, setup))->run((*cell)->devices(), {});
  ASSERT_TRUE(sensor.error);
  EXPECT_EQ(sensor.error->step, CalibrationStep::kSensorPoses);
  EXPECT_EQ(sensor.error->failure, CalibrationFailure::kObjectNotInView);
  const CalibrationResult laser =
      (*makeReferenceCalibration(CalibrationProcedure::kLaserTool, setup))->run((*cell)->devices(), {});
  ASSERT_TRUE(laser.error);
  EXPECT_EQ(laser.error->step, CalibrationStep::kOrientation);
  EXPECT_EQ(laser.error->failure, CalibrationFailure::kSpotNotFound);
  EXPECT_NE(laser.error->describe().find("orientation: spot-not-found: no spot of gray level 60"), std::string::npos);
  // Without the devices a procedure needs: an invalid configuration, nothing moved.
  CalibrationCell no_camera = (*cell)->devices();
  no_camera.camera = nullptr;
  const CalibrationResult blind =
      (*makeReferenceCalibration(CalibrationProcedure::kLaserTool, (*cell)->setup()))->run(no_camera, {});
  ASSERT_TRUE(blind.error);
  EXPECT_EQ(blind.error->failure, CalibrationFailure::kInvalidConfig);
  EXPECT_FALSE(makeReferenceCalibration(CalibrationProcedure::kCombined, (*cell)->setup()).ok());
  LaserToolCalibrationConfig bad = laserToolConfig((*cell)->setup());
  bad.rotation_count = 1;
  const auto refused = LaserToolCalibration::create(bad);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().kind(), ErrorKind::kInvalidArgument);
  EXPECT_NE(std::string(refused.error().message()).find("rotation_count 1"), std::string::npos);
}

}  // namespace
}  // namespace rlw
