// rlw/remote/remote_clock.hpp — RemoteClock: the robot controller's clock (IClock) over the RLW
// wire protocol. In lockstep (TimeMode::kLockstep) the owner's sleepUntil advances the server's
// simulated cell and is answered when it has, so a remote run is deterministic and as fast as the
// machine allows; anyone else's sleep waits for the owner's. In realtime the server answers when
// its clock has reached the time (docs/protocol.md, "Time").
//
// IClock::now() cannot fail: when the connection is gone it returns the last time it read (and
// the next sleepUntil reports the error).
#pragma once

#include <atomic>
#include <memory>

#include "rlw/interfaces/i_clock.hpp"
#include "rlw/remote/connection.hpp"

namespace rlw::remote {

class RemoteClock final : public IClock {
 public:
  /// The clock of an open connection (normally the RemoteRobot's, whose owner drives lockstep).
  explicit RemoteClock(std::shared_ptr<Connection> connection) noexcept;

  Nanoseconds now() override;
  /// kInvalidArgument for a time more than an hour ahead; kRefused for a sleep the server cannot
  /// finish (its cell was reset, it is stopping).
  Status sleepUntil(Nanoseconds t_ns) override;

 private:
  std::shared_ptr<Connection> connection_;
  std::atomic<Nanoseconds> last_now_ns_{0};
};

}  // namespace rlw::remote
