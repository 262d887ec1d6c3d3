// controller_runtime_test.cpp — the controller runtime (rlw/controller/controller_runtime.hpp) over
// a scripted joint port: the order of the port's calls in a cycle, the joint sample from the
// encoders, the triggers on the output and in the stream, power that goes off only when the drives
// say so, the emergency-stop input, a port that refuses power, a cycle that does not allocate.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "../support/allocation_counter.hpp"
#include "rlw/controller/controller_runtime.hpp"

namespace rlw {
namespace {

constexpr Nanoseconds kCycleNs = 4'000'000;

// A joint level whose arm is on every setpoint at once, measured exactly; it logs its calls.
class ScriptedJointPort final : public IJointPort {
 public:
  JointVector heldPosition() noexcept override { return held; }
  void writeSetpoint(const JointVector& q_rad, const JointVector& qd_rad_s) noexcept override {
    log("setpoint");
    if (powered) {
      q = q_rad;
      qd = qd_rad_s;
    } else {
      qd.setZero();
    }
  }
  JointFeedback readEncoders() noexcept override {
    log("encoders");
    return JointFeedback{q, qd};
  }
  void writeProcessOutputs(const ProcessOutputs& o) noexcept override {
    log("outputs");
    outputs = o;
  }
  Status switchPowerOn() noexcept override {
    log("power-on");
    if (refuse_power) return Error(ErrorKind::kRefused, "the safety chain is open");
    powered = true;
    return {};
  }
  bool switchPowerOff() noexcept override {
    log("power-off");
    if (off_requests_refused > 0) {
      --off_requests_refused;
      return false;
    }
    powered = false;
    return true;
  }
  bool emergencyStopEngaged() noexcept override { return emergency_stop; }

  void log(const char* call) noexcept {
    if (calls.size() < calls.capacity()) calls.emplace_back(call);
  }

  JointVector held = jointsFromDegrees((JointVector() << 0.0, 0.0, 90.0, 0.0, 90.0, 0.0).finished());
  JointVector q = held;
  JointVector qd = JointVector::Zero();
  bool powered = false;
  bool refuse_power = false;
  bool emergency_stop = false;
  int off_requests_refused = 0;
  ProcessOutputs outputs;
  std::vector<std::string> calls = [] {
    std::vector<std::string> v;
    v.reserve(64);
    return v;
  }();
};

class RecordingTriggerOutput final : public ITriggerOutput {
 public:
  RecordingTriggerOutput() { sent.reserve(100000); }
  void send(const TriggerEvent& trigger) noexcept override {
    if (sent.size() < sent.capacity()) sent.push_back(trigger);
  }
  std::vector<TriggerEvent> sent;
};

struct Rig {
  ScriptedJointPort port;
  RecordingTriggerOutput triggers;
  std::unique_ptr<ControllerRuntime> runtime;
  Nanoseconds t = 0;

