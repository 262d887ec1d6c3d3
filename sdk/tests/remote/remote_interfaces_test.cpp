// remote_interfaces_test.cpp — the Remote* interfaces against the emulated cell served over
// loopback: every call crosses the wire with nothing lost, lockstep gives the in-process numbers
// bit for bit, the streams are each connection's own (docs/protocol.md).
#include <cstring>

#include <gtest/gtest.h>

#include "remote_test_support.hpp"
#include "rlw/experiments/motion_experiment.hpp"
#include "rlw/remote/remote_clock.hpp"
#include "rlw/remote/remote_laser.hpp"
#include "rlw/remote/remote_robot.hpp"
#include "rlw/remote/remote_sensor.hpp"
#include "rlw/sync/sine_experiment.hpp"

namespace rlw::remote::test {
namespace {

void expectSameSamples(const std::vector<JointSample>& a, const std::vector<JointSample>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].t_ns, b[i].t_ns) << i;
    ASSERT_EQ(a[i].cycle, b[i].cycle) << i;
    ASSERT_TRUE(sameBits(a[i].q_desired_rad, b[i].q_desired_rad)) << i;
    ASSERT_TRUE(sameBits(a[i].qd_desired_rad_s, b[i].qd_desired_rad_s)) << i;
    ASSERT_TRUE(sameBits(a[i].q_measured_rad, b[i].q_measured_rad)) << i;
    ASSERT_TRUE(sameBits(a[i].qd_measured_rad_s, b[i].qd_measured_rad_s)) << i;
  }
}

struct RemoteCell {
  std::unique_ptr<RemoteRobot> robot;
  std::unique_ptr<RemoteClock> clock;
  std::unique_ptr<RemoteLaser> laser;
};

RemoteCell connectOwner(const ServedEmulator& served, std::string name = "owner") {
  ConnectOptions options;
  options.client_name = std::move(name);
  Result<std::unique_ptr<RemoteRobot>> robot = RemoteRobot::connect(served.robotAddress(), options);
  EXPECT_TRUE(robot.ok()) << (robot.ok() ? "" : robot.error().describe());
  if (!robot.ok()) return {};
  RemoteCell out;
  out.clock = std::make_unique<RemoteClock>((*robot)->connection());
  out.laser = std::make_unique<RemoteLaser>((*robot)->connection());
  out.robot = std::move(*robot);
  return out;
}

TEST(RemoteInterfaces, TheHandshakeSaysWhatThePortOffers) {
  auto served = serveEmulator();
  ASSERT_TRUE(served);
  RemoteCell remote = connectOwner(*served);
  ASSERT_TRUE(remote.robot);
  const SessionInfo& s = remote.robot->connection()->session();
  EXPECT_EQ(s.server_name, "emulator");
  EXPECT_EQ(s.server_version.major, kProtocolVersion.major);
  EXPECT_EQ(s.time_mode, TimeMode::kLockstep);
  EXPECT_TRUE(s.services.robot && s.services.laser && s.services.clock);
  EXPECT_FALSE(s.services.sensor);
  EXPECT_FALSE(s.services.camera);  // the served cell has none
  EXPECT_EQ(s.max_frame_bytes, kDefaultMaxFrameBytes);
  EXPECT_TRUE(remote.robot->connection()->ownsDevice());
  const Result<std::unique_ptr<RemoteSensor>> wrong = RemoteSensor::connect(served->robotAddress());
  ASSERT_FALSE(wrong.ok());
  EXPECT_EQ(wrong.error().kind(), ErrorKind::kUnsupported);
  EXPECT_NE(wrong.error().message().find("offers no sensor"), std::string_view::npos) << wrong.error().message();
  EXPECT_TRUE(served->waitForLog("hello from 'owner', protocol 1.2"));
}

