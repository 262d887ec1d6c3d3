// remote_bench.cpp — the RLW wire protocol over loopback (docs/protocol.md, "Speed"):
//   BM_RemoteStatusRoundTrip/tcp, /tls   one IRobot::status() across the wire, per-call median and
//                                        99th percentile as counters (the emulated cell served);
//   BM_RemoteJointStream/wire            joint samples per second one client drains, from a served
//                                        controller that makes a sample per cycle and nothing else;
//   BM_RemoteJointStream/emulator        the same with the emulated cell behind (its simulation
//                                        included), lockstep;
//   BM_RemoteOwnerAndTenObservers        realtime, 2 s: an owner moving the robot and ten observers
//                                        each draining every 20 ms; samples lost (must be 0) and the
//                                        server thread's CPU use.
#include <algorithm>
#include <atomic>
#include <filesystem>
#include <thread>
#include <vector>

#include <unistd.h>

#include <benchmark/benchmark.h>

#include "rlw/emulator/emulated_cell.hpp"
#include "rlw/remote/remote_clock.hpp"
#include "rlw/remote/remote_robot.hpp"
#include "rlw/remote/server.hpp"
#include "tls_test_support.hpp"

namespace rlw {
namespace {

using remote::TimeMode;

// A served emulated cell on a free loopback port.
struct ServedCell {
  std::unique_ptr<EmulatedCell> cell;
  std::unique_ptr<remote::InterfaceCell> parts;
  std::unique_ptr<remote::Server> server;
  std::uint16_t port = 0;
  ~ServedCell() { server.reset(); }
};

std::unique_ptr<ServedCell> serve(TimeMode mode, const remote::ServerOptions& base = {}) {
  auto s = std::make_unique<ServedCell>();
  EmulatedCellConfig config = EmulatedCellConfig::defaults();
  config.time_scale = mode == TimeMode::kLockstep ? 0.0 : 1.0;
  s->cell = std::move(*EmulatedCell::create(config));
  s->parts = std::make_unique<remote::InterfaceCell>(
      "emulator", remote::InterfaceCell::Parts{&s->cell->robot(), &s->cell->laser(), s->cell.get(), nullptr, nullptr});
  remote::ServerOptions options = base;
  options.time_mode = mode;
  s->server = std::move(*remote::Server::create(*s->parts, options));
  s->port = *s->server->listen({"127.0.0.1", 0, remote::Services::robotPort()});
  (void)s->server->start();
  return s;
}

std::string address(const char* scheme, std::uint16_t port) {
  return std::string(scheme) + "://127.0.0.1:" + std::to_string(port);
}

double percentile(std::vector<double>& values, double p) {
  if (values.empty()) return 0.0;
  const auto at = values.begin() + static_cast<std::ptrdiff_t>(p * static_cast<double>(values.size() - 1));
  std::nth_element(values.begin(), at, values.end());
  return *at;
}

void BM_RemoteStatusRoundTrip(benchmark::State& state) {
  const bool tls = state.range(0) == 1;
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("rlw-bench-tls-" + std::to_string(::getpid()));
  remote::ServerOptions options;
  remote::ConnectOptions connect;
  connect.role = remote::Role::kObserver;
  if (tls) {
    const remote::test::TestCertificate cert = remote::test::makeTestCertificate(dir);
    options.tls_certificate_file = cert.certificate_file;
    options.tls_private_key_file = cert.key_file;
    connect.tls_ca_file = cert.certificate_file;
  }
  const auto served = serve(TimeMode::kLockstep, options);
  auto robot = remote::RemoteRobot::connect(address(tls ? "tls" : "tcp", served->port), connect);
  if (!robot.ok()) {
    state.SkipWithError(std::string(robot.error().message()).c_str());
    return;
  }
  std::vector<double> us;
  us.reserve(100000);
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const Result<RobotStatus> s = (*robot)->status();
    const auto t1 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(s);
    us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
  }
  state.SetLabel(tls ? "tls" : "tcp");
  state.counters["median_us"] = percentile(us, 0.5);
  state.counters["p99_us"] = percentile(us, 0.99);
  robot->reset();
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_RemoteStatusRoundTrip)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// A controller that makes one joint sample per 4 ms cycle of its own lockstep clock and nothing
// else: what the wire carries, without a simulation behind it.
class SampleFountain final : public IRobot, public IClock {
 public:
  Result<RobotInfo> info() override { return RobotInfo{"fountain", "1", RobotSpec::rx90(), kCycleNs, 100}; }
  Result<RobotStatus> status() override { return RobotStatus{}; }
  Result<JointVector> here() override { return JointVector(JointVector::Zero()); }
  Result<Pose> here(const Tool&, const Frame&) override { return Pose(); }
  Status enablePower() override { return {}; }
  Status disablePower() override { return {}; }
  Status moveJ(const JointVector&, const JointMotion&) override { return no(); }
  Status moveJ(const Pose&, const Tool&, const Frame&, const JointMotion&) override { return no(); }
  Status moveL(const Pose&, const Tool&, const Frame&, const MotionDescriptor&) override { return no(); }
  Status startTrajectory(const Tool&, const Frame&, std::span<const PathPoint>) override { return no(); }
  Status appendTrajectory(std::span<const PathPoint>) override { return no(); }
  Status stop() override { return {}; }
  Result<std::size_t> drainJointSamples(std::span<JointSample> out) override {
    std::size_t n = 0;
    while (n < out.size() && next_ <= cycle_) {
      JointSample& s = out[n++];
      s.cycle = next_;
      s.t_ns = static_cast<Nanoseconds>(next_) * kCycleNs;
      s.q_desired_rad.setConstant(0.001 * static_cast<double>(next_));
      s.q_measured_rad = s.q_desired_rad;
      s.qd_desired_rad_s.setConstant(0.25);
      s.qd_measured_rad_s.setConstant(0.25);
      ++next_;
    }
    return n;
  }
  Status setTriggerSchedule(const TriggerSchedule&) override { return {}; }
  Result<std::size_t> drainTriggerEvents(std::span<TriggerEvent>) override { return std::size_t{0}; }
  Nanoseconds now() override { return static_cast<Nanoseconds>(cycle_) * kCycleNs; }
  Status sleepUntil(Nanoseconds t_ns) override {
    while (now() < t_ns) ++cycle_;
    return {};
  }

