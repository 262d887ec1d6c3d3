// soak_command.cpp — `rlw soak`: the served controller runtime soaked (docs/protocol.md,
// "Reliability"; thesis 6.3 trajectory-based control, 6.5.1 the synchronisation): the emulated cell
// served in this process on loopback in lockstep, a host streaming one long trajectory into its Tool
// Trajectory Buffer as a long weld job would, while faults drawn from a seed hit it — the owner's
// connection dropped (and ownership given up) with reconnection and resumption, a client that
// drains its streams too slowly, clients sending bad frames, and sensor results lost, late,
// reordered and held back by outages of the sensor PC. It checks that nothing is lost (the joint
// stream has every cycle; the path passes every accepted location; after every drop the arm rests on
// the last one), nothing is mispaired (every result the synchroniser places is tied to its own
// trigger, by the cell's truth), the losses are counted, and the memory stays bounded (the process's
// resident size after the warm-up, the server's queues). Prints one JSON line; exit 1 when a check
// fails.
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "command.hpp"
#include "emulated_served_cell.hpp"
#include "json_writer.hpp"
#include "rlw/core/random.hpp"
#include "rlw/job/reference_tools.hpp"
#include "rlw/kinematics/dgm.hpp"
#include "rlw/remote/remote_cell_control.hpp"
#include "rlw/remote/remote_clock.hpp"
#include "rlw/remote/remote_robot.hpp"
#include "rlw/remote/remote_sensor.hpp"
#include "rlw/remote/server.hpp"
#include "rlw/sync/synchroniser.hpp"

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define RLW_SOAK_UNDER_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define RLW_SOAK_UNDER_ASAN 1
#endif

namespace rlw::cli {
namespace soak_command {

constexpr std::string_view kWords = "soak";

constexpr OptionSpec kOptions[] = {
    OptionSpec::number("simulated-s", "simulated time to soak for")
        .within(Range::closed(5, 3600), "s",
                "long enough for every kind of fault to happen at least once, at most an hour of the cell's time")
        .byDefault("600"),
    OptionSpec::seed("seed of the faults and of the emulated cell"),
};

// The bounds the soak asserts (docs/protocol.md, "Reliability").
constexpr double kMaxRssGrowthMb = 8.0;        // resident size after the warm-up (no sanitizer)
constexpr double kMaxPeakRssMb = 64.0;         // the process's peak resident size (no sanitizer)
constexpr double kPassToleranceMm = 0.01;      // the desired path (cycle to cycle) to a location
constexpr double kRestToleranceMm = 0.1;       // the measured pose at rest to the last location
constexpr Nanoseconds kStepNs = 100'000'000;   // the host's step: one lockstep slice
constexpr std::size_t kAheadLocations = 40;    // the host keeps 2 s of path in the buffer
constexpr double kCircleRadiusMm = 40.0;
constexpr int kLocationsPerLap = 50;           // 5.0 mm apart: 50 ms at 100 mm/s

struct Memory {
  double rss_mb = 0.0;
  double peak_mb = 0.0;
};

// VmRSS and VmHWM of this process (/proc/self/status).
Memory memoryNow() {
  Memory m;
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);) {
    double kb = 0.0;
    if (std::sscanf(line.c_str(), "VmRSS: %lf kB", &kb) == 1) m.rss_mb = kb / 1024.0;
    if (std::sscanf(line.c_str(), "VmHWM: %lf kB", &kb) == 1) m.peak_mb = kb / 1024.0;
  }
  return m;
}

// A client that sends one bad frame before its handshake and must be closed by the server with a
// protocol error (docs/protocol.md, "Faults"): returns whether it was closed within 10 s.
bool sendABadFrame(std::uint16_t port, Random& rng) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return false;
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    ::close(fd);
    return false;
  }
  std::string bytes;
  switch (rng.below(4)) {
    case 0: bytes = std::string(1, '\0'); break;                   // a frame of zero bytes
    case 1: bytes = std::string("\x81\x80\x01", 3); break;         // 16385 bytes announced before the handshake
    case 2: bytes = std::string("\x10" "abc", 4); break;           // truncated: the stream ends inside it
    default: {                                                     // not a Request: wire type 7
      const std::size_t n = 1 + rng.below(100);
      bytes.push_back(static_cast<char>(n));
      bytes.push_back(static_cast<char>(0xff));
      for (std::size_t i = 1; i < n; ++i) bytes.push_back(static_cast<char>(rng.below(256)));
    }
  }
  (void)::send(fd, bytes.data(), bytes.size(), MSG_NOSIGNAL);
  ::shutdown(fd, SHUT_WR);
  bool closed = false;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  char buffer[4096];
  while (std::chrono::steady_clock::now() < deadline) {
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, 100) <= 0) continue;
    const ssize_t n = ::recv(fd, buffer, sizeof buffer, 0);
    if (n <= 0) {
      closed = true;
      break;
    }
  }
  ::close(fd);
  return closed;
}

