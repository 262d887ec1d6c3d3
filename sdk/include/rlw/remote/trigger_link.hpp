// rlw/remote/trigger_link.hpp — the sensor trigger of thesis 6.5.1 over UDP, robot controller to
// sensor: one datagram per trigger carrying its index and the controller time t_T at which it was
// sent (sdk/proto/rlw/protocol/v1/trigger.proto). TriggerSender sends them, TriggerReceiver reads
// them on the sensor's side (docs/protocol.md, "The trigger").
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "rlw/core/result.hpp"
#include "rlw/interfaces/trigger_event.hpp"

namespace rlw::remote {

/// The datagram of one trigger, and back. decodeTriggerDatagram: kParse for bytes that are not
/// one, kUnsupported for another major protocol version.
std::string encodeTriggerDatagram(const TriggerEvent& trigger);
Result<TriggerEvent> decodeTriggerDatagram(std::span<const std::uint8_t> datagram);

class TriggerSender {
 public:
  /// Sends to "HOST:PORT". kInvalidArgument for a bad destination; kIo when it cannot be
  /// resolved or no socket can be opened.
  static Result<std::unique_ptr<TriggerSender>> open(std::string_view destination);
  ~TriggerSender();
  /// One datagram, not blocking, not allocating. kIo when the system refuses it (UDP does not tell
  /// about loss).
  Status send(const TriggerEvent& trigger);

  struct Impl;

 private:
  explicit TriggerSender(std::unique_ptr<Impl> impl) noexcept;
  std::unique_ptr<Impl> impl_;
};

class TriggerReceiver {
 public:
  /// Listens on HOST:PORT ("127.0.0.1:0" picks a free port: port()). kIo when it cannot bind.
  static Result<std::unique_ptr<TriggerReceiver>> open(std::string_view host, std::uint16_t port);
  ~TriggerReceiver();
  std::uint16_t port() const noexcept;
  /// The next trigger, waiting at most `timeout`: nullopt when none came. Datagrams that are not
  /// triggers are skipped and counted (malformed()).
  Result<std::optional<TriggerEvent>> receive(std::chrono::milliseconds timeout);
  /// The next trigger already waiting, without blocking (and without allocating, but for a
  /// datagram that is not a trigger): nullopt when none is.
  /// Datagrams that are not triggers are skipped and counted (malformed()), errors of the socket
  /// counted (errors()).
  std::optional<TriggerEvent> poll() noexcept;
  /// When the datagram of the trigger poll() last returned arrived, on the steady clock (ns since
  /// its epoch): the kernel's receive time (SO_TIMESTAMPNS, taken on the real-time clock and
  /// carried over to the steady one); nullopt where the system gives none.
  std::optional<Nanoseconds> lastArrivalSteadyNs() const noexcept;
  std::uint64_t malformed() const noexcept;
  std::uint64_t errors() const noexcept;

  struct Impl;

 private:
  explicit TriggerReceiver(std::unique_ptr<Impl> impl) noexcept;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rlw::remote
