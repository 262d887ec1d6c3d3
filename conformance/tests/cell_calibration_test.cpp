// cell_calibration_test.cpp — the checks of Cell.Calibration (thesis ch. 4) on deliberately broken
// implementations and cells: an implementation off by a tenth of a millimetre fails the accuracy
// and nothing else; one that does not converge fails the convergence; one whose results wander
// fails the repeatability; a cell without truth leaves the accuracy not verified, never passed; a
// cell that cannot make robot errors leaves the combined check with them not verified.
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "rlw/calibration/calibration_setup.hpp"
#include "rlw/core/units.hpp"
#include "rlw/conformance/calibration_cell_under_test.hpp"
#include "rlw/conformance/cell_calibration_checks.hpp"
#include "rlw/emulator/emulated_calibration_cell.hpp"

namespace rlw::conformance {
namespace {

// The emulated calibration cell, with or without telling its truth, with or without robot errors.
CalibrationCellFactory emulatedCalibrationCell(bool tells_truth, bool can_make_robot_errors) {
  return [=](const CalibrationConditions& conditions) -> Result<CalibrationCellUnderTest> {
    if (conditions.robot_errors == RobotErrors::kPresent && !can_make_robot_errors) {
      return Error(ErrorKind::kUnsupported, "this cell has no robot errors to offer");
    }
    EmulatedCalibrationCellConfig config;
    config.seed = conditions.seed;
    config.actual_model =
        conditions.robot_errors == RobotErrors::kPresent ? ActualModelKind::kEncoderOffsets : ActualModelKind::kNominal;
    Result<std::unique_ptr<EmulatedCalibrationCell>> made = EmulatedCalibrationCell::create(config);
    if (!made.ok()) return made.error();
    const std::shared_ptr<EmulatedCalibrationCell> cell(std::move(*made));
    CalibrationCellUnderTest out;
    out.devices = cell->devices();
    out.setup = cell->setup();
    if (tells_truth) {
      out.truth.T_N_L = cell->truth().tools.T_N_L;
      out.truth.T_N_S = cell->truth().tools.T_N_S;
      out.truth.T_L_S = cell->truth().T_L_S;
    }
    out.key = std::string(toString(config.actual_model)) + " seed " + std::to_string(conditions.seed);
    out.owner = cell;
    return out;
  };
}

// The reference procedure with its result changed after the run.
class Altered final : public ICalibration {
 public:
  Altered(std::unique_ptr<ICalibration> reference, std::function<void(CalibrationResult&)> alter)
      : reference_(std::move(reference)), alter_(std::move(alter)) {}
  CalibrationProcedure procedure() const noexcept override { return reference_->procedure(); }
  std::string_view implementation() const noexcept override { return "altered"; }
  CalibrationResult run(const CalibrationCell& cell, const CalibrationControl& control) override {
    CalibrationResult r = reference_->run(cell, control);
    alter_(r);
    return r;
  }