  Rig() {
    ControllerConfig config;
    config.adapter_name = "scripted";
    Result<std::unique_ptr<ControllerRuntime>> made = ControllerRuntime::create(config, port, triggers);
    if (made.ok()) runtime = std::move(*made);
  }
  void cycles(int n) {
    for (int i = 0; i < n; ++i) runtime->cycle(t += kCycleNs);
  }
  JointVector target() const {
    return port.held + jointsFromDegrees((JointVector() << 5.0, -3.0, 4.0, 0.0, 2.0, 1.0).finished());
  }
};

TEST(ControllerRuntime, ACycleWritesTheSetpointReadsTheEncodersThenWritesTheOutputs) {
  Rig rig;
  ASSERT_NE(rig.runtime, nullptr);
  ASSERT_TRUE(rig.runtime->enablePower().ok());
  ASSERT_TRUE(rig.runtime->moveJ(rig.target(), JointMotion{}).ok());
  rig.port.calls.clear();
  rig.cycles(1);
  EXPECT_EQ(rig.port.calls, (std::vector<std::string>{"setpoint", "encoders", "outputs"}));
  EXPECT_TRUE(rig.port.outputs.arm_moving);
  rig.cycles(9);
  std::vector<JointSample> samples(20);
  const Result<std::size_t> n = rig.runtime->drainJointSamples(samples);
  ASSERT_TRUE(n.ok());
  ASSERT_EQ(*n, 11U);  // the one at rest at the start, then one a cycle
  EXPECT_EQ(samples[0].t_ns, 0);
  EXPECT_EQ(samples[0].q_measured_rad, rig.port.held);
  EXPECT_EQ(samples[10].cycle, 10U);
  EXPECT_EQ(samples[10].t_ns, 10 * kCycleNs);
  // The scripted arm is on its setpoint: what the encoders said is what the sample holds.
  EXPECT_EQ(samples[10].q_measured_rad, rig.port.q);
  EXPECT_EQ(samples[10].q_desired_rad, rig.port.q);
  EXPECT_NE(samples[10].q_desired_rad, rig.port.held);
  EXPECT_EQ(*rig.runtime->here(), rig.port.q);
  const RobotInfo info = *rig.runtime->info();
  EXPECT_EQ(info.adapter_name, "scripted");
  EXPECT_EQ(info.cycle_time_ns, kCycleNs);
}

TEST(ControllerRuntime, TriggersGoToTheOutputAndTheStreamAtTheirExactTimes) {
  Rig rig;
  rig.cycles(2);  // t = 8 ms
  ASSERT_TRUE(rig.runtime->setTriggerSchedule(TriggerSchedule{true, 300.0, 1'000'000}).ok());
  rig.cycles(25);  // to 108 ms: triggers at 9 ms + k · 3.333 ms before 108 ms
  ASSERT_EQ(rig.triggers.sent.size(), 30U);
  std::vector<TriggerEvent> stream(64);
  ASSERT_EQ(*rig.runtime->drainTriggerEvents(stream), 30U);
  for (std::size_t k = 0; k < 30; ++k) {
    EXPECT_EQ(rig.triggers.sent[k].index, k);
    EXPECT_EQ(rig.triggers.sent[k].t_ns, 9'000'000 + std::llround(static_cast<double>(k) * 1e9 / 300.0));
    EXPECT_EQ(stream[k].index, rig.triggers.sent[k].index);
    EXPECT_EQ(stream[k].t_ns, rig.triggers.sent[k].t_ns);
  }
}

TEST(ControllerRuntime, ThePowerGoesOffOnlyOnceTheDrivesSaySo) {
  Rig rig;
  ASSERT_TRUE(rig.runtime->enablePower().ok());
  rig.port.off_requests_refused = 3;
  rig.port.calls.clear();
  ASSERT_TRUE(rig.runtime->disablePower().ok());  // at rest: asked at once, refused
  EXPECT_TRUE(rig.runtime->status()->powered);
  EXPECT_EQ(rig.runtime->moveJ(rig.target(), JointMotion{}).error().kind(), ErrorKind::kRefused);
  rig.cycles(2);  // asked again each cycle, refused twice more
  EXPECT_TRUE(rig.runtime->status()->powered);
  rig.cycles(1);
  EXPECT_FALSE(rig.runtime->status()->powered);
  int asked = 0;
  for (const std::string& call : rig.port.calls) asked += call == "power-off";
  EXPECT_EQ(asked, 4);
  rig.cycles(3);  // and not asked once off
  asked = 0;
  for (const std::string& call : rig.port.calls) asked += call == "power-off";
  EXPECT_EQ(asked, 4);
}

TEST(ControllerRuntime, TheEmergencyStopInputStopsTheArmOnItsRampAndSwitchesThePowerOff) {
  Rig rig;
  ASSERT_TRUE(rig.runtime->enablePower().ok());
  ASSERT_TRUE(rig.runtime->moveJ(rig.target(), JointMotion{}).ok());
  rig.cycles(40);
  ASSERT_TRUE(rig.runtime->status()->moving);
  rig.port.emergency_stop = true;  // seen at the next cycle or call
  rig.cycles(1);
  RobotStatus s = *rig.runtime->status();
  EXPECT_TRUE(s.emergency_stop);
  EXPECT_TRUE(s.moving);  // decelerating on the emergency ramp
  EXPECT_TRUE(s.powered);
  EXPECT_EQ(rig.runtime->moveJ(rig.target(), JointMotion{}).error().kind(), ErrorKind::kRefused);
  for (int i = 0; i < 2000 && rig.runtime->status()->moving; ++i) rig.cycles(1);
  s = *rig.runtime->status();
  EXPECT_FALSE(s.moving);
  EXPECT_FALSE(s.powered);
  EXPECT_EQ(s.last_stop, StopReason::kEmergencyStop);
  EXPECT_FALSE(rig.port.powered);
  const Status refused = rig.runtime->enablePower();
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message().find("emergency stop"), std::string::npos);
  rig.port.emergency_stop = false;
  EXPECT_TRUE(rig.runtime->enablePower().ok());
  EXPECT_TRUE(rig.runtime->status()->powered);
}

TEST(ControllerRuntime, PowerThePortRefusesStaysOffWithThePortsReason) {
  Rig rig;
  rig.port.refuse_power = true;
  const Status refused = rig.runtime->enablePower();
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().kind(), ErrorKind::kRefused);
  EXPECT_NE(refused.error().message().find("safety chain"), std::string::npos);
  EXPECT_FALSE(rig.runtime->status()->powered);
}

TEST(ControllerRuntime, TheCycleDoesNotAllocateWithTriggersAtTheHighestRate) {
  Rig rig;
  ASSERT_TRUE(rig.runtime->enablePower().ok());
  ASSERT_TRUE(rig.runtime->moveJ(rig.target(), JointMotion{}).ok());
  ASSERT_TRUE(rig.runtime->setTriggerSchedule(TriggerSchedule{true, kMaxTriggerRateHz, 0}).ok());
  std::vector<JointSample> samples(16);
  const test::AllocationCounter allocations;
  for (int i = 0; i < 500; ++i) {
    rig.runtime->cycle(rig.t += kCycleNs);
    if (i % 8 == 0) (void)rig.runtime->drainJointSamples(samples);
  }
  EXPECT_EQ(allocations.count(), 0U);
  EXPECT_EQ(rig.triggers.sent.size(), 500U * 40U);
}

TEST(ControllerRuntime, AConfigOutOfRangeIsRefusedNamingTheValue) {
  ScriptedJointPort port;
  RecordingTriggerOutput triggers;
  ControllerConfig config;
  config.sample_capacity = 0;
  Result<std::unique_ptr<ControllerRuntime>> made = ControllerRuntime::create(config, port, triggers);
  ASSERT_FALSE(made.ok());
  EXPECT_EQ(made.error().kind(), ErrorKind::kInvalidArgument);
  EXPECT_NE(made.error().message().find("joint samples 0"), std::string::npos);
  config = ControllerConfig{};
  config.encoder_resolution_rad = 0.01;
  EXPECT_FALSE(ControllerRuntime::create(config, port, triggers).ok());
}

}  // namespace
}  // namespace rlw
