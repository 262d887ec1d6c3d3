// cell_calibration_checks.cpp — the checks of the profile Cell.Calibration
// (rlw/conformance/cell_calibration_checks.hpp; definitions in docs/conformance.md).
#include "rlw/conformance/cell_calibration_checks.hpp"

#include <cmath>
#include <map>
#include <mutex>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "rlw/calibration/sensorward_laser_frame.hpp"
#include "rlw/conformance/figure_recorder.hpp"
#include "rlw/core/units.hpp"
#include "rlw/geometry/quaternion.hpp"

namespace rlw::conformance {
namespace {

// One calibration the checks asked for, and the truth of what it found where the cell knows it.
struct CalibrationOutcome {
  CalibrationResult result;
  std::optional<Pose> truth;
  std::string cell_key;
};

std::optional<Pose> truthOf(const CalibrationCellTruth& truth, CalibrationProcedure procedure) {
  switch (procedure) {
    case CalibrationProcedure::kLaserTool: return truth.T_N_L;
    case CalibrationProcedure::kSensorTool: return truth.T_N_S;
    case CalibrationProcedure::kCombined: return truth.T_L_S;
  }
  return std::nullopt;
}

// Records, once per test, the robot and the sensor adapter a cell reports.
void recordCell(const NamedCalibrationCell& param, const CalibrationCellUnderTest& cell) {
  const std::string id = currentTestId();
  if (id.empty() || FigureRecorder::instance().sensor(id)) return;
  const Result<RobotInfo> robot = cell.devices.robot->info();
  const Result<SensorInfo> sensor = cell.devices.sensor != nullptr ? cell.devices.sensor->info()
                                                                   : Result<SensorInfo>(Error(ErrorKind::kNotFound, ""));
  if (!robot.ok() || !sensor.ok()) return;
  const std::string suite = testing::UnitTest::GetInstance()->current_test_info()->test_suite_name();
  FigureRecorder::instance().recordAdapter(id, AdapterReport{suite.substr(0, suite.find('/')), param.robot,
                                                             robot->adapter_name, robot->adapter_version, robot->spec.name});
  FigureRecorder::instance().recordSensor(id, SensorReport{param.sensor, sensor->adapter_name, sensor->adapter_version});
}

std::string conditionsText(const CalibrationConditions& c) {
  const char* robot = c.robot_errors == RobotErrors::kNone      ? "without robot errors"
                      : c.robot_errors == RobotErrors::kPresent ? "with robot errors"
                                                                : "with its own robot";
  return fmt::format("{}, seed {}", robot, c.seed);
}

// The calibrations made so far in this process, by parameter, procedure, cell and prior.
class CalibrationMemo {
 public:
  static CalibrationMemo& instance() {
    static CalibrationMemo memo;
    return memo;
  }

  // The procedure's calibration of a fresh cell under `conditions`; the combined procedure gets the
  // laser tool calibration of a cell under `laser_conditions` (by default the same) as its prior.
  // Errors: the cell could not be made (kUnsupported: it cannot make the conditions), the
  // implementation could not be made.
  Result<CalibrationOutcome> get(const NamedCalibrationCell& param, CalibrationProcedure procedure,
                                 const CalibrationConditions& conditions,
                                 const std::optional<CalibrationConditions>& laser_conditions = std::nullopt) {
    const CalibrationConditions prior_conditions = laser_conditions.value_or(conditions);
    const std::string id = param.robot + "/" + param.implementation + "/" + param.sensor;
    const AskedKey asked{id, procedure, conditions.robot_errors, conditions.seed,
                         procedure == CalibrationProcedure::kCombined ? prior_conditions.robot_errors : RobotErrors::kCellsOwn,
                         procedure == CalibrationProcedure::kCombined ? prior_conditions.seed : 0};
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (const auto it = asked_.find(asked); it != asked_.end()) return it->second;
    }
    // The prior first, on a cell of its own made and given up before this one: a test cell served
    // over the wire makes one cell at a time (the adapter "remote").
    std::optional<LaserToolOutput> prior;
    std::string prior_key;
    if (procedure == CalibrationProcedure::kCombined) {
      Result<CalibrationOutcome> laser = get(param, CalibrationProcedure::kLaserTool, prior_conditions);
      if (!laser.ok()) return laser.error();
      const Result<LaserToolOutput> output = laserToolOutput(laser->result);
      if (!output.ok()) {
        return Error::format(ErrorKind::kRefused, "the laser tool calibration the combined one needs failed: {}",
                             laser->result.error ? laser->result.error->describe() : std::string(output.error().message()));
      }
      prior = *output;
      prior_key = laser->cell_key;
    }
    Result<CalibrationCellUnderTest> cell = param.make(conditions);
    if (!cell.ok()) return cell.error();
    if (cell->devices.robot == nullptr || cell->devices.clock == nullptr) {
      return Error(ErrorKind::kInternal, "the calibration cell factory gave no robot or clock");
    }
    recordCell(param, *cell);
    // Conditions the factory makes into the same cell (its own robot and none, on an emulator) give
    // the same calibration.
    const Key key{id, procedure, cell->key, prior_key};
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (const auto it = done_.find(key); it != done_.end()) {
        asked_.emplace(asked, it->second);
        return it->second;
      }
    }
    Result<std::unique_ptr<ICalibration>> implementation = param.implement(procedure, cell->setup, prior);
    if (!implementation.ok()) {
      return Error::format(implementation.error().kind(), "the implementation under test could not be made: {}",
                           implementation.error().message());
    }
    CalibrationOutcome outcome;
    outcome.result = (*implementation)->run(cell->devices, CalibrationControl{});
    outcome.truth = truthOf(cell->truth, procedure);
    outcome.cell_key = cell->key;
    std::lock_guard<std::mutex> lock(mutex_);
    done_.emplace(key, outcome);
    asked_.emplace(asked, outcome);
    return outcome;
  }

