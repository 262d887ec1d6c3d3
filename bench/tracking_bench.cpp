// tracking_bench.cpp — BM_TrackingCycle: one synchronised sensor result through the real-time seam
// tracker (thesis 6.5.1, 6.6.2–6.6.4): its joint samples and trigger fed in, the result placed by
// the Synchroniser (eq. 6.26–6.27, 6.1), the safety rules, the orientation correction (eq.
// 6.33–6.42) and the central filter (eq. 6.43–6.48), and the path points taken. BM_IgmCorrection:
// the first-order IGM correction of one setpoint (thesis 7.2), which a correcting controller adds to
// BM_SetpointCycle. BM_TrackingRunLockstep: a whole emulated real-time tracking run of the curved
// sine in lockstep, against the process time it simulates.
#include <chrono>
#include <memory>
#include <vector>

#include <benchmark/benchmark.h>

#include "rlw/core/units.hpp"
#include "rlw/emulator/tracking_experiment.hpp"
#include "rlw/job/reference_tools.hpp"
#include "rlw/kinematics/first_order_igm_correction.hpp"
#include "rlw/kinematics/igm.hpp"
#include "rlw/sensor/laser_line_sensor_model.hpp"
#include "rlw/seam/standard_seam.hpp"
#include "rlw/sync/synchroniser.hpp"
#include "rlw/tracking/thesis_seam_tracker.hpp"

namespace rlw {
namespace {

constexpr Nanoseconds kTrackCycle = 4'000'000;
constexpr Nanoseconds kTrackTriggerPeriod = 5'000'000;
constexpr Nanoseconds kTrackDelay = 4'900'000;

// The sensor moving along the nominal curved sine at 50 mm/s; the actual seam 1 mm beside it.
struct TrackingStreams {
  RobotSpec robot = RobotSpec::rx90();
  Tool sensor_tool{"sensor", referenceSensorTool()};
  Tool laser_tool{"laser", referenceLaserTool()};
  std::shared_ptr<const SeamModel> nominal;
  std::vector<JointSample> samples;
  std::vector<SensorResult> results;

