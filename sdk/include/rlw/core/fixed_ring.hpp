// rlw/core/fixed_ring.hpp — FixedRing<T>: a ring of fixed capacity for the controller runtime's
// streams (joint samples, trigger events; thesis 6.5.1: the joint measurements kept in a cyclic
// buffer on the controller). Storage is allocated once, at construction; pushing and draining never
// allocate. When full, a push drops the oldest item and counts it.
#pragma once

#include <algorithm>
#include <cstddef>
#include <span>
#include <vector>

namespace rlw {

template <typename T>
class FixedRing {
 public:
  /// `capacity` must be positive (the runtime's config validates it).
  explicit FixedRing(std::size_t capacity) : items_(capacity) {}

  void push(const T& item) noexcept {
    if (size_ == items_.size()) {
      head_ = (head_ + 1) % items_.size();
      --size_;
      ++dropped_;
    }
    items_[(head_ + size_) % items_.size()] = item;
    ++size_;
  }

  /// Moves the oldest items into `out`, as many as fit; returns how many.
  std::size_t drain(std::span<T> out) noexcept {
    const std::size_t n = std::min(out.size(), size_);
    for (std::size_t i = 0; i < n; ++i) out[i] = items_[(head_ + i) % items_.size()];
    head_ = (head_ + n) % items_.size();
    size_ -= n;
    return n;
  }

  std::size_t size() const noexcept { return size_; }
  /// Items dropped because the ring was full, since construction.
  std::size_t dropped() const noexcept { return dropped_; }

 private:
  std::vector<T> items_;
  std::size_t head_ = 0;
  std::size_t size_ = 0;
  std::size_t dropped_ = 0;
};

}  // namespace rlw