 private:
  // The parameter is named by its robot, implementation and sensor (googletest copies it per test).
  using Key = std::tuple<std::string, CalibrationProcedure, std::string, std::string>;
  using AskedKey = std::tuple<std::string, CalibrationProcedure, RobotErrors, std::uint64_t, RobotErrors, std::uint64_t>;
  std::mutex mutex_;
  std::map<Key, CalibrationOutcome> done_;
  std::map<AskedKey, CalibrationOutcome> asked_;
};

// The calibration or, in `o`, why not: a skip for conditions the cell cannot make.
std::optional<CalibrationOutcome> calibrate(const NamedCalibrationCell& param, CalibrationProcedure procedure,
                                            const CalibrationConditions& conditions, CheckOutcome& o,
                                            const std::optional<CalibrationConditions>& laser_conditions = std::nullopt) {
  Result<CalibrationOutcome> made = CalibrationMemo::instance().get(param, procedure, conditions, laser_conditions);
  if (made.ok()) return std::move(*made);
  if (made.error().kind() == ErrorKind::kUnsupported) {
    o.skipped = fmt::format("not verified: the cell cannot be made {}: {}", conditionsText(conditions),
                            made.error().message());
  } else {
    o.problems.push_back(fmt::format("{} calibration {}: {}", toString(procedure), conditionsText(conditions),
                                     made.error().describe()));
  }
  return std::nullopt;
}

std::string figureName(std::string_view what, CalibrationStep step) {
  std::string name = fmt::format("{}_{}", what, toString(step));
  for (char& c : name) {
    if (c == '-') c = '_';
  }
  return name;
}

}  // namespace

StepThreshold convergenceThreshold(CalibrationStep step) noexcept {
  switch (step) {
    case CalibrationStep::kHandEye: return {0.02, 0.25};
    case CalibrationStep::kFocusNormal: return {0.01, 0.01};
    default: return {0.01, 0.01};
  }
}

ProcedureThresholds procedureThresholds(CalibrationProcedure procedure) noexcept {
  switch (procedure) {
    case CalibrationProcedure::kLaserTool: return {0.03, 0.02, 0.05, 0.05};
    case CalibrationProcedure::kSensorTool: return {0.02, 0.1, 0.02, -1.0};
    case CalibrationProcedure::kCombined: return {0.05, 0.2, 0.1, -1.0};
  }
  return {0.0, 0.0, 0.0, -1.0};
}