  TrackingStreams() {
    nominal = std::make_shared<const SeamModel>(*makeStandardSeam(StandardSeam::kCurvedSine, StandardSeamParameters{}));
    StandardSeamParameters shifted;
    shifted.T_B_H = shifted.T_B_H * Pose::translation(0.0, 1.0, -0.3);
    const auto actual = std::make_shared<const SeamModel>(*makeStandardSeam(StandardSeam::kCurvedSine, shifted));
    const double speed_mm_s = 50.0;
    const Nanoseconds span = millisecondsToNs(1000.0 * (nominal->length() - 2.0) / speed_mm_s);
    const auto joints_at = [&](Nanoseconds t) {
      const Pose T_B_S = nominal->frame(nominal->locationAtArcLength(speed_mm_s * nsToSeconds(t)));
      return *igm(robot, T_B_S * sensor_tool.T_N_T.inverse(), Configuration{});
    };
    for (Nanoseconds t = 0; t <= span + kTrackDelay + kTrackCycle; t += kTrackCycle) {
      JointSample s;
      s.t_ns = t;
      s.cycle = static_cast<std::uint64_t>(t / kTrackCycle);
      s.q_measured_rad = s.q_desired_rad = joints_at(t);
      samples.push_back(s);
    }
    LaserLineSensorModel model = *LaserLineSensorModel::create(LaserLineSensorSpec::falldorfS5A(), actual);
    for (std::uint64_t i = 0; static_cast<Nanoseconds>(i) * kTrackTriggerPeriod < span; ++i) {
      const Nanoseconds t_s = static_cast<Nanoseconds>(i) * kTrackTriggerPeriod + kTrackDelay;
      const Pose T_B_S = nominal->frame(nominal->locationAtArcLength(speed_mm_s * nsToSeconds(t_s)));
      SensorResult r;
      r.trigger_index = i;
      r.features = model.measureNominal(T_B_S);
      results.push_back(r);
    }
  }
};

void BM_TrackingCycle(benchmark::State& state) {
  const TrackingStreams streams;
  SynchroniserConfig config;
  config.delay_ns = kTrackDelay;
  config.place_offsheet = true;
  std::unique_ptr<ThesisSeamTracker> tracker = std::move(*ThesisSeamTracker::create());
  TrackingSetup setup;
  setup.nominal = streams.nominal;
  setup.T_N_S = streams.sensor_tool.T_N_T;
  setup.T_N_L = streams.laser_tool.T_N_T;
  std::optional<Synchroniser> sync;
  std::vector<SeamObservation> placed(4);
  std::vector<PathPoint> points(8);
  std::size_t i = streams.results.size();  // start a lap at once
  std::size_t k = 0;
  std::size_t accepted = 0;
  for (auto _ : state) {
    if (i == streams.results.size()) {  // a new lap: a new seam
      state.PauseTiming();
      sync.emplace(*Synchroniser::create(streams.robot, streams.sensor_tool, Frame{}, LaserLineSensorSpec::falldorfS5A(), config));
      (void)tracker->begin(setup);
      i = k = 0;
      state.ResumeTiming();
    }
    const Nanoseconds t_trigger = static_cast<Nanoseconds>(i) * kTrackTriggerPeriod;
    while (k < streams.samples.size() && streams.samples[k].t_ns <= t_trigger + kTrackDelay + kTrackCycle) {
      sync->addJointSample(streams.samples[k++]);
    }
    sync->addTrigger({i, t_trigger});
    sync->addResult(streams.results[i]);
    const std::size_t n = sync->placeReady(placed);
    for (std::size_t j = 0; j < n; ++j) accepted += tracker->addObservation(placed[j]) == TrackerVerdict::kAccepted ? 1U : 0U;
    benchmark::DoNotOptimize(tracker->takePathPoints(points));
    ++i;
  }
  state.counters["accepted_fraction"] =
      benchmark::Counter(static_cast<double>(accepted) / static_cast<double>(state.iterations()));
}
BENCHMARK(BM_TrackingCycle);

void BM_IgmCorrection(benchmark::State& state) {
  const RobotSpec robot = RobotSpec::rx90();
  const ActualRobotModel actual = ActualRobotModel::generate(robot.geometry, ActualModelKind::kEncoderOffsets, 1);
  const FirstOrderIgmCorrection correction =
      *FirstOrderIgmCorrection::create(robot, partiallyIdentifiedModel(robot.geometry, actual, 0.1));
  const auto seam = std::make_shared<const SeamModel>(*makeStandardSeam(StandardSeam::kCurvedSine, StandardSeamParameters{}));
  std::vector<JointVector> setpoints;
  for (double s = 0.0; s < seam->length(); s += 0.2) {
    const Pose T_B_L = seam->frame(seam->locationAtArcLength(s));
    setpoints.push_back(*igm(robot, T_B_L * referenceLaserTool().inverse(), Configuration{}));
  }
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(correction.correct(setpoints[i]));
    i = (i + 1) % setpoints.size();
  }
}
BENCHMARK(BM_IgmCorrection);

void BM_TrackingRunLockstep(benchmark::State& state) {
  const TrackingExperiment experiment = TrackingExperiment::make(StandardSeam::kCurvedSine, TrackingMode::kRealTimeTrack);
  double simulated_s = 0.0;
  double wall_s = 0.0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const Result<TrackingExperimentResult> r = runTrackingExperiment(experiment);
    wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!r.ok()) {
      state.SkipWithError("the tracking run failed");
      return;
    }
    simulated_s += nsToSeconds(r->report.t_end_ns);  // from the cell's start to the weld's end
  }
  state.counters["simulated_s"] = benchmark::Counter(simulated_s / static_cast<double>(state.iterations()));
  state.counters["faster_than_real_time"] = benchmark::Counter(simulated_s / wall_s);
}
BENCHMARK(BM_TrackingRunLockstep)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace rlw