TEST(RemoteInterfaces, InfoAndStatusCrossTheWireUnchanged) {
  auto served = serveEmulator();
  ASSERT_TRUE(served);
  RemoteCell remote = connectOwner(*served);
  ASSERT_TRUE(remote.robot);
  const Result<RobotInfo> info = remote.robot->info();
  ASSERT_TRUE(info.ok());
  const RobotSpec rx90 = RobotSpec::rx90();
  EXPECT_EQ(info->adapter_name, "emulator");
  EXPECT_EQ(info->spec.name, rx90.name);
  EXPECT_EQ(info->spec.geometry.d3_mm, rx90.geometry.d3_mm);
  EXPECT_TRUE(sameBits(info->spec.limits.max_velocity_rad_s, rx90.limits.max_velocity_rad_s));
  EXPECT_TRUE(sameBits(info->spec.limits.min_rad, rx90.limits.min_rad));
  EXPECT_EQ(info->cycle_time_ns, 4'000'000);
  EXPECT_GT(info->trajectory_capacity, 0U);
  const Result<RobotStatus> status = remote.robot->status();
  ASSERT_TRUE(status.ok());
  EXPECT_FALSE(status->powered);
  EXPECT_EQ(status->time_ns, 0);
  EXPECT_EQ(status->last_stop, StopReason::kNone);
  const Result<JointVector> q = remote.robot->here();
  ASSERT_TRUE(q.ok());
  EXPECT_TRUE(sameBits(*q, EmulatedCellConfig::defaults().q_initial_rad) || (*q - EmulatedCellConfig::defaults().q_initial_rad).norm() < 1e-5);
  // An error crosses with its kind and message: motion without power.
  const Status refused = remote.robot->moveJ(*q, JointMotion{});
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().kind(), ErrorKind::kRefused);
  EXPECT_NE(refused.error().message().find("power"), std::string_view::npos) << refused.error().message();
}

// The line experiment of thesis 6.4.4 through RemoteRobot and RemoteClock in lockstep gives the
// joint stream of the in-process run, bit for bit.
TEST(RemoteInterfaces, LockstepGivesTheInProcessJointStreamBitForBit) {
  const MotionExperiment line = MotionExperiment::make(MotionExperimentKind::kCorner);
  Result<std::unique_ptr<EmulatedCell>> local = EmulatedCell::create(EmulatedCellConfig::defaults());
  ASSERT_TRUE(local.ok());
  const Result<MotionRun> in_process = runMotionExperiment((*local)->robot(), **local, line);
  ASSERT_TRUE(in_process.ok()) << in_process.error().describe();

  auto served = serveEmulator();
  ASSERT_TRUE(served);
  RemoteCell remote = connectOwner(*served);
  ASSERT_TRUE(remote.robot);
  const Result<MotionRun> over_the_wire = runMotionExperiment(*remote.robot, *remote.clock, line);
  ASSERT_TRUE(over_the_wire.ok()) << over_the_wire.error().describe();
  ASSERT_GT(in_process->samples.size(), 500U);
  expectSameSamples(in_process->samples, over_the_wire->samples);
  EXPECT_EQ(over_the_wire->info.spec.name, "rx90");
}

