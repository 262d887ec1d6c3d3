// remote_camera.cpp — ICamera over the RLW wire protocol (rlw/remote/remote_camera.hpp).
#include "rlw/remote/remote_camera.hpp"

#include "remote_call.hpp"

namespace rlw::remote {

using namespace detail;

RemoteCamera::RemoteCamera(std::shared_ptr<Connection> connection) noexcept : connection_(std::move(connection)) {}

Result<CameraInfo> RemoteCamera::info() {
  wire::Request rq;
  rq.mutable_camera_info();
  const Result<wire::Reply> reply = call(*connection_, rq);
  if (!reply.ok()) return reply.error();
  CameraInfo info;
  read(reply->camera_info().info(), info);
  return info;
}

Result<Image> RemoteCamera::capture() {
  wire::Request rq;
  rq.mutable_camera_capture();
  const Result<wire::Reply> reply = call(*connection_, rq);
  if (!reply.ok()) return reply.error();
  Image image;
  if (const Status s = fromReply(*connection_, read(reply->camera_capture().image(), image, "image")); !s.ok()) {
    return s.error();
  }
  return image;
}

}  // namespace rlw::remote
