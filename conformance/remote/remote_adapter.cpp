// remote_adapter.cpp — the adapter "remote" (rlw/conformance/remote_target.hpp): the Robot.Motion
// and Cell.Sync suites instantiated with factories that connect to a server of the RLW wire
// protocol, take ownership, and ask a test cell for a fresh cell per check.
#include <chrono>
#include <memory>

#include "rlw/conformance/cell_sync_suite.hpp"
#include "rlw/conformance/remote_target.hpp"
#include "rlw/conformance/robot_motion_suite.hpp"
#include "rlw/remote/remote_cell_control.hpp"
#include "rlw/remote/remote_clock.hpp"
#include "rlw/remote/remote_robot.hpp"
#include "rlw/remote/remote_sensor.hpp"

namespace rlw::conformance {
namespace {

RemoteTarget& target() {
  static RemoteTarget t;
  return t;
}

// What a check holds for as long as it runs: the connections and the clients on them.
struct RemoteRig {
  std::unique_ptr<remote::RemoteRobot> robot;
  std::unique_ptr<remote::RemoteClock> clock;
  std::unique_ptr<remote::RemoteCellControl> control;
  std::unique_ptr<remote::RemoteSensor> sensor;
};

constexpr Nanoseconds kRestPollNs = 20'000'000;
constexpr Nanoseconds kRestLimitNs = 60'000'000'000;

// A served robot that is not a test cell is made ready by hand: stopped, at rest, its streams
// drained, so that the check begins with what it does.
Status bringToRest(IRobot& robot, IClock& clock) {
  if (const Status stopped = robot.stop(); !stopped.ok()) return stopped;
  const Nanoseconds deadline = clock.now() + kRestLimitNs;
  for (;;) {
    const Result<RobotStatus> s = robot.status();
    if (!s.ok()) return s.error();
    if (!s->moving) break;
    if (clock.now() > deadline) return Error(ErrorKind::kTimeout, "the served robot did not come to rest");
    if (const Status slept = clock.sleepFor(kRestPollNs); !slept.ok()) return slept;
  }
  std::vector<JointSample> samples(256);
  std::vector<TriggerEvent> triggers(256);
  for (;;) {
    const Result<std::size_t> n = robot.drainJointSamples(samples);
    if (!n.ok()) return n.error();
    if (*n < samples.size()) break;
  }
  for (;;) {
    const Result<std::size_t> n = robot.drainTriggerEvents(triggers);
    if (!n.ok()) return n.error();
    if (*n < triggers.size()) break;
  }
  return {};
}

Result<std::shared_ptr<RemoteRig>> connectRobot(const remote::CellSetup& setup) {
  const RemoteTarget& t = target();
  if (t.robot_address.empty()) {
    return Error(ErrorKind::kUnsupported, "no server to certify: give its address, --robot tcp://HOST:PORT");
  }
  remote::ConnectOptions options = t.options;
  options.client_name = "rlw conformance";
  options.role = remote::Role::kOwner;
  Result<std::shared_ptr<remote::Connection>> connection = remote::Connection::open(t.robot_address, options);
  if (!connection.ok()) return connection.error();
  const remote::Services& services = (*connection)->session().services;
  if (!services.robot || !services.clock) {
    return Error::format(ErrorKind::kInvalidArgument, "{} offers {}: a robot and its clock are needed",
                         (*connection)->describe(), services.describe());
  }
  auto rig = std::make_shared<RemoteRig>();
  rig->robot = std::make_unique<remote::RemoteRobot>(*connection);
  rig->clock = std::make_unique<remote::RemoteClock>(*connection);
  rig->control = std::make_unique<remote::RemoteCellControl>(*connection);
  if (rig->control->offered()) {
    if (const Status fresh = rig->control->reset(setup); !fresh.ok()) return fresh.error();
    return rig;
  }
  if (setup.delay_ms || setup.loss_fraction > 0.0) {
    return Error::format(ErrorKind::kUnsupported,
                         "{} is not a test cell: it cannot set its sensor's delay or lose results on request",
                         (*connection)->describe());
  }
  if (const Status rest = bringToRest(*rig->robot, *rig->clock); !rest.ok()) return rest.error();
  return rig;
}

Result<RobotUnderTest> makeRemoteRobot() {
  Result<std::shared_ptr<RemoteRig>> rig = connectRobot({});
  if (!rig.ok()) return rig.error();
  RobotUnderTest out;
  out.robot = (*rig)->robot.get();
  out.clock = (*rig)->clock.get();
  if ((*rig)->control->offered()) {
    out.press_emergency_stop = [control = (*rig)->control.get()] { return control->pressEmergencyStop(); };
  }
  out.owner = *rig;
  return out;
}

Result<CellUnderTest> makeRemoteCell(const CellConditions& conditions) {
  const RemoteTarget& t = target();
  if (t.sensor_address.empty()) {
    return Error(ErrorKind::kUnsupported, "no sensor server: give its address, --sensor tcp://HOST:PORT");
  }
  Result<std::shared_ptr<RemoteRig>> made = connectRobot(remote::CellSetup{conditions.delay_ms, conditions.loss_fraction});
  if (!made.ok()) return made.error();
  RemoteRig& rig = **made;
  remote::ConnectOptions options = t.options;
  options.client_name = "rlw conformance";
  options.role = remote::Role::kOwner;
  Result<std::unique_ptr<remote::RemoteSensor>> sensor = remote::RemoteSensor::connect(t.sensor_address, options);
  if (!sensor.ok()) return sensor.error();
  rig.sensor = std::move(*sensor);
  CellUnderTest out;
  out.robot = rig.robot.get();
  out.sensor = rig.sensor.get();
  out.clock = rig.clock.get();
  if (!rig.control->offered()) {
    (void)rig.sensor->stop();
    return Error::format(ErrorKind::kUnsupported,
                         "{} is not a test cell: it does not say where its seam and its sensor tool are",
                         rig.robot->connection()->describe());
  }
  const Result<remote::SeamStart> start = rig.control->seamStart();
  if (!start.ok()) return start.error();
  out.sensor_tool = start->sensor_tool;
  out.T_B_S_start = start->T_B_S_start;
  const Result<std::optional<Nanoseconds>> delay = rig.control->trueDelayNs();
  if (delay.ok()) out.truth.delay_ns = *delay;
  remote::RemoteCellControl* control = rig.control.get();
  out.truth.acquisition = [control](std::uint64_t index) -> std::optional<KnownAcquisition> {
    const Result<std::optional<remote::TrueAcquisition>> a = control->trueAcquisition(index);
    if (!a.ok() || !a->has_value()) return std::nullopt;
    return KnownAcquisition{(*a)->t_acquisition_ns, (*a)->ideal_features};
  };
  out.truth.results_lost = [control]() -> std::size_t {
    const Result<std::uint64_t> lost = control->trueResultsLost();
    return lost.ok() ? static_cast<std::size_t>(*lost) : 0;
  };
  out.owner = *made;
  return out;
}

}  // namespace

void setRemoteTarget(const RemoteTarget& t) { target() = t; }
const RemoteTarget& remoteTarget() { return target(); }

INSTANTIATE_TEST_SUITE_P(remote, RobotMotion, testing::Values(NamedRobotFactory{"served", &makeRemoteRobot}),
                         robotFactoryName);

INSTANTIATE_TEST_SUITE_P(remote, CellSync, testing::Values(NamedCellFactory{"served", "remote", &makeRemoteCell}),
                         cellFactoryName);

}  // namespace rlw::conformance