 private:
  std::unique_ptr<ICalibration> reference_;
  std::function<void(CalibrationResult&)> alter_;
};

CalibrationImplementation alteredReference(std::function<void(CalibrationResult&)> alter) {
  return [alter](CalibrationProcedure procedure, const CalibrationSetup& setup,
                 const std::optional<LaserToolOutput>& laser) -> Result<std::unique_ptr<ICalibration>> {
    Result<std::unique_ptr<ICalibration>> reference = referenceImplementation()(procedure, setup, laser);
    if (!reference.ok()) return reference.error();
    return std::unique_ptr<ICalibration>(new Altered(std::move(*reference), alter));
  };
}

// Each parameter is named differently: the checks keep calibrations by robot, implementation and sensor.
NamedCalibrationCell cellWith(const std::string& implementation, CalibrationImplementation implement,
                              bool tells_truth = true, bool can_make_robot_errors = true) {
  return {"rx90", implementation, "emulator", emulatedCalibrationCell(tells_truth, can_make_robot_errors),
          std::move(implement)};
}

TEST(CellCalibrationChecks, TheReferenceOnTheEmulatedCellPasses) {
  const NamedCalibrationCell cell = cellWith("reference", referenceImplementation());
  const CheckOutcome converges = checkCalibrationConverges(cell, CalibrationProcedure::kSensorTool);
  EXPECT_TRUE(converges.passed());
  ASSERT_NE(converges.find("final_correction_mm_hand_eye"), nullptr);
  const CheckOutcome accuracy = checkCalibrationAccuracy(cell, CalibrationProcedure::kSensorTool);
  EXPECT_TRUE(accuracy.passed());
  EXPECT_FALSE(accuracy.skipped);
  ASSERT_NE(accuracy.find("position_error_mm"), nullptr);
  EXPECT_LT(accuracy.find("position_error_mm")->value, 0.02);
}

TEST(CellCalibrationChecks, ATenthOfAMillimetreOffFailsTheAccuracyOnly) {
  const NamedCalibrationCell cell =
      cellWith("offset", alteredReference([](CalibrationResult& r) { r.estimate = r.estimate * Pose::translation(0.1, 0.0, 0.0); }));
  const CheckOutcome accuracy = checkCalibrationAccuracy(cell, CalibrationProcedure::kSensorTool);
  EXPECT_FALSE(accuracy.passed());
  ASSERT_NE(accuracy.find("position_error_mm"), nullptr);
  EXPECT_GT(accuracy.find("position_error_mm")->value, 0.08);
  EXPECT_TRUE(checkCalibrationConverges(cell, CalibrationProcedure::kSensorTool).passed());
  EXPECT_TRUE(checkCalibrationResiduals(cell, CalibrationProcedure::kSensorTool).passed());
}

TEST(CellCalibrationChecks, ASensorFoundAsideOfItsPlaceAboutTheBeamFailsTheCombinedAccuracy) {
  // The sensor's origin moved 0.5° about the beam (0.48 mm aside at its 55 mm), its frame not
  // turned: in the sensor-ward frame no position error, but the sensor's frame turned by 0.5°
  // against the beam–sensor plane, which the rotation threshold catches. (Turning the whole of
  // T_L_S about the beam is only another x axis of L: the same in L', rightly.)
  const NamedCalibrationCell cell = cellWith("aside", alteredReference([](CalibrationResult& r) {
    if (r.procedure != CalibrationProcedure::kCombined) return;
    const Eigen::Vector3d p = r.estimate.position();
    const Eigen::Vector3d moved = Pose::rotZ(degToRad(0.5)).transformPoint(p);
    r.estimate = Pose::translation(moved - p) * r.estimate;
  }));
  const CheckOutcome accuracy = checkCalibrationAccuracy(cell, CalibrationProcedure::kCombined);
  EXPECT_FALSE(accuracy.passed());
  ASSERT_NE(accuracy.find("position_error_mm"), nullptr);
  EXPECT_LT(accuracy.find("position_error_mm")->value, 0.05);
  ASSERT_NE(accuracy.find("rotation_error_deg"), nullptr);
  EXPECT_GT(accuracy.find("rotation_error_deg")->value, kCombinedRotationErrorDeg);
  EXPECT_GT(accuracy.find("laser_tool_frame_position_error_mm")->value, 0.4);
}

TEST(CellCalibrationChecks, ACalibrationThatDoesNotConvergeFails) {
  const NamedCalibrationCell cell = cellWith("unconverged", alteredReference([](CalibrationResult& r) {
    r.converged = false;
    r.error = CalibrationError{CalibrationStep::kHandEye, CalibrationFailure::kNoConvergence,
                               Error(ErrorKind::kTimeout, "still moving")};
    // Its corrections grow: the last one is the first one doubled.
    CalibrationIteration worse = r.iterations.front();
    worse.iteration = static_cast<int>(r.iterations.size()) + 1;
    worse.correction_mm *= 2.0;
    r.iterations.push_back(worse);
  }));
  const CheckOutcome o = checkCalibrationConverges(cell, CalibrationProcedure::kSensorTool);
  EXPECT_FALSE(o.passed());
  ASSERT_FALSE(o.problems.empty());
  EXPECT_NE(o.problems.front().find("did not converge"), std::string::npos) << o.problems.front();
  ASSERT_NE(o.find("final_correction_mm_hand_eye"), nullptr);
  EXPECT_GT(o.find("final_correction_mm_hand_eye")->value, 0.02);
}

TEST(CellCalibrationChecks, ResultsThatWanderFailTheRepeatability) {
  // Each run 0.05 mm further along x than the one before: 0.225 mm from their mean at the ends.
  auto runs = std::make_shared<int>(0);
  const NamedCalibrationCell cell = cellWith("wandering", alteredReference([runs](CalibrationResult& r) {
    r.estimate = r.estimate * Pose::translation(0.05 * (*runs)++, 0.0, 0.0);
  }));
  const CheckOutcome o = checkCalibrationRepeats(cell, CalibrationProcedure::kSensorTool);
  EXPECT_FALSE(o.passed());
  ASSERT_NE(o.find("position_spread_mm"), nullptr);
  EXPECT_NEAR(o.find("position_spread_mm")->value, 0.225, 0.02);
  ASSERT_NE(o.find("runs"), nullptr);
  EXPECT_EQ(o.find("runs")->value, 10.0);
}

TEST(CellCalibrationChecks, WithoutTheTruthTheAccuracyIsNotVerifiedNeverPassed) {
  const NamedCalibrationCell cell = cellWith("truthless", referenceImplementation(), /*tells_truth=*/false);
  const CheckOutcome accuracy = checkCalibrationAccuracy(cell, CalibrationProcedure::kSensorTool);
  ASSERT_TRUE(accuracy.skipped);
  EXPECT_NE(accuracy.skipped->find("not verified"), std::string::npos) << *accuracy.skipped;
  EXPECT_EQ(accuracy.find("position_error_mm"), nullptr);
  // What needs no truth is still checked.
  const CheckOutcome converges = checkCalibrationConverges(cell, CalibrationProcedure::kSensorTool);
  EXPECT_FALSE(converges.skipped);
  EXPECT_TRUE(converges.passed());
}

TEST(CellCalibrationChecks, ACellWithoutRobotErrorsLeavesTheCombinedCheckWithThemNotVerified) {
  const NamedCalibrationCell cell =
      cellWith("errorless", referenceImplementation(), /*tells_truth=*/true, /*can_make_robot_errors=*/false);
  const CheckOutcome o = checkCalibrationAccuracy(cell, CalibrationProcedure::kCombined);
  ASSERT_TRUE(o.skipped);
  EXPECT_NE(o.skipped->find("not verified"), std::string::npos) << *o.skipped;
  EXPECT_EQ(o.find("position_error_with_robot_errors_mm"), nullptr);
}

}  // namespace
}  // namespace rlw::conformance
