// wire_format_test.cpp — the frames and the value types of the wire protocol: delimited frames in
// pieces of any size, their problems; every value type to its message and back bit for bit; every
// ErrorKind with its message; what read() refuses; addresses; the trigger datagram (docs/protocol.md).
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <thread>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "frame_codec.hpp"
#include "remote_test_support.hpp"
#include "rlw/remote/address.hpp"
#include "../support/allocation_counter.hpp"
#include "rlw/controller/controller_runtime.hpp"
#include "rlw/emulator/emulated_cell_config.hpp"
#include "rlw/emulator/emulated_joint_port.hpp"
#include "rlw/remote/trigger_link.hpp"
#include "rlw/remote/udp_trigger_input.hpp"
#include "rlw/remote/udp_trigger_output.hpp"
#include "wire_convert.hpp"

namespace rlw::remote::test {
namespace {

namespace wire = ::rlw::protocol::v1;
using detail::FrameDecoder;

std::span<const std::uint8_t> bytesOf(const std::string& s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

TEST(Frames, WholeFramesComeBackFromPiecesOfAnySize) {
  std::string stream;
  for (int i = 1; i <= 3; ++i) {
    wire::Request r;
    r.set_id(static_cast<std::uint64_t>(i));
    r.mutable_robot_here_tool()->mutable_tool()->set_name(std::string(static_cast<std::size_t>(100 * i), 'x'));
    detail::appendFrame(r, stream);
  }
  for (const std::size_t piece : {std::size_t{1}, std::size_t{3}, std::size_t{7}, stream.size()}) {
    FrameDecoder decoder(1 << 20);
    std::vector<std::uint64_t> ids;
    for (std::size_t at = 0; at < stream.size(); at += piece) {
      decoder.append(bytesOf(stream.substr(at, piece)));
      wire::Request r;
      while (decoder.next(r) == FrameDecoder::Outcome::kFrame) ids.push_back(r.id());
    }
    EXPECT_EQ(ids, (std::vector<std::uint64_t>{1, 2, 3})) << piece;
    EXPECT_EQ(decoder.buffered(), 0U);
  }
}

TEST(Frames, TheProblemsOfAFrameAreNamed) {
  wire::Request r;
  {
    FrameDecoder d(1 << 20);
    d.append(bytesOf(std::string(1, '\0')));
    EXPECT_EQ(d.next(r), FrameDecoder::Outcome::kEmpty);
  }
  {
    FrameDecoder d(100);
    d.append(bytesOf("\x65"));  // 101 bytes announced
    EXPECT_EQ(d.next(r), FrameDecoder::Outcome::kOversized);
    EXPECT_EQ(d.problemSize(), 101U);
  }
  {
    FrameDecoder d(1 << 20);
    d.append(bytesOf("\x03\x08"));  // three bytes announced, one there: a frame has begun
    EXPECT_EQ(d.next(r), FrameDecoder::Outcome::kNeedMore);
    EXPECT_EQ(d.buffered(), 2U);
  }
  {
    FrameDecoder d(1 << 20);
    d.append(bytesOf(std::string("\x02\x0f\x00", 3)));  // wire type 7
    EXPECT_EQ(d.next(r), FrameDecoder::Outcome::kMalformed);
  }
  {
    FrameDecoder d(1 << 20);
    d.append(bytesOf(std::string(9, '\x80')));  // a varint may still end
    EXPECT_EQ(d.next(r), FrameDecoder::Outcome::kNeedMore);
    d.append(bytesOf(std::string(1, '\x80')));  // ten bytes that do not end one
    EXPECT_EQ(d.next(r), FrameDecoder::Outcome::kMalformed);
  }
}

TEST(WireValues, EveryErrorKindCrossesWithItsMessage) {
  for (int k = 0; k <= static_cast<int>(ErrorKind::kInternal); ++k) {
    const Error e = Error::format(static_cast<ErrorKind>(k), "kind {}: what was wrong and what is allowed", k);
    wire::Error w;
    detail::write(e, w);
    const Error back = detail::read(w);
    EXPECT_EQ(back.kind(), e.kind());
    EXPECT_EQ(back.message(), e.message());
  }
  wire::Error unknown;
  unknown.set_kind(static_cast<wire::ErrorKind>(77));
  unknown.set_message("from the future");
  const Error e = detail::read(unknown);
  EXPECT_EQ(e.kind(), ErrorKind::kInternal);
  EXPECT_NE(e.message().find("unknown kind 77: from the future"), std::string_view::npos);
}

TEST(WireValues, APoseCrossesBitForBit) {
  const Pose p = Pose::fromXyzEuler(123.456, -0.001, 1e-9, 0.3, -1.2, 2.9);
  wire::Pose w;
  detail::write(p, w);
  Pose back;
  ASSERT_TRUE(detail::read(w, back, "pose").ok());
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(sameBits(back.position()[i], p.position()[i]));
  EXPECT_TRUE(sameBits(back.orientation().w(), p.orientation().w()));
  EXPECT_TRUE(sameBits(back.orientation().x(), p.orientation().x()));
  EXPECT_TRUE(sameBits(back.orientation().y(), p.orientation().y()));
  EXPECT_TRUE(sameBits(back.orientation().z(), p.orientation().z()));
  // A quaternion that is not of unit length did not come from a Pose.
  w.mutable_orientation()->set_w(2.0);
  Pose untouched = Pose::translation(1, 2, 3);
  const Status refused = detail::read(w, untouched, "T_F_T");
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().kind(), ErrorKind::kInvalidArgument);
  EXPECT_NE(refused.error().message().find("T_F_T.orientation has norm"), std::string_view::npos);
  EXPECT_EQ(untouched.position().x(), 1.0);  // a refused read changes nothing
  wire::Pose zero;  // an absent pose: zero quaternion
  EXPECT_FALSE(detail::read(zero, untouched, "pose").ok());
}

TEST(WireValues, TheRobotsValuesCrossUnchanged) {
  RobotInfo info;
  info.adapter_name = "emulator";
  info.adapter_version = "0.1.0";
  info.spec = RobotSpec::rx130();
  info.cycle_time_ns = 4'000'000;
  info.trajectory_capacity = 1000;
  info.encoder_resolution_rad = 2.5e-6;
  wire::RobotInfo wi;
  detail::write(info, wi);
  RobotInfo info_back;
  ASSERT_TRUE(detail::read(wi, info_back, "info").ok());
  EXPECT_EQ(info_back.encoder_resolution_rad, 2.5e-6);
  EXPECT_EQ(info_back.spec.name, "rx130");
  EXPECT_EQ(info_back.spec.geometry.rl4_mm, info.spec.geometry.rl4_mm);
  EXPECT_EQ(info_back.spec.limits.max_acceleration_rad_s2, info.spec.limits.max_acceleration_rad_s2);
  EXPECT_EQ(info_back.trajectory_capacity, 1000U);
  // A resolution that is no encoder's is refused, naming the field and the range.
  for (const double bad : {-1e-6, 0.02, std::numeric_limits<double>::quiet_NaN()}) {
    wire::RobotInfo wrong = wi;
    wrong.set_encoder_resolution_rad(bad);
    RobotInfo untouched;
    const Status refused = detail::read(wrong, untouched, "info");
    ASSERT_FALSE(refused.ok()) << bad;
    EXPECT_NE(std::string(refused.error().message()).find("info.encoder_resolution_rad"), std::string::npos)
        << refused.error().message();
    EXPECT_EQ(untouched.trajectory_capacity, 0U);  // nothing written on a refusal
  }

  RobotStatus status;
  status.time_ns = 123'456'789;
  status.powered = true;
  status.moving = true;
  status.decelerating_to_end = true;
  status.buffer_room = 17;
  status.samples_dropped = 3;
  status.last_stop = StopReason::kMotionError;
  status.last_error = Error(ErrorKind::kJointLimit, "joint 5 at 121 deg");
  wire::RobotStatus ws;
  detail::write(status, ws);
  RobotStatus status_back;
  ASSERT_TRUE(detail::read(ws, status_back, "status").ok());
  EXPECT_EQ(status_back.time_ns, status.time_ns);
  EXPECT_TRUE(status_back.powered && status_back.moving && status_back.decelerating_to_end);
  EXPECT_EQ(status_back.buffer_room, 17U);
  EXPECT_EQ(status_back.samples_dropped, 3U);
  EXPECT_EQ(status_back.last_stop, StopReason::kMotionError);
  ASSERT_TRUE(status_back.last_error.has_value());
  EXPECT_EQ(status_back.last_error->kind(), ErrorKind::kJointLimit);
  ws.set_last_stop(static_cast<wire::StopReason>(9));
  EXPECT_FALSE(detail::read(ws, status_back, "status").ok());

  JointSample sample;
  sample.t_ns = 8'000'000;
  sample.cycle = 2;
  sample.q_desired_rad << 0.1, -0.2, 1.5707963267948966, 1e-300, -0.0, 3.0;
  sample.q_measured_rad = sample.q_desired_rad * 0.999;
  sample.qd_desired_rad_s.setConstant(0.25);
  wire::JointSample wj;
  detail::write(sample, wj);
  JointSample sample_back;
  ASSERT_TRUE(detail::read(wj, sample_back, "sample").ok());
  EXPECT_EQ(sample_back.cycle, 2U);
  for (int j = 0; j < kJointCount; ++j) {
    EXPECT_TRUE(sameBits(sample_back.q_desired_rad[j], sample.q_desired_rad[j]));
    EXPECT_TRUE(sameBits(sample_back.q_measured_rad[j], sample.q_measured_rad[j]));
  }
  wj.mutable_q_measured_rad()->RemoveLast();
  const Status five = detail::read(wj, sample_back, "sample");
  ASSERT_FALSE(five.ok());
  EXPECT_NE(five.error().message().find("sample.q_measured_rad has 5 values: a joint vector has 6"),
            std::string_view::npos);
}

TEST(WireValues, TheSensorsValuesCrossUnchanged) {
  SensorResult r;
  r.trigger_index = 41;
  r.t_received_ns = 12'000'000;
  r.features = SensorFeatures{true, 0.0, 1.25, -0.5, 0.01};
  r.profile_mm = {{-7.0, 0.1}, {0.0, 0.2}, {7.0, 0.3}};
  wire::SensorResult w;
  detail::write(r, w);
  SensorResult back;
  ASSERT_TRUE(detail::read(w, back, "result").ok());
  EXPECT_EQ(back.trigger_index, 41U);
  EXPECT_EQ(back.features.sy_mm, 1.25);
  ASSERT_EQ(back.profile_mm.size(), 3U);
  EXPECT_EQ(back.profile_mm[2].y(), 0.3);
  // Off-sheet features are NaN, and stay NaN.
  SensorResult off;
  detail::write(off, w);
  ASSERT_TRUE(detail::read(w, back, "result").ok());
  EXPECT_FALSE(back.features.onsheet);
  EXPECT_TRUE(std::isnan(back.features.sx_mm));
  EXPECT_TRUE(back.profile_mm.empty());
  w.add_profile_sy_mm(1.0);
  EXPECT_FALSE(detail::read(w, back, "result").ok());  // columns of different lengths

  SensorInfo info{"emulator", "0.1.0", LaserLineSensorSpec::falldorfS5A()};
  wire::SensorInfo wi;
  detail::write(info, wi);
  SensorInfo info_back;
  detail::read(wi, info_back);
  EXPECT_EQ(info_back.spec.diode_angle_rad, info.spec.diode_angle_rad);
  EXPECT_EQ(info_back.spec.quantisation.sy_mm, info.spec.quantisation.sy_mm);
  EXPECT_EQ(info_back.spec.image_columns_px, 512);

  SensorMode mode;
  EXPECT_FALSE(detail::read(static_cast<wire::SensorMode>(5), mode, "mode").ok());
}

TEST(WireValues, MotionTheLaserAndTheCameraCrossUnchanged) {
  const PathPoint p{Pose::fromXyzEulerDeg(1, 2, 3, 10, 20, 30), MotionDescriptor{50, 500, 600, 0.5, 5, 6},
                    Equipment{true, 1234.5, true, false}};
  wire::PathPoint wp;
  detail::write(p, wp);
  PathPoint back;
  ASSERT_TRUE(detail::read(wp, back, "points[0]").ok());
  EXPECT_TRUE(back.motion == p.motion);
  EXPECT_TRUE(back.equipment == p.equipment);
  EXPECT_TRUE(back.T_F_T.isApprox(p.T_F_T, 0.0, 0.0));

  LaserStatus laser{2, true, false, true, true, 1500.0, 4000.0, Error(ErrorKind::kRefused, "door")};
  wire::LaserStatus wl;
  detail::write(laser, wl);
  LaserStatus laser_back;
  detail::read(wl, laser_back);
  EXPECT_EQ(laser_back.station, 2);
  EXPECT_TRUE(laser_back.firing && laser_back.pilot_on && laser_back.door_closed);
  EXPECT_EQ(laser_back.max_power_w, 4000.0);
  ASSERT_TRUE(laser_back.last_error.has_value());

  Image image{3, 2, 99, {1, 2, 3, 4, 5, 6}};
  wire::Image wimg;
  detail::write(image, wimg);
  Image image_back;
  ASSERT_TRUE(detail::read(wimg, image_back, "image").ok());
  EXPECT_EQ(image_back.pixels, image.pixels);
  wimg.set_height_px(3);
  EXPECT_FALSE(detail::read(wimg, image_back, "image").ok());
}

TEST(Addresses, TcpAndTlsAddressesAreParsedAndOthersRefused) {
  const Result<Address> a = Address::parse("tcp://127.0.0.1:4000");
  ASSERT_TRUE(a.ok());
  EXPECT_EQ(a->host, "127.0.0.1");
  EXPECT_EQ(a->port, 4000);
  EXPECT_EQ(a->scheme, Address::Scheme::kTcp);
  const Result<Address> v6 = Address::parse("tls://[::1]:2000");
  ASSERT_TRUE(v6.ok());
  EXPECT_EQ(v6->host, "::1");
  EXPECT_EQ(v6->scheme, Address::Scheme::kTls);
  EXPECT_EQ(v6->toString(), "tls://[::1]:2000");
  for (const char* bad : {"udp://h:1", "tcp://h", "tcp://:4000", "tcp://h:0", "tcp://h:65536", "tcp://h:40x", "emulator"}) {
    const Result<Address> r = Address::parse(bad);
    ASSERT_FALSE(r.ok()) << bad;
    EXPECT_EQ(r.error().kind(), ErrorKind::kInvalidArgument);
  }
  EXPECT_TRUE(Address::looksLikeAddress("tcp://x:1"));
  EXPECT_FALSE(Address::looksLikeAddress("emulator"));
}

TEST(TriggerDatagrams, CarryTheIndexAndTheControllerTime) {
  const std::string d = encodeTriggerDatagram(TriggerEvent{123456789012ULL, 4'900'000});
  const Result<TriggerEvent> back = decodeTriggerDatagram(bytesOf(d));
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back->index, 123456789012ULL);
  EXPECT_EQ(back->t_ns, 4'900'000);
  EXPECT_EQ(decodeTriggerDatagram({}).error().kind(), ErrorKind::kParse);
  EXPECT_EQ(decodeTriggerDatagram(bytesOf("\xff\xff")).error().kind(), ErrorKind::kParse);
  EXPECT_EQ(decodeTriggerDatagram(bytesOf(std::string("\x08\x07", 2))).error().kind(), ErrorKind::kUnsupported);
}

TEST(TriggerDatagrams, GoFromTheSenderToTheReceiverOverUdp) {
  Result<std::unique_ptr<TriggerReceiver>> receiver = TriggerReceiver::open("127.0.0.1", 0);
  ASSERT_TRUE(receiver.ok()) << receiver.error().describe();
  Result<std::unique_ptr<TriggerSender>> sender =
      TriggerSender::open("127.0.0.1:" + std::to_string((*receiver)->port()));
  ASSERT_TRUE(sender.ok()) << sender.error().describe();
  for (std::uint64_t i = 0; i < 5; ++i) {
    ASSERT_TRUE((*sender)->send(TriggerEvent{i, static_cast<Nanoseconds>(i) * 5'000'000}).ok());
  }
  for (std::uint64_t i = 0; i < 5; ++i) {
    const Result<std::optional<TriggerEvent>> t = (*receiver)->receive(std::chrono::milliseconds(2000));
    ASSERT_TRUE(t.ok());
    ASSERT_TRUE(t->has_value());
    EXPECT_EQ((*t)->index, i);
    EXPECT_EQ((*t)->t_ns, static_cast<Nanoseconds>(i) * 5'000'000);
  }
  const Result<std::optional<TriggerEvent>> none = (*receiver)->receive(std::chrono::milliseconds(20));
  ASSERT_TRUE(none.ok());
  EXPECT_FALSE(none->has_value());
  EXPECT_FALSE(TriggerSender::open("no-port").ok());
}

// The controller runtime as a controller runs it, its trigger output a UDP socket: every trigger of
// the schedule arrives as a datagram with its index and exact controller time, and the cycles that
// send them allocate nothing.
TEST(TriggerDatagrams, TheControllerRuntimeSendsThemFromItsCycleWithoutAllocating) {
  Result<std::unique_ptr<TriggerReceiver>> receiver = TriggerReceiver::open("127.0.0.1", 0);
  ASSERT_TRUE(receiver.ok()) << receiver.error().describe();
  Result<std::unique_ptr<UdpTriggerOutput>> output =
      UdpTriggerOutput::open("127.0.0.1:" + std::to_string((*receiver)->port()));
  ASSERT_TRUE(output.ok()) << output.error().describe();
  EmulatedJointPort port(EmulatedCellConfig::defaults());
  Result<std::unique_ptr<ControllerRuntime>> runtime = ControllerRuntime::create(ControllerConfig{}, port, **output);
  ASSERT_TRUE(runtime.ok()) << runtime.error().describe();
  ASSERT_TRUE((*runtime)->setTriggerSchedule(TriggerSchedule{true, 200.0, 1'000'000}).ok());
  Nanoseconds t = 0;
  (*runtime)->cycle(t += 4'000'000);  // the first datagram: the socket's first send
  const ::rlw::test::AllocationCounter allocations;
  for (int i = 0; i < 24; ++i) (*runtime)->cycle(t += 4'000'000);  // to 100 ms: 1 ms + 5 ms · k
  EXPECT_EQ(allocations.count(), 0U);
  EXPECT_EQ((*output)->sent(), 20U);
  EXPECT_EQ((*output)->failed(), 0U);
  for (std::uint64_t i = 0; i < 20; ++i) {
    const Result<std::optional<TriggerEvent>> got = (*receiver)->receive(std::chrono::milliseconds(2000));
    ASSERT_TRUE(got.ok());
    ASSERT_TRUE(got->has_value()) << "trigger " << i << " did not arrive";
    EXPECT_EQ((*got)->index, i);
    EXPECT_EQ((*got)->t_ns, 1'000'000 + static_cast<Nanoseconds>(i) * 5'000'000);
  }
}

// The sensor PC's end: a poll returns at once when nothing waits, skips and counts a datagram that
// is not a trigger (protobuf's parser may allocate for its unknown bytes: read before the count),
// and reads the triggers in order without allocating.
TEST(TriggerDatagrams, ASensorPcPollsThemWithoutBlockingOrAllocating) {
  Result<std::unique_ptr<UdpTriggerInput>> input = UdpTriggerInput::open("127.0.0.1", 0);
  ASSERT_TRUE(input.ok()) << input.error().describe();
  Result<std::unique_ptr<UdpTriggerOutput>> output =
      UdpTriggerOutput::open("127.0.0.1:" + std::to_string((*input)->port()));
  ASSERT_TRUE(output.ok()) << output.error().describe();
  ITriggerInput& in = **input;
  EXPECT_FALSE(in.receive().has_value());  // nothing sent yet: at once, no wait
  {
    // Not a trigger, from another socket to the same port.
    const int raw = ::socket(AF_INET, SOCK_DGRAM, 0);
    ASSERT_GE(raw, 0);
    sockaddr_in to{};
    to.sin_family = AF_INET;
    to.sin_port = htons((*input)->port());
    to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    const char bytes[] = "\xff\xff\xff";
    EXPECT_EQ(::sendto(raw, bytes, 3, 0, reinterpret_cast<const sockaddr*>(&to), sizeof to), 3);
    ::close(raw);
  }
  (*output)->send(TriggerEvent{7, 35'000'000});
  (*output)->send(TriggerEvent{8, 40'000'000});
  (*output)->send(TriggerEvent{9, 45'000'000});
  std::vector<TriggerEvent> got;
  got.reserve(8);
  std::optional<TriggerEvent> first;
  for (int spin = 0; spin < 2'000'000 && !first; ++spin) first = in.receive();  // loopback: at once
  ASSERT_TRUE(first.has_value());
  got.push_back(*first);
  const ::rlw::test::AllocationCounter allocations;
  for (int spin = 0; spin < 2'000'000 && got.size() < 3; ++spin) {
    if (const std::optional<TriggerEvent> t = in.receive()) got.push_back(*t);
  }
  EXPECT_FALSE(in.receive().has_value());
  EXPECT_EQ(allocations.count(), 0U);
  ASSERT_EQ(got.size(), 3U);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(got[i].index, 7 + i);
    EXPECT_EQ(got[i].t_ns, 35'000'000 + static_cast<Nanoseconds>(i) * 5'000'000);
  }
  EXPECT_EQ((*input)->received(), 3U);
  EXPECT_EQ((*input)->malformed(), 1U);
  EXPECT_EQ((*input)->errors(), 0U);
}