struct Report {
  double simulated_s = 0.0;
  double wall_s = 0.0;
  std::uint64_t cycles = 0;
  std::uint64_t cycle_gaps = 0;
  std::uint64_t samples_dropped = 0;
  std::uint64_t trajectories = 0;
  std::uint64_t locations_accepted = 0;
  std::uint64_t locations_passed = 0;
  std::uint64_t appends_refused = 0;
  double worst_pass_mm = 0.0;
  double worst_rest_mm = 0.0;
  std::uint64_t owner_drops = 0;
  std::uint64_t ownership_releases = 0;
  std::uint64_t rests_off_location = 0;
  std::uint64_t bad_frame_clients = 0;
  std::uint64_t bad_frame_clients_closed = 0;
  std::uint64_t protocol_errors = 0;
  std::uint64_t slow_reader_drains = 0;
  std::uint64_t slow_reader_received = 0;
  std::uint64_t slow_reader_lost_counted = 0;
  std::uint64_t slow_reader_expected = 0;
  std::uint64_t results = 0;
  std::uint64_t placed = 0;
  std::uint64_t mispaired = 0;
  std::uint64_t truth_unknown = 0;
  std::uint64_t results_missing = 0;
  std::array<std::uint64_t, kSyncDropReasonCount> sync_dropped{};
  std::uint64_t sensor_results_lost = 0;
  Memory warm;
  Memory end;
  std::uint64_t output_bytes_peak = 0;
  std::uint64_t input_bytes_peak = 0;
  std::vector<std::string> failures;

  void check(bool ok, std::string what) {
    if (!ok) failures.push_back(std::move(what));
  }
};

