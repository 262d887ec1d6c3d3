// remote_faults_test.cpp — the server over real sockets when clients misbehave, come in crowds,
// race for the robot, stop reading, go silent or vanish; the version, the token and TLS from the
// client's side (docs/protocol.md, "Faults", "Security").
#include <atomic>
#include <barrier>
#include <filesystem>
#include <limits>
#include <map>
#include <thread>

#include <gtest/gtest.h>

#include "remote_test_support.hpp"
#include "rlw/emulator/tracking_experiment.hpp"
#include "rlw/job/reference_tools.hpp"
#include "rlw/kinematics/dgm.hpp"
#include "rlw/remote/remote_clock.hpp"
#include "rlw/remote/remote_laser.hpp"
#include "rlw/remote/remote_robot.hpp"
#include "rlw/remote/remote_sensor.hpp"
#include "rlw/tracking/thesis_seam_tracker.hpp"
#include "tls_test_support.hpp"

namespace rlw::remote::test {
namespace {

using namespace std::chrono_literals;

ConnectOptions observer(std::string name = "observer") {
  ConnectOptions o;
  o.role = Role::kObserver;
  o.client_name = std::move(name);
  return o;
}

std::filesystem::path scratchDirectory(const std::string& name) {
  const std::filesystem::path p = std::filesystem::temp_directory_path() / ("rlw-remote-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::create_directories(p);
  return p;
}

// Each bad input closes its own connection with a protocol error and leaves the owner's alone.
TEST(RemoteFaults, BadFramesCloseTheirConnectionOnly) {
  auto served = serveEmulator();
  ASSERT_TRUE(served);
  Result<std::unique_ptr<RemoteRobot>> owner = RemoteRobot::connect(served->robotAddress());
  ASSERT_TRUE(owner.ok());
  RemoteClock clock((*owner)->connection());
  const auto expectClosedWith = [&](RawClient& raw, wire::ProtocolErrorCode code, const char* what) {
    const std::optional<wire::Reply> reply = raw.read();
    ASSERT_TRUE(reply.has_value()) << what;
    ASSERT_TRUE(reply->has_protocol_error()) << what << ": " << reply->ShortDebugString();
    EXPECT_EQ(reply->protocol_error().code(), code) << what;
    EXPECT_TRUE(raw.closedByServer()) << what;
    // The owner's session goes on.
    ASSERT_TRUE((*owner)->status().ok()) << what;
    ASSERT_TRUE(clock.sleepFor(4'000'000).ok()) << what;
  };
  {
    RawClient raw(served->robot_port);
    wire::Request status = request([](wire::Request& r) { r.mutable_robot_status(); });
    raw.send(status);
    expectClosedWith(raw, wire::PROTOCOL_ERROR_HANDSHAKE_REQUIRED, "a request before the handshake");
  }
  {
    RawClient raw(served->robot_port);
    ASSERT_TRUE(raw.hello().has_hello());
    raw.send(std::string(1, '\0'));
    expectClosedWith(raw, wire::PROTOCOL_ERROR_EMPTY_FRAME, "a zero-length frame");
  }
  {
    RawClient raw(served->robot_port);
    ASSERT_TRUE(raw.hello().has_hello());
    raw.send(std::string("\x81\x80\x80\x01", 4));  // 2 MiB + 1 announced
    expectClosedWith(raw, wire::PROTOCOL_ERROR_OVERSIZED_FRAME, "a frame over the maximum");
  }
  {
    RawClient raw(served->robot_port);
    ASSERT_TRUE(raw.hello().has_hello());
    wire::Request status = request([](wire::Request& r) { r.mutable_robot_status(); });
    status.set_id(2);
    const std::string frame = frameOf(status);
    raw.send(frame.substr(0, frame.size() / 2));
    raw.shutdownWrite();
    expectClosedWith(raw, wire::PROTOCOL_ERROR_TRUNCATED_FRAME, "a truncated frame");
  }
  {
    RawClient raw(served->robot_port);
    ASSERT_TRUE(raw.hello().has_hello());
    raw.send(std::string("\x05\x08\x02\xb8\x3e\x01", 6));  // request 2 with field 999 (varint 1) only
    expectClosedWith(raw, wire::PROTOCOL_ERROR_UNKNOWN_MESSAGE, "an unknown message");
  }
  {
    RawClient raw(served->robot_port);
    ASSERT_TRUE(raw.hello().has_hello());
    raw.send(std::string("\x03\xff\xff\xff", 4));
    expectClosedWith(raw, wire::PROTOCOL_ERROR_MALFORMED_FRAME, "a malformed frame");
  }
  EXPECT_GE(served->server->stats().protocol_errors, 6U);
  EXPECT_TRUE(served->waitForLog("fault: truncated frame: the stream ended"));
}

TEST(RemoteFaults, TwoClientsAskingForTheRobotAtOnceGetOneOwner) {
  auto served = serveEmulator();
  ASSERT_TRUE(served);
  constexpr int kClients = 8;
  std::barrier start(kClients);
  std::vector<Result<std::shared_ptr<Connection>>> results(kClients, Error(ErrorKind::kInternal, "not run"));
  std::vector<std::thread> threads;
  for (int i = 0; i < kClients; ++i) {
    threads.emplace_back([&, i] {
      ConnectOptions o;
      o.client_name = "racer-" + std::to_string(i);
      start.arrive_and_wait();
      results[static_cast<std::size_t>(i)] = Connection::open(served->robotAddress(), o);
    });
  }
  for (std::thread& t : threads) t.join();
  int owners = 0;
  std::string winner;
  for (int i = 0; i < kClients; ++i) {
    if (results[static_cast<std::size_t>(i)].ok()) {
      ++owners;
      winner = "'racer-" + std::to_string(i) + "'";
    }
  }
  ASSERT_EQ(owners, 1);
  for (const auto& r : results) {
    if (r.ok()) continue;
    EXPECT_EQ(r.error().kind(), ErrorKind::kRefused);
    EXPECT_NE(r.error().message().find(winner), std::string_view::npos) << r.error().message();
  }
}

TEST(RemoteFaults, AHundredClientsAtOnceAreAllServed) {
  auto served = serveEmulator();
  ASSERT_TRUE(served);
  constexpr int kClients = 100;
  std::barrier start(kClients);
  std::atomic<int> served_ok{0};
  std::vector<std::thread> threads;
  for (int i = 0; i < kClients; ++i) {
    threads.emplace_back([&, i] {
      start.arrive_and_wait();
      Result<std::unique_ptr<RemoteRobot>> robot = RemoteRobot::connect(served->robotAddress(), observer("crowd-" + std::to_string(i)));
      if (!robot.ok()) return;
      std::vector<JointSample> samples(16);
      if ((*robot)->status().ok() && (*robot)->info().ok() && (*robot)->drainJointSamples(samples).ok()) ++served_ok;
    });
  }
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(served_ok.load(), kClients);
  EXPECT_GE(served->server->stats().connections_accepted, static_cast<std::uint64_t>(kClients));
}

// Realtime: a client pipelines requests and never reads a reply. The cell's cycle goes on, the
// owner's stream has no gap, and the reader-less connection is closed when a reply cannot be
// written within the write timeout.
TEST(RemoteFaults, AClientThatNeverReadsStallsNothing) {
  ServerOptions options;
  options.time_mode = TimeMode::kRealtime;
  options.write_timeout = 500ms;
  auto served = serveEmulator(options);
  ASSERT_TRUE(served);
  Result<std::unique_ptr<RemoteRobot>> owner = RemoteRobot::connect(served->robotAddress());
  ASSERT_TRUE(owner.ok());
  RemoteClock clock((*owner)->connection());
  RawClient sink(served->robot_port);
  sink.setReceiveBuffer(4096);
  ASSERT_TRUE(sink.hello().has_hello());
  std::string flood;
  for (int i = 0; i < 20000; ++i) {
    wire::Request info = request([](wire::Request& r) { r.mutable_robot_info(); });
    info.set_id(static_cast<std::uint64_t>(i + 2));
    flood += frameOf(info);
  }
  std::thread flooder([&] { sink.send(flood); });
  std::vector<JointSample> all;
  const Nanoseconds t0 = clock.now();
  std::vector<JointSample> buffer(256);
  (void)(*owner)->drainJointSamples(buffer);
  for (int i = 0; i < 50; ++i) {
    ASSERT_TRUE(clock.sleepFor(20'000'000).ok());
    const Result<std::size_t> n = (*owner)->drainJointSamples(buffer);
    ASSERT_TRUE(n.ok());
    all.insert(all.end(), buffer.begin(), buffer.begin() + static_cast<std::ptrdiff_t>(*n));
  }
  EXPECT_GE(clock.now() - t0, 1'000'000'000);
  ASSERT_GT(all.size(), 200U);
  for (std::size_t i = 1; i < all.size(); ++i) ASSERT_EQ(all[i].cycle, all[i - 1].cycle + 1);
  EXPECT_EQ((*owner)->status()->samples_dropped, 0U);
  EXPECT_TRUE(served->waitForLog("was not taken by the client within the write timeout"));
  flooder.join();
}

// A host streaming a trajectory into a Tool Trajectory Buffer of 16 locations, 40 locations in
// all, topping the buffer up every 40 ms (the same appends at the same controller times in every
// run). With `misbehave`, at every step the host also floods the buffer with appends it must refuse
// — 20 of more locations than it has room for (kRefused), one whose last location is out of reach
// (kUnreachable), one with a NaN (kInvalidArgument) — and an observer pipelines a burst of 10,000
// requests (status, info, drains, appends it may not make) and reads every reply.
struct StreamedRun {
  std::vector<JointSample> samples;
  std::vector<std::size_t> room;  ///< buffer room after each step's appends
  std::size_t accepted = 0;       ///< locations the buffer took
  std::size_t flood = 0;          ///< appends sent that must be refused
  std::size_t refused = 0;        ///< appends refused, each with the kind expected
  std::size_t burst_answered = 0;
  Pose rest;
  Pose last;
  RobotStatus end;
};

StreamedRun streamALineWhileTheHostMisbehaves(bool misbehave) {
  StreamedRun run;
  EmulatedCellConfig config = EmulatedCellConfig::defaults();
  config.motion.trajectory_capacity = 16;
  auto served = serveEmulator(lockstepOptions(), config);
  if (!served) return run;
  Result<std::unique_ptr<RemoteRobot>> owner = RemoteRobot::connect(served->robotAddress());
  EXPECT_TRUE(owner.ok());
  if (!owner.ok()) return run;
  RemoteRobot& robot = **owner;
  RemoteClock clock(robot.connection());
  const Tool tool{"laser", referenceLaserTool()};
  EXPECT_TRUE(robot.enablePower().ok());
  const Pose start = *robot.here(tool, Frame{});
  std::vector<PathPoint> line;
  for (int k = 0; k < 40; ++k) line.push_back(PathPoint{start * Pose::translation(4.0 * (k + 1), (k % 2) * 1.5, 0), {}, {}});
  run.last = line.back().T_F_T;

  constexpr int kBurst = 10'000;
  std::optional<RawClient> burst;
  std::thread reader;
  if (misbehave) {
    burst.emplace(served->robot_port);
    EXPECT_TRUE(burst->hello().has_hello());
    std::string frames;
    for (int i = 0; i < kBurst; ++i) {
      wire::Request r = request([i](wire::Request& q) {
        switch (i % 4) {
          case 0: q.mutable_robot_status(); break;
          case 1: q.mutable_robot_info(); break;
          case 2: q.mutable_robot_drain_joint_samples()->set_max_samples(64); break;
          default: q.mutable_robot_append_trajectory(); break;  // an observer's: refused
        }
      });
      r.set_id(static_cast<std::uint64_t>(i + 2));
      frames += frameOf(r);
    }
    reader = std::thread([&] {
      for (int i = 0; i < kBurst; ++i) {
        const std::optional<wire::Reply> reply = burst->read();
        if (!reply || reply->id() != static_cast<std::uint64_t>(i + 2)) return;
        if ((i % 4 == 3) != (reply->has_error() && reply->error().kind() == wire::ERROR_KIND_REFUSED)) return;
        ++run.burst_answered;
      }
    });
    burst->send(frames);
  }

  std::size_t next = 8;
  EXPECT_TRUE(robot.startTrajectory(tool, Frame{}, std::span(line).first(next)).ok());
  run.accepted = next;
  std::vector<JointSample> buffer(256);
  const auto refusedAs = [&](const Status& s, ErrorKind kind) {
    ++run.flood;
    EXPECT_FALSE(s.ok());
    if (!s.ok() && s.error().kind() == kind) ++run.refused;
  };
  for (int step = 0; step < 400; ++step) {
    const RobotStatus before = *robot.status();
    if (!before.moving) break;
    if (misbehave) {
      for (std::size_t extra = 1; extra <= 20; ++extra) {
        std::vector<PathPoint> too_many(before.buffer_room + extra, line.back());
        for (std::size_t i = 0; i < too_many.size(); ++i) too_many[i].T_F_T = start * Pose::translation(200.0 + static_cast<double>(i), 0, 0);
        refusedAs(robot.appendTrajectory(too_many), ErrorKind::kRefused);  // no room, or the end has begun
      }
      if (!before.decelerating_to_end && before.buffer_room >= 2) {
        std::vector<PathPoint> unreachable = {PathPoint{start * Pose::translation(300, 0, 0), {}, {}},
                                              PathPoint{start * Pose::translation(5000, 0, 0), {}, {}}};
        refusedAs(robot.appendTrajectory(unreachable), ErrorKind::kUnreachable);
        std::vector<PathPoint> nan = {PathPoint{start * Pose::translation(300, 0, 0), {}, {}}};
        nan[0].motion.linear_velocity_mm_s = std::numeric_limits<double>::quiet_NaN();
        refusedAs(robot.appendTrajectory(nan), ErrorKind::kInvalidArgument);
      }
      // None of it changed the buffer.
      EXPECT_EQ(robot.status()->buffer_room, before.buffer_room) << "step " << step;
    }
    if (next < line.size() && !before.decelerating_to_end && before.buffer_room > 0) {
      const std::size_t n = std::min(before.buffer_room, line.size() - next);
      EXPECT_TRUE(robot.appendTrajectory(std::span(line).subspan(next, n)).ok()) << "step " << step;
      next += n;
      run.accepted += n;
    }
    run.room.push_back(robot.status()->buffer_room);
    EXPECT_TRUE(clock.sleepFor(40'000'000).ok());
    const Result<std::size_t> n = robot.drainJointSamples(buffer);
    EXPECT_TRUE(n.ok());
    if (n.ok()) run.samples.insert(run.samples.end(), buffer.begin(), buffer.begin() + static_cast<std::ptrdiff_t>(*n));
  }
  run.end = *robot.status();
  run.rest = *robot.here(tool, Frame{});
  if (reader.joinable()) reader.join();
  return run;
}

// The controller keeps its cycle and its motion when the host misbehaves (lockstep): the joint
// stream has a sample every cycle, the flood of appends is refused with its typed errors and
// changes nothing, the burst is answered in full, and the motion is the undisturbed run's, bit for
// bit.
TEST(RemoteFaults, ABurstOfRequestsAndAFloodOfAppendsLeaveTheCycleAndTheMotionExact) {
  const StreamedRun clean = streamALineWhileTheHostMisbehaves(false);
  const StreamedRun flooded = streamALineWhileTheHostMisbehaves(true);
  EXPECT_EQ(flooded.burst_answered, 10'000U);
  EXPECT_EQ(clean.accepted, 40U);
  EXPECT_EQ(flooded.accepted, 40U);
  EXPECT_EQ(clean.refused, 0U);
  EXPECT_GE(flooded.flood, 20U * flooded.room.size());
  EXPECT_EQ(flooded.refused, flooded.flood);  // every flooded append refused with the kind expected
  EXPECT_EQ(flooded.room, clean.room);  // the buffer held exactly the accepted locations, step by step
  ASSERT_GT(clean.samples.size(), 400U);
  ASSERT_EQ(flooded.samples.size(), clean.samples.size());
  for (std::size_t i = 0; i < clean.samples.size(); ++i) {
    if (i > 0) {
      ASSERT_EQ(flooded.samples[i].cycle, flooded.samples[i - 1].cycle + 1) << i;  // no gap
    }
    ASSERT_EQ(flooded.samples[i].t_ns, clean.samples[i].t_ns) << i;
    ASSERT_TRUE(sameBits(flooded.samples[i].q_desired_rad, clean.samples[i].q_desired_rad)) << i;
    ASSERT_TRUE(sameBits(flooded.samples[i].q_measured_rad, clean.samples[i].q_measured_rad)) << i;
  }
  EXPECT_EQ(flooded.end.samples_dropped, 0U);
  EXPECT_EQ(flooded.end.last_stop, StopReason::kCompleted);
  EXPECT_FALSE(flooded.end.moving);
  // At rest on the last accepted location: the desired pose on it, the measured one within the
  // servo's and the encoders' error.
  const Pose desired = dgm(RobotSpec::rx90().geometry, flooded.samples.back().q_desired_rad) * referenceLaserTool();
  EXPECT_LT(desired.distanceTo(flooded.last), 1e-6);
  EXPECT_LT(flooded.rest.distanceTo(flooded.last), 0.1);
}

// Real-time seam tracking over the wire (lockstep) while the sensor PC stops answering for 200 ms
// in every 800 (half of what it makes then comes 100 ms after it answers again, behind newer
// results; the rest is lost). The missing results are counted on both sides, and every result the
// synchroniser placed and the tracker accepted is tied to its own trigger: the truth's trigger time
// for its index; a late one is placed with its own trigger and refused by the tracker as out of
// order, never accepted.
TEST(RemoteFaults, ASensorPcThatStopsAnsweringIsCountedAndNoLateResultIsPairedWithAnotherTrigger) {
  const TrackingExperiment experiment = TrackingExperiment::make(StandardSeam::kLine, TrackingMode::kRealTimeTrack);
  EmulatedCellConfig config = experiment.cellConfig();
  config.sensor.faults.outage_start_ms = 500.0;
  config.sensor.faults.outage_ms = 200.0;
  config.sensor.faults.outage_period_ms = 800.0;
  config.sensor.faults.outage_late_fraction = 0.5;
  config.sensor.faults.outage_late_ms = 100.0;
  auto served = serveEmulator(lockstepOptions(), config);
  ASSERT_TRUE(served);
  Result<std::unique_ptr<RemoteRobot>> robot = RemoteRobot::connect(served->robotAddress());
  Result<std::unique_ptr<RemoteSensor>> sensor = RemoteSensor::connect(served->sensorAddress());
  ASSERT_TRUE(robot.ok() && sensor.ok());
  RemoteLaser laser((*robot)->connection());
  RemoteClock clock((*robot)->connection());
  std::unique_ptr<ThesisSeamTracker> tracker = std::move(*ThesisSeamTracker::create(experiment.tracker));
  TrackingJob job = experiment.job();
  job.keep_observations = true;
  const Result<TrackingReport> report = runSeamTracking(**robot, **sensor, laser, clock, *tracker, job);
  ASSERT_TRUE(report.ok()) << report.error().describe();
  EXPECT_FALSE(report->error.has_value()) << report->error->describe();
  robot->reset();
  sensor->reset();
  served->server.reset();  // the cell is the test's again

  const EmulatedSensorCounters counters = served->cell->sensor().counters();
  std::map<std::uint64_t, Nanoseconds> t_trigger_of;
  for (const AcquisitionTruth& a : served->cell->acquisitions()) t_trigger_of[a.trigger_index] = a.t_trigger_ns;
  EXPECT_GT(counters.withheld, 40U);
  EXPECT_GT(counters.lost, 10U);
  EXPECT_GT(counters.late, 10U);
  // Missing on the host's side: every lost result (and at most the few still on their way at the end).
  EXPECT_GE(report->results_missing, counters.lost);
  EXPECT_LE(report->results_missing, counters.lost + 4);
  EXPECT_LE(report->results + counters.lost, counters.triggers_received);
  EXPECT_GE(report->results + counters.lost + 4, counters.triggers_received);

  std::size_t late_placed = 0;
  std::uint64_t newest = 0;
  std::uint64_t last_accepted = 0;
  bool any_accepted = false;
  for (const TrackedObservation& o : report->observations) {
    const std::uint64_t i = o.observation.trigger_index;
    ASSERT_EQ(t_trigger_of.count(i), 1U) << i;
    EXPECT_EQ(o.observation.t_trigger_ns, t_trigger_of.at(i)) << "result " << i << " paired with another trigger";
    EXPECT_EQ(o.observation.t_sensor_ns, o.observation.t_trigger_ns + job.sync.delay_ns) << i;
    if (i < newest) {
      ++late_placed;
      EXPECT_NE(o.verdict, TrackerVerdict::kAccepted) << "late result " << i << " after " << newest;
    }
    if (o.verdict == TrackerVerdict::kAccepted) {
      if (any_accepted) {
        EXPECT_GT(i, last_accepted);
      }
      last_accepted = i;
      any_accepted = true;
    }
    newest = std::max(newest, i);
  }
  EXPECT_TRUE(any_accepted);
  EXPECT_GT(late_placed, 5U);
}

// Lockstep: the owner starts a trajectory with the laser on and goes away. The laser goes off at
// once, the robot runs to the last location and stops there, and the owner, back, takes it again.
TEST(RemoteFaults, WhenTheOwnerGoesTheRobotRunsToTheEndOfItsBufferAndTheLaserGoesOff) {
  auto served = serveEmulator();
  ASSERT_TRUE(served);
  const Tool tool{"laser", referenceLaserTool()};
  Pose last;
  {
    Result<std::unique_ptr<RemoteRobot>> owner = RemoteRobot::connect(served->robotAddress());
    ASSERT_TRUE(owner.ok());
    RemoteLaser laser((*owner)->connection());
    RemoteClock clock((*owner)->connection());
    ASSERT_TRUE((*owner)->enablePower().ok());
    ASSERT_TRUE(laser.selectStation(1).ok());
    ASSERT_TRUE(laser.fire(true).ok());
    const Pose start = *(*owner)->here(tool, Frame{});
    last = start * Pose::translation(80, 0, 0);
    const std::vector<PathPoint> points = {PathPoint{start * Pose::translation(40, 0, 0), {}, {}}, PathPoint{last, {}, {}}};
    ASSERT_TRUE((*owner)->startTrajectory(tool, Frame{}, points).ok());
    ASSERT_TRUE(clock.sleepFor(300'000'000).ok());
    ASSERT_TRUE((*owner)->status()->moving);
  }  // the owner's connection closes here
  Result<std::unique_ptr<RemoteRobot>> watcher = RemoteRobot::connect(served->robotAddress(), observer());
  ASSERT_TRUE(watcher.ok());
  RemoteLaser watched_laser((*watcher)->connection());
  EXPECT_FALSE(watched_laser.status()->firing);
  ASSERT_TRUE(served->waitForLog("the robot is at rest"));
  const RobotStatus rest = *(*watcher)->status();
  EXPECT_FALSE(rest.moving);
  EXPECT_EQ(rest.last_stop, StopReason::kCompleted);
  EXPECT_LT((*watcher)->here(tool, Frame{})->distanceTo(last), 0.01);
  EXPECT_TRUE(served->logged("laser off"));
  EXPECT_TRUE((*watcher)->connection()->acquireOwnership().ok());  // the robot is free again

  // The host comes back 5 s later: the arm has held its last location, and the host resumes from
  // there, to the end of a new trajectory.
  RemoteClock clock((*watcher)->connection());
  ASSERT_TRUE(clock.sleepFor(5'000'000'000).ok());
  EXPECT_LT((*watcher)->here(tool, Frame{})->distanceTo(last), 0.01);
  ASSERT_TRUE((*watcher)->enablePower().ok());
  const Pose back = last * Pose::translation(-40, 0, 0);
  const std::vector<PathPoint> resume = {PathPoint{back, {}, {}}};
  ASSERT_TRUE((*watcher)->startTrajectory(tool, Frame{}, resume).ok());
  for (int i = 0; i < 100 && (*watcher)->status()->moving; ++i) ASSERT_TRUE(clock.sleepFor(100'000'000).ok());
  const RobotStatus resumed = *(*watcher)->status();
  EXPECT_FALSE(resumed.moving);
  EXPECT_EQ(resumed.last_stop, StopReason::kCompleted);
  EXPECT_LT((*watcher)->here(tool, Frame{})->distanceTo(back), 0.01);
}

TEST(RemoteFaults, ASilentOwnerIsClosedAtTheHeartbeatTimeout) {
  ServerOptions options = lockstepOptions();
  options.heartbeat_timeout = 300ms;
  auto served = serveEmulator(options);
  ASSERT_TRUE(served);
  Result<std::unique_ptr<RemoteRobot>> owner = RemoteRobot::connect(served->robotAddress());
  ASSERT_TRUE(owner.ok());
  EXPECT_EQ((*owner)->connection()->session().heartbeat_timeout, 300ms);
  ASSERT_TRUE(served->waitForLog("fault: timeout: silent for"));
  const Result<RobotStatus> late = (*owner)->status();
  ASSERT_FALSE(late.ok());
  EXPECT_EQ(late.error().kind(), ErrorKind::kDisconnected);
  EXPECT_NE(late.error().message().find("heartbeat timeout"), std::string_view::npos) << late.error().message();
  // A new owner may come.
  EXPECT_TRUE(RemoteRobot::connect(served->robotAddress()).ok());
}

// A stand-in server of another major version: it answers the Hello with its own.
void serveOneHello(int listen_fd, wire::Reply reply) {
  const int fd = ::accept(listen_fd, nullptr, nullptr);
  if (fd < 0) return;
  char buffer[4096];
  (void)::recv(fd, buffer, sizeof buffer, 0);
  reply.set_id(reply.has_protocol_error() ? 0 : 1);
  std::string bytes;
  detail::appendFrame(reply, bytes);
  (void)::send(fd, bytes.data(), bytes.size(), MSG_NOSIGNAL);
  ::close(fd);
}

int listenOnLoopback(std::uint16_t& port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
  ::listen(fd, 4);
  socklen_t n = sizeof a;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &n);
  port = ntohs(a.sin_port);
  return fd;
}

TEST(RemoteFaults, AClientRefusesAServerOfAnotherMajorVersionNamingBoth) {
  std::uint16_t port = 0;
  const int fd = listenOnLoopback(port);
  wire::Reply newer;
  newer.mutable_hello()->set_protocol_major(2);
  newer.mutable_hello()->set_protocol_minor(3);
  std::thread fake(serveOneHello, fd, newer);
  const Result<std::shared_ptr<Connection>> refused = Connection::open("tcp://127.0.0.1:" + std::to_string(port));
  fake.join();
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().kind(), ErrorKind::kUnsupported);
  EXPECT_NE(refused.error().message().find("speaks RLW protocol 2.3 and this client " + kProtocolVersion.toString()), std::string_view::npos)
      << refused.error().message();
  // And one that refuses this client first, saying its version.
  wire::Reply mismatch;
  mismatch.mutable_protocol_error()->set_code(wire::PROTOCOL_ERROR_VERSION_MISMATCH);
  mismatch.mutable_protocol_error()->set_server_protocol_major(0);
  mismatch.mutable_protocol_error()->set_server_protocol_minor(9);
  std::thread older(serveOneHello, fd, mismatch);
  const Result<std::shared_ptr<Connection>> refused_too = Connection::open("tcp://127.0.0.1:" + std::to_string(port));
  older.join();
  ::close(fd);
  ASSERT_FALSE(refused_too.ok());
  EXPECT_EQ(refused_too.error().kind(), ErrorKind::kUnsupported);
  EXPECT_NE(refused_too.error().message().find("0.9 and this client " + kProtocolVersion.toString()), std::string_view::npos);
}

TEST(RemoteFaults, BeyondLoopbackAServerNeedsATokenAndAClientTheRightOne) {
  Result<std::unique_ptr<EmulatedCell>> cell = EmulatedCell::create(EmulatedCellConfig::defaults());
  ASSERT_TRUE(cell.ok());
  InterfaceCell served("emulator", {&(*cell)->robot(), &(*cell)->laser(), cell->get(), nullptr, nullptr});
  {
    Result<std::unique_ptr<Server>> open = Server::create(served, lockstepOptions());
    ASSERT_TRUE(open.ok());
    const Result<std::uint16_t> refused = (*open)->listen({"0.0.0.0", 0, Services::robotPort()});
    ASSERT_FALSE(refused.ok());
    EXPECT_EQ(refused.error().kind(), ErrorKind::kInvalidArgument);
    EXPECT_NE(refused.error().message().find("needed"), std::string_view::npos) << refused.error().message();
  }
  ServerOptions options = lockstepOptions();
  options.token = "a-token-of-at-least-16-bytes";
  Result<std::unique_ptr<Server>> server = Server::create(served, options);
  ASSERT_TRUE(server.ok());
  const Result<std::uint16_t> port = (*server)->listen({"0.0.0.0", 0, Services::robotPort()});
  ASSERT_TRUE(port.ok()) << port.error().describe();
  ASSERT_TRUE((*server)->start().ok());
  const std::string address = "tcp://127.0.0.1:" + std::to_string(*port);
  const Result<std::shared_ptr<Connection>> none = Connection::open(address);
  ASSERT_FALSE(none.ok());
  EXPECT_EQ(none.error().kind(), ErrorKind::kRefused);
  EXPECT_NE(none.error().message().find("needs a token"), std::string_view::npos) << none.error().message();
  ConnectOptions wrong;
  wrong.token = "a-token-of-at-least-16-bytez";
  EXPECT_EQ(Connection::open(address, wrong).error().kind(), ErrorKind::kRefused);
  ConnectOptions right;
  right.token = options.token;
  Result<std::unique_ptr<RemoteRobot>> robot = RemoteRobot::connect(address, right);
  ASSERT_TRUE(robot.ok()) << robot.error().describe();
  EXPECT_TRUE((*robot)->status().ok());
  robot->reset();
  server->reset();  // before the cell
}

TEST(RemoteFaults, TlsCarriesTheSameCallsAndRefusesAnUntrustedServer) {
  const std::filesystem::path dir = scratchDirectory("tls");
  const TestCertificate cert = makeTestCertificate(dir);
  const TestCertificate other = makeTestCertificate(dir, "other");
  ASSERT_TRUE(cert.ok && other.ok);
  ServerOptions options = lockstepOptions();
  options.tls_certificate_file = cert.certificate_file;
  options.tls_private_key_file = cert.key_file;
  auto served = serveEmulator(options);
  ASSERT_TRUE(served);
  const std::string tls_address = "tls://127.0.0.1:" + std::to_string(served->robot_port);
  ConnectOptions trusting;
  trusting.tls_ca_file = cert.certificate_file;
  Result<std::unique_ptr<RemoteRobot>> robot = RemoteRobot::connect(tls_address, trusting);
  ASSERT_TRUE(robot.ok()) << robot.error().describe();
  RemoteClock clock((*robot)->connection());
  ASSERT_TRUE(clock.sleepFor(100'000'000).ok());
  std::vector<JointSample> samples(100);
  EXPECT_EQ((*robot)->drainJointSamples(samples).value(), 26U);
  ConnectOptions suspicious;
  suspicious.tls_ca_file = other.certificate_file;
  suspicious.role = Role::kObserver;
  const Result<std::shared_ptr<Connection>> untrusted = Connection::open(tls_address, suspicious);
  ASSERT_FALSE(untrusted.ok());
  EXPECT_EQ(untrusted.error().kind(), ErrorKind::kRefused);
  EXPECT_NE(untrusted.error().message().find("TLS handshake"), std::string_view::npos) << untrusted.error().message();
  ConnectOptions plain = observer();
  plain.call_timeout = 2000ms;
  const Result<std::shared_ptr<Connection>> cleartext =
      Connection::open("tcp://127.0.0.1:" + std::to_string(served->robot_port), plain);
  EXPECT_FALSE(cleartext.ok());
  EXPECT_TRUE((*robot)->status().ok());  // the TLS session is unaffected
  std::filesystem::remove_all(dir);
}

TEST(RemoteFaults, RealtimeSleepsFollowTheWallClock) {
  ServerOptions options;
  options.time_mode = TimeMode::kRealtime;
  auto served = serveEmulator(options);
  ASSERT_TRUE(served);
  Result<std::unique_ptr<RemoteRobot>> owner = RemoteRobot::connect(served->robotAddress());
  ASSERT_TRUE(owner.ok());
  EXPECT_EQ((*owner)->connection()->session().time_mode, TimeMode::kRealtime);
  RemoteClock clock((*owner)->connection());
  const Nanoseconds t0 = clock.now();
  const auto wall0 = std::chrono::steady_clock::now();
  ASSERT_TRUE(clock.sleepFor(100'000'000).ok());
  EXPECT_GE(clock.now(), t0 + 100'000'000);
  EXPECT_GE(std::chrono::steady_clock::now() - wall0, 90ms);  // the cell's cycles are whole 4 ms steps
}

}  // namespace
}  // namespace rlw::remote::test
