// rlw/remote/udp_trigger_output.hpp — UdpTriggerOutput: the controller runtime's trigger output as
// the thesis' controller had it, one UDP datagram per trigger to the sensor PC (thesis 6.5.1;
// rlw/controller/i_trigger_output.hpp, the datagram of rlw/remote/trigger_link.hpp).
//
// send() is called from the controller's cycle: it encodes on the stack and sends without blocking
// or allocating (test TriggerDatagrams.TheControllerRuntimeSendsThemFromItsCycleWithoutAllocating).
// UDP does not tell about loss; a datagram the system refuses is counted (failed()), and the
// synchroniser accounts for the result that never comes by its index.
#pragma once

#include <cstdint>
#include <memory>
#include <string_view>
#include <utility>

#include "rlw/controller/i_trigger_output.hpp"
#include "rlw/core/result.hpp"
#include "rlw/remote/trigger_link.hpp"

namespace rlw::remote {

class UdpTriggerOutput final : public ITriggerOutput {
 public:
  /// To "HOST:PORT": TriggerSender::open's errors.
  static Result<std::unique_ptr<UdpTriggerOutput>> open(std::string_view destination) {
    Result<std::unique_ptr<TriggerSender>> sender = TriggerSender::open(destination);
    if (!sender.ok()) return sender.error();
    return std::unique_ptr<UdpTriggerOutput>(new UdpTriggerOutput(std::move(*sender)));
  }

  void send(const TriggerEvent& trigger) noexcept override {
    if (sender_->send(trigger).ok()) {
      ++sent_;
    } else {
      ++failed_;
    }
  }
  std::uint64_t sent() const noexcept { return sent_; }
  /// Datagrams the system refused (kIo from TriggerSender::send).
  std::uint64_t failed() const noexcept { return failed_; }

 private:
  explicit UdpTriggerOutput(std::unique_ptr<TriggerSender> sender) noexcept : sender_(std::move(sender)) {}
  std::unique_ptr<TriggerSender> sender_;
  std::uint64_t sent_ = 0;
  std::uint64_t failed_ = 0;
};

}  // namespace rlw::remote
