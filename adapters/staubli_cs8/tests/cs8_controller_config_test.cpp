// cs8_controller_config_test.cpp — the CS8 controller's configuration file and I/O mapping
// (adapters/staubli_cs8): the example file, every refusal naming its field, the outputs of a
// cycle; and the controller runtime with that configuration over the emulated joint level, whose
// ranges are the file's and whose process outputs map to the CS8's.
#include <gtest/gtest.h>

#include <string>

#include "rlw/controller/controller_runtime.hpp"
#include "rlw/emulator/emulated_cell_config.hpp"
#include "rlw/emulator/emulated_joint_port.hpp"
#include "rlw/staubli_cs8/cs8_controller_config.hpp"

namespace rlw {
namespace {

const std::string kExample = std::string(RLW_CS8_CONFIG_DIR) + "/cs8-rx90.json";

// The error of `json` with one field replaced: "key": value.
Error refusal(std::string json) {
  Result<Cs8ControllerConfig> c = Cs8ControllerConfig::fromJson(json);
  return c.ok() ? Error(ErrorKind::kInternal, "accepted") : c.error();
}

TEST(Cs8ControllerConfig, TheExampleFileGivesTheRuntimeItsArmRangesCycleAndPorts) {
  const Result<Cs8ControllerConfig> c = Cs8ControllerConfig::load(kExample);
  ASSERT_TRUE(c.ok()) << c.error().message();
  EXPECT_EQ(c->controller.adapter_name, "staubli_cs8");
  EXPECT_EQ(c->controller.robot.name, "rx90");
  EXPECT_DOUBLE_EQ(c->controller.robot.limits.min_rad[0], degToRad(-150.0));
  EXPECT_DOUBLE_EQ(c->controller.robot.limits.max_rad[0], degToRad(150.0));
  EXPECT_DOUBLE_EQ(c->controller.robot.limits.max_rad[4], degToRad(120.0));
  EXPECT_EQ(c->controller.motion.cycle_ns, 4'000'000);
  EXPECT_EQ(c->controller.motion.trajectory_capacity, 512U);
  EXPECT_EQ(c->trigger_destination, "192.168.1.20:2001");
  EXPECT_EQ(c->listen_address, "192.168.1.10");
  EXPECT_EQ(c->robot_port, 4000);
  EXPECT_EQ(c->token_file, "/etc/rlw/token");
  EXPECT_EQ(c->io.laser_power_w_per_volt, 400.0);
}

TEST(Cs8ControllerConfig, DefaultsAreTheLlisCycleAndPortOnLoopback) {
  const Result<Cs8ControllerConfig> c = Cs8ControllerConfig::fromJson(R"({"arm_model": "RX130"})");
  ASSERT_TRUE(c.ok()) << c.error().message();
  EXPECT_EQ(c->controller.robot.name, "rx130");
  EXPECT_EQ(c->controller.motion.cycle_ns, 4'000'000);
  EXPECT_EQ(c->robot_port, 4000);
  EXPECT_EQ(c->listen_address, "127.0.0.1");
  EXPECT_TRUE(c->trigger_destination.empty());
}

TEST(Cs8ControllerConfig, EveryValueOutOfRangeIsRefusedNamingItsFieldAndWhatIsAllowed) {
  const struct {
    const char* json;
    ErrorKind kind;
    const char* words;
  } cases[] = {
      {R"({"arm_model": "rx90", "colour": "red"})", ErrorKind::kParse, "colour"},
      {R"({"arm_model": "rx60"})", ErrorKind::kInvalidArgument, "allowed: rx90, rx130"},
      {R"({"arm_model": "rx90", "cycle_ms": 0.5})", ErrorKind::kInvalidArgument, "cycle_ms is 0.5; allowed 1 to 16"},
      {R"({"arm_model": "rx90", "joint_ranges": {"min_deg": [-170, 0, 0, 0, 0, 0], "max_deg": [1, 1, 1, 1, 1, 1]}})",
       ErrorKind::kInvalidArgument, "joint 1: [-170, 1] deg"},
      {R"({"arm_model": "rx90", "joint_ranges": {"min_deg": [0], "max_deg": [1]}})", ErrorKind::kInvalidArgument,
       "each needs 6"},
      {R"({"arm_model": "rx90", "io": {"laser_on_output": 5, "motion_active_output": 5, "process_gas_output": 2,
          "crossjet_output": 3, "laser_power_w_per_volt": 400}})",
       ErrorKind::kInvalidArgument, "io.laser_on_output and io.motion_active_output are both digital output 5"},
      {R"({"arm_model": "rx90", "io": {"laser_on_output": 40, "motion_active_output": 1, "process_gas_output": 2,
          "crossjet_output": 3, "laser_power_w_per_volt": 400}})",
       ErrorKind::kInvalidArgument, "io.laser_on_output is 40; allowed are digital outputs 0 to 31"},
      {R"({"arm_model": "rx90", "io": {"laser_on_output": 0, "motion_active_output": 1, "process_gas_output": 2,
          "crossjet_output": 3}})",
       ErrorKind::kInvalidArgument, "io.laser_power_w_per_volt is 0"},
      {R"({"arm_model": "rx90", "trigger_destination": "sensor-pc"})", ErrorKind::kInvalidArgument,
       "HOST:PORT with a port from 1 to 65535"},
      {R"({"arm_model": "rx90", "trigger_destination": "sensor-pc:70000"})", ErrorKind::kInvalidArgument,
       "trigger_destination is 'sensor-pc:70000'"},
      {R"({"arm_model": "rx90", "robot_port": 70000})", ErrorKind::kInvalidArgument, "robot_port is 70000"},
      {R"({"arm_model": "rx90", "listen_address": "0.0.0.0"})", ErrorKind::kInvalidArgument, "a token_file is needed"},
      {R"({"arm_model": "rx90", "encoder_resolution_rad": 0.01})", ErrorKind::kInvalidArgument, "encoder resolution"},
  };
  for (const auto& c : cases) {
    const Error e = refusal(c.json);
    EXPECT_EQ(e.kind(), c.kind) << c.json << ": " << e.message();
    EXPECT_NE(e.message().find(c.words), std::string::npos) << e.message();
  }
  const Result<Cs8ControllerConfig> missing = Cs8ControllerConfig::load(kExample + ".missing");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message().find("cs8-rx90.json.missing"), std::string::npos) << missing.error().message();
}

