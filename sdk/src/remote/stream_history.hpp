// stream_history.hpp — StreamHistory: one stream of the served cell (joint samples, trigger
// events, sensor results) as the server keeps it for all its connections: a ring of the last N
// entries, numbered from 0 since the cell was made, and per connection a cursor, the number of the
// next entry it reads. A connection that falls more than N behind loses the oldest, counted: a
// client that never reads never holds the cell up (docs/protocol.md, "Streams").
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace rlw::remote::detail {

template <typename T>
class StreamHistory {
 public:
  explicit StreamHistory(std::size_t capacity) : items_(std::max<std::size_t>(capacity, 1)) {}

  /// The number the next entry will get: how many have been pushed since the last clear().
  std::uint64_t head() const noexcept { return head_; }
  /// The number of the oldest entry still kept.
  std::uint64_t oldest() const noexcept { return head_ > items_.size() ? head_ - items_.size() : 0; }
  /// Entries a reader at `cursor` has lost.
  std::uint64_t lost(std::uint64_t cursor) const noexcept { return cursor < oldest() ? oldest() - cursor : 0; }

  void push(const T& item) {
    items_[static_cast<std::size_t>(head_ % items_.size())] = item;
    ++head_;
  }
  void clear() noexcept { head_ = 0; }

  /// Gives the reader at `cursor` up to `max` entries, oldest first, while `take(entry)` returns
  /// true; adds what it had lost to `dropped` and moves the cursor past what it read.
  template <typename Take>
  std::size_t read(std::uint64_t& cursor, std::uint64_t& dropped, std::size_t max, Take&& take) const {
    dropped += lost(cursor);
    cursor = std::max(cursor, oldest());
    std::size_t n = 0;
    while (n < max && cursor < head_) {
      if (!take(items_[static_cast<std::size_t>(cursor % items_.size())])) break;
      ++cursor;
      ++n;
    }
    return n;
  }

 private:
  std::vector<T> items_;
  std::uint64_t head_ = 0;
};

}  // namespace rlw::remote::detail
