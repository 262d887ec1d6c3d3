// server_core.cpp — the sessions, roles, streams, time and shutdown of a server of the RLW wire
// protocol (server_core.hpp; docs/protocol.md). The calls themselves are in server_dispatch.cpp.
#include "server_core.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "finite_check.hpp"
#include "log_text.hpp"
#include "rlw/remote/protocol_version.hpp"
#include "rlw/remote/token.hpp"
#include "wire_convert.hpp"

namespace rlw::remote::detail {
namespace {

constexpr std::size_t kScratchEntries = 256;

std::string_view codeName(wire::ProtocolErrorCode code) {
  switch (code) {
    case wire::PROTOCOL_ERROR_MALFORMED_FRAME: return "malformed frame";
    case wire::PROTOCOL_ERROR_TRUNCATED_FRAME: return "truncated frame";
    case wire::PROTOCOL_ERROR_OVERSIZED_FRAME: return "oversized frame";
    case wire::PROTOCOL_ERROR_EMPTY_FRAME: return "empty frame";
    case wire::PROTOCOL_ERROR_OUT_OF_ORDER: return "out of order";
    case wire::PROTOCOL_ERROR_UNKNOWN_MESSAGE: return "unknown message";
    case wire::PROTOCOL_ERROR_HANDSHAKE_REQUIRED: return "handshake required";
    case wire::PROTOCOL_ERROR_NOT_AUTHENTICATED: return "not authenticated";
    case wire::PROTOCOL_ERROR_VERSION_MISMATCH: return "version mismatch";
    case wire::PROTOCOL_ERROR_TIMEOUT: return "timeout";
    case wire::PROTOCOL_ERROR_SERVER_FULL: return "server full";
    case wire::PROTOCOL_ERROR_SHUTDOWN: return "shutdown";
    default: break;
  }
  return "protocol error";
}

// The name of the call a request makes: "robot_status".
std::string callName(const wire::Request& request) {
  const google::protobuf::FieldDescriptor* field =
      wire::Request::descriptor()->FindFieldByNumber(static_cast<int>(request.call_case()));
  return field != nullptr ? field->name() : std::string("nothing");
}

double seconds(WallNs ns) { return static_cast<double>(ns) * 1e-9; }

}  // namespace

CoreConfig CoreConfig::from(const ServerOptions& options) {
  CoreConfig c;
  c.time_mode = options.time_mode;
  c.heartbeat_timeout_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(options.heartbeat_timeout).count();
  c.read_timeout_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(options.read_timeout).count();
  c.max_frame_bytes = options.max_frame_bytes;
  c.max_connections = options.max_connections;
  c.token = options.token;
  c.joint_sample_history = options.joint_sample_history;
  c.trigger_history = options.trigger_history;
  c.result_history = options.result_history;
  c.lockstep_slice_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(options.lockstep_slice).count();
  c.rest_limit_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(options.rest_limit).count();
  c.collect_triggers = !options.trigger_destination.empty();
  c.log = options.log;
  return c;
}

ServerCore::ServerCore(ServedCell& cell, CoreConfig config)
    : cell_(&cell),
      config_(std::move(config)),
      joints_(config_.joint_sample_history),
      triggers_(config_.trigger_history),
      results_(config_.result_history),
      joint_scratch_(kScratchEntries),
      trigger_scratch_(kScratchEntries),
      result_scratch_(kScratchEntries) {}

ServerCore::~ServerCore() = default;

std::size_t ServerCore::addListener(const Services& services, std::string name) {
  listeners_.push_back(Listener{services, std::move(name), 0});
  return listeners_.size() - 1;
}

void ServerCore::log(std::string_view line) const {
  if (config_.log) config_.log(line);
}

std::string ServerCore::who(const Connection& c) const {
  if (c.client_name.empty()) return fmt::format("connection {} (from {})", c.id, c.peer);
  return fmt::format("connection {} ('{}' from {})", c.id, c.client_name, c.peer);
}

std::string ServerCore::deviceName(const Listener& l) const {
  if (l.services.robot) return "robot";
  if (l.services.sensor) return "sensor";
  return "cell";
}

void ServerCore::markDirty(Connection& c) {
  if (std::find(dirty_.begin(), dirty_.end(), c.id) == dirty_.end()) dirty_.push_back(c.id);
}

std::vector<ConnectionId> ServerCore::takeDirty() {
  std::vector<ConnectionId> out;
  out.swap(dirty_);
  return out;
}

// ---- connections ------------------------------------------------------------------------------

ConnectionId ServerCore::open(std::size_t listener, std::string peer, WallNs now) {
  auto c = std::make_unique<Connection>();
  c->id = next_id_++;
  c->listener = std::min(listener, listeners_.empty() ? std::size_t{0} : listeners_.size() - 1);
  c->peer = std::move(peer);
  c->last_input_ns = now;
  c->joint_cursor = joints_.head();
  c->trigger_cursor = triggers_.head();
  c->result_cursor = results_.head();
  Connection& ref = *c;
  connections_.emplace(ref.id, std::move(c));
  ++stats_.connections_accepted;
  log(fmt::format("connection {} from {} on the {}", ref.id, ref.peer,
                  listeners_.empty() ? std::string("server") : listeners_[ref.listener].name));
  if (listeners_.empty()) {
    protocolError(ref, wire::PROTOCOL_ERROR_SHUTDOWN, "this server has no port open");
  } else if (shutdown_) {
    protocolError(ref, wire::PROTOCOL_ERROR_SHUTDOWN, "the server is stopping");
  } else if (connections_.size() > config_.max_connections) {
    protocolError(ref, wire::PROTOCOL_ERROR_SERVER_FULL,
                  fmt::format("the server serves at most {} connections", config_.max_connections));
  }
  return ref.id;
}

void ServerCore::receive(ConnectionId id, std::span<const std::uint8_t> bytes, WallNs now) {
  const auto it = connections_.find(id);
  if (it == connections_.end() || it->second->finished) return;
  Connection& c = *it->second;
  c.last_input_ns = now;
  c.decoder.append(bytes);
  stats_.input_bytes_peak = std::max<std::uint64_t>(stats_.input_bytes_peak, c.decoder.buffered());
  process(c, now);
}

void ServerCore::process(Connection& c, WallNs now) {
  bool consumed = false;
  while (!c.finished && !c.sleep && !c.writing && c.output.empty()) {
    wire::Request request;
    const FrameDecoder::Outcome outcome = c.decoder.next(request);
    if (outcome == FrameDecoder::Outcome::kNeedMore) break;
    if (outcome == FrameDecoder::Outcome::kOversized) {
      protocolError(c, wire::PROTOCOL_ERROR_OVERSIZED_FRAME,
                    fmt::format("a frame of {} bytes: at most {} bytes{}", c.decoder.problemSize(),
                                c.decoder.maxFrameBytes(), c.greeted ? "" : " before the handshake"));
      return;
    }
    if (outcome == FrameDecoder::Outcome::kEmpty) {
      protocolError(c, wire::PROTOCOL_ERROR_EMPTY_FRAME, "a frame of zero bytes carries no request");
      return;
    }
    if (outcome == FrameDecoder::Outcome::kMalformed) {
      protocolError(c, wire::PROTOCOL_ERROR_MALFORMED_FRAME,
                    c.decoder.problemSize() == 0
                        ? std::string("the size prefix of a frame is not a varint")
                        : fmt::format("a frame of {} bytes that is not a Request", c.decoder.problemSize()));
      return;
    }
    consumed = true;
    handle(c, request, now);
  }
  if (c.decoder.buffered() == 0) {
    c.partial_since_ns = 0;
  } else if (consumed || c.partial_since_ns == 0) {
    c.partial_since_ns = now;
  }
}

void ServerCore::handle(Connection& c, const wire::Request& request, WallNs now) {
  ++stats_.requests;
  ++c.requests;
  if (!c.greeted) {
    if (request.call_case() != wire::Request::kHello) {
      protocolError(c, wire::PROTOCOL_ERROR_HANDSHAKE_REQUIRED,
                    fmt::format("{} before Hello: the first request of a connection is Hello", callName(request)));
      return;
    }
    if (request.id() != 1) {
      protocolError(c, wire::PROTOCOL_ERROR_OUT_OF_ORDER,
                    fmt::format("Hello numbered {}: requests are numbered from 1", request.id()));
      return;
    }
    c.last_request_id = 1;
    handleHello(c, request);
    return;
  }
  if (request.id() != c.last_request_id + 1) {
    protocolError(c, wire::PROTOCOL_ERROR_OUT_OF_ORDER,
                  fmt::format("request number {} where {} was next", request.id(), c.last_request_id + 1));
    return;
  }
  c.last_request_id = request.id();
  if (request.call_case() == wire::Request::kHello) {
    protocolError(c, wire::PROTOCOL_ERROR_OUT_OF_ORDER, "a second Hello: the session has begun");
    return;
  }
  if (request.call_case() == wire::Request::CALL_NOT_SET) {
    const google::protobuf::UnknownFieldSet& unknown = request.GetReflection()->GetUnknownFields(request);
    protocolError(c, wire::PROTOCOL_ERROR_UNKNOWN_MESSAGE,
                  unknown.field_count() > 0
                      ? fmt::format("a request of a kind this server does not know (field {}); it speaks "
                                    "protocol {}",
                                    unknown.field(0).number(), kProtocolVersion.toString())
                      : std::string("a request without a call"));
    return;
  }
  (void)now;
  if (const Status finite = checkFinite(request); !finite.ok()) {
    sendError(c, request.id(), finite.error());
    return;
  }
  wire::Reply reply;
  reply.set_id(request.id());
  dispatch(c, request, reply);
  if (reply.result_case() != wire::Reply::RESULT_NOT_SET) send(c, reply);
}

void ServerCore::handleHello(Connection& c, const wire::Request& request) {
  const wire::HelloRequest& hello = request.hello();
  if (!config_.token.empty() && !tokensEqual(hello.token(), config_.token)) {
    protocolError(c, wire::PROTOCOL_ERROR_NOT_AUTHENTICATED,
                  hello.token().empty() ? "this server needs a token: give the one of its token file"
                                        : "wrong token");
    return;
  }
  if (hello.protocol_major() != kProtocolVersion.major) {
    protocolError(c, wire::PROTOCOL_ERROR_VERSION_MISMATCH,
                  fmt::format("the client speaks RLW protocol {}.{} and this server {}: major versions differ",
                              hello.protocol_major(), hello.protocol_minor(), kProtocolVersion.toString()));
    return;
  }
  c.greeted = true;
  c.client_name = escapedForLog(hello.client_name());
  c.decoder.setMaxFrameBytes(config_.max_frame_bytes);
  const Listener& l = listeners_[c.listener];
  wire::Reply reply;
  reply.set_id(request.id());
  wire::HelloReply& out = *reply.mutable_hello();
  out.set_protocol_major(kProtocolVersion.major);
  out.set_protocol_minor(kProtocolVersion.minor);
  out.set_server_name(cell_->name());
  out.set_connection_id(c.id);
  out.set_time_mode(config_.time_mode == TimeMode::kLockstep ? wire::TIME_MODE_LOCKSTEP : wire::TIME_MODE_REALTIME);
  wire::Services& s = *out.mutable_services();
  s.set_robot(l.services.robot && cell_->robot() != nullptr);
  s.set_laser(l.services.laser && cell_->laser() != nullptr);
  s.set_clock(l.services.clock && cell_->clock() != nullptr);
  s.set_camera(l.services.camera && cell_->camera() != nullptr);
  s.set_sensor(l.services.sensor && cell_->sensor() != nullptr);
  s.set_cell_control(l.services.cell_control && cell_->offersCellControl());
  out.set_heartbeat_timeout_ms(static_cast<std::uint64_t>(config_.heartbeat_timeout_ns / 1'000'000));
  out.set_max_frame_bytes(config_.max_frame_bytes);
  if (l.owner != 0 && connections_.count(l.owner) != 0) out.set_owner(who(*connections_.at(l.owner)));
  log(fmt::format("connection {}: hello from '{}', protocol {}.{}", c.id, c.client_name, hello.protocol_major(),
                  hello.protocol_minor()));
  send(c, reply);
}

void ServerCore::protocolError(Connection& c, wire::ProtocolErrorCode code, std::string_view message) {
  ++stats_.protocol_errors;
  log(fmt::format("connection {}: fault: {}: {}", c.id, codeName(code), message));
  wire::Reply reply;
  reply.set_id(0);
  wire::ProtocolError& e = *reply.mutable_protocol_error();
  e.set_code(code);
  e.set_message(std::string(message));
  e.set_server_protocol_major(kProtocolVersion.major);
  e.set_server_protocol_minor(kProtocolVersion.minor);
  appendFrame(reply, c.output);
  if (!listeners_.empty() && listeners_[c.listener].owner == c.id) {
    releaseOwnership(listeners_[c.listener], fmt::format("its owner, connection {}, had a fault", c.id));
  }
  finish(c, fmt::format("{}", codeName(code)));
}

void ServerCore::finish(Connection& c, std::string reason) {
  if (!c.finished) c.finish_reason = std::move(reason);
  c.finished = true;
  c.sleep.reset();
  markDirty(c);
}

void ServerCore::send(Connection& c, wire::Reply& reply) {
  const std::size_t size = reply.ByteSizeLong();
  if (size > config_.max_frame_bytes) {
    const std::uint64_t id = reply.id();
    reply.Clear();
    reply.set_id(id);
    write(Error::format(ErrorKind::kUnsupported, "the reply of {} bytes is larger than the maximum frame of {} bytes",
                        size, config_.max_frame_bytes),
          *reply.mutable_error());
  }
  appendFrame(reply, c.output);
  stats_.output_bytes_peak = std::max<std::uint64_t>(stats_.output_bytes_peak, c.output.size());
  markDirty(c);
}

void ServerCore::sendError(Connection& c, std::uint64_t id, const Error& error) {
  wire::Reply reply;
  reply.set_id(id);
  write(error, *reply.mutable_error());
  send(c, reply);
}

void ServerCore::peerEnded(ConnectionId id, WallNs now) {
  (void)now;
  const auto it = connections_.find(id);
  if (it == connections_.end() || it->second->finished) return;
  Connection& c = *it->second;
  if (c.decoder.buffered() > 0) {
    protocolError(c, wire::PROTOCOL_ERROR_TRUNCATED_FRAME,
                  fmt::format("the stream ended {} bytes into a frame", c.decoder.buffered()));
    return;
  }
  finish(c, "the client closed the connection");
}

void ServerCore::transportFault(ConnectionId id, std::string_view what, WallNs now) {
  (void)now;
  const auto it = connections_.find(id);
  if (it == connections_.end()) return;
  Connection& c = *it->second;
  ++stats_.protocol_errors;
  log(fmt::format("connection {}: fault: {}", c.id, what));
  if (listeners_[c.listener].owner == c.id) {
    releaseOwnership(listeners_[c.listener], fmt::format("its owner, connection {}, had a fault", c.id));
  }
  finish(c, std::string(what));
}

void ServerCore::close(ConnectionId id, std::string_view why, WallNs now) {
  (void)now;
  const auto it = connections_.find(id);
  if (it == connections_.end()) return;
  Connection& c = *it->second;
  if (!listeners_.empty() && listeners_[c.listener].owner == c.id) {
    releaseOwnership(listeners_[c.listener], fmt::format("its owner, connection {}, is gone", c.id));
  }
  const std::uint64_t joints = c.joints_dropped + joints_.lost(c.joint_cursor);
  const std::uint64_t triggers = c.triggers_dropped + triggers_.lost(c.trigger_cursor);
  const std::uint64_t results = c.results_dropped + results_.lost(c.result_cursor);
  stats_.stream_entries_dropped += joints + triggers + results;
  std::string dropped;
  if (joints + triggers + results > 0) {
    dropped = fmt::format("; it did not drain {} joint samples, {} trigger events, {} sensor results", joints,
                          triggers, results);
  }
  const std::string_view reason = !why.empty() ? why : !c.finish_reason.empty() ? std::string_view(c.finish_reason)
                                                                                   : std::string_view("closed");
  log(fmt::format("connection {} closed: {} ({} requests{})", c.id, reason, c.requests, dropped));
  connections_.erase(it);
}

bool ServerCore::takeOutput(ConnectionId id, std::string& out) {
  const auto it = connections_.find(id);
  if (it == connections_.end() || it->second->output.empty() || it->second->writing) return false;
  Connection& c = *it->second;
  out.append(c.output);
  c.output.clear();
  c.writing = true;
  return true;
}

void ServerCore::outputWritten(ConnectionId id, WallNs now) {
  const auto it = connections_.find(id);
  if (it == connections_.end()) return;
  Connection& c = *it->second;
  c.writing = false;
  c.last_input_ns = now;  // the silence that counts is the client's, from the last answer on
  process(c, now);
  markDirty(c);
}

bool ServerCore::wantsInput(ConnectionId id) const {
  const auto it = connections_.find(id);
  if (it == connections_.end()) return false;
  const Connection& c = *it->second;
  return !c.finished && !c.sleep && !c.writing && c.output.empty() &&
         c.decoder.buffered() <= c.decoder.maxFrameBytes() + 16;
}

bool ServerCore::finished(ConnectionId id) const {
  const auto it = connections_.find(id);
  return it == connections_.end() || it->second->finished;
}

// ---- roles --------------------------------------------------------------------------------------

void ServerCore::releaseOwnership(Listener& listener, std::string_view why) {
  listener.owner = 0;
  log(fmt::format("the {} has no owner: {}", deviceName(listener), why));
  if (shutdown_) return;
  if (listener.services.laser && cell_->laser() != nullptr) {
    const Status off = cell_->laser()->fire(false);
    log(off.ok() ? std::string("laser off") : fmt::format("laser off failed: {}", off.error().describe()));
  }
  if (listener.services.robot && !robotAtRest()) {
    log("the robot runs on to the end of its buffer and stops there");
    if (config_.time_mode == TimeMode::kLockstep && cell_->clock() != nullptr) {
      resting_ = Resting{static_cast<std::size_t>(&listener - listeners_.data()),
                         cell_->clock()->now() + config_.rest_limit_ns};
    }
  }
}

bool ServerCore::robotAtRest() {
  IRobot* r = cell_->robot();
  if (r == nullptr) return true;
  const Result<RobotStatus> s = r->status();
  return !s.ok() || !s->moving;
}

// ---- time ---------------------------------------------------------------------------------------

void ServerCore::pump() {
  bool robot_served = false, sensor_served = false;
  for (const Listener& l : listeners_) {
    robot_served = robot_served || l.services.robot;
    sensor_served = sensor_served || l.services.sensor;
  }
  if (IRobot* r = robot_served ? cell_->robot() : nullptr) {
    // Bounded: an implementation that always has more cannot hold the server in here.
    for (std::size_t round = 0; round <= config_.joint_sample_history / kScratchEntries; ++round) {
      const Result<std::size_t> n = r->drainJointSamples(joint_scratch_);
      if (!n.ok()) break;
      for (std::size_t i = 0; i < *n; ++i) joints_.push(joint_scratch_[i]);
      if (*n < joint_scratch_.size()) break;
    }
    for (std::size_t round = 0; round <= config_.trigger_history / kScratchEntries; ++round) {
      const Result<std::size_t> n = r->drainTriggerEvents(trigger_scratch_);
      if (!n.ok()) break;
      for (std::size_t i = 0; i < *n; ++i) {
        triggers_.push(trigger_scratch_[i]);
        if (config_.collect_triggers) new_triggers_.push_back(trigger_scratch_[i]);
      }
      if (*n < trigger_scratch_.size()) break;
    }
  }
  if (ISensor* s = sensor_served ? cell_->sensor() : nullptr) {
    for (std::size_t round = 0; round <= config_.result_history / kScratchEntries; ++round) {
      const Result<std::size_t> n = s->drainResults(result_scratch_);
      if (!n.ok()) break;
      for (std::size_t i = 0; i < *n; ++i) results_.push(result_scratch_[i]);
      if (*n < result_scratch_.size()) break;
    }
  }
}

std::vector<TriggerEvent> ServerCore::takeNewTriggers() {
  std::vector<TriggerEvent> out;
  out.swap(new_triggers_);
  return out;
}

void ServerCore::completeSleeps() {
  IClock* clk = cell_->clock();
  if (clk == nullptr) return;
  const Nanoseconds now_c = clk->now();
  for (auto& [id, c] : connections_) {
    if (!c->sleep || c->sleep->target_ns > now_c) continue;
    wire::Reply reply;
    reply.set_id(c->sleep->request_id);
    reply.mutable_clock_sleep_until()->set_t_ns(now_c);
    c->sleep.reset();
    send(*c, reply);
  }
}

void ServerCore::tick(WallNs now) {
  if (config_.time_mode == TimeMode::kRealtime) {
    pump();
    completeSleeps();
    if (shutdown_ && !shutdown_->done) {
      const bool overdue = now - shutdown_->started_ns > config_.rest_limit_ns;
      if (overdue) log("the robot did not come to rest in time");
      if (overdue || robotAtRest()) finishShutdown();
    }
  }
  checkTimeouts(now);
}

void ServerCore::checkTimeouts(WallNs now) {
  for (auto& [id, cp] : connections_) {
    Connection& c = *cp;
    if (c.finished || c.sleep || c.writing || !c.output.empty()) continue;
    if (c.decoder.buffered() > 0 && c.partial_since_ns != 0 && now - c.partial_since_ns > config_.read_timeout_ns) {
      protocolError(c, wire::PROTOCOL_ERROR_TRUNCATED_FRAME,
                    fmt::format("a frame begun {:.1f} s ago is still incomplete ({} bytes of it received)",
                                seconds(now - c.partial_since_ns), c.decoder.buffered()));
    } else if (now - c.last_input_ns > config_.heartbeat_timeout_ns) {
      protocolError(c, wire::PROTOCOL_ERROR_TIMEOUT,
                    fmt::format("silent for {:.1f} s: the heartbeat timeout is {:.1f} s",
                                seconds(now - c.last_input_ns), seconds(config_.heartbeat_timeout_ns)));
    }
  }
}

bool ServerCore::hasWork() const {
  if (config_.time_mode != TimeMode::kLockstep || cell_->clock() == nullptr) return false;
  if (shutdown_) return !shutdown_->done;
  if (resting_) return true;
  for (const Listener& l : listeners_) {
    if (!l.services.clock || l.owner == 0) continue;
    const auto it = connections_.find(l.owner);
    if (it != connections_.end() && it->second->sleep) return true;
  }
  return false;
}

void ServerCore::advance(WallNs now) {
  (void)now;
  if (!hasWork()) return;
  IClock& clk = *cell_->clock();
  const Nanoseconds now_c = clk.now();
  Nanoseconds target = now_c + config_.lockstep_slice_ns;
  Connection* driver = nullptr;
  if (shutdown_) {
    if (robotAtRest() || now_c >= shutdown_->deadline_ns) {
      if (now_c >= shutdown_->deadline_ns) log("the robot did not come to rest in time");
      finishShutdown();
      return;
    }
  } else if (resting_) {
    if (robotAtRest() || now_c >= resting_->deadline_ns) {
      log(robotAtRest() ? fmt::format("the robot is at rest (t = {:.3f} s)", nsToSeconds(now_c))
                        : std::string("the robot did not come to rest in time"));
      resting_.reset();
      completeSleeps();
      return;
    }
  } else {
    for (const Listener& l : listeners_) {
      if (!l.services.clock || l.owner == 0) continue;
      const auto it = connections_.find(l.owner);
      if (it != connections_.end() && it->second->sleep) driver = it->second.get();
    }
    if (driver == nullptr) return;
    target = std::min(target, driver->sleep->target_ns);
  }
  const Status slept = clk.sleepUntil(target);
  pump();
  if (!slept.ok() && driver != nullptr && driver->sleep) {
    const std::uint64_t request_id = driver->sleep->request_id;
    driver->sleep.reset();
    sendError(*driver, request_id, slept.error());
  }
  completeSleeps();
}

void ServerCore::beginShutdown(WallNs now) {
  if (shutdown_) return;
  shutdown_ = Shutdown{now, 0, false};
  log("stopping: bringing the robot to rest");
  for (auto& [id, c] : connections_) {
    if (!c->sleep) continue;
    const std::uint64_t request_id = c->sleep->request_id;
    c->sleep.reset();
    sendError(*c, request_id, Error(ErrorKind::kRefused, "the server is stopping"));
  }
  resting_.reset();
  if (ILaser* l = cell_->laser()) (void)l->fire(false);
  if (IRobot* r = cell_->robot()) (void)r->stop();
  if (IClock* c = cell_->clock()) shutdown_->deadline_ns = c->now() + config_.rest_limit_ns;
  if (config_.time_mode == TimeMode::kRealtime || cell_->clock() == nullptr) {
    if (robotAtRest()) finishShutdown();
  }
}

void ServerCore::finishShutdown() {
  if (!shutdown_ || shutdown_->done) return;
  if (IRobot* r = cell_->robot()) {
    const Status off = r->disablePower();
    IClock* clk = cell_->clock();
    log(fmt::format("the robot is at rest{}; power {}", clk ? fmt::format(" (t = {:.3f} s)", nsToSeconds(clk->now())) : "",
                    off.ok() ? "off" : "off failed: " + off.error().describe()));
  }
  shutdown_->done = true;
  for (auto& [id, c] : connections_) {
    if (!c->finished) protocolError(*c, wire::PROTOCOL_ERROR_SHUTDOWN, "the server is stopping");
  }
}

ServerStats ServerCore::stats() const {
  ServerStats s = stats_;
  s.connections_open = connections_.size();
  for (const auto& [id, c] : connections_) {
    s.stream_entries_dropped += c->joints_dropped + joints_.lost(c->joint_cursor) + c->triggers_dropped +
                                triggers_.lost(c->trigger_cursor) + c->results_dropped + results_.lost(c->result_cursor);
  }
  return s;
}

}  // namespace rlw::remote::detail
