// cell_sync_test.cpp — the Cell.Sync checks can fail and can skip: the pairing figures on a
// synthetic run catch a result placed at its neighbour's image; an ISensor decorator around the
// emulated sensor that numbers its results itself (as a host pairing by arrival would) fails the
// loss check; without the truth the delay check reports its figure and skips; a cell that cannot
// make a condition, or a sensor that does not run free, skips with the reason. And the runner
// runs the checks selected of the profile for a robot with a sensor, and refuses what it cannot run.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "rlw/conformance/cell_sync_checks.hpp"
#include "rlw/conformance/certificate_json.hpp"
#include "rlw/conformance/certificate_verification.hpp"
#include "rlw/conformance/runner.hpp"
#include "rlw/conformance/sync_figures.hpp"
#include "rlw/conformance/sync_run.hpp"
#include "rlw/emulator/emulated_cell.hpp"

namespace rlw::conformance::test {
namespace {

// ---- the figures on a synthetic run ----------------------------------------------------------

// The sensor's s_y at image i of the synthetic runs: 20 µm further each image (4 mm/s), more than
// the 16.75 µm that noise and quantisation allow.
double syntheticSy(std::uint64_t image) { return 0.1 + 0.02 * static_cast<double>(image); }

// Triggers every 5 ms from t = 0, one onsheet result per trigger, the delay found 4.9 ms; the
// truth has every image 4.9 ms after its trigger.
SyncRun syntheticRun(std::size_t n) {
  SyncRun run;
  run.name = "synthetic";
  run.sensor.spec = LaserLineSensorSpec::falldorfS5A();
  run.settings.trigger_rate_hz = 200.0;
  run.analysis.delay.delay_ns = 4'900'000;
  for (std::size_t i = 0; i < n; ++i) {
    const auto t = static_cast<Nanoseconds>(i) * 5'000'000;
    run.record.triggers.push_back({i, t});
    SensorResult r;
    r.trigger_index = i;
    r.t_received_ns = t + 12'000'000;
    r.features = {true, 0.0, syntheticSy(i), 0.0, 0.0};
    run.record.results.push_back(r);
  }
  run.analysis.results = n;
  run.analysis.placed = n;
  return run;
}

CellTruth syntheticTruth() {
  CellTruth truth;
  truth.delay_ns = 4'900'000;
  truth.acquisition = [](std::uint64_t i) -> std::optional<KnownAcquisition> {
    if (i >= 100) return std::nullopt;
    return KnownAcquisition{static_cast<Nanoseconds>(i) * 5'000'000 + 4'900'000,
                            {true, 0.0, syntheticSy(i), 0.0, 0.0}};
  };
  return truth;
}

TEST(SyncFigures, CorrectPairingPassesEveryFigure) {
  const SyncRun run = syntheticRun(100);
  const PairingFigures p = pairingFigures(run, syntheticTruth());
  EXPECT_EQ(p.mispaired.value, 0.0);
  EXPECT_LT(p.time_error.value, 1e-9);
  EXPECT_EQ(p.time_error.threshold, 2.5);  // half of the 5 ms trigger period
  EXPECT_LT(p.feature_error.value, 1e-9);
  EXPECT_DOUBLE_EQ(*p.feature_error.threshold, 10.0 + 6.25 + 0.5);  // table 3.1: noise + half a step of s_y
  EXPECT_TRUE(unaccountedResults(run).passed());
  EXPECT_EQ(resultsLost(run).value, 0.0);
  EXPECT_TRUE(resultsLostMiscount(run, 0).passed());
}

TEST(SyncFigures, ResultsNumberedByArrivalAfterALossCarryTheirNeighboursImage) {
  SyncRun run = syntheticRun(100);
  for (std::size_t i = 41; i < 100; ++i) run.record.results[i].trigger_index = i - 1;
  run.record.results.erase(run.record.results.begin() + 40);  // result 40 lost
  run.analysis.results = 99;
  run.analysis.placed = 99;
  const PairingFigures p = pairingFigures(run, syntheticTruth());
  // Each is placed where the image its index names was (the time agrees) but shows the next one.
  EXPECT_EQ(p.mispaired.value, 59.0);
  EXPECT_NE(p.mispaired.where.find("first: result 40"), std::string::npos) << p.mispaired.where;
  EXPECT_NEAR(p.feature_error.value, 20.0, 1e-6);
  EXPECT_FALSE(p.feature_error.passed());
  EXPECT_TRUE(p.time_error.passed());
  EXPECT_EQ(resultsLost(run).value, 1.0);
  EXPECT_TRUE(resultsLostMiscount(run, 1).passed());
  EXPECT_FALSE(resultsLostMiscount(run, 0).passed());
}

TEST(SyncFigures, TriggerTimesOfTheWrongTriggerAreMispaired) {
  // The robot reports trigger i with the time it sent trigger i + 1, from trigger 50 on.
  SyncRun run = syntheticRun(100);
  for (std::size_t i = 50; i < 100; ++i) run.record.triggers[i].t_ns += 5'000'000;
  const PairingFigures p = pairingFigures(run, syntheticTruth());
  EXPECT_EQ(p.mispaired.value, 50.0);
  EXPECT_NEAR(p.time_error.value, 5.0, 1e-9);
  EXPECT_FALSE(p.time_error.passed());
  EXPECT_TRUE(p.feature_error.passed());
}

TEST(SyncFigures, AnIndexThatNamesNoImageIsMispaired) {
  const SyncRun run = syntheticRun(101);  // the truth knows images 0 to 99 only
  const PairingFigures p = pairingFigures(run, syntheticTruth());
  EXPECT_EQ(p.mispaired.value, 1.0);
  EXPECT_NE(p.mispaired.where.find("names no image"), std::string::npos) << p.mispaired.where;
}

TEST(SyncFigures, UnaccountedResultsAndTheCostOfFreeRunning) {
  SyncRun run = syntheticRun(10);
  run.analysis.placed = 7;
  run.analysis.dropped = 2;
  const Figure unaccounted = unaccountedResults(run);
  EXPECT_EQ(unaccounted.value, 1.0);
  EXPECT_FALSE(unaccounted.passed());
  SyncRun triggered = run;
  SyncRun free_running = run;
  triggered.analysis.residual_max_um = 30.0;
  free_running.analysis.residual_max_um = 40.0;
  EXPECT_DOUBLE_EQ(freeRunningCost(triggered, free_running).value, 0.75);
  EXPECT_FALSE(freeRunningCost(triggered, free_running).passed());
  free_running.analysis.residual_max_um = 90.0;
  EXPECT_TRUE(freeRunningCost(triggered, free_running).passed());
  EXPECT_NEAR(delayError(run, 5'000'000).value, 0.1, 1e-12);
}

// ---- broken cells ----------------------------------------------------------------------------

enum class SensorFault {
  kNone,
  kNumbersByArrival,  ///< results numbered by the order they arrive in, from the first trigger's index
  kSwapsLabels,       ///< the results of triggers 20k + 7 and 20k + 8 carry each other's index
  kNoFreeRunning,     ///< start(kFreeRunning) is kUnsupported
  kRefusesStart,      ///< start() is always kRefused
  kRepeatsResults,    ///< every tenth result is delivered twice
};

class BrokenSensor final : public ISensor {
 public:
  BrokenSensor(ISensor& inner, SensorFault fault) : inner_(inner), fault_(fault) {}

