// rlw/conformance/remote_target.hpp — the adapter "remote": the conformance suites run against a
// server of the RLW wire protocol in another process, reached at the addresses set here
// (`rlw conformance --robot tcp://HOST:PORT [--sensor tcp://HOST:PORT]`; docs/conformance.md,
// docs/protocol.md). No adapter code is compiled in: the robot, sensor and clock are the
// Remote* clients of rlw::remote. A server that offers the test-cell controls (an emulated cell)
// makes a fresh cell for every check, presses its emergency stop and tells its truth, so that its
// figures are those of the cell in process, bit for bit in lockstep; a real cell's checks that
// need those are skipped, saying why.
#pragma once

#include <string>
#include <string_view>

#include "rlw/remote/connect_options.hpp"

namespace rlw::conformance {

/// The name the remote suites are instantiated under: "remote/RobotMotion.<Check>/served",
/// "remote/CellSync.<Check>/served_with_remote".
inline constexpr std::string_view kRemoteAdapter = "remote";

struct RemoteTarget {
  std::string robot_address;   ///< "tcp://127.0.0.1:4000"; empty: the remote checks skip
  std::string sensor_address;  ///< for the cell profiles; "tcp://127.0.0.1:2000"
  remote::ConnectOptions options;  ///< the token, timeouts, TLS; the name and role are set here
};

/// The servers the remote checks connect to (set before runConformance: the run's child process
/// inherits it).
void setRemoteTarget(const RemoteTarget& target);
const RemoteTarget& remoteTarget();

}  // namespace rlw::conformance
