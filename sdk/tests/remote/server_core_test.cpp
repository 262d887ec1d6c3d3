// server_core_test.cpp — the server's decisions, driven with bytes and a wall time of the test's
// choosing (no sockets, no waiting): the handshake, the token, the version, request numbers,
// unknown messages, bad frames, NaN and infinity in every number of every request, the roles, the
// owner lost, timeouts, a client that never drains (docs/protocol.md).
#include <cmath>
#include <functional>
#include <limits>

#include <google/protobuf/descriptor.h>
#include <gtest/gtest.h>

#include "remote_test_support.hpp"
#include "rlw/remote/token.hpp"
#include "wire_convert.hpp"

namespace rlw::remote::test {
namespace {

using detail::ServerCore;
using google::protobuf::FieldDescriptor;
using google::protobuf::Message;

constexpr detail::WallNs kSecond = 1'000'000'000;

// An emulated cell (lockstep) behind a ServerCore with a robot port (index 0) and a sensor port
// (index 1).
struct CoreCell {
  explicit CoreCell(detail::CoreConfig config = {}) {
    config.time_mode = TimeMode::kLockstep;
    config.log = [this](std::string_view line) { log.emplace_back(line); };
    cell = std::move(*EmulatedCell::create(EmulatedCellConfig::defaults()));
    served = std::make_unique<InterfaceCell>(
        "emulator", InterfaceCell::Parts{&cell->robot(), &cell->laser(), cell.get(), nullptr, &cell->sensor()});
    core = std::make_unique<ServerCore>(*served, config);
    core->addListener(Services::robotPort(), "robot port");
    core->addListener(Services::sensorPort(), "sensor port");
  }
  bool logged(std::string_view words) const {
    for (const std::string& l : log) {
      if (l.find(words) != std::string::npos) return true;
    }
    return false;
  }
  std::unique_ptr<EmulatedCell> cell;
  std::unique_ptr<InterfaceCell> served;
  std::unique_ptr<ServerCore> core;
  std::vector<std::string> log;
};

wire::ProtocolErrorCode protocolErrorOf(const std::vector<wire::Reply>& replies) {
  if (replies.size() != 1 || !replies[0].has_protocol_error()) return wire::PROTOCOL_ERROR_UNSPECIFIED;
  return replies[0].protocol_error().code();
}

ErrorKind errorOf(const wire::Reply& reply) {
  EXPECT_TRUE(reply.has_error()) << reply.ShortDebugString();
  return detail::fromWire(reply.error().kind());
}

wire::Request statusRequest() {
  return request([](wire::Request& r) { r.mutable_robot_status(); });
}

// ---- the handshake ----------------------------------------------------------------------------

TEST(ServerCore, TheFirstRequestMustBeHello) {
  CoreCell c;
  CoreClient client(*c.core);
  wire::Request status = statusRequest();
  status.set_id(1);
  const std::vector<wire::Reply> replies = client.sendBytes(frameOf(status));
  EXPECT_EQ(protocolErrorOf(replies), wire::PROTOCOL_ERROR_HANDSHAKE_REQUIRED);
  EXPECT_NE(replies[0].protocol_error().message().find("robot_status before Hello"), std::string::npos);
  EXPECT_TRUE(c.core->finished(client.id()));
  EXPECT_FALSE(c.core->wantsInput(client.id()));
  EXPECT_TRUE(c.logged("fault: handshake required"));
}

TEST(ServerCore, HelloIsAnsweredWithWhatThePortOffers) {
  CoreCell c;
  CoreClient robot_port(*c.core, 0);
  const wire::Reply hello = robot_port.hello();
  ASSERT_TRUE(hello.has_hello()) << hello.ShortDebugString();
  EXPECT_EQ(hello.id(), 1U);
  EXPECT_EQ(hello.hello().protocol_major(), kProtocolVersion.major);
  EXPECT_EQ(hello.hello().server_name(), "emulator");
  EXPECT_EQ(hello.hello().time_mode(), wire::TIME_MODE_LOCKSTEP);
  EXPECT_TRUE(hello.hello().services().robot());
  EXPECT_FALSE(hello.hello().services().sensor());
  EXPECT_FALSE(hello.hello().services().cell_control());  // an InterfaceCell has no test-cell controls
  CoreClient sensor_port(*c.core, 1);
  const wire::Reply h2 = sensor_port.hello();
  EXPECT_TRUE(h2.hello().services().sensor());
  EXPECT_FALSE(h2.hello().services().robot());
  // The robot is not on the sensor's port.
  EXPECT_EQ(errorOf(sensor_port.call(statusRequest())), ErrorKind::kUnsupported);
}

TEST(ServerCore, AnotherMajorVersionIsRefusedNamingBoth) {
  CoreCell c;
  CoreClient client(*c.core);
  wire::Request hello = helloRequest("", kProtocolVersion.major + 1);
  hello.set_id(1);
  const std::vector<wire::Reply> replies = client.sendBytes(frameOf(hello));
  ASSERT_EQ(protocolErrorOf(replies), wire::PROTOCOL_ERROR_VERSION_MISMATCH);
  const std::string& m = replies[0].protocol_error().message();
  EXPECT_NE(m.find(ProtocolVersion{kProtocolVersion.major + 1, kProtocolVersion.minor}.toString()), std::string::npos) << m;
  EXPECT_NE(m.find(kProtocolVersion.toString()), std::string::npos) << m;
  EXPECT_EQ(replies[0].protocol_error().server_protocol_major(), kProtocolVersion.major);
}

TEST(ServerCore, ASecondHelloAndAWrongRequestNumberAreOutOfOrder) {
  CoreCell c;
  CoreClient twice(*c.core);
  ASSERT_TRUE(twice.hello().has_hello());
  wire::Request again = helloRequest();
  again.set_id(2);
  EXPECT_EQ(protocolErrorOf(twice.sendBytes(frameOf(again))), wire::PROTOCOL_ERROR_OUT_OF_ORDER);

  CoreClient skipping(*c.core);
  ASSERT_TRUE(skipping.hello().has_hello());
  wire::Request status = statusRequest();
  status.set_id(5);
  const std::vector<wire::Reply> replies = skipping.sendBytes(frameOf(status));
  ASSERT_EQ(protocolErrorOf(replies), wire::PROTOCOL_ERROR_OUT_OF_ORDER);
  EXPECT_NE(replies[0].protocol_error().message().find("request number 5 where 2 was next"), std::string::npos);
}

TEST(ServerCore, AnUnknownMessageIsAProtocolError) {
  CoreCell c;
  CoreClient client(*c.core);
  ASSERT_TRUE(client.hello().has_hello());
  // A request with only a field this server does not know (as from a newer minor version): the
  // id (field 1, varint 2) and field 999 (length-delimited, empty).
  std::string body;
  body += '\x08';
  body += '\x02';
  body += "\xba\x3e";  // field 999, wire type 2: (999 << 3) | 2 = 7994 = 0xba 0x3e
  body += '\x00';
  std::string frame;
  frame += static_cast<char>(body.size());
  frame += body;
  const std::vector<wire::Reply> replies = client.sendBytes(frame);
  ASSERT_EQ(protocolErrorOf(replies), wire::PROTOCOL_ERROR_UNKNOWN_MESSAGE);
  EXPECT_NE(replies[0].protocol_error().message().find("field 999"), std::string::npos)
      << replies[0].protocol_error().message();
}

// ---- frames -----------------------------------------------------------------------------------

TEST(ServerCore, AZeroLengthFrameIsAProtocolError) {
  CoreCell c;
  CoreClient client(*c.core);
  ASSERT_TRUE(client.hello().has_hello());
  EXPECT_EQ(protocolErrorOf(client.sendBytes(std::string(1, '\0'))), wire::PROTOCOL_ERROR_EMPTY_FRAME);
}

TEST(ServerCore, AFrameOverTheMaximumIsRefusedBeforeItArrives) {
  detail::CoreConfig config;
  config.max_frame_bytes = 1 << 20;
  CoreCell c(config);
  CoreClient client(*c.core);
  ASSERT_TRUE(client.hello().has_hello());
  // Only the size prefix of a 2 MiB frame: refused at once, nothing buffered for it.
  std::string prefix = "\x80\x80\x80\x01";  // 2^21
  const std::vector<wire::Reply> replies = client.sendBytes(prefix);
  ASSERT_EQ(protocolErrorOf(replies), wire::PROTOCOL_ERROR_OVERSIZED_FRAME);
  EXPECT_NE(replies[0].protocol_error().message().find("2097152 bytes: at most 1048576"), std::string::npos)
      << replies[0].protocol_error().message();
  // Before the handshake the limit is the small one of a Hello.
  CoreClient early(*c.core);
  EXPECT_EQ(protocolErrorOf(early.sendBytes("\x80\x40")), wire::PROTOCOL_ERROR_OVERSIZED_FRAME);  // 8192 bytes
}

TEST(ServerCore, BytesThatAreNotARequestAreMalformed) {
  CoreCell c;
  CoreClient client(*c.core);
  ASSERT_TRUE(client.hello().has_hello());
  // Five bytes of a field with wire type 7, which does not exist.
  EXPECT_EQ(protocolErrorOf(client.sendBytes(std::string("\x05\x0f\xff\xff\xff\xff", 6))),
            wire::PROTOCOL_ERROR_MALFORMED_FRAME);
  CoreClient garbage(*c.core);
  EXPECT_EQ(protocolErrorOf(garbage.sendBytes(std::string(10, '\xff'))), wire::PROTOCOL_ERROR_MALFORMED_FRAME);
}

TEST(ServerCore, ATruncatedFrameIsAProtocolErrorWhenTheStreamEndsOrStalls) {
  detail::CoreConfig config;
  config.read_timeout_ns = 2 * kSecond;
  CoreCell c(config);
  const std::string whole = frameOf([] {
    wire::Request r = statusRequest();
    r.set_id(2);
    return r;
  }());
  CoreClient ended(*c.core);
  ASSERT_TRUE(ended.hello().has_hello());
  EXPECT_TRUE(ended.sendBytes(whole.substr(0, 1)).empty());  // waits for the rest
  c.core->peerEnded(ended.id(), 0);
  EXPECT_EQ(protocolErrorOf(ended.collect()), wire::PROTOCOL_ERROR_TRUNCATED_FRAME);

  CoreClient stalled(*c.core);
  ASSERT_TRUE(stalled.hello().has_hello());
  wire::Request laser = request([](wire::Request& r) { r.mutable_robot_here_tool()->mutable_tool()->set_name("laser"); });
  laser.set_id(2);
  const std::string frame = frameOf(laser);
  EXPECT_TRUE(stalled.sendBytes(frame.substr(0, frame.size() - 1), kSecond).empty());
  c.core->tick(2 * kSecond);  // 1 s later: still within the read timeout
  EXPECT_FALSE(c.core->finished(stalled.id()));
  c.core->tick(3 * kSecond + 1);
  EXPECT_EQ(protocolErrorOf(stalled.collect()), wire::PROTOCOL_ERROR_TRUNCATED_FRAME);
  // The other connections go on.
  CoreClient other(*c.core);
  ASSERT_TRUE(other.hello().has_hello());
  EXPECT_TRUE(other.call(statusRequest()).has_robot_status());
}

TEST(ServerCore, AFrameInPiecesOfOneByteIsStillOneRequest) {
  CoreCell c;
  CoreClient client(*c.core);
  wire::Request hello = helloRequest();
  hello.set_id(1);
  const std::string bytes = frameOf(hello);
  std::vector<wire::Reply> replies;
  for (const char b : bytes) {
    for (wire::Reply& r : client.sendBytes(std::string(1, b))) replies.push_back(r);
  }
  ASSERT_EQ(replies.size(), 1U);
  EXPECT_TRUE(replies[0].has_hello());
}

// ---- the token --------------------------------------------------------------------------------

TEST(ServerCore, WithATokenAClientWithoutItIsRefusedBeforeAnythingElseIsRead) {
  detail::CoreConfig config;
  config.token = "0123456789abcdef-secret";
  CoreCell c(config);
  // A Hello without the token and a power request behind it, in one piece: the Hello is refused,
  // the power request never read.
  wire::Request hello = helloRequest();
  hello.set_id(1);
  wire::Request power = request([](wire::Request& r) { r.mutable_robot_enable_power(); });
  power.set_id(2);
  CoreClient none(*c.core);
  const std::vector<wire::Reply> replies = none.sendBytes(frameOf(hello) + frameOf(power));
  ASSERT_EQ(protocolErrorOf(replies), wire::PROTOCOL_ERROR_NOT_AUTHENTICATED);
  EXPECT_NE(replies[0].protocol_error().message().find("needs a token"), std::string::npos);
  CoreClient wrong(*c.core);
  const wire::Reply refused = wrong.hello("0123456789abcdef-secreT");
  ASSERT_TRUE(refused.has_protocol_error());
  EXPECT_EQ(refused.protocol_error().message(), "wrong token");
  CoreClient right(*c.core);
  ASSERT_TRUE(right.hello("0123456789abcdef-secret").has_hello());
  EXPECT_TRUE(right.call(statusRequest()).has_robot_status());
  EXPECT_FALSE(c.cell->robot().status()->powered);  // the unauthenticated request did nothing
}

TEST(ServerCore, TokensAreComparedByteForByte) {
  EXPECT_TRUE(tokensEqual("abcdefghijklmnop", "abcdefghijklmnop"));
  EXPECT_FALSE(tokensEqual("abcdefghijklmnoq", "abcdefghijklmnop"));
  EXPECT_FALSE(tokensEqual("abcdefghijklmno", "abcdefghijklmnop"));
  EXPECT_FALSE(tokensEqual("abcdefghijklmnopq", "abcdefghijklmnop"));
  EXPECT_FALSE(tokensEqual("", "abcdefghijklmnop"));
  EXPECT_FALSE(tokensEqual(std::string("abcdefghijklmnop\0", 17), "abcdefghijklmnop"));
}

// ---- NaN and infinity ---------------------------------------------------------------------------

// Every path to a double field below `type`: scalars, the first element of repeated ones, and
// through sub-messages (repeated ones at index 0).
struct DoublePath {
  std::vector<const FieldDescriptor*> fields;
  std::string name;
};

void collectDoublePaths(const google::protobuf::Descriptor& type, DoublePath prefix, std::vector<DoublePath>& out) {
  for (int i = 0; i < type.field_count(); ++i) {
    const FieldDescriptor* f = type.field(i);
    DoublePath p = prefix;
    p.fields.push_back(f);
    p.name += (p.name.empty() ? "" : ".") + f->name() + (f->is_repeated() ? "[0]" : "");
    if (f->cpp_type() == FieldDescriptor::CPPTYPE_DOUBLE) out.push_back(p);
    if (f->cpp_type() == FieldDescriptor::CPPTYPE_MESSAGE) collectDoublePaths(*f->message_type(), p, out);
  }
}

// Sets the double at `path` (creating what lies on the way; a repeated field's first element).
void setDouble(Message& root, const DoublePath& path, double value) {
  Message* m = &root;
  for (std::size_t i = 0; i + 1 < path.fields.size(); ++i) {
    const FieldDescriptor* f = path.fields[i];
    const google::protobuf::Reflection& r = *m->GetReflection();
    if (f->is_repeated()) {
      if (r.FieldSize(*m, f) == 0) r.AddMessage(m, f);
      m = r.MutableRepeatedMessage(m, f, 0);
    } else {
      m = r.MutableMessage(m, f);
    }
  }
  const FieldDescriptor* last = path.fields.back();
  const google::protobuf::Reflection& r = *m->GetReflection();
  if (last->is_repeated()) {
    if (r.FieldSize(*m, last) == 0) r.AddDouble(m, last, 0.0);
    r.SetRepeatedDouble(m, last, 0, value);
  } else {
    r.SetDouble(m, last, value);
  }
}

// A valid request for every call that carries numbers, built from the robot's current state.
std::vector<wire::Request> numericRequests(EmulatedCell& cell) {
  namespace d = detail;
  const JointVector q = *cell.robot().here();
  const Tool tool{"laser", referenceLaserTool()};
  const Frame frame{"base", Pose()};
  const Pose here = *cell.robot().here(tool, frame);
  std::vector<PathPoint> points = {PathPoint{here * Pose::translation(10, 0, 0), {}, {}},
                                   PathPoint{here * Pose::translation(20, 0, 0), {}, {true, 100.0, false, false}}};
  std::vector<wire::Request> out;
  out.push_back(request([&](wire::Request& r) {
    d::write(tool, *r.mutable_robot_here_tool()->mutable_tool());
    d::write(frame, *r.mutable_robot_here_tool()->mutable_frame());
  }));
  out.push_back(request([&](wire::Request& r) {
    d::write(q, *r.mutable_robot_move_joints()->mutable_target_rad());
    d::write(JointMotion{}, *r.mutable_robot_move_joints()->mutable_motion());
  }));
  out.push_back(request([&](wire::Request& r) {
    auto& m = *r.mutable_robot_move_tool_joints();
    d::write(here, *m.mutable_t_f_t());
    d::write(tool, *m.mutable_tool());
    d::write(frame, *m.mutable_frame());
    d::write(JointMotion{}, *m.mutable_motion());
  }));
  out.push_back(request([&](wire::Request& r) {
    auto& m = *r.mutable_robot_move_linear();
    d::write(points[0].T_F_T, *m.mutable_t_f_t());
    d::write(tool, *m.mutable_tool());
    d::write(frame, *m.mutable_frame());
    d::write(MotionDescriptor{}, *m.mutable_motion());
  }));
  out.push_back(request([&](wire::Request& r) {
    auto& m = *r.mutable_robot_start_trajectory();
    d::write(tool, *m.mutable_tool());
    d::write(frame, *m.mutable_frame());
    for (const PathPoint& p : points) d::write(p, *m.add_points());
  }));
  out.push_back(request([&](wire::Request& r) {
    for (const PathPoint& p : points) d::write(p, *r.mutable_robot_append_trajectory()->add_points());
  }));
  out.push_back(request([&](wire::Request& r) {
    auto& m = *r.mutable_robot_oscillate();
    d::write(tool, *m.mutable_tool());
    d::write(frame, *m.mutable_frame());
    d::write(OscillationMove{}, *m.mutable_move());
  }));
  out.push_back(request([&](wire::Request& r) {
    d::write(TriggerSchedule{true, 200.0, 0}, *r.mutable_robot_set_trigger_schedule()->mutable_schedule());
  }));
  out.push_back(request([](wire::Request& r) { r.mutable_laser_set_power()->set_watts(1000.0); }));
  out.push_back(request([](wire::Request& r) {
    r.mutable_cell_reset()->set_has_delay_ms(true);
    r.mutable_cell_reset()->set_delay_ms(5.0);
    r.mutable_cell_reset()->set_loss_fraction(0.1);
  }));
  out.push_back(request([](wire::Request& r) {
    r.mutable_cell_reset_tracking()->set_reorder_fraction(0.03);
    r.mutable_cell_reset_tracking()->set_loss_fraction(0.02);
  }));
  out.push_back(request([](wire::Request& r) {
    wire::CellFollowWorldRequest& m = *r.mutable_cell_follow_world();
    m.set_time_scale(1.0);
    wire::WorldCycle& c = *m.add_cycles();
    c.set_t1_ns(4'000'000);
    for (int j = 0; j < 6; ++j) {
      c.add_q0_rad(0.1);
      c.add_qd0_rad_s(0.0);
      c.add_q1_rad(0.1);
      c.add_qd1_rad_s(0.0);
    }
  }));
  return out;
}

// What a refused request must leave as it was.
struct Observed {
  RobotStatus robot;
  LaserStatus laser;
  JointVector q;
  bool operator==(const Observed& o) const {
    return robot.time_ns == o.robot.time_ns && robot.powered == o.robot.powered && robot.moving == o.robot.moving &&
           robot.buffer_room == o.robot.buffer_room && robot.last_stop == o.robot.last_stop &&
           laser.power_setpoint_w == o.laser.power_setpoint_w && laser.firing == o.laser.firing && q == o.q;
  }
};

Observed observe(EmulatedCell& cell) {
  return {*cell.robot().status(), *cell.laser().status(), *cell.robot().here()};
}

TEST(ServerCore, NaNOrInfinityInAnyNumberOfAnyRequestIsRefusedAndChangesNothing) {
  CoreCell c;
  CoreClient owner(*c.core);
  ASSERT_TRUE(owner.hello().has_hello());
  ASSERT_TRUE(owner.call(request([](wire::Request& r) { r.mutable_acquire_ownership(); })).has_acquire_ownership());
  ASSERT_TRUE(owner.call(request([](wire::Request& r) { r.mutable_robot_enable_power(); })).has_robot_enable_power());
  const std::vector<wire::Request> templates = numericRequests(*c.cell);
  // Every call with a double in the schema has a template here.
  std::size_t calls_with_numbers = 0;
  const google::protobuf::OneofDescriptor& calls = *wire::Request::descriptor()->FindOneofByName("call");
  for (int i = 0; i < calls.field_count(); ++i) {
    std::vector<DoublePath> paths;
    collectDoublePaths(*calls.field(i)->message_type(), {}, paths);
    if (!paths.empty()) ++calls_with_numbers;
  }
  EXPECT_EQ(calls_with_numbers, templates.size());
  std::size_t checked = 0;
  for (const wire::Request& t : templates) {
    const FieldDescriptor* call = wire::Request::descriptor()->FindFieldByNumber(static_cast<int>(t.call_case()));
    std::vector<DoublePath> paths;
    collectDoublePaths(*wire::Request::descriptor(), {}, paths);
    for (const DoublePath& p : paths) {
      if (p.fields.front() != call) continue;
      for (const double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                               -std::numeric_limits<double>::infinity()}) {
        const Observed before = observe(*c.cell);
        wire::Request r = t;
        setDouble(r, p, bad);
        const wire::Reply reply = owner.call(r);
        ASSERT_TRUE(reply.has_error()) << p.name;
        EXPECT_EQ(detail::fromWire(reply.error().kind()), ErrorKind::kInvalidArgument) << p.name;
        EXPECT_NE(reply.error().message().find(p.name), std::string::npos) << reply.error().message() << " / " << p.name;
        EXPECT_NE(reply.error().message().find("every number must be finite"), std::string::npos);
        EXPECT_TRUE(observe(*c.cell) == before) << p.name;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 3U * 60U);  // every double of every call, three bad values each
}

// ---- roles ------------------------------------------------------------------------------------

TEST(ServerCore, AnObserversMotionIsRefusedNamingTheOwner) {
  CoreCell c;
  CoreClient owner(*c.core);
  ASSERT_TRUE(owner.hello().has_hello());
  ASSERT_TRUE(owner.call(request([](wire::Request& r) { r.mutable_acquire_ownership(); })).has_acquire_ownership());
  CoreClient observer(*c.core);
  ASSERT_TRUE(observer.hello().has_hello());
  const wire::Reply taken = observer.call(request([](wire::Request& r) { r.mutable_acquire_ownership(); }));
  ASSERT_EQ(errorOf(taken), ErrorKind::kRefused);
  EXPECT_NE(taken.error().message().find("owned by connection 1 ('test' from test:1)"), std::string::npos)
      << taken.error().message();
  for (const wire::Request& r : std::vector<wire::Request>{
           request([](wire::Request& x) { x.mutable_robot_enable_power(); }),
           request([](wire::Request& x) { x.mutable_robot_stop(); }),
           request([](wire::Request& x) { x.mutable_laser_fire()->set_on(true); }),
           request([](wire::Request& x) { x.mutable_robot_set_trigger_schedule()->mutable_schedule()->set_rate_hz(10); }),
       }) {
    const wire::Reply refused = observer.call(r);
    ASSERT_EQ(errorOf(refused), ErrorKind::kRefused) << r.ShortDebugString();
    EXPECT_NE(refused.error().message().find("owned by connection 1"), std::string::npos) << refused.error().message();
  }
  EXPECT_FALSE(c.cell->robot().status()->powered);
  EXPECT_TRUE(observer.call(statusRequest()).has_robot_status());  // status is for everyone
}

TEST(ServerCore, OwnershipGoesToTheFirstWhoAsksAndIsFreeOnceReleased) {
  CoreCell c;
  CoreClient a(*c.core), b(*c.core);
  ASSERT_TRUE(a.hello().has_hello());
  ASSERT_TRUE(b.hello().has_hello());
  const auto acquire = [](CoreClient& x) {
    return x.call(request([](wire::Request& r) { r.mutable_acquire_ownership(); }));
  };
  EXPECT_TRUE(acquire(a).has_acquire_ownership());
  EXPECT_TRUE(acquire(a).has_acquire_ownership());  // owning it already is not an error
  EXPECT_EQ(errorOf(acquire(b)), ErrorKind::kRefused);
  EXPECT_EQ(errorOf(b.call(request([](wire::Request& r) { r.mutable_release_ownership(); }))), ErrorKind::kRefused);
  EXPECT_TRUE(a.call(request([](wire::Request& r) { r.mutable_release_ownership(); })).has_release_ownership());
  EXPECT_TRUE(acquire(b).has_acquire_ownership());
  // The sensor's port has an owner of its own.
  CoreClient s(*c.core, 1);
  ASSERT_TRUE(s.hello().has_hello());
  EXPECT_EQ(errorOf(s.call(request([](wire::Request& r) { r.mutable_sensor_start(); }))), ErrorKind::kRefused);
  EXPECT_TRUE(acquire(s).has_acquire_ownership());
  EXPECT_TRUE(s.call(request([](wire::Request& r) { r.mutable_sensor_start(); })).has_sensor_start());
}

// ---- faults -----------------------------------------------------------------------------------

// The owner goes silent in the middle of a trajectory with the laser on: past the heartbeat
// timeout its connection is closed, the laser goes off at once, and the server (in lockstep)
// lets the robot run to the end of its buffer, where it stops smoothly. Then another connection
// may take the robot.
TEST(ServerCore, ASilentOwnerLosesTheRobotWhichRunsToTheEndOfItsBufferWithTheLaserOff) {
  detail::CoreConfig config;
  config.heartbeat_timeout_ns = 2 * kSecond;
  CoreCell c(config);
  CoreClient owner(*c.core);
  ASSERT_TRUE(owner.hello().has_hello());
  ASSERT_TRUE(owner.call(request([](wire::Request& r) { r.mutable_acquire_ownership(); })).has_acquire_ownership());
  ASSERT_TRUE(owner.call(request([](wire::Request& r) { r.mutable_robot_enable_power(); })).has_robot_enable_power());
  ASSERT_TRUE(owner.call(request([](wire::Request& r) { r.mutable_laser_select_station()->set_station(1); })).has_laser_select_station());
  ASSERT_TRUE(owner.call(request([](wire::Request& r) { r.mutable_laser_fire()->set_on(true); })).has_laser_fire());
  const Tool tool{"laser", referenceLaserTool()};
  const Pose start = *c.cell->robot().here(tool, Frame{});
  const Pose last = start * Pose::translation(60, 0, 0);
  ASSERT_TRUE(owner
                  .call(request([&](wire::Request& r) {
                    auto& m = *r.mutable_robot_start_trajectory();
                    detail::write(tool, *m.mutable_tool());
                    detail::write(Frame{}, *m.mutable_frame());
                    detail::write(PathPoint{start * Pose::translation(30, 0, 0), {}, {}}, *m.add_points());
                    detail::write(PathPoint{last, {}, {}}, *m.add_points());
                  }))
                  .has_robot_start_trajectory());
  ASSERT_TRUE(owner.call(request([](wire::Request& r) { r.mutable_clock_sleep_until()->set_t_ns(200'000'000); })).has_clock_sleep_until());
  ASSERT_TRUE(c.cell->robot().status()->moving);
  owner.run_work = false;
  c.core->tick(1 * kSecond);
  EXPECT_FALSE(c.core->finished(owner.id()));
  c.core->tick(3 * kSecond);  // silent for more than 2 s
  EXPECT_EQ(protocolErrorOf(owner.collect(3 * kSecond)), wire::PROTOCOL_ERROR_TIMEOUT);
  EXPECT_FALSE(c.cell->laser().status()->firing);  // at once
  EXPECT_TRUE(c.logged("the robot runs on to the end of its buffer"));
  // A new client cannot take the robot while it comes to rest; the server runs the cell on.
  CoreClient next(*c.core);
  next.run_work = false;  // look before the server has run the cell on
  ASSERT_TRUE(next.hello().has_hello());
  EXPECT_EQ(errorOf(next.call(request([](wire::Request& r) { r.mutable_acquire_ownership(); }))), ErrorKind::kRefused);
  while (c.core->hasWork()) c.core->advance(3 * kSecond);
  const RobotStatus rest = *c.cell->robot().status();
  EXPECT_FALSE(rest.moving);
  EXPECT_EQ(rest.last_stop, StopReason::kCompleted);
  EXPECT_LT(c.cell->robot().here(tool, Frame{})->distanceTo(last), 0.01);  // on the last location
  EXPECT_FALSE(c.cell->laser().status()->firing);
  EXPECT_TRUE(c.logged("the robot is at rest"));
  EXPECT_TRUE(next.call(request([](wire::Request& r) { r.mutable_acquire_ownership(); })).has_acquire_ownership());
}

TEST(ServerCore, AClientThatNeverDrainsLosesItsOldestSamplesCountedAndHoldsNothingUp) {
  detail::CoreConfig config;
  config.joint_sample_history = 100;
  CoreCell c(config);
  CoreClient owner(*c.core);
  CoreClient idle(*c.core);
  ASSERT_TRUE(owner.hello().has_hello());
  ASSERT_TRUE(idle.hello().has_hello());
  ASSERT_TRUE(owner.call(request([](wire::Request& r) { r.mutable_acquire_ownership(); })).has_acquire_ownership());
  std::size_t owner_samples = 0;
  for (int second = 1; second <= 4; ++second) {  // 4 s, 1000 cycles, drained every 100 ms
    for (int tenth = 1; tenth <= 10; ++tenth) {
      const Nanoseconds t = (second - 1) * 1'000'000'000LL + tenth * 100'000'000LL;
      ASSERT_TRUE(owner.call(request([&](wire::Request& r) { r.mutable_clock_sleep_until()->set_t_ns(t); })).has_clock_sleep_until());
      const wire::Reply drained = owner.call(request([](wire::Request& r) { r.mutable_robot_drain_joint_samples()->set_max_samples(1000); }));
      owner_samples += static_cast<std::size_t>(drained.robot_drain_joint_samples().samples_size());
    }
    (void)idle.call(request([](wire::Request& r) { r.mutable_heartbeat(); }));
  }
  EXPECT_EQ(owner_samples, 1001U);  // samples 0 … 1000, none lost
  const wire::Reply owner_status = owner.call(statusRequest());
  EXPECT_EQ(owner_status.robot_status().status().samples_dropped(), 0U);
  const wire::Reply idle_status = idle.call(statusRequest());
  EXPECT_EQ(idle_status.robot_status().status().samples_dropped(), 901U);  // only the last 100 are kept
  const wire::Reply late = idle.call(request([](wire::Request& r) { r.mutable_robot_drain_joint_samples()->set_max_samples(1000); }));
  ASSERT_EQ(late.robot_drain_joint_samples().samples_size(), 100);
  EXPECT_EQ(late.robot_drain_joint_samples().samples(0).cycle(), 901U);
  EXPECT_EQ(idle.call(statusRequest()).robot_status().status().samples_dropped(), 901U);
  EXPECT_EQ(c.core->stats().stream_entries_dropped, 901U);
}

TEST(ServerCore, AnOwnersSleepAdvancesTheCellAnObserversWaitsForIt) {
  CoreCell c;
  CoreClient owner(*c.core), observer(*c.core);
  ASSERT_TRUE(owner.hello().has_hello());
  ASSERT_TRUE(observer.hello().has_hello());
  ASSERT_TRUE(owner.call(request([](wire::Request& r) { r.mutable_acquire_ownership(); })).has_acquire_ownership());
  wire::Request wait = request([](wire::Request& r) { r.mutable_clock_sleep_until()->set_t_ns(500'000'000); });
  wait.set_id(2);
  EXPECT_TRUE(observer.sendBytes(frameOf(wait)).empty());  // nobody drives the clock yet
  EXPECT_EQ(c.cell->now(), 0);
  const wire::Reply slept = owner.call(request([](wire::Request& r) { r.mutable_clock_sleep_until()->set_t_ns(1'000'000'000); }));
  ASSERT_TRUE(slept.has_clock_sleep_until());
  EXPECT_EQ(slept.clock_sleep_until().t_ns(), 1'000'000'000);
  EXPECT_EQ(c.cell->now(), 1'000'000'000);
  const std::vector<wire::Reply> woken = observer.collect();
  ASSERT_EQ(woken.size(), 1U);
  EXPECT_EQ(woken[0].id(), 2U);
  EXPECT_GE(woken[0].clock_sleep_until().t_ns(), 500'000'000);
  // More than an hour ahead is a unit mistake.
  EXPECT_EQ(errorOf(owner.call(request([](wire::Request& r) {
              r.mutable_clock_sleep_until()->set_t_ns(std::numeric_limits<std::int64_t>::max());
            }))),
            ErrorKind::kInvalidArgument);
  EXPECT_TRUE(owner.call(request([](wire::Request& r) {
                     r.mutable_clock_sleep_until()->set_t_ns(std::numeric_limits<std::int64_t>::min());
                   }))
                  .has_clock_sleep_until());  // the past: at once
}

TEST(ServerCore, BeyondTheConnectionLimitAConnectionIsRefused) {
  detail::CoreConfig config;
  config.max_connections = 2;
  CoreCell c(config);
  CoreClient a(*c.core), b(*c.core);
  CoreClient third(*c.core);
  EXPECT_EQ(protocolErrorOf(third.collect()), wire::PROTOCOL_ERROR_SERVER_FULL);
  EXPECT_TRUE(a.hello().has_hello());
}

TEST(ServerCore, AShutdownBringsTheRobotToRestAndSwitchesItsPowerOff) {
  CoreCell c;
  CoreClient owner(*c.core);
  ASSERT_TRUE(owner.hello().has_hello());
  ASSERT_TRUE(owner.call(request([](wire::Request& r) { r.mutable_acquire_ownership(); })).has_acquire_ownership());
  ASSERT_TRUE(owner.call(request([](wire::Request& r) { r.mutable_robot_enable_power(); })).has_robot_enable_power());
  JointVector target = *c.cell->robot().here();
  target[0] += 0.5;
  ASSERT_TRUE(owner.call(request([&](wire::Request& r) {
                     detail::write(target, *r.mutable_robot_move_joints()->mutable_target_rad());
                     detail::write(JointMotion{}, *r.mutable_robot_move_joints()->mutable_motion());
                   }))
                  .has_robot_move_joints());
  ASSERT_TRUE(owner.call(request([](wire::Request& r) { r.mutable_clock_sleep_until()->set_t_ns(300'000'000); })).has_clock_sleep_until());
  ASSERT_TRUE(c.cell->robot().status()->moving);
  c.core->beginShutdown(0);
  EXPECT_FALSE(c.core->shutdownDone());
  while (c.core->hasWork()) c.core->advance(0);
  EXPECT_TRUE(c.core->shutdownDone());
  const RobotStatus s = *c.cell->robot().status();
  EXPECT_FALSE(s.moving);
  EXPECT_EQ(s.last_stop, StopReason::kStopRequested);
  EXPECT_EQ(protocolErrorOf(owner.collect()), wire::PROTOCOL_ERROR_SHUTDOWN);
  EXPECT_TRUE(c.logged("the robot is at rest"));
}

// ---- the calibration and tracking cells (protocol 1.1) ---------------------------------------

// A test cell that makes no cell: it records the resets it is asked for and has a weld record of
// its own, so that what the server checks before a reset, and how it pages the truth, can be seen.
class RecordingTestCell final : public ServedCell {
 public:
  explicit RecordingTestCell(EmulatedCell& cell) : cell_(cell) {}
  std::string name() const override { return "recording"; }
  IRobot* robot() override { return &cell_.robot(); }
  ILaser* laser() override { return &cell_.laser(); }
  IClock* clock() override { return &cell_; }
  ICamera* camera() override { return nullptr; }
  ISensor* sensor() override { return &cell_.sensor(); }
  bool offersCellControl() const override { return true; }
  Status resetForCalibration(const CalibrationCellConditions& setup) override {
    calibration_resets.push_back(setup);
    return {};
  }
  Status resetForTracking(const TrackingCellConditions& setup) override {
    tracking_resets.push_back(setup);
    return {};
  }
  Result<std::vector<FocalSample>> trueFocalPoints() override { return focal; }

  std::vector<CalibrationCellConditions> calibration_resets;
  std::vector<TrackingCellConditions> tracking_resets;
  std::vector<FocalSample> focal;

 private:
  EmulatedCell& cell_;
};

TEST(ServerCore, TheCalibrationAndTrackingCellsAreUnsupportedByACellThatIsNoTestCell) {
  CoreCell c;
  CoreClient owner(*c.core);
  ASSERT_TRUE(owner.hello().has_hello());
  ASSERT_TRUE(owner.call(request([](wire::Request& r) { r.mutable_acquire_ownership(); })).has_acquire_ownership());
  for (const wire::Request& r : std::vector<wire::Request>{
           request([](wire::Request& x) { x.mutable_cell_reset_calibration()->set_seed(3); }),
           request([](wire::Request& x) { x.mutable_cell_calibration_setup(); }),
           request([](wire::Request& x) { x.mutable_cell_reset_tracking(); }),
           request([](wire::Request& x) { x.mutable_cell_tracking_job(); }),
           request([](wire::Request& x) { x.mutable_cell_true_focal_points(); }),
       }) {
    const wire::Reply reply = owner.call(r);
    ASSERT_EQ(errorOf(reply), ErrorKind::kUnsupported) << r.ShortDebugString();
    EXPECT_NE(reply.error().message().find("this port offers no test-cell controls"), std::string::npos)
        << reply.error().message();
  }
}

TEST(ServerCore, ABadCalibrationOrTrackingResetIsRefusedNamingTheFieldAndMakesNoCell) {
  std::unique_ptr<EmulatedCell> cell = std::move(*EmulatedCell::create(EmulatedCellConfig::defaults()));
  RecordingTestCell served(*cell);
  detail::CoreConfig config;
  config.time_mode = TimeMode::kLockstep;
  config.max_frame_bytes = 4096;  // (4096 - 256) / 48 = 80 focal samples a reply
  ServerCore core(served, config);
  core.addListener(Services::robotPort(), "robot port");
  CoreClient owner(core);
  ASSERT_TRUE(owner.hello().has_hello());
  CoreClient observer(core);
  ASSERT_TRUE(observer.hello().has_hello());
  ASSERT_TRUE(owner.call(request([](wire::Request& r) { r.mutable_acquire_ownership(); })).has_acquire_ownership());

  EXPECT_EQ(errorOf(observer.call(request([](wire::Request& r) { r.mutable_cell_reset_calibration(); }))),
            ErrorKind::kRefused);
  EXPECT_EQ(errorOf(observer.call(request([](wire::Request& r) { r.mutable_cell_reset_tracking(); }))),
            ErrorKind::kRefused);
  const std::pair<wire::Request, std::string> bad[] = {
      {request([](wire::Request& r) { r.mutable_cell_reset_calibration()->set_robot_errors(static_cast<wire::CellRobotErrors>(7)); }),
       "cell_reset_calibration.robot_errors is 7: not a robot-errors value"},
      {request([](wire::Request& r) { r.mutable_cell_reset_tracking()->set_seam(static_cast<wire::StandardSeam>(9)); }),
       "cell_reset_tracking.seam is 9: not a standard seam"},
      {request([](wire::Request& r) { r.mutable_cell_reset_tracking()->set_robot_errors(static_cast<wire::ActualModelKind>(-1)); }),
       "cell_reset_tracking.robot_errors is -1: not a robot error model"},
      {request([](wire::Request& r) { r.mutable_cell_reset_tracking()->set_reorder_fraction(1.0); }),
       "cell_reset_tracking.reorder_fraction 1 is outside [0, 1)"},
      {request([](wire::Request& r) { r.mutable_cell_reset_tracking()->set_loss_fraction(-0.5); }),
       "cell_reset_tracking.loss_fraction -0.5 is outside [0, 1)"},
  };
  for (const auto& [r, words] : bad) {
    const wire::Reply reply = owner.call(r);
    ASSERT_EQ(errorOf(reply), ErrorKind::kInvalidArgument) << r.ShortDebugString();
    EXPECT_NE(reply.error().message().find(words), std::string::npos) << reply.error().message();
  }
  EXPECT_TRUE(served.calibration_resets.empty());
  EXPECT_TRUE(served.tracking_resets.empty());

  ASSERT_TRUE(owner.call(request([](wire::Request& r) {
                     r.mutable_cell_reset_calibration()->set_robot_errors(wire::CELL_ROBOT_ERRORS_PRESENT);
                     r.mutable_cell_reset_calibration()->set_seed(17);
                   }))
                  .has_cell_reset_calibration());
  ASSERT_EQ(served.calibration_resets.size(), 1U);
  EXPECT_EQ(served.calibration_resets[0].robot_errors, RobotErrors::kPresent);
  EXPECT_EQ(served.calibration_resets[0].seed, 17U);
  ASSERT_TRUE(owner.call(request([](wire::Request& r) {
                     wire::CellResetTrackingRequest& t = *r.mutable_cell_reset_tracking();
                     t.set_seam(wire::STANDARD_SEAM_LINE);
                     t.set_robot_errors(wire::ACTUAL_MODEL_KIND_LINK_ANGLES);
                     t.set_compensate(true);
                     t.set_reorder_fraction(0.03);
                     t.set_loss_fraction(0.02);
                   }))
                  .has_cell_reset_tracking());
  ASSERT_EQ(served.tracking_resets.size(), 1U);
  EXPECT_EQ(served.tracking_resets[0].seam, StandardSeam::kLine);
  EXPECT_EQ(served.tracking_resets[0].robot_errors, ActualModelKind::kLinkAngles);
  EXPECT_TRUE(served.tracking_resets[0].compensate);
  EXPECT_EQ(served.tracking_resets[0].reorder_fraction, 0.03);
  EXPECT_EQ(served.tracking_resets[0].loss_fraction, 0.02);

  // The truth of where the laser fired comes in pages that fit the frame, from where the client asks.
  for (int i = 0; i < 1000; ++i) served.focal.push_back({static_cast<Nanoseconds>(i) * 4'000'000, Eigen::Vector3d(i, 0.5 * i, -1.0)});
  const auto focalFrom = [&](std::uint64_t from) {
    return owner.call(request([from](wire::Request& r) { r.mutable_cell_true_focal_points()->set_from(from); }));
  };
  const wire::Reply first = focalFrom(0);
  ASSERT_TRUE(first.has_cell_true_focal_points()) << first.ShortDebugString();
  EXPECT_EQ(first.cell_true_focal_points().total(), 1000U);
  EXPECT_EQ(first.cell_true_focal_points().samples_size(), 80);
  const wire::Reply last = focalFrom(960);
  ASSERT_EQ(last.cell_true_focal_points().samples_size(), 40);
  EXPECT_EQ(last.cell_true_focal_points().samples(39).t_ns(), Nanoseconds{999} * 4'000'000);
  EXPECT_EQ(last.cell_true_focal_points().samples(39).focal_point_mm().y(), 499.5);
  EXPECT_EQ(focalFrom(5000).cell_true_focal_points().samples_size(), 0);
  // A cell that has not been made one says so: not a silent, empty answer.
  const wire::Reply job = observer.call(request([](wire::Request& r) { r.mutable_cell_tracking_job(); }));
  EXPECT_EQ(errorOf(job), ErrorKind::kUnsupported);
}

// ---- the world of a split cell (protocol 1.2) ------------------------------------------------

// The sensor PC's half of a split cell that records the world steps it is given.
class RecordingWorldCell final : public ServedCell {
 public:
  explicit RecordingWorldCell(EmulatedCell& cell) : cell_(cell) {}
  std::string name() const override { return "recording"; }
  IRobot* robot() override { return nullptr; }
  ILaser* laser() override { return nullptr; }
  IClock* clock() override { return nullptr; }
  ICamera* camera() override { return nullptr; }
  ISensor* sensor() override { return &cell_.sensor(); }
  bool offersCellControl() const override { return true; }
  Result<Nanoseconds> followWorld(const WorldStep& step) override {
    steps.push_back(step);
    return step.cycles.empty() ? Nanoseconds{0} : step.cycles.back().t1_ns;
  }
  std::vector<WorldStep> steps;

 private:
  EmulatedCell& cell_;
};

wire::Request worldStep(std::size_t cycles) {
  return request([cycles](wire::Request& r) {
    wire::CellFollowWorldRequest& m = *r.mutable_cell_follow_world();
    m.set_cell_key("rx90 seed 1");
    for (std::size_t i = 0; i < cycles; ++i) {
      wire::WorldCycle& c = *m.add_cycles();
      c.set_t0_ns(static_cast<std::int64_t>(i) * 4'000'000);
      c.set_t1_ns(static_cast<std::int64_t>(i + 1) * 4'000'000);
      for (int j = 0; j < 6; ++j) {
        c.add_q0_rad(0.1 * j);
        c.add_qd0_rad_s(0.0);
        c.add_q1_rad(0.1 * j + 1e-4);
        c.add_qd1_rad_s(0.025);
      }
      c.set_triggers_sent(1);
    }
  });
}

// The world port is owned by the robot's half: an observer's step is refused; every step is read
// and checked before the cell sees it (too many cycles, a joint vector of five, a cycle that ends
// before it starts, a negative time scale, a NaN: each kInvalidArgument naming the field, nothing given
// to the cell); a good one reaches the cell value for value and its new results are taken for the
// sensor's hosts. A cell that is not the sensor PC's half answers kUnsupported.
TEST(ServerCore, AWorldStepIsTheOwnersAndIsCheckedBeforeTheCellSeesIt) {
  std::unique_ptr<EmulatedCell> cell = std::move(*EmulatedCell::create(EmulatedCellConfig::defaults()));
  RecordingWorldCell served(*cell);
  ServerCore core(served, detail::CoreConfig{});
  core.addListener(Services::worldPort(), "world port");
  CoreClient owner(core);
  ASSERT_TRUE(owner.hello().has_hello());
  CoreClient observer(core);
  ASSERT_TRUE(observer.hello().has_hello());
  ASSERT_TRUE(owner.call(request([](wire::Request& r) { r.mutable_acquire_ownership(); })).has_acquire_ownership());
  EXPECT_EQ(errorOf(observer.call(worldStep(2))), ErrorKind::kRefused);

  const auto refused = [&](wire::Request r, const std::string& words) {
    const wire::Reply reply = owner.call(r);
    ASSERT_EQ(errorOf(reply), ErrorKind::kInvalidArgument) << reply.ShortDebugString();
    EXPECT_NE(reply.error().message().find(words), std::string::npos) << reply.error().message();
  };
  refused(worldStep(WorldStep::kMaxCycles + 1), "cell_follow_world has 1025 cycles: at most 1024");
  wire::Request five = worldStep(3);
  five.mutable_cell_follow_world()->mutable_cycles(2)->mutable_qd1_rad_s()->RemoveLast();
  refused(five, "cell_follow_world.cycles[2].qd1_rad_s has 5 values");
  wire::Request backwards = worldStep(2);
  backwards.mutable_cell_follow_world()->mutable_cycles(1)->set_t1_ns(4'000'000);
  refused(backwards, "cell_follow_world.cycles[1] ends at 4000000 ns, not after its start");
  wire::Request negative = worldStep(1);
  negative.mutable_cell_follow_world()->set_time_scale(-1.0);
  refused(negative, "time_scale -1");
  wire::Request fast = worldStep(1);
  fast.mutable_cell_follow_world()->set_time_scale(2000.0);
  refused(fast, "up to 1000");
  wire::Request before = worldStep(1);
  before.mutable_cell_follow_world()->set_wall_start_ns(-1);
  refused(before, "wall_start_ns -1 is outside [0, 2^60]");
  wire::Request late = worldStep(2);
  late.mutable_cell_follow_world()->mutable_cycles(1)->set_wall_ns(std::numeric_limits<std::int64_t>::max());
  refused(late, "cycles[1].wall_ns");
  wire::Request nan = worldStep(2);
  nan.mutable_cell_follow_world()->mutable_cycles(1)->set_q1_rad(2, std::nan(""));
  refused(nan, "q1_rad");
  EXPECT_TRUE(served.steps.empty());

  const wire::Reply good = owner.call(worldStep(25));
  ASSERT_TRUE(good.has_cell_follow_world()) << good.ShortDebugString();
  EXPECT_EQ(good.cell_follow_world().t_ns(), 100'000'000);
  ASSERT_EQ(served.steps.size(), 1U);
  const WorldStep& step = served.steps.front();
  EXPECT_EQ(step.cell_key, "rx90 seed 1");
  ASSERT_EQ(step.cycles.size(), 25U);
  EXPECT_EQ(step.cycles[24].t0_ns, 96'000'000);
  EXPECT_EQ(step.cycles[24].q1_rad[5], 0.5 + 1e-4);
  EXPECT_EQ(step.cycles[24].qd1_rad_s[3], 0.025);
  EXPECT_EQ(step.cycles[24].triggers_sent, 1U);

  // A test cell that is not the sensor PC's half of a split cell has no world to follow.
  RecordingTestCell whole(*cell);
  ServerCore whole_core(whole, detail::CoreConfig{});
  whole_core.addListener(Services::robotPort(), "robot port");
  CoreClient host(whole_core);
  ASSERT_TRUE(host.hello().has_hello());
  ASSERT_TRUE(host.call(request([](wire::Request& r) { r.mutable_acquire_ownership(); })).has_acquire_ownership());
  const wire::Reply unsupported = host.call(worldStep(1));
  ASSERT_EQ(errorOf(unsupported), ErrorKind::kUnsupported) << unsupported.ShortDebugString();
  EXPECT_NE(unsupported.error().message().find("no world to follow"), std::string::npos);
}

}  // namespace
}  // namespace rlw::remote::test
