// sync_bench.cpp — BM_SyncMeasurement: the synchronisation of one sensor result (thesis 6.5.1): its
// trigger found by index, t_S = t_T + ΔT (eq. 6.26), the joints interpolated at t_S over a full
// ring of 500 samples (eq. 6.27), and the seam location T_F_G (eq. 6.1 with eq. 3.12) — the joint
// sample and trigger of each 5 ms included, as a host feeds them.
#include <cmath>
#include <memory>
#include <vector>

#include <benchmark/benchmark.h>

#include "rlw/core/units.hpp"
#include "rlw/job/reference_tools.hpp"
#include "rlw/kinematics/dgm.hpp"
#include "rlw/kinematics/igm.hpp"
#include "rlw/sensor/laser_line_sensor_model.hpp"
#include "rlw/seam/standard_seam.hpp"
#include "rlw/sync/synchroniser.hpp"

namespace rlw {
namespace {

constexpr Nanoseconds kCycle = 4'000'000;
constexpr Nanoseconds kTriggerPeriod = 5'000'000;
constexpr Nanoseconds kDelay = 4'900'000;

void BM_SyncMeasurement(benchmark::State& state) {
  const RobotSpec robot = RobotSpec::rx90();
  const Tool tool{"sensor", referenceSensorTool()};
  const Frame frame{"base", Pose::identity()};
  const LaserLineSensorSpec spec = LaserLineSensorSpec::falldorfS5A();
  const auto seam = std::make_shared<const SeamModel>(*makeStandardSeam(StandardSeam::kLine, StandardSeamParameters{}));
  const Pose T_B_S = seam->frame(seam->locationAtArcLength(seam->length() / 2.0));
  const JointVector q0 = *igm(robot, T_B_S * tool.T_N_T.inverse(),
                              Configuration{Shoulder::kLefty, Elbow::kAbove, Wrist::kPositive});
  // One second of a 1.5 Hz sweep across the seam (joint 1, ±0.3°), measured ideally: the joint
  // samples of every 4 ms and the result of every 5 ms trigger, precomputed.
  const auto q_at = [&](Nanoseconds t) {
    JointVector q = q0;
    q[0] += degToRad(0.3) * std::sin(2.0 * kPi * 1.5 * nsToSeconds(t));
    return q;
  };
  constexpr Nanoseconds kSpan = 1'000'000'000;
  std::vector<JointSample> samples;
  for (Nanoseconds t = 0; t <= kSpan + kDelay + kCycle; t += kCycle) {
    JointSample s;
    s.t_ns = t;
    s.cycle = static_cast<std::uint64_t>(t / kCycle);
    s.q_measured_rad = s.q_desired_rad = q_at(t);
    samples.push_back(s);
  }
  LaserLineSensorModel model = *LaserLineSensorModel::create(spec, seam);
  std::vector<SensorResult> results;
  for (std::uint64_t i = 0; static_cast<Nanoseconds>(i) * kTriggerPeriod < kSpan; ++i) {
    SensorResult r;
    r.trigger_index = i;
    r.features = model.measureNominal(dgm(robot.geometry, q_at(static_cast<Nanoseconds>(i) * kTriggerPeriod + kDelay)) * tool.T_N_T);
    results.push_back(r);
  }
  SynchroniserConfig config;
  config.delay_ns = kDelay;
  Synchroniser sync = *Synchroniser::create(robot, tool, frame, spec, config);
  std::vector<SeamObservation> out(4);
  // Round after round through the second: trigger indices and times keep increasing.
  std::uint64_t round = 0;
  std::size_t i = 0;
  std::size_t k = 0;
  std::size_t placed = 0;
  for (auto _ : state) {
    const Nanoseconds offset = static_cast<Nanoseconds>(round * samples.size()) * kCycle;
    const Nanoseconds t_trigger = static_cast<Nanoseconds>(i) * kTriggerPeriod;
    // Feed the joint samples up to just past t_S, then the trigger and its result.
    while (k < samples.size() && samples[k].t_ns <= t_trigger + kDelay + kCycle) {
      JointSample s = samples[k++];
      s.t_ns += offset;
      sync.addJointSample(s);
    }
    const std::uint64_t index = round * results.size() + i;
    sync.addTrigger({index, t_trigger + offset});
    SensorResult r = results[i];
    r.trigger_index = index;
    sync.addResult(r);
    placed += sync.placeReady(out);
    benchmark::DoNotOptimize(out[0].T_F_G);
    if (++i == results.size()) {
      state.PauseTiming();
      i = 0;
      while (k < samples.size()) {  // the rest of the round's samples
        JointSample s = samples[k++];
        s.t_ns += offset;
        sync.addJointSample(s);
      }
      k = 0;
      ++round;
      state.ResumeTiming();
    }
  }
  if (sync.droppedTotal() != 0) state.SkipWithError("a result was dropped");
  state.counters["placed"] = static_cast<double>(placed);
}
BENCHMARK(BM_SyncMeasurement);

}  // namespace
}  // namespace rlw
