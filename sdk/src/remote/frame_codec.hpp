// frame_codec.hpp — the frames of the RLW wire protocol: one protobuf message each, written and
// read with protobuf's delimited-message format (google/protobuf/util/delimited_message_util.h:
// the size as a varint, then the message), at most a maximum size (docs/protocol.md, "Frames").
//
// FrameDecoder takes the bytes of a stream as they arrive, in pieces of any size, and gives back
// whole messages, or the first problem: a frame over the maximum, a zero-length frame, bytes that
// are not the message. Nothing it is given can make it crash or hold more than the maximum frame
// plus one read (the fuzzer's target, with the server's dispatch).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <google/protobuf/message.h>

namespace rlw::remote::detail {

/// Appends `message` as one frame to `out`.
void appendFrame(const google::protobuf::MessageLite& message, std::string& out);

class FrameDecoder {
 public:
  enum class Outcome { kNeedMore, kFrame, kOversized, kEmpty, kMalformed };

  explicit FrameDecoder(std::size_t max_frame_bytes) noexcept : max_frame_bytes_(max_frame_bytes) {}

  /// The largest frame accepted from now on.
  void setMaxFrameBytes(std::size_t max_frame_bytes) noexcept { max_frame_bytes_ = max_frame_bytes; }
  std::size_t maxFrameBytes() const noexcept { return max_frame_bytes_; }

  void append(std::span<const std::uint8_t> bytes);
  /// The next whole frame into `message` (kFrame), or kNeedMore, or the problem with the next
  /// frame; after a problem the stream cannot be read on (problemSize() gives the size read).
  Outcome next(google::protobuf::Message& message);

  /// Bytes received and not yet given back as a frame: non-zero means a frame has begun.
  std::size_t buffered() const noexcept { return data_.size() - begin_; }
  /// The size prefix of the frame of the last problem (kOversized, kMalformed).
  std::uint64_t problemSize() const noexcept { return problem_size_; }

 private:
  std::size_t max_frame_bytes_;
  std::vector<std::uint8_t> data_;
  std::size_t begin_ = 0;
  std::uint64_t problem_size_ = 0;
};

}  // namespace rlw::remote::detail
