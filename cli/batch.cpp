// batch.cpp — line-by-line batch mode and single-shot output (batch.hpp).
#include "batch.hpp"

#include <istream>
#include <ostream>

#include "json_writer.hpp"
#include "rlw/core/input_limits.hpp"
#include "rlw/core/printable_text.hpp"
#include "rlw/io/text_io.hpp"

namespace rlw::cli {

std::string errorJson(const Error& error) {
  JsonWriter w;
  w.beginObject().key("error").beginObject();
  w.key("kind").value(toString(error.kind()));
  w.key("message").value(printableText(error.message()));
  w.endObject().endObject();
  return w.str();
}

int runBatch(Io& io, std::string_view words, const std::function<Result<std::string>(std::string_view)>& one) {
  int code = kExitOk;
  std::string line;
  std::size_t number = 0;
  for (;;) {
    const Result<bool> read = readBoundedLine(io.in, line, kMaxInputLineBytes);
    if (read.ok() && !*read) break;
    ++number;
    if (!read.ok()) {
      // Too long or unreadable: its place in the output, then the end of the batch.
      printLine(io, errorJson(read.error()));
      io.err << "rlw " << words << ": line " << number << ": " << printableText(read.error().describe())
             << "; the batch stops here\n";
      return kExitFailed;
    }
    std::string_view text = line;
    while (!text.empty() && (text.back() == '\r' || text.back() == ' ' || text.back() == '\t')) text.remove_suffix(1);
    while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
    if (text.empty() || text.front() == '#') continue;
    const Result<std::string> json = one(text);
    if (json.ok()) {
      if (!printLine(io, *json)) return kExitFailed;
    } else {
      if (!printLine(io, errorJson(json.error()))) return kExitFailed;
      io.err << "rlw " << words << ": line " << number << ": " << printableText(json.error().describe()) << '\n';
      code = kExitFailed;
    }
  }
  return code;
}

int runSingle(Io& io, std::string_view words, const Result<std::string>& json) {
  if (!json.ok()) return reportError(io, words, json.error());
  printLine(io, *json);
  return kExitOk;
}

}  // namespace rlw::cli