 private:
  static constexpr Nanoseconds kCycleNs = 4'000'000;
  static Status no() { return Error(ErrorKind::kUnsupported, "a sample fountain does not move"); }
  std::uint64_t cycle_ = 0;
  std::uint64_t next_ = 0;
};

void BM_RemoteJointStream(benchmark::State& state) {
  const bool emulator = state.range(0) == 1;
  SampleFountain fountain;
  remote::InterfaceCell fountain_parts("fountain", {&fountain, nullptr, &fountain, nullptr, nullptr});
  std::unique_ptr<ServedCell> served;
  std::unique_ptr<remote::Server> server;
  std::uint16_t port = 0;
  if (emulator) {
    served = serve(TimeMode::kLockstep);
    port = served->port;
  } else {
    remote::ServerOptions options;
    options.time_mode = TimeMode::kLockstep;
    server = std::move(*remote::Server::create(fountain_parts, options));
    port = *server->listen({"127.0.0.1", 0, remote::Services::robotPort()});
    (void)server->start();
  }
  auto robot = remote::RemoteRobot::connect(address("tcp", port));
  if (!robot.ok()) {
    state.SkipWithError(std::string(robot.error().message()).c_str());
    return;
  }
  remote::RemoteClock clock((*robot)->connection());
  std::vector<JointSample> buffer(2500);
  std::int64_t samples = 0;
  for (auto _ : state) {
    (void)clock.sleepFor(10'000'000'000);  // 2500 cycles, drained in one batch
    for (;;) {
      const Result<std::size_t> n = (*robot)->drainJointSamples(buffer);
      if (!n.ok() || *n == 0) break;
      samples += static_cast<std::int64_t>(*n);
    }
  }
  state.SetItemsProcessed(samples);
  state.SetLabel(emulator ? "emulator" : "wire");
  robot->reset();
  server.reset();
}
BENCHMARK(BM_RemoteJointStream)->Arg(0)->Arg(1)->UseRealTime()->Unit(benchmark::kMillisecond);

void BM_RemoteOwnerAndTenObservers(benchmark::State& state) {
  constexpr int kObservers = 10;
  constexpr auto kRun = std::chrono::seconds(2);
  for (auto _ : state) {
    const auto served = serve(TimeMode::kRealtime);
    auto owner = remote::RemoteRobot::connect(address("tcp", served->port));
    if (!owner.ok()) {
      state.SkipWithError(std::string(owner.error().message()).c_str());
      return;
    }
    (void)(*owner)->enablePower();
    JointVector target = *(*owner)->here();
    target[0] += 0.5;
    (void)(*owner)->moveJ(target, JointMotion{0.2, 0.2});
    std::atomic<std::int64_t> received{0}, gaps{0}, failures{0};
    const remote::ServerStats before = served->server->stats();
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<std::thread> clients;
    for (int i = 0; i <= kObservers; ++i) {
      clients.emplace_back([&, i] {
        remote::ConnectOptions o;
        o.role = remote::Role::kObserver;
        std::unique_ptr<remote::RemoteRobot> mine;
        IRobot* robot = owner->get();
        if (i > 0) {
          auto r = remote::RemoteRobot::connect(address("tcp", served->port), o);
          if (!r.ok()) {
            ++failures;
            return;
          }
          mine = std::move(*r);
          robot = mine.get();
        }
        std::vector<JointSample> buffer(256);
        std::uint64_t last = 0;
        bool first = true;
        while (std::chrono::steady_clock::now() - t0 < kRun) {
          std::this_thread::sleep_for(std::chrono::milliseconds(20));
          const Result<std::size_t> n = robot->drainJointSamples(buffer);
          if (!n.ok()) {
            ++failures;
            return;
          }
          for (std::size_t k = 0; k < *n; ++k) {
            if (!first && buffer[k].cycle != last + 1) ++gaps;
            last = buffer[k].cycle;
            first = false;
          }
          received += static_cast<std::int64_t>(*n);
        }
        const Result<RobotStatus> s = robot->status();
        if (!s.ok() || s->samples_dropped != 0) ++gaps;
      });
    }
    for (std::thread& c : clients) c.join();
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const remote::ServerStats after = served->server->stats();
    state.counters["samples_received"] = static_cast<double>(received.load());
    state.counters["samples_lost"] = static_cast<double>(gaps.load());
    state.counters["client_failures"] = static_cast<double>(failures.load());
    state.counters["server_cpu_percent"] = 100.0 * nsToSeconds(after.cpu_time_ns - before.cpu_time_ns) / wall_s;
  }
}
BENCHMARK(BM_RemoteOwnerAndTenObservers)->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);

}  // namespace
}  // namespace rlw
