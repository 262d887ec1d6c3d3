// conformance_report.cpp — verdicts and counts (rlw/conformance/conformance_report.hpp).
#include "rlw/conformance/conformance_report.hpp"

#include <algorithm>

namespace rlw::conformance {

std::string_view toString(Verdict verdict) noexcept {
  switch (verdict) {
    case Verdict::kPass:
      return "pass";
    case Verdict::kFail:
      return "fail";
    case Verdict::kNotVerified:
      return "not verified";
  }
  return "fail";
}

std::size_t ConformanceReport::count(Verdict verdict) const noexcept {
  return static_cast<std::size_t>(std::count_if(checks.begin(), checks.end(),
                                                [&](const CheckReport& c) { return c.verdict == verdict; }));
}

bool ConformanceReport::passed() const noexcept {
  return count(Verdict::kFail) == 0 && count(Verdict::kPass) > 0;
}

}  // namespace rlw::conformance
