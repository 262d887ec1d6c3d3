// trigger_log.cpp — trigger times by index (rlw/sync/trigger_log.hpp).
#include "rlw/sync/trigger_log.hpp"

#include <algorithm>

namespace rlw {

TriggerLog::TriggerLog(std::size_t capacity) : slots_(std::max<std::size_t>(capacity, 1)) {}

void TriggerLog::record(const TriggerEvent& event) noexcept {
  Slot& slot = slots_[event.index % slots_.size()];
  if (slot.used && !slot.taken && !slot.answered && slot.index != event.index) ++overwritten_unanswered_;
  slot.index = event.index;
  slot.t_ns = event.t_ns;
  slot.used = true;
  slot.taken = false;
  slot.answered = false;
}

TriggerLookup TriggerLog::find(std::uint64_t index, Nanoseconds& t_trigger) const noexcept {
  const Slot& slot = slots_[index % slots_.size()];
  if (!slot.used || slot.index < index) return TriggerLookup::kUnknown;
  if (slot.index > index) return TriggerLookup::kStale;
  if (slot.taken) return TriggerLookup::kTaken;
  t_trigger = slot.t_ns;
  return TriggerLookup::kFound;
}

TriggerLookup TriggerLog::take(std::uint64_t index, Nanoseconds& t_trigger) noexcept {
  const TriggerLookup found = find(index, t_trigger);
  if (found == TriggerLookup::kFound) slots_[index % slots_.size()].taken = true;
  return found;
}

void TriggerLog::answer(std::uint64_t index) noexcept {
  Slot& slot = slots_[index % slots_.size()];
  if (slot.used && slot.index == index) slot.answered = true;
}

std::size_t TriggerLog::unanswered() const noexcept {
  return overwritten_unanswered_ +
         static_cast<std::size_t>(std::count_if(slots_.begin(), slots_.end(),
                                                [](const Slot& s) { return s.used && !s.taken && !s.answered; }));
}

}  // namespace rlw
