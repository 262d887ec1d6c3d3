// protocol_fuzz.cpp — libFuzzer target for the server side of the RLW wire protocol
// (docs/protocol.md, "Fuzzing"): the bytes one client sends, through the frame decoder, the
// session (handshake, token, request numbers) and the dispatch of every call to an emulated cell
// in lockstep, with the driver's part played here: replies taken, lockstep work run (bounded),
// the wall clock moved on for the timeouts. Whatever the bytes, nothing may crash, leak or hang.
//
// The first byte chooses the setting: bit 0 a server with a token ("fuzz-token-0123456789"),
// bit 1 the sensor's port instead of the robot's, bits 2-4 the size of the pieces the bytes arrive
// in (1, 2, 4, ... 64 bytes, or 0: all at once). The seed corpus (fuzz/corpus/protocol) is
// recorded from real sessions (`rlw serve --record-dir`), see scripts/fuzz-protocol.sh.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include <google/protobuf/stubs/logging.h>

#include "rlw/emulator/emulated_cell.hpp"
#include "server_core.hpp"

namespace {

constexpr rlw::remote::detail::WallNs kSecond = 1'000'000'000;
constexpr int kMaxSlicesPerInput = 25;  // 2.5 s of simulated time at the default slice

struct Harness {
  std::unique_ptr<rlw::EmulatedCell> cell;
  std::unique_ptr<rlw::remote::InterfaceCell> parts;
  std::unique_ptr<rlw::remote::detail::ServerCore> core;
};

Harness makeHarness(bool token) {
  Harness h;
  // Small rings: the cell is made afresh for every input.
  rlw::EmulatedCellConfig cell_config = rlw::EmulatedCellConfig::defaults();
  cell_config.sample_capacity = 64;
  cell_config.trigger_capacity = 200;
  cell_config.weld_record_capacity = 200;
  cell_config.sensor.result_capacity = 200;
  cell_config.sensor.truth_capacity = 200;
  cell_config.motion.trajectory_capacity = 32;
  h.cell = std::move(*rlw::EmulatedCell::create(cell_config));
  h.parts = std::make_unique<rlw::remote::InterfaceCell>(
      "emulator", rlw::remote::InterfaceCell::Parts{&h.cell->robot(), &h.cell->laser(), h.cell.get(), nullptr,
                                                    &h.cell->sensor()});
  rlw::remote::detail::CoreConfig config;
  config.time_mode = rlw::remote::TimeMode::kLockstep;
  config.heartbeat_timeout_ns = 3 * kSecond;
  config.read_timeout_ns = 2 * kSecond;
  config.joint_sample_history = 64;
  config.trigger_history = 64;
  config.result_history = 64;
  if (token) config.token = "fuzz-token-0123456789";
  h.core = std::make_unique<rlw::remote::detail::ServerCore>(*h.parts, config);
  h.core->addListener(rlw::remote::Services::robotPort(), "robot port");
  h.core->addListener(rlw::remote::Services::sensorPort(), "sensor port");
  return h;
}

// What the asio driver does after every event: write out the replies, run lockstep work.
void serviceConnection(rlw::remote::detail::ServerCore& core, rlw::remote::detail::ConnectionId id,
                       rlw::remote::detail::WallNs now, int& slices) {
  for (int guard = 0; guard < 10000; ++guard) {
    while (core.hasWork() && slices < kMaxSlicesPerInput) {
      core.advance(now);
      ++slices;
    }
    std::string out;
    if (!core.takeOutput(id, out)) return;
    core.outputWritten(id, now);
  }
}

}  // namespace

// protobuf logs every string that is not UTF-8 it refuses to parse; the server refuses the frame.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  google::protobuf::SetLogHandler(nullptr);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::uint8_t setting = data[0];
  const std::span<const std::uint8_t> bytes(data + 1, size - 1);
  Harness h = makeHarness((setting & 1U) != 0);
  rlw::remote::detail::ServerCore& core = *h.core;
  rlw::remote::detail::WallNs now = 0;
  const rlw::remote::detail::ConnectionId id = core.open((setting & 2U) != 0 ? 1 : 0, "fuzz:1", now);
  const unsigned shift = (setting >> 2U) & 7U;
  const std::size_t piece = shift == 0 ? bytes.size() : (std::size_t{1} << (shift - 1));
  int slices = 0;
  for (std::size_t at = 0; at < bytes.size() && core.exists(id) && !core.finished(id); at += piece) {
    core.receive(id, bytes.subspan(at, std::min(piece, bytes.size() - at)), now);
    serviceConnection(core, id, now, slices);
    now += kSecond / 10;
    core.tick(now);
  }
  // The stream ends (or stalls past the timeouts), then the connection goes.
  core.peerEnded(id, now);
  now += 10 * kSecond;
  core.tick(now);
  serviceConnection(core, id, now, slices);
  core.close(id, "fuzz input ended", now);
  // And the server stops cleanly from whatever state the input left.
  core.beginShutdown(now);
  for (int i = 0; i < kMaxSlicesPerInput && core.hasWork(); ++i) core.advance(now);
  return 0;
}
