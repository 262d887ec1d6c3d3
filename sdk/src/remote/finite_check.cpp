// finite_check.cpp — the first non-finite number of a message, by reflection (finite_check.hpp).
// The path is built only for the field found, on the way back up.
#include "finite_check.hpp"

#include <cmath>
#include <string>
#include <vector>

#include <google/protobuf/descriptor.h>

namespace rlw::remote::detail {
namespace {

using google::protobuf::FieldDescriptor;
using google::protobuf::Message;
using google::protobuf::Reflection;

// The name of a field, with its index when repeated, in front of what lies below it.
void prepend(std::string& path, const FieldDescriptor& field, int index) {
  std::string head = field.name();
  if (index >= 0) head += "[" + std::to_string(index) + "]";
  path = path.empty() ? head : head + "." + path;
}

bool nonFinite(double v) { return !std::isfinite(v); }

// True when a non-finite number was found: its path below `message` and its value.
bool find(const Message& message, std::string& path, double& value) {
  const Reflection& reflection = *message.GetReflection();
  std::vector<const FieldDescriptor*> fields;
  reflection.ListFields(message, &fields);
  for (const FieldDescriptor* field : fields) {
    const FieldDescriptor::CppType type = field->cpp_type();
    if (type != FieldDescriptor::CPPTYPE_DOUBLE && type != FieldDescriptor::CPPTYPE_FLOAT &&
        type != FieldDescriptor::CPPTYPE_MESSAGE) {
      continue;
    }
    const int n = field->is_repeated() ? reflection.FieldSize(message, field) : 1;
    for (int i = 0; i < n; ++i) {
      const int index = field->is_repeated() ? i : -1;
      bool found = false;
      if (type == FieldDescriptor::CPPTYPE_DOUBLE) {
        value = field->is_repeated() ? reflection.GetRepeatedDouble(message, field, i)
                                     : reflection.GetDouble(message, field);
        found = nonFinite(value);
      } else if (type == FieldDescriptor::CPPTYPE_FLOAT) {
        value = static_cast<double>(field->is_repeated() ? reflection.GetRepeatedFloat(message, field, i)
                                                         : reflection.GetFloat(message, field));
        found = nonFinite(value);
      } else {
        const Message& sub = field->is_repeated() ? reflection.GetRepeatedMessage(message, field, i)
                                                  : reflection.GetMessage(message, field);
        found = find(sub, path, value);
      }
      if (found) {
        prepend(path, *field, index);
        return true;
      }
    }
  }
  return false;
}

}  // namespace

Status checkFinite(const Message& message) {
  std::string path;
  double value = 0.0;
  if (!find(message, path, value)) return {};
  return Error::format(ErrorKind::kInvalidArgument, "{} is {}: every number must be finite", path, value);
}

}  // namespace rlw::remote::detail
