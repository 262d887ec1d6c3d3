// frame_codec.cpp — delimited protobuf frames (frame_codec.hpp). The size prefix is read with
// protobuf's CodedInputStream and the frame with util::ParseDelimitedFromCodedStream: no varint
// code of our own.
#include "frame_codec.hpp"

#include <google/protobuf/io/coded_stream.h>
#include <google/protobuf/io/zero_copy_stream_impl_lite.h>
#include <google/protobuf/util/delimited_message_util.h>

namespace rlw::remote::detail {
namespace {

// protobuf reads a varint of up to ten bytes; with fewer buffered a failed read may only be short.
constexpr std::size_t kMaxVarintBytes = 10;

}  // namespace

void appendFrame(const google::protobuf::MessageLite& message, std::string& out) {
  google::protobuf::io::StringOutputStream stream(&out);
  google::protobuf::util::SerializeDelimitedToZeroCopyStream(message, &stream);
}

void FrameDecoder::append(std::span<const std::uint8_t> bytes) {
  if (begin_ > 0 && begin_ * 2 >= data_.size()) {
    data_.erase(data_.begin(), data_.begin() + static_cast<std::ptrdiff_t>(begin_));
    begin_ = 0;
  }
  data_.insert(data_.end(), bytes.begin(), bytes.end());
}

FrameDecoder::Outcome FrameDecoder::next(google::protobuf::Message& message) {
  const std::size_t available = buffered();
  if (available == 0) return Outcome::kNeedMore;
  const std::uint8_t* const start = data_.data() + begin_;
  const int window = static_cast<int>(std::min<std::size_t>(available, kMaxVarintBytes));
  google::protobuf::io::CodedInputStream prefix(start, window);
  std::uint32_t size = 0;
  if (!prefix.ReadVarint32(&size)) {
    if (available >= kMaxVarintBytes) {
      problem_size_ = 0;
      return Outcome::kMalformed;
    }
    return Outcome::kNeedMore;
  }
  problem_size_ = size;
  if (size > max_frame_bytes_) return Outcome::kOversized;
  if (size == 0) return Outcome::kEmpty;
  const std::size_t header = static_cast<std::size_t>(prefix.CurrentPosition());
  if (available - header < size) return Outcome::kNeedMore;
  google::protobuf::io::CodedInputStream frame(start, static_cast<int>(header + size));
  bool clean_eof = false;
  message.Clear();
  if (!google::protobuf::util::ParseDelimitedFromCodedStream(&message, &frame, &clean_eof)) {
    return Outcome::kMalformed;
  }
  begin_ += header + size;
  if (begin_ == data_.size()) {
    data_.clear();
    begin_ = 0;
  }
  return Outcome::kFrame;
}

}  // namespace rlw::remote::detail
