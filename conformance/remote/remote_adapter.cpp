// remote_adapter.cpp — the adapter "remote" (rlw/conformance/remote_target.hpp): the Robot.Motion,
// Cell.Sync, Cell.Calibration and Cell.Tracking suites instantiated with factories that connect to
// a server of the RLW wire protocol, take ownership, and ask a test cell for a fresh cell per check
// (and, for the cell profiles, for what its host knows and its truth).
#include <chrono>
#include <functional>
#include <memory>

#include "rlw/conformance/cell_calibration_suite.hpp"
#include "rlw/conformance/cell_sync_suite.hpp"
#include "rlw/conformance/cell_tracking_suite.hpp"
#include "rlw/conformance/remote_target.hpp"
#include "rlw/conformance/robot_motion_suite.hpp"
#include "rlw/remote/remote_camera.hpp"
#include "rlw/remote/remote_cell_control.hpp"
#include "rlw/remote/remote_clock.hpp"
#include "rlw/remote/remote_laser.hpp"
#include "rlw/remote/remote_robot.hpp"
#include "rlw/remote/remote_sensor.hpp"

namespace rlw::conformance {
namespace {

RemoteTarget& target() {
  static RemoteTarget t;
  return t;
}

// The robot connection's clock, which keeps the sensor's connection alive too: a check that uses
// only the robot for a while (the laser tool calibration looks through the camera) still owns the
// sensor, which the server would close after its heartbeat timeout of silence. A heartbeat changes
// nothing in the cell, so the figures stay those of the cell in process.
class KeepAliveClock final : public IClock {
 public:
  explicit KeepAliveClock(std::shared_ptr<remote::Connection> connection)
      : clock_(std::move(connection)), last_(std::chrono::steady_clock::now()) {}
  /// The connection to keep alive; none until set.
  void keepAlive(std::shared_ptr<remote::Connection> other) { other_ = std::move(other); }

  Nanoseconds now() override { return clock_.now(); }
  Status sleepUntil(Nanoseconds t_ns) override {
    if (other_) {
      const auto wall = std::chrono::steady_clock::now();
      if (wall - last_ >= kKeepAliveEvery) {
        if (const Result<std::int64_t> alive = other_->heartbeat(); !alive.ok()) return alive.error();
        last_ = wall;
      }
    }
    return clock_.sleepUntil(t_ns);
  }