  Result<SensorInfo> info() override { return inner_.info(); }
  Status start(SensorMode mode) override {
    if (fault_ == SensorFault::kNoFreeRunning && mode == SensorMode::kFreeRunning) {
      return Error(ErrorKind::kUnsupported, "this sensor only takes triggers");
    }
    if (fault_ == SensorFault::kRefusesStart)
      return Error(ErrorKind::kRefused, "the sensor is busy elsewhere");
    return inner_.start(mode);
  }
  Status stop() override { return inner_.stop(); }
  Result<std::size_t> drainResults(std::span<SensorResult> out) override {
    const Result<std::size_t> n = inner_.drainResults(out);
    if (n.ok() && fault_ == SensorFault::kNumbersByArrival) {
      for (std::size_t i = 0; i < *n; ++i) {
        if (!next_) next_ = out[i].trigger_index;
        out[i].trigger_index = (*next_)++;
      }
    }
    if (n.ok() && fault_ == SensorFault::kSwapsLabels) {
      for (std::size_t i = 0; i < *n; ++i) {
        const std::uint64_t index = out[i].trigger_index;
        if (index % 20 == 7) out[i].trigger_index = index + 1;
        if (index % 20 == 8) out[i].trigger_index = index - 1;
      }
    }
    if (n.ok() && fault_ == SensorFault::kRepeatsResults) {
      std::size_t count = *n;
      for (std::size_t i = 0; i < *n && count < out.size(); ++i) {
        if (out[i].trigger_index % 10 == 3) out[count++] = out[i];
      }
      return count;
    }
    return n;
  }