// The sensor PC knows when a trigger arrived, not only when it read it: the kernel's receive time,
// on the steady clock — after the send, before the reading, even when the datagram waited long.
TEST(TriggerDatagrams, TheSensorPcKnowsWhenATriggerArrived) {
  Result<std::unique_ptr<UdpTriggerInput>> input = UdpTriggerInput::open("127.0.0.1", 0);
  ASSERT_TRUE(input.ok()) << input.error().describe();
  Result<std::unique_ptr<UdpTriggerOutput>> output =
      UdpTriggerOutput::open("127.0.0.1:" + std::to_string((*input)->port()));
  ASSERT_TRUE(output.ok()) << output.error().describe();
  const auto steadyNs = [] {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
  };
  EXPECT_FALSE((*input)->arrivalSteadyNs().has_value());
  const Nanoseconds before_send = steadyNs();
  (*output)->send(TriggerEvent{1, 4'000'000});
  std::this_thread::sleep_for(std::chrono::milliseconds(30));  // it waits on the socket
  const Nanoseconds before_read = steadyNs();
  std::optional<TriggerEvent> t;
  for (int spin = 0; spin < 2'000'000 && !t; ++spin) t = (*input)->receive();
  ASSERT_TRUE(t.has_value());
  const std::optional<Nanoseconds> arrival = (*input)->arrivalSteadyNs();
  ASSERT_TRUE(arrival.has_value()) << "SO_TIMESTAMPNS gives the datagram's receive time on Linux";
  // The two clocks are read a few µs apart when the real-time stamp is carried over: allow 1 ms.
  EXPECT_GE(*arrival, before_send - 1'000'000);
  EXPECT_LT(*arrival, before_read - 20'000'000) << "the arrival, not the reading 30 ms later";
}

}  // namespace
}  // namespace rlw::remote::test
