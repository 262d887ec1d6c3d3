// emulated_sensor_config_test.cpp — validation of the emulated sensor's and the joint elasticity's
// configuration: every field out of range is refused with kInvalidArgument naming it and its range,
// and the cell refuses to be made with it.
#include "rlw/emulator/emulated_sensor_config.hpp"

#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "rlw/emulator/emulated_cell.hpp"

namespace rlw {
namespace {

struct Case {
  std::string name;
  std::function<void(EmulatedCellConfig&)> spoil;
  std::string message;  ///< a part of the message
};

class SensorConfigValidation : public testing::TestWithParam<Case> {};

TEST_P(SensorConfigValidation, IsRefusedNamingTheFieldAndTheRange) {
  EmulatedCellConfig config;
  ASSERT_TRUE(config.validate().ok());
  GetParam().spoil(config);
  const Status s = config.validate();
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().kind(), ErrorKind::kInvalidArgument);
  EXPECT_NE(std::string(s.error().message()).find(GetParam().message), std::string::npos)
      << s.error().message();
  const Result<std::unique_ptr<EmulatedCell>> cell = EmulatedCell::create(config);
  ASSERT_FALSE(cell.ok());
  EXPECT_EQ(cell.error().kind(), ErrorKind::kInvalidArgument);
}

INSTANTIATE_TEST_SUITE_P(
    Fields, SensorConfigValidation,
    testing::Values(
        Case{"fixed", [](EmulatedCellConfig& c) { c.sensor.timing.fixed_latency_ms = -1.0; },
             "sensor timing: fixed_latency_ms -1 is outside [0, 100] ms"},
        Case{"network_min", [](EmulatedCellConfig& c) { c.sensor.timing.network_latency_min_ms = 200.0; },
             "network_latency_min_ms 200 is outside [0, 100] ms"},
        Case{"network_max", [](EmulatedCellConfig& c) { c.sensor.timing.network_latency_max_ms = 0.01; },
             "network_latency_max_ms 0.01 is outside [0.05, 100] ms (from network_latency_min_ms)"},
        Case{"poll", [](EmulatedCellConfig& c) { c.sensor.timing.poll_rate_hz = 10.0; },
             "poll_rate_hz 10 is outside [100, 1000000] Hz"},
        Case{"drift", [](EmulatedCellConfig& c) { c.sensor.timing.clock_drift_ppm = 5000.0; },
             "clock_drift_ppm 5000 is outside [-1000, 1000] ppm"},
        Case{"start", [](EmulatedCellConfig& c) { c.sensor.timing.start_jitter_max_ms = std::nan(""); },
             "start_jitter_max_ms nan is outside [0, 100] ms"},
        Case{"acquisition", [](EmulatedCellConfig& c) { c.sensor.timing.acquisition_ms = 0.0; },
             "acquisition_ms 0 is outside (0, 100] ms"},
        Case{"processing_min", [](EmulatedCellConfig& c) { c.sensor.timing.processing_min_ms = -0.5; },
             "processing_min_ms -0.5 is outside [0, 1000] ms"},
        Case{"processing_max", [](EmulatedCellConfig& c) { c.sensor.timing.processing_max_ms = 0.1; },
             "processing_max_ms 0.1 is outside [0.5, 1000] ms"},
        Case{"result", [](EmulatedCellConfig& c) { c.sensor.timing.result_latency_ms = 101.0; },
             "result_latency_ms 101 is outside [0, 100] ms"},
        Case{"rate", [](EmulatedCellConfig& c) { c.sensor.timing.max_rate_hz = 0.0; },
             "max_rate_hz 0 is outside (0, 10000] Hz"},
        Case{"loss", [](EmulatedCellConfig& c) { c.sensor.faults.loss_fraction = 1.5; },
             "sensor faults: loss_fraction 1.5 is outside [0, 1]"},
        Case{"late", [](EmulatedCellConfig& c) { c.sensor.faults.late_fraction = -0.1; },
             "late_fraction -0.1 is outside [0, 1]"},
        Case{"late_extra", [](EmulatedCellConfig& c) { c.sensor.faults.late_extra_ms = -5.0; },
             "late_extra_ms -5 is outside [0, 10000] ms"},
        Case{"reorder", [](EmulatedCellConfig& c) { c.sensor.faults.reorder_fraction = 2.0; },
             "reorder_fraction 2 is outside [0, 1]"},
        Case{"free_running", [](EmulatedCellConfig& c) { c.sensor.free_running_rate_hz = 250.0; },
             "free_running_rate_hz 250 is outside (0, 200] Hz"},
        Case{"free_running_period",
             [](EmulatedCellConfig& c) {
               c.sensor.timing.max_rate_hz = 1000.0;
               c.sensor.free_running_rate_hz = 500.0;
             },
             "period of 1.9998 ms on the controller's clock, shorter than the acquisition of 3.5 ms"},
        Case{"capacity", [](EmulatedCellConfig& c) { c.sensor.result_capacity = 0; },
             "result_capacity 0 is outside [1, 10000000]"},
        Case{"truth", [](EmulatedCellConfig& c) { c.sensor.truth_capacity = 0; },
             "truth_capacity 0 is outside [1, 10000000]"},
        Case{"spec", [](EmulatedCellConfig& c) { c.sensor.spec.scan_line_mm = -1.0; }, "sensor: spec: "},
        Case{"natural_frequency", [](EmulatedCellConfig& c) { c.elasticity.natural_frequency_hz = 0.5; },
             "joint elasticity natural_frequency_hz 0.5 is outside [1, 1000] Hz"},
        Case{"damping", [](EmulatedCellConfig& c) { c.elasticity.damping_ratio = 0.0; },
             "joint elasticity damping_ratio 0 is outside (0, 10]"},
        Case{"stiff", [](EmulatedCellConfig& c) { c.elasticity.natural_frequency_hz = 200.0; },
             "too stiff for the joint controller's RK4 step of 1 ms: at most 79.6 Hz"},
        Case{"tool", [](EmulatedCellConfig& c) { c.T_N_S = Pose::translation(std::nan(""), 0.0, 0.0); },
             "must be finite poses"}),
    [](const testing::TestParamInfo<Case>& param_info) { return param_info.param.name; });

TEST(SensorConfig, TheDefaultsValidateAndARigidArmNeedsNoElasticity) {
  EmulatedCellConfig config;
  EXPECT_TRUE(config.validate().ok());
  config.elasticity.enabled = false;
  config.elasticity.natural_frequency_hz = 0.0;  // not used
  EXPECT_TRUE(config.validate().ok());
  // The stiff elasticity is fine with a finer RK4 step.
  config.elasticity.enabled = true;
  config.elasticity.natural_frequency_hz = 200.0;
  config.joint_controller.substeps = 16;
  EXPECT_TRUE(config.validate().ok());
}

TEST(SensorConfig, TheDefaultSceneIsTheStandardLineSeam) {
  const EmulatedCellConfig config;
  ASSERT_EQ(config.seams.size(), 1U);
  EXPECT_NEAR(config.seams.front().length(), 200.0, 1e-9);
  EXPECT_TRUE(config.T_N_S.isApprox(referenceSensorTool()));
}

}  // namespace
}  // namespace rlw