// The soak itself; the numbers and the failed checks in the report. An error: the soak could not
// run at all (no cell, no server, no connection).
Result<Report> soak(double simulated_s, std::uint64_t seed) {
  Report r;
  r.simulated_s = simulated_s;
  const auto wall0 = std::chrono::steady_clock::now();

  EmulatedCellConfig config = EmulatedCellConfig::defaults();
  config.time_scale = 0.0;
  config.seed = seed;
  config.sensor.faults.loss_fraction = 0.01;
  config.sensor.faults.late_fraction = 0.02;
  config.sensor.faults.late_extra_ms = 20.0;
  config.sensor.faults.reorder_fraction = 0.01;
  config.sensor.faults.outage_start_ms = 3000.0;  // the sensor PC stops answering for 0.3 s every 11 s
  config.sensor.faults.outage_ms = 300.0;
  config.sensor.faults.outage_period_ms = 11000.0;
  config.sensor.faults.outage_late_fraction = 0.5;
  config.sensor.faults.outage_late_ms = 150.0;
  Result<std::unique_ptr<EmulatedServedCell>> cell = EmulatedServedCell::create(config);
  if (!cell.ok()) return cell.error();
  const EmulatedSensorTiming timing = config.sensor.timing;

  remote::ServerOptions options;
  options.time_mode = remote::TimeMode::kLockstep;
  options.joint_sample_history = 2500;  // 10 s: the slow reader loses some, counted
  options.trigger_history = 2000;
  options.result_history = 2000;
  Result<std::unique_ptr<remote::Server>> server = remote::Server::create(**cell, options);
  if (!server.ok()) return server.error();
  const Result<std::uint16_t> robot_port = (*server)->listen({"127.0.0.1", 0, remote::Services::robotPort()});
  if (!robot_port.ok()) return robot_port.error();
  const Result<std::uint16_t> sensor_port = (*server)->listen({"127.0.0.1", 0, remote::Services::sensorPort()});
  if (!sensor_port.ok()) return sensor_port.error();
  if (const Status started = (*server)->start(); !started) return started.error();
  const std::string robot_address = "tcp://127.0.0.1:" + std::to_string(*robot_port);
  const std::string sensor_address = "tcp://127.0.0.1:" + std::to_string(*sensor_port);

  remote::ConnectOptions as_owner;
  as_owner.client_name = "soak host";
  remote::ConnectOptions as_observer;
  as_observer.role = remote::Role::kObserver;
  as_observer.client_name = "soak recorder";
  remote::ConnectOptions as_slow = as_observer;
  as_slow.client_name = "soak slow reader";

  Result<std::unique_ptr<remote::RemoteRobot>> recorder = remote::RemoteRobot::connect(robot_address, as_observer);
  if (!recorder.ok()) return recorder.error();
  remote::RemoteCellControl truth((*recorder)->connection());
  Result<std::unique_ptr<remote::RemoteRobot>> slow = remote::RemoteRobot::connect(robot_address, as_slow);
  if (!slow.ok()) return slow.error();
  Result<std::unique_ptr<remote::RemoteSensor>> sensor = remote::RemoteSensor::connect(sensor_address, as_owner);
  if (!sensor.ok()) return sensor.error();
  Result<std::shared_ptr<remote::Connection>> owner = remote::Connection::open(robot_address, as_owner);
  if (!owner.ok()) return owner.error();
  auto robot = std::make_unique<remote::RemoteRobot>(*owner);
  auto clock = std::make_unique<remote::RemoteClock>(*owner);

  const Result<RobotInfo> info = robot->info();
  if (!info.ok()) return info.error();
  const Tool tool{"laser", referenceLaserTool()};
  const Result<Pose> here = robot->here(tool, Frame{});
  if (!here.ok()) return here.error();
  const Pose centre = *here * Pose::translation(-kCircleRadiusMm, 0, 0);
  const auto locationOf = [&](std::uint64_t k) {  // round a circle in the tool's x-y plane
    const double theta = 2.0 * 3.14159265358979323846 * static_cast<double>(k + 1) / kLocationsPerLap;
    return PathPoint{centre * Pose::translation(kCircleRadiusMm * std::cos(theta), kCircleRadiusMm * std::sin(theta), 0),
                     {}, {}};
  };
  if (const Status on = robot->enablePower(); !on) return on.error();
  TriggerSchedule schedule;
  schedule.enabled = true;
  if (const Status s = robot->setTriggerSchedule(schedule); !s) return s.error();
  if (const Status s = (*sensor)->start(SensorMode::kTriggered); !s) return s.error();

  SynchroniserConfig sync_config;
  sync_config.place_offsheet = true;  // every result placed (the scene has no seam under the circle)
  // After a drop the host reads the seconds of the arm's rest at once: joints and triggers for 10 s.
  sync_config.joint_capacity = 2500;
  sync_config.trigger_capacity = 2000;
  sync_config.pending_capacity = 256;
  Result<Synchroniser> sync = Synchroniser::create(info->spec, Tool{"sensor", referenceSensorTool()}, Frame{},
                                                   config.sensor.spec, sync_config);
  if (!sync.ok()) return sync.error();

  Random rng(seed ^ 0x50A6ULL);
  const Nanoseconds end_ns = static_cast<Nanoseconds>(simulated_s * 1e9);
  const Nanoseconds warm_ns = std::min<Nanoseconds>(120'000'000'000, end_ns / 4);
  Nanoseconds next_drop = static_cast<Nanoseconds>(rng.uniform(4e9, 16e9));
  Nanoseconds next_bad_frame = static_cast<Nanoseconds>(rng.uniform(0.5e9, 3e9));
  Nanoseconds next_slow_drain = static_cast<Nanoseconds>(rng.uniform(12e9, 20e9));
  bool warmed = false;

  std::uint64_t next_location = 0;      // the job's next location to append
  std::deque<PathPoint> ahead;          // accepted, not yet passed
  bool moving = false;                  // a trajectory is running
  std::optional<std::uint64_t> last_cycle;
  std::uint64_t slow_first_cycle = 0;   // the first cycle the slow reader's copy holds
  bool slow_started = false;
  std::optional<Eigen::Vector3d> previous_tcp;  // the desired tool position of the last cycle
  JointVector last_desired = JointVector::Zero();
  std::vector<JointSample> samples(2000);
  std::vector<TriggerEvent> triggers(2000);
  std::vector<SensorResult> results(2000);
  std::vector<SeamObservation> placed(256);
  const double delay_min_ns = timing.minDelayMs() * 1e6 - 50'000.0;
  const double delay_max_ns = timing.maxDelayMs() * 1e6 + 50'000.0;

  // Places what can be placed, each against the cell's truth: its true acquisition within the
  // sensor's range of delays from its trigger's time (a neighbour's trigger would be 5 ms off).
  const auto placeAndCheck = [&]() -> Status {
    for (;;) {
      const std::size_t n = sync->placeReady(placed);
      for (std::size_t i = 0; i < n; ++i) {
        ++r.placed;
        const Result<std::optional<remote::TrueAcquisition>> t = truth.trueAcquisition(placed[i].trigger_index);
        if (!t.ok()) return t.error();
        if (!t->has_value()) {
          ++r.truth_unknown;
          continue;
        }
        const double delay = static_cast<double>((*t)->t_acquisition_ns - placed[i].t_trigger_ns);
        if (delay < delay_min_ns || delay > delay_max_ns) ++r.mispaired;
      }
      if (n < placed.size()) break;
    }
    return {};
  };

  // Everything the recorder and the sensor's owner have to read now: joints (continuity, the
  // locations passed), triggers and results (the synchroniser, each placement against the truth).
  const auto drainAll = [&]() -> Status {
    for (;;) {
      const Result<std::size_t> n = (*recorder)->drainJointSamples(samples);
      if (!n.ok()) return n.error();
      for (std::size_t i = 0; i < *n; ++i) {
        const JointSample& s = samples[i];
        if (!slow_started) {
          slow_started = true;
          slow_first_cycle = s.cycle;
        }
        if (last_cycle && s.cycle != *last_cycle + 1) ++r.cycle_gaps;
        last_cycle = s.cycle;
        ++r.cycles;
        sync->addJointSample(s);
        // The desired tool path between this cycle and the last: does it pass the next location?
        const Eigen::Vector3d tcp = (dgm(info->spec.geometry, s.q_desired_rad) * tool.T_N_T).position();
        const Eigen::Vector3d from = previous_tcp.value_or(tcp);
        previous_tcp = tcp;
        last_desired = s.q_desired_rad;
        while (!ahead.empty()) {
          const Eigen::Vector3d p = ahead.front().T_F_T.position();
          const Eigen::Vector3d chord = tcp - from;
          const double u = chord.squaredNorm() > 0.0 ? std::clamp((p - from).dot(chord) / chord.squaredNorm(), 0.0, 1.0) : 0.0;
          const double d = (from + u * chord - p).norm();
          // Passed once the nearest point of the path so far lies before this cycle's end.
          if (u >= 1.0 || d > kPassToleranceMm) break;
          r.worst_pass_mm = std::max(r.worst_pass_mm, d);
          ++r.locations_passed;
          ahead.pop_front();
        }
      }
      if (*n == 0) break;  // a drain may stop short of a full frame while more waits
    }
    for (;;) {
      const Result<std::size_t> n = (*recorder)->drainTriggerEvents(triggers);
      if (!n.ok()) return n.error();
      for (std::size_t i = 0; i < *n; ++i) sync->addTrigger(triggers[i]);
      if (*n == 0) break;
    }
    for (;;) {
      const Result<std::size_t> n = (*sensor)->drainResults(results);
      if (!n.ok()) return n.error();
      r.results += *n;
      for (std::size_t i = 0; i < *n; ++i) {
        sync->addResult(results[i]);
        if (sync->waiting() >= sync_config.pending_capacity / 2) {  // a backlog after a rest
          if (const Status s = placeAndCheck(); !s) return s;
        }
      }
      if (*n == 0) break;
    }
    return placeAndCheck();
  };

  // Tops the buffer up to kAheadLocations ahead, starting a trajectory when none runs.
  const auto feed = [&]() -> Status {
    const std::size_t want = kAheadLocations > ahead.size() ? kAheadLocations - ahead.size() : 0;
    if (want == 0) return {};
    std::vector<PathPoint> points;
    for (std::size_t i = 0; i < want; ++i) points.push_back(locationOf(next_location + i));
    Status s;
    if (moving) {
      const Result<RobotStatus> st = robot->status();
      if (!st.ok()) return st.error();
      if (st->buffer_room < points.size()) points.resize(st->buffer_room);
      if (points.empty()) return {};
      s = robot->appendTrajectory(points);
    } else {
      s = robot->startTrajectory(tool, Frame{}, points);
      if (s) ++r.trajectories;
    }
    if (!s) {
      ++r.appends_refused;
      r.check(false, "an append or start was refused: " + s.error().describe());
      return {};
    }
    moving = true;
    next_location += points.size();
    r.locations_accepted += points.size();
    for (const PathPoint& p : points) ahead.push_back(p);
    return {};
  };

  // The owner goes (connection closed, or ownership given up), the server brings the arm to rest
  // at the end of its buffer, and the host comes back, checks where the arm is and resumes.
  const auto dropAndResume = [&]() -> Status {
    const bool closing = rng.bernoulli(0.5);
    if (closing) {
      ++r.owner_drops;
      clock.reset();
      robot.reset();
      (*owner)->close();
      owner->reset();
    } else {
      ++r.ownership_releases;
      if (const Status s = (*owner)->releaseOwnership(); !s) return s.error();
    }
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    for (;;) {
      if (closing) {
        Result<std::shared_ptr<remote::Connection>> again = remote::Connection::open(robot_address, as_owner);
        if (again.ok()) {
          owner = std::move(again);
          robot = std::make_unique<remote::RemoteRobot>(*owner);
          clock = std::make_unique<remote::RemoteClock>(*owner);
          break;
        }
        if (again.error().kind() != ErrorKind::kRefused) return again.error();
      } else {
        const Status s = (*owner)->acquireOwnership();
        if (s) break;
        if (s.error().kind() != ErrorKind::kRefused) return s.error();
      }
      if (std::chrono::steady_clock::now() > deadline) {
        return Error(ErrorKind::kTimeout, "the robot did not come to rest within 60 s after its owner went");
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    if (const Status s = drainAll(); !s) return s;
    const Result<RobotStatus> st = robot->status();
    if (!st.ok()) return st.error();
    const Result<Pose> at = robot->here(tool, Frame{});
    if (!at.ok()) return at.error();
    // At rest on the last location it was given: the desired pose on it, the measured one within
    // the servo's and the encoders' error.
    const Pose last = locationOf(next_location - 1).T_F_T;
    const double desired_off = (dgm(info->spec.geometry, last_desired) * tool.T_N_T).distanceTo(last);
    r.worst_rest_mm = std::max(r.worst_rest_mm, at->distanceTo(last));
    const bool on_last = !st->moving && st->last_stop == StopReason::kCompleted && desired_off < 1e-6 &&
                         at->distanceTo(last) < kRestToleranceMm && ahead.empty();
    if (!on_last) ++r.rests_off_location;
    moving = false;
    if (!st->powered) {
      if (const Status on = robot->enablePower(); !on) return on.error();
    }
    return {};
  };

  for (;;) {
    const Nanoseconds t = clock->now();  // controller time (a drop's rest moves it on too)
    if (t >= end_ns) break;
    if (const Status s = feed(); !s) return s.error();
    if (const Status s = clock->sleepUntil(t + kStepNs); !s) return s.error();
    if (const Status s = drainAll(); !s) return s.error();
    const Result<std::int64_t> alive = (*slow)->connection()->heartbeat();
    if (!alive.ok()) return alive.error();
    if (t >= next_slow_drain) {  // drains once in 12–20 s: more than its 10 s copy holds
      next_slow_drain = t + static_cast<Nanoseconds>(rng.uniform(12e9, 20e9));
      ++r.slow_reader_drains;
      for (;;) {
        const Result<std::size_t> n = (*slow)->drainJointSamples(samples);
        if (!n.ok()) return n.error();
        r.slow_reader_received += *n;
        if (*n == 0) break;
      }
    }
    if (t >= next_bad_frame) {
      next_bad_frame = t + static_cast<Nanoseconds>(rng.uniform(0.5e9, 3e9));
      ++r.bad_frame_clients;
      if (sendABadFrame(*robot_port, rng)) ++r.bad_frame_clients_closed;
    }
    if (t >= next_drop) {
      next_drop = t + static_cast<Nanoseconds>(rng.uniform(4e9, 16e9));
      if (const Status s = dropAndResume(); !s) return s.error();
    }
    if (!warmed && t >= warm_ns) {
      warmed = true;
      r.warm = memoryNow();
    }
  }
  // The end of the job: no more locations; the arm runs to the last one and rests there.
  for (int i = 0; i < 600; ++i) {
    const Result<RobotStatus> st = robot->status();
    if (!st.ok()) return st.error();
    if (!st->moving) break;
    if (const Status s = clock->sleepFor(kStepNs); !s) return s.error();
  }
  // The triggers off, and a second for what is still on its way (an outage's late results too).
  if (const Status s = robot->setTriggerSchedule(TriggerSchedule{}); !s) return s.error();
  if (const Status s = clock->sleepFor(1'000'000'000); !s) return s.error();
  if (const Status s = drainAll(); !s) return s.error();
  const Result<Pose> at = robot->here(tool, Frame{});
  if (!at.ok()) return at.error();
  const Pose last = locationOf(next_location - 1).T_F_T;
  r.worst_rest_mm = std::max(r.worst_rest_mm, at->distanceTo(last));
  r.check((dgm(info->spec.geometry, last_desired) * tool.T_N_T).distanceTo(last) < 1e-6 &&
              at->distanceTo(last) < kRestToleranceMm,
          "the arm does not rest on the last location");
  const Result<RobotStatus> recorded = (*recorder)->status();
  if (!recorded.ok()) return recorded.error();
  r.samples_dropped = recorded->samples_dropped;
  for (;;) {
    const Result<std::size_t> n = (*slow)->drainJointSamples(samples);
    if (!n.ok()) return n.error();
    r.slow_reader_received += *n;
    if (*n == 0) break;
  }
  const Result<RobotStatus> slow_status = (*slow)->status();
  if (!slow_status.ok()) return slow_status.error();
  r.slow_reader_lost_counted = slow_status->samples_dropped;
  r.slow_reader_expected = last_cycle ? *last_cycle + 1 - slow_first_cycle : 0;
  const Result<std::uint64_t> lost = truth.trueResultsLost();
  if (!lost.ok()) return lost.error();
  r.sensor_results_lost = *lost;
  r.results_missing = sync->missingCount();
  for (std::size_t i = 0; i < kSyncDropReasonCount; ++i) r.sync_dropped[i] = sync->droppedCount(static_cast<SyncDropReason>(i));
  const remote::ServerStats stats = (*server)->stats();
  r.protocol_errors = stats.protocol_errors;
  r.output_bytes_peak = stats.output_bytes_peak;
  r.input_bytes_peak = stats.input_bytes_peak;
  r.end = memoryNow();
  if (!warmed) r.warm = r.end;

  // The checks.
  r.check(r.cycle_gaps == 0 && r.samples_dropped == 0, "the recorder's joint stream has a gap or lost samples");
  r.check(r.cycles >= static_cast<std::uint64_t>(end_ns / info->cycle_time_ns), "fewer cycles than the time soaked");
  r.check(r.locations_passed == r.locations_accepted && ahead.empty(), "an accepted location was not passed");
  r.check(r.rests_off_location == 0, "after a drop the arm did not rest on the last accepted location");
  r.check(r.bad_frame_clients > 0 && r.bad_frame_clients_closed == r.bad_frame_clients &&
              r.protocol_errors == r.bad_frame_clients,
          "a bad frame was not answered with a protocol error and a close");
  r.check(r.owner_drops + r.ownership_releases > 0, "no owner was lost");
  r.check(r.slow_reader_drains > 0 && r.slow_reader_lost_counted > 0 &&
              r.slow_reader_received + r.slow_reader_lost_counted == r.slow_reader_expected,
          "the slow reader's losses are not counted exactly");
  r.check(r.mispaired == 0 && r.truth_unknown == 0, "a result was paired with another trigger");
  r.check(r.placed > 0 && r.sensor_results_lost > 0, "no result placed, or none lost");
  r.check(r.results_missing == r.sensor_results_lost, "the missing results are not the lost ones");
  r.check(r.output_bytes_peak <= options.max_frame_bytes + 16 && r.input_bytes_peak <= 2 * options.max_frame_bytes,
          "a server queue beyond one frame");
#if !defined(RLW_SOAK_UNDER_ASAN)
  r.check(r.end.rss_mb - r.warm.rss_mb <= kMaxRssGrowthMb, "the resident size grew after the warm-up");
  r.check(r.end.peak_mb <= kMaxPeakRssMb, "the peak resident size is beyond its bound");
#endif
  // Stop the cell before the connections go.
  slow->reset();
  recorder->reset();
  sensor->reset();
  clock.reset();
  robot.reset();
  server->reset();
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return r;
}

int run(const Arguments& args, Io& io) {
  const Result<Report> r = soak(args.number("simulated-s"), args.integer("seed"));
  if (!r.ok()) return reportError(io, kWords, r.error());
  JsonWriter w;
  w.beginObject();
  w.key("passed").value(r->failures.empty());
  w.key("simulated_s").value(r->simulated_s);
  w.key("wall_s").value(r->wall_s);
  w.key("cycles").value(r->cycles);
  w.key("cycle_gaps").value(r->cycle_gaps);
  w.key("samples_dropped").value(r->samples_dropped);
  w.key("trajectories").value(r->trajectories);
  w.key("locations_accepted").value(r->locations_accepted);
  w.key("locations_passed").value(r->locations_passed);
  w.key("worst_pass_mm").value(r->worst_pass_mm);
  w.key("worst_rest_mm").value(r->worst_rest_mm);
  w.key("owner_drops").value(r->owner_drops);
  w.key("ownership_releases").value(r->ownership_releases);
  w.key("bad_frame_clients").value(r->bad_frame_clients);
  w.key("protocol_errors").value(r->protocol_errors);
  w.key("slow_reader_drains").value(r->slow_reader_drains);
  w.key("slow_reader_received").value(r->slow_reader_received);
  w.key("slow_reader_lost_counted").value(r->slow_reader_lost_counted);
  w.key("results").value(r->results);
  w.key("placed").value(r->placed);
  w.key("mispaired").value(r->mispaired);
  w.key("results_missing").value(r->results_missing);
  w.key("sync_dropped").beginObject();
  for (std::size_t i = 0; i < kSyncDropReasonCount; ++i) {
    w.key(toString(static_cast<SyncDropReason>(i))).value(r->sync_dropped[i]);
  }
  w.endObject();
  w.key("sensor_results_lost").value(r->sensor_results_lost);
  w.key("rss_after_warmup_mb").value(r->warm.rss_mb);
  w.key("rss_end_mb").value(r->end.rss_mb);
  w.key("peak_rss_mb").value(r->end.peak_mb);
  w.key("server_output_bytes_peak").value(r->output_bytes_peak);
  w.key("server_input_bytes_peak").value(r->input_bytes_peak);
  w.key("failures").beginArray();
  for (const std::string& f : r->failures) w.value(f);
  w.endArray();
  w.endObject();
  if (!printLine(io, w.str())) return kExitFailed;
  if (!r->failures.empty()) {
    return reportError(io, kWords, Error(ErrorKind::kInternal, "a check failed: " + r->failures.front()));
  }
  return kExitOk;
}

}  // namespace soak_command

const Command kSoakCommand = {
    "soak",
    "soaks the served controller: simulated minutes of trajectory streaming over loopback under faults",
    "rlw soak [--simulated-s S] [--seed N]",
    "Serves the emulated cell in this process on loopback ports in lockstep and streams one long\n"
    "trajectory into its Tool Trajectory Buffer for S simulated seconds (a circle of 40 mm, a location\n"
    "every 5 mm, 2 s of path kept ahead), draining the joint, trigger and result streams every 100 ms\n"
    "and synchronising every sensor result, while faults drawn from the seed hit it: the owner's\n"
    "connection closed or its ownership given up every 4-16 s (the robot runs to the end of its buffer\n"
    "and rests; the host comes back and resumes), a client that drains its joint stream every 12-20 s\n"
    "from a 10 s history, a client with a bad frame every 0.5-3 s, and sensor results lost (1 %), late\n"
    "(2 %), reordered (1 %) and held back by a sensor PC that stops answering for 0.3 s every 11 s.\n"
    "Checks: the joint stream has every cycle; the desired path passes within 0.01 mm of every\n"
    "accepted location; after every drop the arm rests on the last one; every bad frame is answered\n"
    "with a protocol error and a close; the slow reader's losses are counted exactly; every placed result\n"
    "is tied to its own trigger (the cell's truth); the missing results are the lost ones; the\n"
    "server's queues stay within a frame, and (without a sanitizer) the resident size grows by at\n"
    "most 8 MB after the warm-up and peaks below 64 MB. Prints one JSON line with the counts, the\n"
    "wall time and the memory (docs/protocol.md, \"Reliability\"). Exit 1 when a check fails.",
    soak_command::kOptions,
    soak_command::run};

}  // namespace rlw::cli
