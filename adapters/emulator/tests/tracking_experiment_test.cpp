// tracking_experiment_test.cpp — real-time teaching and tracking on the emulated cell, scored by
// the weld record (rlw/emulator/tracking_experiment.hpp, rlw/tracking/tracking_run.hpp; thesis 6.6).
#include <cstdio>

#include <gtest/gtest.h>

#include "rlw/emulator/emulated_cell.hpp"
#include "rlw/emulator/tracking_experiment.hpp"

namespace rlw {
namespace {

void print(const char* what, const TrackingExperimentResult& r) {
  std::printf("%s: completed %d lateral max %.4f rms %.4f p95 %.4f focal max %.4f rms %.4f p95 %.4f welded %.2f of %.2f "
              "beyond %zu duration %.2f s min reach %.1f accepted %zu offsheet %zu tooclose %zu points %zu\n",
              what, r.report.completed, r.score.lateral.max_mm, r.score.lateral.rms_mm, r.score.lateral.p95_mm,
              r.score.focal.max_mm, r.score.focal.rms_mm, r.score.focal.p95_mm, r.score.length_welded_mm,
              r.score.seam_length_mm, r.score.beyond_ends, r.report.durationS(), r.report.min_reach_ahead_mm,
              r.report.tracker.count(TrackerVerdict::kAccepted), r.report.tracker.count(TrackerVerdict::kOffsheet),
              r.report.tracker.count(TrackerVerdict::kTooClose), r.report.path_points_appended);
  if (r.report.error) std::printf("  error: %s\n", r.report.error->describe().c_str());
}

TEST(TrackingExperiment, ExploreSpeed) {
  for (const double v : {50.0, 25.0, 10.0}) {
    for (const bool slow_weld : {false, true}) {
      TrackingExperiment e = TrackingExperiment::make(StandardSeam::kCurvedSine, TrackingMode::kRealTimeTeach);
      if (slow_weld) e.tracker.weld_motion.linear_velocity_mm_s = v; else e.sensor_speed_mm_s = v;
      const Result<TrackingExperimentResult> r = runTrackingExperiment(e);
      ASSERT_TRUE(r.ok());
      std::printf("v %.0f %s: lateral max %.4f rms %.4f\n", v, slow_weld ? "weld" : "pass", r->score.lateral.max_mm, r->score.lateral.rms_mm);
    }
  }
}

TEST(TrackingExperiment, Explore) {
  for (const StandardSeam seam : {StandardSeam::kLine, StandardSeam::kCurvedSine, StandardSeam::kCorner}) {
    for (const TrackingMode mode : {TrackingMode::kRealTimeTeach, TrackingMode::kRealTimeTrack}) {
     for (const ActualModelKind k : {ActualModelKind::kNominal, ActualModelKind::kEncoderOffsets, ActualModelKind::kArmLengths, ActualModelKind::kLinkAngles}) {
     for (const bool comp : {false, true}) {
      TrackingExperiment e = TrackingExperiment::make(seam, mode);
      e.robot_errors = k;
      e.compensate = comp;
      std::printf("%s%s ", std::string(toString(k)).c_str(), comp ? "+comp" : "");
      const Result<TrackingExperimentResult> r = runTrackingExperiment(e);
      if (!r.ok()) {
        std::printf("%s %s: error %s\n", std::string(toString(seam)).c_str(), std::string(toString(mode)).c_str(),
                    r.error().describe().c_str());
        continue;
      }
      print((std::string(toString(seam)) + " " + std::string(toString(mode))).c_str(), *r);
      if (false) {
        const auto& a = r->score.along;
        const Nanoseconds t0 = a.front().t_ns;
        for (std::size_t i = 0; i < a.size(); i += (i < 40 || i + 40 > a.size()) ? 4U : 60U) {
          std::printf("   t %.3f s %.2f lat %.4f foc %.4f\n", nsToSeconds(a[i].t_ns - t0), a[i].seam_at_mm, a[i].lateral_mm, a[i].focal_mm);
        }
      }
     }
     }
    }
  }
}

}  // namespace
}  // namespace rlw
