// cell_tracking_test.cpp — the Cell.Tracking checks can fail and cannot pass without the truth: a
// tracker that drops results the rules keep fails DropsNothingItShouldNot, one that keeps results
// delivered out of order fails it too, and a cell that offers no truth leaves the two accuracy checks
// not verified (skipped). The registered emulator passes them all (the suite itself runs in this
// binary through the registration).
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "rlw/conformance/cell_tracking_checks.hpp"
#include "rlw/emulator/emulated_cell.hpp"
#include "rlw/emulator/tracking_experiment.hpp"
#include "rlw/tracking/thesis_seam_tracker.hpp"

namespace rlw::conformance::test {
namespace {

// An emulated tracking cell on the tracking experiment of the conditions; `with_truth` false
// stands for a real cell, which does not know where the laser really fired.
TrackingCellFactory emulatedTrackingCells(bool with_truth) {
  return [with_truth](const TrackingCellConditions& c) -> Result<TrackingCellUnderTest> {
    TrackingExperiment e = TrackingExperiment::make(c.seam, TrackingMode::kRealTimeTrack);
    e.robot_errors = c.robot_errors;
    e.compensate = c.compensate;
    EmulatedCellConfig config = e.cellConfig();
    config.sensor.faults.reorder_fraction = c.reorder_fraction;
    config.sensor.faults.loss_fraction = c.loss_fraction;
    std::shared_ptr<EmulatedCell> cell(std::move(*EmulatedCell::create(config)));
    TrackingCellUnderTest out{&cell->robot(), &cell->sensor(), &cell->laser(), cell.get(), e.job(), e.tracker, {}, cell};
    if (with_truth) {
      out.truth.true_seam = cell->config().seams.front();
      out.truth.focal_points = [p = cell.get()] {
        std::vector<FocalSample> f;
        for (const WeldSample& w : p->weldRecord()) f.push_back({w.t_ns, w.focal_point_mm});
        return f;
      };
    }
    return out;
  };
}

// The thesis' tracker with one fault: every `nth` result it would accept it drops as too close, or
// (keep_older) it accepts results delivered out of order.
class BrokenTracker final : public ISeamTracker {
 public:
  BrokenTracker(std::unique_ptr<ThesisSeamTracker> inner, int nth, bool keep_older)
      : inner_(std::move(inner)), nth_(nth), keep_older_(keep_older) {}
  std::string_view name() const noexcept override { return "broken"; }
  Status begin(const TrackingSetup& setup) override { return inner_->begin(setup); }
  TrackerVerdict addObservation(const SeamObservation& o) noexcept override {
    if (keep_older_ && have_newest_ && o.trigger_index < newest_) return TrackerVerdict::kAccepted;  // claims so
    newest_ = std::max(newest_, o.trigger_index);
    have_newest_ = true;
    const TrackerVerdict v = inner_->addObservation(o);
    if (v == TrackerVerdict::kAccepted && nth_ > 0 && ++accepted_ % nth_ == 0) return TrackerVerdict::kTooClose;
    return v;
  }
  void finish() noexcept override { inner_->finish(); }
  std::size_t takePathPoints(std::span<PathPoint> out) noexcept override { return inner_->takePathPoints(out); }
  TrackerCounters counters() const noexcept override { return inner_->counters(); }
  TrackerProgress progress() const noexcept override { return inner_->progress(); }

 private:
  std::unique_ptr<ThesisSeamTracker> inner_;
  int nth_;
  bool keep_older_;
  int accepted_ = 0;
  std::uint64_t newest_ = 0;
  bool have_newest_ = false;
};

TrackerFactory brokenTrackers(int nth, bool keep_older) {
  return [nth, keep_older](const TrackingCellUnderTest& cell) -> Result<std::unique_ptr<ISeamTracker>> {
    return std::unique_ptr<ISeamTracker>(
        std::make_unique<BrokenTracker>(std::move(*ThesisSeamTracker::create(cell.reference_config)), nth, keep_older));
  };
}

TrackerFactory thesisTrackers() {
  return [](const TrackingCellUnderTest& cell) -> Result<std::unique_ptr<ISeamTracker>> {
    return std::unique_ptr<ISeamTracker>(std::move(*ThesisSeamTracker::create(cell.reference_config)));
  };
}

TEST(CellTrackingChecks, ATrackerThatDropsWhatTheRulesKeepFails) {
  const CheckOutcome o = checkDropsNothingItShouldNot(emulatedTrackingCells(true), brokenTrackers(20, false));
  ASSERT_NE(o.find("wrongly_dropped_results"), nullptr);
  EXPECT_GT(o.find("wrongly_dropped_results")->value, 10.0);
  EXPECT_FALSE(o.passed());
}

TEST(CellTrackingChecks, ATrackerThatKeepsResultsOutOfOrderFails) {
  const CheckOutcome o = checkDropsNothingItShouldNot(emulatedTrackingCells(true), brokenTrackers(0, true));
  ASSERT_NE(o.find("wrongly_kept_results"), nullptr);
  EXPECT_GT(o.find("wrongly_kept_results")->value, 5.0);
  EXPECT_FALSE(o.passed());
}

TEST(CellTrackingChecks, WithoutTheTruthTheAccuracyIsNotVerified) {
  const CheckOutcome line = checkTracksTheLineWithoutRobotErrors(emulatedTrackingCells(false), thesisTrackers());
  ASSERT_TRUE(line.skipped.has_value());
  EXPECT_NE(line.skipped->find("not verified"), std::string::npos);
  EXPECT_EQ(line.find("lateral_error_max_mm"), nullptr);
  // The checks that need no truth still run and pass.
  const CheckOutcome sensor = checkKeepsTheSensorOnTheSeam(emulatedTrackingCells(false), thesisTrackers());
  EXPECT_FALSE(sensor.skipped.has_value());
  EXPECT_TRUE(sensor.passed());
}

TEST(CellTrackingChecks, ACellThatCannotMakeTheConditionsSkips) {
  const TrackingCellFactory real = [](const TrackingCellConditions& c) -> Result<TrackingCellUnderTest> {
    if (c.robot_errors != ActualModelKind::kNominal || c.compensate) {
      return Error(ErrorKind::kUnsupported, "a real arm has the errors it has");
    }
    return emulatedTrackingCells(false)(c);
  };
  const CheckOutcome o = checkTracksTheCurvedSineWithTheCorrection(real, thesisTrackers());
  ASSERT_TRUE(o.skipped.has_value());
  EXPECT_TRUE(o.problems.empty());
}

}  // namespace
}  // namespace rlw::conformance::test