 private:
  static constexpr std::chrono::milliseconds kKeepAliveEvery{1000};
  remote::RemoteClock clock_;
  std::shared_ptr<remote::Connection> other_;
  std::chrono::steady_clock::time_point last_;
};

// What a check holds for as long as it runs: the connections and the clients on them.
struct RemoteRig {
  std::unique_ptr<remote::RemoteRobot> robot;
  std::unique_ptr<KeepAliveClock> clock;
  std::unique_ptr<remote::RemoteCellControl> control;
  std::unique_ptr<remote::RemoteSensor> sensor;
  std::unique_ptr<remote::RemoteLaser> laser;
  std::unique_ptr<remote::RemoteCamera> camera;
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

// The robot's connection, owned, with its clock and the test-cell controls (if offered) on it.
Result<std::shared_ptr<RemoteRig>> openRig() {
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
  rig->clock = std::make_unique<KeepAliveClock>(*connection);
  rig->control = std::make_unique<remote::RemoteCellControl>(*connection);
  return rig;
}

Result<std::shared_ptr<RemoteRig>> connectRobot(const remote::CellSetup& setup) {
  Result<std::shared_ptr<RemoteRig>> opened = openRig();
  if (!opened.ok()) return opened.error();
  std::shared_ptr<RemoteRig> rig = *opened;
  const std::shared_ptr<remote::Connection>& connection = rig->robot->connection();
  if (rig->control->offered()) {
    if (const Status fresh = rig->control->reset(setup); !fresh.ok()) return fresh.error();
    return rig;
  }
  if (setup.delay_ms || setup.loss_fraction > 0.0) {
    return Error::format(ErrorKind::kUnsupported,
                         "{} is not a test cell: it cannot set its sensor's delay or lose results on request",
                         connection->describe());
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

// The sensor's connection, owned.
Status connectSensor(RemoteRig& rig) {
  const RemoteTarget& t = target();
  if (t.sensor_address.empty()) {
    return Error(ErrorKind::kUnsupported, "no sensor server: give its address, --sensor tcp://HOST:PORT");
  }
  remote::ConnectOptions options = t.options;
  options.client_name = "rlw conformance";
  options.role = remote::Role::kOwner;
  Result<std::unique_ptr<remote::RemoteSensor>> sensor = remote::RemoteSensor::connect(t.sensor_address, options);
  if (!sensor.ok()) return sensor.error();
  rig.sensor = std::move(*sensor);
  rig.clock->keepAlive(rig.sensor->connection());
  return {};
}

// A fresh cell of a profile the test cell makes by `reset`; kUnsupported, saying what is missing,
// from a served cell that is not a test cell (its checks end not verified with that reason).
Result<std::shared_ptr<RemoteRig>> connectTestCell(const std::function<Status(remote::RemoteCellControl&)>& reset,
                                                   std::string_view missing) {
  if (target().sensor_address.empty()) {
    return Error(ErrorKind::kUnsupported, "no sensor server: give its address, --sensor tcp://HOST:PORT");
  }
  Result<std::shared_ptr<RemoteRig>> opened = openRig();
  if (!opened.ok()) return opened.error();
  std::shared_ptr<RemoteRig> rig = *opened;
  if (!rig->control->offered()) {
    return Error::format(ErrorKind::kUnsupported, "{} is not a test cell: it does not say {}",
                         rig->robot->connection()->describe(), missing);
  }
  if (const Status fresh = reset(*rig->control); !fresh.ok()) return fresh.error();
  if (const Status sensor = connectSensor(*rig); !sensor.ok()) return sensor.error();
  rig->laser = std::make_unique<remote::RemoteLaser>(rig->robot->connection());
  return rig;
}

Result<CalibrationCellUnderTest> makeRemoteCalibrationCell(const CalibrationConditions& conditions) {
  Result<std::shared_ptr<RemoteRig>> made = connectTestCell(
      [&](remote::RemoteCellControl& control) {
        return control.resetForCalibration(conditions);
      },
      "where its calibration objects stand");
  if (!made.ok()) return made.error();
  RemoteRig& rig = **made;
  rig.camera = std::make_unique<remote::RemoteCamera>(rig.robot->connection());
  const Result<remote::CalibrationCellKnowledge> known = rig.control->calibrationCell();
  if (!known.ok()) return known.error();
  CalibrationCellUnderTest out;
  out.devices = CalibrationCell{rig.robot.get(), rig.clock.get(), rig.sensor.get(), rig.camera.get(), rig.laser.get()};
  out.setup = known->setup;
  out.truth = CalibrationCellTruth{known->T_N_L, known->T_N_S, known->T_L_S};
  out.key = known->key;
  out.owner = *made;
  return out;
}

Result<TrackingCellUnderTest> makeRemoteTrackingCell(const TrackingCellConditions& conditions) {
  Result<std::shared_ptr<RemoteRig>> made = connectTestCell(
      [&](remote::RemoteCellControl& control) {
        return control.resetForTracking(conditions);
      },
      "which seam it offers and the job its host knows");
  if (!made.ok()) return made.error();
  RemoteRig& rig = **made;
  Result<remote::TrackingCellKnowledge> known = rig.control->trackingCell();
  if (!known.ok()) return known.error();
  TrackingCellUnderTest out;
  out.robot = rig.robot.get();
  out.sensor = rig.sensor.get();
  out.laser = rig.laser.get();
  out.clock = rig.clock.get();
  out.job = std::move(known->job);
  out.reference_config = known->reference_config;
  out.truth.true_seam = std::move(known->true_seam);
  out.truth.focal_points = [control = rig.control.get()] {
    Result<std::vector<FocalSample>> focal = control->trueFocalPoints();
    return focal.ok() ? std::move(*focal) : std::vector<FocalSample>();
  };
  out.owner = *made;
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
  if (const Status sensor = connectSensor(rig); !sensor.ok()) return sensor.error();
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

INSTANTIATE_TEST_SUITE_P(remote, CellCalibration,
                         testing::Values(NamedCalibrationCell{"served", "thesis", "remote", &makeRemoteCalibrationCell,
                                                              referenceImplementation()}),
                         calibrationCellName);

INSTANTIATE_TEST_SUITE_P(remote, CellTracking,
                         testing::Values(NamedTrackingCellFactory{"served", "remote", "thesis", &makeRemoteTrackingCell,
                                                                  referenceTracker()}),
                         trackingFactoryName);

}  // namespace rlw::conformance