CheckOutcome checkCalibrationConverges(const NamedCalibrationCell& cell, CalibrationProcedure procedure) {
  CheckOutcome o;
  const std::optional<CalibrationOutcome> run = calibrate(cell, procedure, CalibrationConditions{}, o);
  if (!run) return o;
  const CalibrationResult& r = run->result;
  if (!r.converged) {
    o.problems.push_back(fmt::format("the {} calibration did not converge: {}", toString(procedure),
                                     r.error ? r.error->describe() : std::string("no error given")));
  }
  if (r.iterations.empty()) o.problems.push_back("the calibration reported no iteration");
  // Per step, in the order the steps ran: the iterations, the last correction, and how the
  // corrections fell while they were above the threshold.
  std::vector<CalibrationStep> steps;
  for (const CalibrationIteration& it : r.iterations) {
    if (steps.empty() || steps.back() != it.step) steps.push_back(it.step);
  }
  for (const CalibrationStep step : steps) {
    std::vector<const CalibrationIteration*> its;
    for (const CalibrationIteration& it : r.iterations) {
      if (it.step == step) its.push_back(&it);
    }
    const std::string where = fmt::format("{} {}", toString(procedure), toString(step));
    o.add({figureName("iterations", step), static_cast<double>(its.size()), std::nullopt, where});
    if (its.size() < 2) continue;  // measured once, not iterated: nothing converges
    const StepThreshold t = convergenceThreshold(step);
    const CalibrationIteration& last = *its.back();
    o.add({figureName("final_correction_mm", step), last.correction_mm, t.correction_mm, where});
    o.add({figureName("final_correction_deg", step), radToDeg(last.correction_rad), t.correction_deg, where});
    const auto size = [&](const CalibrationIteration& i) {
      return std::max(i.correction_mm / t.correction_mm, radToDeg(i.correction_rad) / t.correction_deg);
    };
    Series convergence{"calibration convergence", std::string(toString(step)), "iteration",
                       "correction / its threshold (converged below 1)", {}, {}, true, true};
    for (const CalibrationIteration* it : its) {
      convergence.x.push_back(static_cast<double>(it->iteration));
      convergence.y.push_back(size(*it));
    }
    o.addSeries(std::move(convergence));
    double growth = 0.0;
    std::string grew_at = where;
    for (std::size_t k = 0; k + 1 < its.size(); ++k) {
      if (size(*its[k]) < 1.0) break;  // below the threshold: converged there
      const double ratio = size(*its[k + 1]) / size(*its[k]);
      if (ratio > growth) {
        growth = ratio;
        grew_at = fmt::format("{}, iteration {} to {}", where, its[k]->iteration, its[k + 1]->iteration);
      }
    }
    o.add({figureName("correction_ratio", step), growth, 0.999, grew_at});
  }
  return o;
}

CheckOutcome checkCalibrationResiduals(const NamedCalibrationCell& cell, CalibrationProcedure procedure) {
  CheckOutcome o;
  const std::optional<CalibrationOutcome> run = calibrate(cell, procedure, CalibrationConditions{}, o);
  if (!run) return o;
  if (run->result.residuals.empty()) o.problems.push_back("the calibration reported no residual");
  for (const CalibrationResidual& res : run->result.residuals) {
    o.add({"residual_" + res.name, res.value, res.threshold, std::string(toString(procedure))});
  }
  if (!run->result.converged) {
    o.problems.push_back(fmt::format("the calibration did not converge: {}",
                                     run->result.error ? run->result.error->describe() : std::string("no error")));
  }
  return o;
}

CheckOutcome checkCalibrationRepeats(const NamedCalibrationCell& cell, CalibrationProcedure procedure) {
  CheckOutcome o;
  std::vector<Pose> found;
  for (int seed = 1; seed <= kCalibrationRepeats; ++seed) {
    CalibrationConditions conditions;
    conditions.seed = static_cast<std::uint64_t>(seed);
    const std::optional<CalibrationOutcome> run = calibrate(cell, procedure, conditions, o);
    if (!run) return o;
    if (!run->result.converged) {
      o.problems.push_back(fmt::format("seed {}: did not converge: {}", seed,
                                       run->result.error ? run->result.error->describe() : std::string("no error")));
      continue;
    }
    found.push_back(run->result.estimate);
  }
  if (found.size() < 2) return o;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  std::vector<Eigen::Quaterniond> q;
  for (const Pose& p : found) {
    mean += p.position();
    q.push_back(p.orientation());
  }
  mean /= static_cast<double>(found.size());
  const Result<Eigen::Quaterniond> mean_q = averageQuaternions(q);
  if (!mean_q.ok()) {
    o.problems.push_back(std::string(mean_q.error().message()));
    return o;
  }
  const Pose average(mean, *mean_q);
  double spread_mm = 0.0;
  double spread_rad = 0.0;
  int worst_mm = 0;
  int worst_rad = 0;
  for (std::size_t i = 0; i < found.size(); ++i) {
    if (found[i].distanceTo(average) > spread_mm) {
      spread_mm = found[i].distanceTo(average);
      worst_mm = static_cast<int>(i) + 1;
    }
    if (found[i].angleTo(average) > spread_rad) {
      spread_rad = found[i].angleTo(average);
      worst_rad = static_cast<int>(i) + 1;
    }
  }
  const ProcedureThresholds t = procedureThresholds(procedure);
  o.add({"runs", static_cast<double>(found.size()), std::nullopt, fmt::format("{} seeds", kCalibrationRepeats)});
  o.add({"position_spread_mm", spread_mm, t.spread_mm, fmt::format("run {} from the mean of {}", worst_mm, found.size())});
  o.add({"rotation_spread_deg", radToDeg(spread_rad), t.spread_deg,
         fmt::format("run {} from the mean of {}", worst_rad, found.size())});
  return o;
}