// An observer's copy of the joint stream is its own: draining it takes nothing from the owner's.
TEST(RemoteInterfaces, EveryConnectionDrainsItsOwnCopyOfTheStreams) {
  auto served = serveEmulator();
  ASSERT_TRUE(served);
  RemoteCell owner = connectOwner(*served);
  ASSERT_TRUE(owner.robot);
  ConnectOptions observe;
  observe.role = Role::kObserver;
  Result<std::unique_ptr<RemoteRobot>> observer = RemoteRobot::connect(served->robotAddress(), observe);
  ASSERT_TRUE(observer.ok());
  ASSERT_TRUE(owner.robot->setTriggerSchedule(TriggerSchedule{true, 200.0, 0}).ok());
  ASSERT_TRUE(owner.clock->sleepFor(1'000'000'000).ok());
  std::vector<JointSample> a(1000), b(1000);
  std::vector<TriggerEvent> ta(1000), tb(1000);
  const Result<std::size_t> na = owner.robot->drainJointSamples(a);
  const Result<std::size_t> nb = (*observer)->drainJointSamples(b);
  const Result<std::size_t> ma = owner.robot->drainTriggerEvents(ta);
  const Result<std::size_t> mb = (*observer)->drainTriggerEvents(tb);
  ASSERT_TRUE(na.ok() && nb.ok() && ma.ok() && mb.ok());
  EXPECT_EQ(*na, 251U);  // samples 0 … 250 (t = 0 … 1 s)
  EXPECT_EQ(*nb, *na);
  EXPECT_EQ(*ma, 200U);  // 200 Hz for 1 s
  EXPECT_EQ(*mb, *ma);
  a.resize(*na);
  b.resize(*nb);
  expectSameSamples(a, b);
  for (std::size_t i = 0; i < *ma; ++i) {
    EXPECT_EQ(ta[i].index, tb[i].index);
    EXPECT_EQ(ta[i].t_ns, tb[i].t_ns);
  }
  EXPECT_EQ((*observer)->drainJointSamples(b).value(), 0U);
}

// The sine experiment of 6.5.2 with RemoteSensor on the sensor's port: every result arrives with
// its trigger's index, as in process.
TEST(RemoteInterfaces, TheSensorsResultsCrossTheWireAsInProcess) {
  const auto runOn = [](IRobot& robot, ISensor& sensor, IClock& clock) {
    EXPECT_TRUE(robot.enablePower().ok());
    EXPECT_TRUE(sensor.start(SensorMode::kTriggered).ok());
    EXPECT_TRUE(robot.setTriggerSchedule(TriggerSchedule{true, 200.0, 0}).ok());
    EXPECT_TRUE(clock.sleepFor(500'000'000).ok());
    std::vector<SensorResult> results(500);
    const Result<std::size_t> n = sensor.drainResults(results);
    EXPECT_TRUE(n.ok());
    results.resize(n.ok() ? *n : 0);
    return results;
  };
  Result<std::unique_ptr<EmulatedCell>> local = EmulatedCell::create(EmulatedCellConfig::defaults());
  ASSERT_TRUE(local.ok());
  const std::vector<SensorResult> expected = runOn((*local)->robot(), (*local)->sensor(), **local);
  auto served = serveEmulator();
  ASSERT_TRUE(served);
  RemoteCell remote = connectOwner(*served);
  ASSERT_TRUE(remote.robot);
  Result<std::unique_ptr<RemoteSensor>> sensor = RemoteSensor::connect(served->sensorAddress());
  ASSERT_TRUE(sensor.ok()) << sensor.error().describe();
  const Result<SensorInfo> info = (*sensor)->info();
  ASSERT_TRUE(info.ok());
  EXPECT_EQ(info->spec.scan_line_mm, LaserLineSensorSpec::falldorfS5A().scan_line_mm);
  const std::vector<SensorResult> got = runOn(*remote.robot, **sensor, *remote.clock);
  ASSERT_GT(expected.size(), 90U);
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].trigger_index, expected[i].trigger_index);
    EXPECT_EQ(got[i].t_received_ns, expected[i].t_received_ns);
    EXPECT_EQ(got[i].skipped, expected[i].skipped);
    EXPECT_EQ(got[i].features.onsheet, expected[i].features.onsheet);
    EXPECT_TRUE(sameBits(got[i].features.sy_mm, expected[i].features.sy_mm)) << i;  // NaN off-sheet too
    EXPECT_TRUE(sameBits(got[i].features.sz_mm, expected[i].features.sz_mm)) << i;
  }
}

TEST(RemoteInterfaces, TheLaserIsSwitchedByTheRobotsOwnerOnly) {
  auto served = serveEmulator();
  ASSERT_TRUE(served);
  RemoteCell owner = connectOwner(*served, "welder");
  ASSERT_TRUE(owner.robot);
  ASSERT_TRUE(owner.laser->selectStation(2).ok());
  ASSERT_TRUE(owner.laser->setPower(1500.0).ok());
  ASSERT_TRUE(owner.laser->fire(true).ok());
  const Result<LaserStatus> on = owner.laser->status();
  ASSERT_TRUE(on.ok());
  EXPECT_TRUE(on->firing);
  EXPECT_EQ(on->station, 2);
  EXPECT_EQ(on->power_setpoint_w, 1500.0);
  const Status range = owner.laser->setPower(5000.0);
  ASSERT_FALSE(range.ok());
  EXPECT_EQ(range.error().kind(), ErrorKind::kInvalidArgument);

  ConnectOptions observe;
  observe.role = Role::kObserver;
  observe.client_name = "onlooker";
  Result<std::shared_ptr<Connection>> connection = Connection::open(served->robotAddress(), observe);
  ASSERT_TRUE(connection.ok());
  RemoteLaser watcher(*connection);
  const Status refused = watcher.fire(false);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().kind(), ErrorKind::kRefused);
  EXPECT_NE(refused.error().message().find("'welder'"), std::string_view::npos) << refused.error().message();
  EXPECT_TRUE(watcher.status()->firing);  // status is for everyone; nothing changed
}

}  // namespace
}  // namespace rlw::remote::test