TEST(Cs8IoMapping, ACyclesOutputsAreTheMappedBitsAndThePowerVoltage) {
  Cs8IoMapping m;
  m.laser_on_output = 7;
  m.motion_active_output = 8;
  m.process_gas_output = 9;
  m.crossjet_output = 30;
  m.laser_power_analog_output = 2;
  ASSERT_TRUE(m.validate().ok());
  ProcessOutputs o;
  o.equipment = Equipment{true, 2000.0, true, false};
  o.arm_moving = true;
  Cs8Outputs out = cs8Outputs(o, m);
  EXPECT_EQ(out.digital, (1U << 7) | (1U << 8) | (1U << 9));
  EXPECT_EQ(out.analog_output, 2U);
  EXPECT_DOUBLE_EQ(out.analog_volts, 5.0);
  o.equipment = Equipment{false, 6000.0, false, true};
  o.arm_moving = false;
  out = cs8Outputs(o, m);
  EXPECT_EQ(out.digital, 1U << 30);
  EXPECT_DOUBLE_EQ(out.analog_volts, 10.0);  // clamped to the output's range
}

// The runtime as the CS8 would run it, over the emulated joint level instead of the LLI.
class NoTriggers final : public ITriggerOutput {
 public:
  void send(const TriggerEvent&) noexcept override { ++sent; }
  int sent = 0;
};

TEST(Cs8ControllerConfig, TheRuntimeWithTheFileKeepsItsRangesAndMapsItsOutputs) {
  const Result<Cs8ControllerConfig> c = Cs8ControllerConfig::load(kExample);
  ASSERT_TRUE(c.ok()) << c.error().message();
  EmulatedJointPort port(EmulatedCellConfig::defaults());
  NoTriggers triggers;
  Result<std::unique_ptr<ControllerRuntime>> made = ControllerRuntime::create(c->controller, port, triggers);
  ASSERT_TRUE(made.ok()) << made.error().message();
  ControllerRuntime& runtime = **made;
  EXPECT_EQ(runtime.info()->adapter_name, "staubli_cs8");
  ASSERT_TRUE(runtime.enablePower().ok());
  // Joint 1 at 155°: inside the RX90's ±160°, outside this cell's ±150°.
  JointVector target = port.heldPosition();
  target[0] = degToRad(155.0);
  const Status refused = runtime.moveJ(target, JointMotion{});
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().kind(), ErrorKind::kJointLimit) << refused.error().message();
  target[0] = degToRad(10.0);
  ASSERT_TRUE(runtime.moveJ(target, JointMotion{}).ok());
  Nanoseconds t = 0;
  runtime.cycle(t += runtime.config().motion.cycle_ns);
  EXPECT_EQ(cs8Outputs(port.processOutputs(), c->io).digital, 1U << c->io.motion_active_output);
  for (int i = 0; i < 5000 && runtime.status()->moving; ++i) runtime.cycle(t += runtime.config().motion.cycle_ns);
  EXPECT_FALSE(runtime.status()->moving);
  for (int i = 0; i < 250; ++i) runtime.cycle(t += runtime.config().motion.cycle_ns);  // the servo settles
  EXPECT_NEAR(runtime.here()->coeff(0), degToRad(10.0), 1e-5);
  EXPECT_EQ(cs8Outputs(port.processOutputs(), c->io).digital, 0U);
}

}  // namespace
}  // namespace rlw
