// rlw/remote/udp_trigger_input.hpp — UdpTriggerInput: the sensor PC's trigger input as the thesis'
// sensor PC had it, the UDP socket the controller's trigger datagrams arrive on (thesis 6.5.1;
// rlw/controller/i_trigger_input.hpp, the datagram of rlw/remote/trigger_link.hpp). The other end
// is UdpTriggerOutput.
//
// receive() is called from the sensor PC's poll: it reads a waiting trigger without blocking or
// allocating (test TriggerDatagrams.ASensorPcPollsThemWithoutBlockingOrAllocating); datagrams that
// are not triggers are skipped and counted (malformed(); protobuf's parser may allocate for their
// unknown bytes).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string_view>
#include <utility>

#include "rlw/controller/i_trigger_input.hpp"
#include "rlw/core/result.hpp"
#include "rlw/remote/trigger_link.hpp"

namespace rlw::remote {

class UdpTriggerInput final : public ITriggerInput {
 public:
  /// Listens on HOST:PORT (port 0 picks a free one: port()): TriggerReceiver::open's errors.
  static Result<std::unique_ptr<UdpTriggerInput>> open(std::string_view host, std::uint16_t port) {
    Result<std::unique_ptr<TriggerReceiver>> receiver = TriggerReceiver::open(host, port);
    if (!receiver.ok()) return receiver.error();
    return std::unique_ptr<UdpTriggerInput>(new UdpTriggerInput(std::move(*receiver)));
  }

  std::optional<TriggerEvent> receive() noexcept override {
    std::optional<TriggerEvent> t = receiver_->poll();
    if (t) ++received_;
    return t;
  }
  std::optional<Nanoseconds> arrivalSteadyNs() const noexcept override { return receiver_->lastArrivalSteadyNs(); }
  std::uint16_t port() const noexcept { return receiver_->port(); }
  std::uint64_t received() const noexcept { return received_; }
  std::uint64_t malformed() const noexcept { return receiver_->malformed(); }
  /// Errors of the socket (TriggerReceiver::errors).
  std::uint64_t errors() const noexcept { return receiver_->errors(); }

 private:
  explicit UdpTriggerInput(std::unique_ptr<TriggerReceiver> receiver) noexcept : receiver_(std::move(receiver)) {}
  std::unique_ptr<TriggerReceiver> receiver_;
  std::uint64_t received_ = 0;
};

}  // namespace rlw::remote
