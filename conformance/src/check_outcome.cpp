// check_outcome.cpp — collecting a check's figures (rlw/conformance/check_outcome.hpp).
#include "rlw/conformance/check_outcome.hpp"

#include <algorithm>

namespace rlw::conformance {

void CheckOutcome::add(const Figure& figure) {
  const auto it =
      std::find_if(figures.begin(), figures.end(), [&](const Figure& f) { return f.name == figure.name; });
  if (it == figures.end()) {
    figures.push_back(figure);
  } else {
    *it = worse(*it, figure);
  }
}

bool CheckOutcome::passed() const noexcept {
  return problems.empty() &&
         std::all_of(figures.begin(), figures.end(), [](const Figure& f) { return f.passed(); });
}

const Figure* CheckOutcome::find(const std::string& name) const noexcept {
  const auto it =
      std::find_if(figures.begin(), figures.end(), [&](const Figure& f) { return f.name == name; });
  return it == figures.end() ? nullptr : &*it;
}

}  // namespace rlw::conformance
