// json_writer.hpp — a small streaming JSON writer for the `rlw` tool's output. Numbers are printed
// in their shortest round-trip form; NaN and infinities (not JSON) become null. Strings are made
// printable first (rlw/core/printable_text.hpp): control characters and bytes that are not UTF-8
// become visible escapes, so the output is one line of valid JSON whatever a string held. (Reading JSON is
// done through protobuf's JSON mapping, never by hand.)
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace rlw::cli {

class JsonWriter {
 public:
  JsonWriter& beginObject();
  JsonWriter& endObject();
  JsonWriter& beginArray();
  JsonWriter& endArray();
  JsonWriter& key(std::string_view name);
  JsonWriter& value(double v);
  JsonWriter& value(std::int64_t v);
  JsonWriter& value(std::uint64_t v);
  JsonWriter& value(int v) { return value(static_cast<std::int64_t>(v)); }
  JsonWriter& value(bool v);
  JsonWriter& value(std::string_view v);
  JsonWriter& value(const char* v) { return value(std::string_view(v)); }
  JsonWriter& null();
  /// An array of numbers.
  JsonWriter& numbers(std::span<const double> values);
  /// Inserts already-formatted JSON as one value.
  JsonWriter& raw(std::string_view json);

  const std::string& str() const { return out_; }

 private:
  void separate();
  void appendString(std::string_view v);

  std::string out_;
  std::vector<bool> has_items_;
  bool after_key_ = false;
};

}  // namespace rlw::cli
