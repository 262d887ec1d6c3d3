// rlw/remote/remote_camera.hpp — RemoteCamera: an ICamera served by a server of the RLW wire
// protocol (the coaxial camera of thesis 2.2.4, 4.2). An image larger than the connection's
// maximum frame is refused by the server with kUnsupported naming both sizes.
#pragma once

#include <memory>

#include "rlw/interfaces/i_camera.hpp"
#include "rlw/remote/connection.hpp"

namespace rlw::remote {

class RemoteCamera final : public ICamera {
 public:
  explicit RemoteCamera(std::shared_ptr<Connection> connection) noexcept;

  Result<CameraInfo> info() override;
  Result<Image> capture() override;

 private:
  std::shared_ptr<Connection> connection_;
};

}  // namespace rlw::remote
