// seam_file.cpp — seam-file JSON through protobuf's JSON mapping (rlw/io/seam_file.hpp). When the
// mapping refuses a file, the file is parsed again as plain JSON (google.protobuf.Value) only to
// say in plain words where it differs from the format: which point and field, what it holds, what
// is allowed — never the parser's own message ("Root element must be a message", "TYPE_DOUBLE").
#include "rlw/io/seam_file.hpp"

#include <cmath>
#include <cstdlib>

#include <google/protobuf/struct.pb.h>
#include <google/protobuf/util/json_util.h>

#include "rlw/core/input_limits.hpp"
#include "rlw/core/printable_text.hpp"
#include "rlw/io/text_io.hpp"
#include "rlw/seam.pb.h"

namespace rlw {
namespace {

using google::protobuf::Value;

constexpr std::string_view kFormat = R"({"points":[{"position_mm":[x,y,z],"normal":[nx,ny,nz]}, ...]})";

Result<Eigen::Vector3d> vector3(const google::protobuf::RepeatedField<double>& values, std::size_t point,
                                std::string_view field, double max_abs, std::string_view unit) {
  if (values.size() != 3) {
    return Error::format(ErrorKind::kInvalidArgument, "seam point {}: {} has {} values; give exactly 3", point,
                         field, values.size());
  }
  for (int k = 0; k < 3; ++k) {
    if (!(std::abs(values[k]) <= max_abs)) {  // also NaN
      return Error::format(ErrorKind::kInvalidArgument, "seam point {}: {}[{}] is {}; give a number in [{:g}, {:g}]{}",
                           point, field, k, values[k], -max_abs, max_abs, unit);
    }
  }
  return Eigen::Vector3d(values[0], values[1], values[2]);
}

// What a JSON value is, for a message: "a list", "the string \"abc\"", "the number 3".
std::string describe(const Value& v) {
  switch (v.kind_case()) {
    case Value::kNullValue: return "null";
    case Value::kNumberValue: return fmt::format("the number {}", v.number_value());
    case Value::kStringValue: {
      std::string text = v.string_value().substr(0, 40);
      if (v.string_value().size() > 40) text += "...";
      return fmt::format("the text \"{}\"", printableText(text));
    }
    case Value::kBoolValue: return v.bool_value() ? "true" : "false";
    case Value::kStructValue: return "an object";
    case Value::kListValue: return "a list";
    case Value::KIND_NOT_SET: break;
  }
  return "empty";
}

// Whether protobuf's JSON mapping takes `v` for a double: a number, or a string holding one
// ("1.5", "NaN", "Infinity").
bool isDouble(const Value& v) {
  if (v.kind_case() == Value::kNumberValue) return true;
  if (v.kind_case() != Value::kStringValue) return false;
  const std::string& s = v.string_value();
  if (s == "NaN" || s == "Infinity" || s == "-Infinity") return true;
  char* end = nullptr;
  (void)std::strtod(s.c_str(), &end);
  return !s.empty() && end == s.c_str() + s.size();
}

// The first place where `root` is not a seam file, in plain words; empty when none is found.
std::string firstDifference(const Value& root) {
  if (root.kind_case() != Value::kStructValue) {
    return fmt::format("the file holds {}, not an object; a seam file is {}", describe(root), kFormat);
  }
  for (const auto& [key, value] : root.struct_value().fields()) {
    if (key != "points") {
      return fmt::format("unknown field \"{}\" at the top; a seam file is {}", printableText(key), kFormat);
    }
    if (value.kind_case() == Value::kNullValue) continue;
    if (value.kind_case() != Value::kListValue) {
      return fmt::format("\"points\" is {}; give a list of points", describe(value));
    }
    const auto& points = value.list_value().values();
    for (int i = 0; i < points.size(); ++i) {
      const Value& point = points[i];
      if (point.kind_case() != Value::kStructValue) {
        return fmt::format("seam point {} is {}; give {{\"position_mm\":[x,y,z],\"normal\":[nx,ny,nz]}}", i,
                           describe(point));
      }
      for (const auto& [field, values] : point.struct_value().fields()) {
        const bool position = field == "position_mm" || field == "positionMm";
        if (!position && field != "normal") {
          return fmt::format("seam point {}: unknown field \"{}\"; a point has \"position_mm\" and \"normal\"", i,
                             printableText(field));
        }
        const std::string_view name = position ? "position_mm" : "normal";
        const std::string_view unit = position ? " in mm" : "";
        if (values.kind_case() == Value::kNullValue) continue;
        if (values.kind_case() != Value::kListValue) {
          return fmt::format("seam point {}: {} is {}; give a list of 3 numbers{}", i, name, describe(values),
                             unit);
        }
        const auto& items = values.list_value().values();
        for (int k = 0; k < items.size(); ++k) {
          if (!isDouble(items[k])) {
            return fmt::format("seam point {}: {}[{}] is {}; give a number{}", i, name, k, describe(items[k]),
                               unit);
          }
        }
      }
    }
  }
  return {};
}

// The first line of a parser's message, made printable (for what the plain-word diagnosis missed).
std::string firstLine(std::string_view message) {
  return printableText(message.substr(0, message.find('\n')));
}

Error notASeamFile(std::string_view json, std::string_view parser_message) {
  if (const std::size_t bad = firstInvalidUtf8(json); bad != std::string_view::npos) {
    return Error::format(ErrorKind::kParse, "the seam file is not UTF-8 text: byte {} is {}; JSON is UTF-8", bad,
                         printableText(json.substr(bad, 1)));
  }
  Value root;
  const auto status =
      google::protobuf::util::JsonStringToMessage(google::protobuf::StringPiece(json.data(), json.size()), &root);
  if (!status.ok()) {
    if (json.find_first_not_of(" \t\r\n") == std::string_view::npos) {
      return Error::format(ErrorKind::kParse, "the seam file is empty; expected {}", kFormat);
    }
    return Error::format(ErrorKind::kParse, "the seam file is not valid JSON ({}); expected {}",
                         firstLine(std::string(status.message())), kFormat);
  }
  const std::string difference = firstDifference(root);
  if (!difference.empty()) return Error(ErrorKind::kParse, difference);
  return Error::format(ErrorKind::kParse, "not a seam file ({}); expected {}", firstLine(parser_message), kFormat);
}

}  // namespace

Result<std::vector<SeamBasePoint>> parseSeamPointsJson(std::string_view json) {
  proto::SeamPoints message;
  google::protobuf::util::JsonParseOptions options;
  options.ignore_unknown_fields = false;
  const auto status = google::protobuf::util::JsonStringToMessage(
      google::protobuf::StringPiece(json.data(), json.size()), &message, options);
  if (!status.ok()) return notASeamFile(json, std::string(status.message()));
  std::vector<SeamBasePoint> points;
  points.reserve(static_cast<std::size_t>(message.points_size()));
  for (int i = 0; i < message.points_size(); ++i) {
    const auto index = static_cast<std::size_t>(i);
    const Result<Eigen::Vector3d> p =
        vector3(message.points(i).position_mm(), index, "position_mm", kMaxCoordinateMm, " mm");
    if (!p.ok()) return p.error();
    // A normal is a direction: any finite length is scaled to 1 (SeamModel); the bound only keeps
    // the arithmetic finite.
    const Result<Eigen::Vector3d> n = vector3(message.points(i).normal(), index, "normal", 1e6, "");
    if (!n.ok()) return n.error();
    points.push_back({*p, *n});
  }
  return points;
}

Result<std::vector<SeamBasePoint>> readSeamFile(const std::string& path) {
  const Result<std::string> text = readTextFile(path, kMaxSeamFileBytes, "seam file");
  if (!text.ok()) return text.error();
  Result<std::vector<SeamBasePoint>> points = parseSeamPointsJson(*text);
  if (!points.ok()) {
    return Error::format(points.error().kind(), "seam file '{}': {}", printableText(path), points.error().message());
  }
  return points;
}

std::string seamPointsToJson(std::span<const SeamBasePoint> points) {
  proto::SeamPoints message;
  for (const SeamBasePoint& p : points) {
    proto::SeamBasePoint* out = message.add_points();
    for (int k = 0; k < 3; ++k) out->add_position_mm(p.position_mm[k]);
    for (int k = 0; k < 3; ++k) out->add_normal(p.normal[k]);
  }
  google::protobuf::util::JsonPrintOptions options;
  options.preserve_proto_field_names = true;
  std::string json;
  const auto status = google::protobuf::util::MessageToJsonString(message, &json, options);
  (void)status;  // printing a well-formed message cannot fail
  return json;
}

}  // namespace rlw
