// finite_check.hpp — every number of a request must be finite: the first NaN or infinity in a
// message, with the path of its field ("robot_move_linear.motion.linear_velocity_mm_s"), by
// protobuf reflection over every double and float field, so that a field added to the schema is
// covered without a line here (docs/protocol.md, "Bad input").
#pragma once

#include <google/protobuf/message.h>

#include "rlw/core/result.hpp"

namespace rlw::remote::detail {

/// kInvalidArgument naming the first field that holds NaN or an infinity, and its value.
Status checkFinite(const google::protobuf::Message& message);

}  // namespace rlw::remote::detail