CheckOutcome checkCalibrationAccuracy(const NamedCalibrationCell& cell, CalibrationProcedure procedure) {
  CheckOutcome o;
  const ProcedureThresholds t = procedureThresholds(procedure);
  CalibrationConditions without;
  without.robot_errors = RobotErrors::kNone;
  const std::optional<CalibrationOutcome> run = calibrate(cell, procedure, without, o);
  if (!run) return o;
  if (!run->truth) {
    o.skipped = fmt::format("not verified: the cell does not know the true {} (an emulator does)",
                            transformName(procedure));
    return o;
  }
  if (!run->result.converged) {
    o.problems.push_back(fmt::format("the calibration did not converge: {}",
                                     run->result.error ? run->result.error->describe() : std::string("no error")));
  }
  const std::string where = fmt::format("{} without robot errors", transformName(procedure));
  if (procedure != CalibrationProcedure::kCombined) {
    o.add({"position_error_mm", run->result.estimate.distanceTo(*run->truth), t.error_mm, where});
    o.add({"rotation_error_deg", radToDeg(run->result.estimate.angleTo(*run->truth)),
           t.error_deg >= 0.0 ? std::optional<double>(t.error_deg) : std::nullopt, where});
    return o;
  }
  // T_L_S is compared in the sensor-ward laser frame (thesis 3.4: x_L toward the sensor), which the
  // head defines; in the laser tool's own frame its x axis is the flange's, and a robot error that
  // turns the wrist turns it (docs/calibration.md). That figure is kept, checked only without robot errors.
  // In L' the sensor's place about the beam is its frame's turn: the rotation is thresholded too.
  // Without robot errors the laser tool's frame is the truth's, and the figure in it holds as well.
  const auto addCombined = [&](const CalibrationOutcome& c, const std::string& suffix, const std::string& about,
                               bool laser_frame_checked) {
    const Pose estimate = inSensorwardLaserFrame(c.result.estimate);
    const Pose truth = inSensorwardLaserFrame(*c.truth);
    o.add({"position_error" + suffix + "_mm", estimate.distanceTo(truth), t.error_mm, about + ", in the sensor-ward laser frame"});
    o.add({"rotation_error" + suffix + "_deg", radToDeg(estimate.angleTo(truth)), kCombinedRotationErrorDeg,
           about + ", in the sensor-ward laser frame"});
    o.add({"laser_tool_frame_position_error" + suffix + "_mm", c.result.estimate.distanceTo(*c.truth),
           laser_frame_checked ? std::optional<double>(t.error_mm) : std::nullopt,
           about + ", in the frame of the laser tool it started from"});
  };
  addCombined(*run, "", where, true);
  // The combined transform with robot errors: its own measurement, given the laser tool as found
  // without them (the thesis' claim: no robot motion enters it), then end to end, the laser tool
  // found on the same robot.
  CalibrationConditions with;
  with.robot_errors = RobotErrors::kPresent;
  CheckOutcome with_errors;
  const std::optional<CalibrationOutcome> robot = calibrate(cell, procedure, with, with_errors, without);
  if (!robot) {
    // Without robot errors it was measured; with them it cannot be: the check is not verified.
    o.skipped = with_errors.skipped;
    for (const std::string& p : with_errors.problems) o.problems.push_back(p);
    return o;
  }
  if (!robot->truth) return o;
  if (!robot->result.converged) {
    o.problems.push_back(fmt::format("with robot errors the calibration did not converge: {}",
                                     robot->result.error ? robot->result.error->describe() : std::string("no error")));
  }
  addCombined(*robot, "_with_robot_errors", "T_L_S with robot errors, the laser tool found without them", false);
  const std::optional<CalibrationOutcome> end_to_end = calibrate(cell, procedure, with, with_errors);
  if (!end_to_end || !end_to_end->truth) return o;
  if (!end_to_end->result.converged) {
    o.problems.push_back(fmt::format("end to end with robot errors the calibration did not converge: {}",
                                     end_to_end->result.error ? end_to_end->result.error->describe()
                                                              : std::string("no error")));
    return o;
  }
  addCombined(*end_to_end, "_end_to_end", "T_L_S and the laser tool it started from, both with robot errors",
              false);
  return o;
}

}  // namespace rlw::conformance