 private:
  ISensor& inner_;
  SensorFault fault_;
  std::optional<std::uint64_t> next_;
};

struct CellOptions {
  SensorFault fault = SensorFault::kNone;
  bool with_truth = true;
  bool makes_delays = true;
  /// Each cell the factory makes has this much more delay than the one before (ms): a delay that
  /// is no constant of the cell.
  double delay_drift_ms = 0.0;
};

// The emulated RX90 cell over its line seam, as the registration file makes it, with the sensor
// behind a BrokenSensor.
CellFactory brokenCell(CellOptions options) {
  auto cells_made = std::make_shared<int>(0);
  return [options, cells_made](const CellConditions& conditions) -> Result<CellUnderTest> {
    if (conditions.delay_ms && !options.makes_delays) {
      return Error(ErrorKind::kUnsupported, "this cell's delay is what its sensor has");
    }
    struct Owner {
      std::unique_ptr<EmulatedCell> cell;
      std::unique_ptr<BrokenSensor> sensor;
    };
    EmulatedCellConfig config = EmulatedCellConfig::defaults();
    config.sensor.faults.loss_fraction = conditions.loss_fraction;
    if (conditions.delay_ms) {
      config.sensor.timing.fixed_latency_ms += *conditions.delay_ms - config.sensor.timing.meanDelayMs();
    }
    config.sensor.timing.fixed_latency_ms += options.delay_drift_ms * (*cells_made)++;
    Result<std::unique_ptr<EmulatedCell>> made = EmulatedCell::create(config);
    if (!made.ok()) return made.error();
    auto owner = std::make_shared<Owner>();
    owner->cell = std::move(*made);
    owner->sensor = std::make_unique<BrokenSensor>(owner->cell->sensor(), options.fault);
    EmulatedCell* cell = owner->cell.get();
    const SeamModel& seam = cell->config().seams.front();
    CellUnderTest out;
    out.robot = &cell->robot();
    out.sensor = owner->sensor.get();
    out.clock = cell;
    out.sensor_tool = Tool{"sensor", cell->config().T_N_S};
    out.T_B_S_start = seam.frame(seam.locationAtArcLength(0.5 * seam.length()));
    if (options.with_truth) {
      out.truth.delay_ns = cell->config().sensor.timing.meanDelayNs();
      out.truth.acquisition = [cell](std::uint64_t index) -> std::optional<KnownAcquisition> {
        for (const AcquisitionTruth& a : cell->acquisitions()) {
          if (a.trigger_index == index) return KnownAcquisition{a.t_acquisition_ns, a.ideal_features};
        }
        return std::nullopt;
      };
      out.truth.results_lost = [cell] { return cell->sensor().counters().lost; };
    }
    out.owner = owner;
    return out;
  };
}

const Figure* expectFigure(const CheckOutcome& outcome, const std::string& name) {
  const Figure* f = outcome.find(name);
  EXPECT_NE(f, nullptr) << name << " missing; problems: " << testing::PrintToString(outcome.problems);
  return f;
}

TEST(BrokenCell, SwappedLabelsAreMispaired) {
  const CheckOutcome outcome = checkLostResultsNotMispaired(brokenCell({SensorFault::kSwapsLabels}));
  EXPECT_FALSE(outcome.passed());
  const Figure* mispaired = expectFigure(outcome, "mispaired_results");
  ASSERT_NE(mispaired, nullptr);
  // 2 of every 20 results carry the wrong index; the features show it wherever the sensor moves.
  EXPECT_GT(mispaired->value, 40.0) << describe(*mispaired);
  EXPECT_LT(mispaired->value, 85.0) << describe(*mispaired);
  const Figure* features = expectFigure(outcome, "max_feature_error_um");
  ASSERT_NE(features, nullptr);
  EXPECT_GT(features->value, *features->threshold) << describe(*features);
  // The synchronised seam shows it too, without any truth: those results are placed 5 ms off.
  const Figure* residual = expectFigure(outcome, "residual_max_um");
  ASSERT_NE(residual, nullptr);
  EXPECT_GT(residual->value, kResidualMaxUm) << describe(*residual);
}

TEST(BrokenCell, ResultsNumberedByArrivalAfterLossesFailTheLossCheck) {
  // Every lost result shifts the numbers of all that follow by a trigger period: no single delay
  // aligns the results with the joints, and the estimate refuses to give one (kInconclusive).
  const CheckOutcome outcome = checkLostResultsNotMispaired(brokenCell({SensorFault::kNumbersByArrival}));
  EXPECT_FALSE(outcome.passed());
  ASSERT_EQ(outcome.problems.size(), 1U);
  EXPECT_NE(outcome.problems.front().find("inconclusive: "), std::string::npos) << outcome.problems.front();
  EXPECT_NE(outcome.problems.front().find("the series do not belong together"), std::string::npos)
      << outcome.problems.front();
}

TEST(BrokenCell, NumberingByArrivalIsHarmlessWithoutLosses) {
  const CheckOutcome outcome = checkSynchronisedResidual(brokenCell({SensorFault::kNumbersByArrival}));
  EXPECT_TRUE(outcome.passed()) << testing::PrintToString(outcome.problems);
}

TEST(BrokenCell, WithoutTheTruthTheDelayIsReportedAndTheCheckSkipped) {
  CellOptions options;
  options.with_truth = false;
  const CheckOutcome delay = checkFindsTheDelay(brokenCell(options));
  ASSERT_TRUE(delay.skipped.has_value());
  EXPECT_NE(delay.skipped->find("true delay"), std::string::npos) << *delay.skipped;
  const Figure* estimated = expectFigure(delay, "estimated_delay_ms");
  ASSERT_NE(estimated, nullptr);
  EXPECT_NEAR(estimated->value, 4.9, 0.1);
  EXPECT_EQ(delay.find("delay_error_ms"), nullptr);
  // The loss check still counts and synchronises; it cannot look at the images, so it is not
  // verified (never passed silently).
  const CheckOutcome loss = checkLostResultsNotMispaired(brokenCell(options));
  EXPECT_TRUE(loss.problems.empty()) << testing::PrintToString(loss.problems);
  ASSERT_TRUE(loss.skipped.has_value());
  EXPECT_EQ(loss.skipped->rfind("not verified: ", 0), 0U) << *loss.skipped;
  EXPECT_EQ(loss.find("mispaired_results"), nullptr);
  EXPECT_NE(loss.find("unaccounted_results"), nullptr);
  EXPECT_GT(loss.find("results_lost")->value, 0.0);
  // A delay asked for is a delay known: the other-delay check needs no truth.
  const CheckOutcome other = checkFindsAnotherDelay(brokenCell(options));
  EXPECT_TRUE(other.passed()) << testing::PrintToString(other.problems);
  EXPECT_FALSE(other.skipped.has_value());
}

TEST(BrokenCell, WithoutTheTruthTheRepeatabilityAndTheAccountingAreStillChecked) {
  CellOptions options;
  options.with_truth = false;
  const CheckOutcome repeat = checkDelayRepeatable(brokenCell(options));
  EXPECT_TRUE(repeat.passed()) << testing::PrintToString(repeat.problems);
  EXPECT_FALSE(repeat.skipped.has_value());
  for (const char* name : {"estimated_delay_run1_ms", "estimated_delay_run2_ms", "estimated_delay_run3_ms"}) {
    ASSERT_NE(repeat.find(name), nullptr) << name;
    EXPECT_NEAR(repeat.find(name)->value, 4.9, 0.1) << name;
  }
  const Figure* spread = expectFigure(repeat, "delay_spread_ms");
  ASSERT_NE(spread, nullptr);
  EXPECT_LT(spread->value, 0.5 * kDelaySpreadMs);
  const CheckOutcome accounted = checkResultsAccountedFor(brokenCell(options));
  EXPECT_TRUE(accounted.passed()) << testing::PrintToString(accounted.problems);
  EXPECT_FALSE(accounted.skipped.has_value());
  EXPECT_EQ(accounted.find("unaccounted_results")->value, 0.0);
  EXPECT_EQ(accounted.find("repeated_results")->value, 0.0);
  EXPECT_EQ(accounted.find("results_of_no_trigger")->value, 0.0);
}

TEST(BrokenCell, ADelayThatMovesFromRunToRunFailsTheRepeatability) {
  CellOptions options;
  options.with_truth = false;
  options.delay_drift_ms = 0.3;  // 0.6 ms between the first run and the third
  const CheckOutcome repeat = checkDelayRepeatable(brokenCell(options));
  EXPECT_FALSE(repeat.passed());
  const Figure* spread = expectFigure(repeat, "delay_spread_ms");
  ASSERT_NE(spread, nullptr);
  EXPECT_NEAR(spread->value, 0.6, 0.1);
}

TEST(BrokenCell, ResultsRepeatedFailTheAccounting) {
  const CheckOutcome accounted = checkResultsAccountedFor(brokenCell({SensorFault::kRepeatsResults}));
  EXPECT_FALSE(accounted.passed());
  EXPECT_TRUE(accounted.problems.empty()) << testing::PrintToString(accounted.problems);
  const Figure* repeated = expectFigure(accounted, "repeated_results");
  ASSERT_NE(repeated, nullptr);
  EXPECT_GT(repeated->value, 50.0);  // every tenth of about 800
  EXPECT_EQ(accounted.find("results_of_no_trigger")->value, 0.0);
}

TEST(BrokenCell, ConditionsTheCellCannotMakeSkipWithTheReason) {
  CellOptions options;
  options.makes_delays = false;
  const CheckOutcome other = checkFindsAnotherDelay(brokenCell(options));
  ASSERT_TRUE(other.skipped.has_value());
  EXPECT_EQ(*other.skipped,
            "not verified: the cell cannot make a delay of 7.3 ms: this cell's delay is what its sensor has");
  EXPECT_TRUE(other.figures.empty());
  options.fault = SensorFault::kNoFreeRunning;
  const CheckOutcome free_running = checkFreeRunningIsWorse(brokenCell(options));
  ASSERT_TRUE(free_running.skipped.has_value());
  EXPECT_NE(free_running.skipped->find("only takes triggers"), std::string::npos) << *free_running.skipped;
}

TEST(BrokenCell, ASensorThatWillNotStartLeavesTheTriggersOff) {
  // runSineExperiment has switched the robot's triggers on when the sensor refuses to start: it
  // must switch them off again (the cell as it was).
  const Result<CellUnderTest> cell = brokenCell({SensorFault::kRefusesStart})({});
  ASSERT_TRUE(cell.ok());
  const Result<SyncRun> run = runSync(*cell, syncSettings(SensorMode::kTriggered));
  ASSERT_FALSE(run.ok());
  EXPECT_EQ(run.error().kind(), ErrorKind::kRefused);
  EXPECT_NE(std::string(run.error().message()).find("the sensor is busy elsewhere"), std::string::npos);
  std::array<TriggerEvent, 64> triggers;
  ASSERT_TRUE(cell->robot->drainTriggerEvents(triggers).ok());
  ASSERT_TRUE(cell->clock->sleepFor(100'000'000).ok());
  const Result<std::size_t> later = cell->robot->drainTriggerEvents(triggers);
  ASSERT_TRUE(later.ok());
  EXPECT_EQ(*later, 0U);
  const CheckOutcome outcome = checkFindsTheDelay(brokenCell({SensorFault::kRefusesStart}));
  EXPECT_FALSE(outcome.passed());
  ASSERT_EQ(outcome.problems.size(), 1U);
  EXPECT_EQ(outcome.problems.front().rfind("refused: the sine experiment (1.5 Hz, 2 mm, triggered): ", 0), 0U)
      << outcome.problems.front();
}

// ---- the runner --------------------------------------------------------------------------------

TEST(Runner, RunsTheChecksSelectedOfTheCellProfileForARobotWithASensor) {
  EXPECT_EQ(registeredSensors(), (std::vector<std::string>{"emulator"}));
  const Result<Profile> profile = findProfile("Cell.Sync");
  ASSERT_TRUE(profile.ok());
  EXPECT_TRUE(profile->needs_sensor);
  EXPECT_EQ(registeredChecks(*profile),
            (std::vector<std::string>{"FindsTheDelay", "SynchronisedResidual", "FindsAnotherDelay",
                                      "LostResultsNotMispaired", "DelayRepeatable", "ResultsAccountedFor",
                                      "FreeRunningIsWorse"}));
  // The whole profile runs once per CI run, in the tool's tests (cli/tests/emulator_certificate.hpp):
  // here only the two checks that plot, with the profile left to the default (narrowed to the one
  // that has them), the second named twice (once counts).
  RunOptions options{{"emulator"}, {}};
  options.sensors = {"emulator"};
  options.checks = {"SynchronisedResidual", "FreeRunningIsWorse", "SynchronisedResidual"};
  // As in a sharded CI job: the runner still runs every check selected (a certificate is never a share).
  const char* const shards = std::getenv("GTEST_TOTAL_SHARDS");
  const char* const index = std::getenv("GTEST_SHARD_INDEX");
  const std::string saved_shards = shards ? shards : "";
  const std::string saved_index = index ? index : "";
  setenv("GTEST_TOTAL_SHARDS", "3", 1);
  setenv("GTEST_SHARD_INDEX", "2", 1);
  const Result<ConformanceReport> report = runConformance(options);
  for (const auto& [name, value] : {std::pair{"GTEST_TOTAL_SHARDS", saved_shards}, std::pair{"GTEST_SHARD_INDEX", saved_index}}) {
    if (value.empty()) {
      unsetenv(name);
    } else {
      setenv(name, value.c_str(), 1);
    }
  }
  ASSERT_TRUE(report.ok()) << report.error().describe();
  EXPECT_TRUE(report->passed());
  EXPECT_TRUE(report->partial());
  EXPECT_EQ(report->selected_checks, (std::vector<std::string>{"SynchronisedResidual", "FreeRunningIsWorse"}));
  EXPECT_EQ(report->profiles, (std::vector<std::string>{"Cell.Sync"}));
  ASSERT_EQ(report->checks.size(), 2U);
  for (const CheckReport& c : report->checks) {
    EXPECT_EQ(c.verdict, Verdict::kPass) << c.id << ": " << testing::PrintToString(c.messages);
    EXPECT_EQ(c.profile, "Cell.Sync");
    EXPECT_EQ(c.robot, "rx90");
    EXPECT_EQ(c.sensor, "emulator");
    EXPECT_EQ(c.id, "emulator/CellSync." + c.name + "/rx90_with_emulator");
  }
  // The residual the checks plotted reaches the runner, downsampled with its peak: the largest |e_i|
  // of the series is the figure residual_max_um itself.
  for (const CheckReport& c : report->checks) {
    ASSERT_EQ(c.series.size(), c.name == "SynchronisedResidual" ? 1U : 2U) << c.id;
    const Series& e = c.series.front();
    EXPECT_EQ(e.plot, "synchronised residual");
    EXPECT_EQ(e.label, "triggered");
    EXPECT_LE(e.y.size(), kMaxSeriesPoints);
    double largest = 0.0;
    for (const double y : e.y) largest = std::max(largest, std::abs(y));
    const auto max = std::find_if(c.figures.begin(), c.figures.end(),
                                  [](const Figure& f) { return f.name == "residual_max_um"; });
    ASSERT_NE(max, c.figures.end()) << c.id;
    EXPECT_EQ(largest, max->value) << c.id;
  }
  ASSERT_EQ(report->sensors.size(), 1U);
  EXPECT_EQ(report->sensors.front().name, "emulator");
  EXPECT_EQ(report->sensors.front().reported_name, "emulator");
  ASSERT_EQ(report->adapters.size(), 1U);
  EXPECT_EQ(report->adapters.front().robot, "rx90");
  // The certificate says it is partial, and still verifies.
  const std::string json = certificateJson(*report);
  EXPECT_NE(json.find(R"("selected_checks":["SynchronisedResidual","FreeRunningIsWorse"])"), std::string::npos) << json;
  const Result<VerifiedCertificate> verified = verifyCertificate(json);
  ASSERT_TRUE(verified.ok()) << verified.error().describe();
  EXPECT_EQ(verified->selected_checks, report->selected_checks);
  EXPECT_EQ(verified->checks, 2U);
}

TEST(Runner, RefusesACellProfileWithoutASensorAndUnknownCells) {
  const Result<ConformanceReport> none = runConformance({{"emulator"}, {"Cell.Sync"}});
  ASSERT_FALSE(none.ok());
  EXPECT_EQ(none.error().kind(), ErrorKind::kInvalidArgument);
  EXPECT_EQ(
      none.error().message(),
      "the profile Cell.Sync tests a robot with a sensor on it: choose a sensor adapter too; this build "
      "certifies: emulator");
  RunOptions unknown{{"emulator"}, {"Cell.Sync"}};
  unknown.sensors = {"falldorf"};
  const Result<ConformanceReport> sensor = runConformance(unknown);
  ASSERT_FALSE(sensor.ok());
  EXPECT_EQ(sensor.error().kind(), ErrorKind::kNotFound);
  EXPECT_EQ(sensor.error().message(), "unknown sensor adapter 'falldorf'; this build certifies: emulator");
  // A check no profile of the run has is refused, listing the allowed ones; so is a profile asked for
  // by name of which no check is selected (it would be dropped without a word). Nothing runs.
  RunOptions check{{"emulator"}, {"Cell.Sync"}};
  check.sensors = {"emulator"};
  check.checks = {"PassesThroughEveryLocation"};
  const Result<ConformanceReport> unknown_check = runConformance(check);
  ASSERT_FALSE(unknown_check.ok());
  EXPECT_EQ(unknown_check.error().kind(), ErrorKind::kNotFound);
  EXPECT_EQ(unknown_check.error().message(),
            "unknown check 'PassesThroughEveryLocation': no profile of this run has it; allowed: FindsTheDelay, "
            "SynchronisedResidual, FindsAnotherDelay, LostResultsNotMispaired, DelayRepeatable, ResultsAccountedFor, "
            "FreeRunningIsWorse");
  check.profiles = {"Robot.Motion", "Cell.Sync"};
  check.checks = {"DelayRepeatable"};
  const Result<ConformanceReport> unselected = runConformance(check);
  ASSERT_FALSE(unselected.ok());
  EXPECT_EQ(unselected.error().kind(), ErrorKind::kInvalidArgument);
  EXPECT_EQ(unselected.error().message().rfind(
                "the profile Robot.Motion is chosen but none of its checks is selected (DelayRepeatable); its "
                "checks: JointPositionsMatchVelocities, ",
                0),
            0U)
      << unselected.error().message();
  EXPECT_EQ(findCheck("NoSuchCheck").error().kind(), ErrorKind::kNotFound);
  EXPECT_TRUE(findCheck("DelayRepeatable").ok());
  RunOptions no_cell{{"faulty"}, {"Cell.Sync"}};
  no_cell.sensors = {"emulator"};
  const Result<ConformanceReport> cell = runConformance(no_cell);
  ASSERT_FALSE(cell.ok());
  EXPECT_EQ(cell.error().kind(), ErrorKind::kNotFound);
  EXPECT_EQ(cell.error().message(),
            "this build registers no cell of robot adapter 'faulty' with sensor adapter 'emulator' for the "
            "profile Cell.Sync");
}

}  // namespace
}  // namespace rlw::conformance::test
