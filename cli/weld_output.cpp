// weld_output.cpp — the --robot-errors names and the weld statistics as JSON (weld_output.hpp).
#include "weld_output.hpp"

namespace rlw::cli {

Result<ActualModelKind> robotErrorsFromName(std::string_view name) {
  if (name == "none") return ActualModelKind::kNominal;
  const Result<ActualModelKind> kind = actualModelKindFromName(name);
  if (!kind.ok() || *kind == ActualModelKind::kNominal) {
    return Error::format(ErrorKind::kNotFound,
                         "unknown robot errors '{}'; allowed: none, encoder-offsets, arm-lengths, link-angles", name);
  }
  return kind;
}

std::string_view robotErrorsName(ActualModelKind kind) noexcept {
  return kind == ActualModelKind::kNominal ? "none" : toString(kind);
}

void writeErrorStatistics(JsonWriter& w, std::string_view key, const ErrorStatistics& s) {
  w.key(key).beginObject();
  w.key("max").value(s.max_mm);
  w.key("rms").value(s.rms_mm);
  w.key("p95").value(s.p95_mm);
  w.endObject();
}

Status requireScored(const WeldScore& score) {
  if (score.lateral.samples > 0) return {};
  return Error::format(ErrorKind::kInconclusive,
                       "none of the {} focal points of the weld lies on the true seam (all beyond its ends): "
                       "nothing to score",
                       score.samples);
}

void writeError(JsonWriter& w, const Error& error) {
  w.key("error").beginObject();
  w.key("kind").value(toString(error.kind()));
  w.key("message").value(error.message());
  w.endObject();
}

}  // namespace rlw::cli
