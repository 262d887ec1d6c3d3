// seam_source.hpp — the seam a command works on: a standard seam by name (--seam) or a seam file
// (--seam-file), exactly one of the two; and the options that name them, shared by the commands.
#pragma once

#include <memory>

#include "arguments.hpp"
#include "rlw/core/result.hpp"
#include "rlw/seam/seam_model.hpp"
#include "rlw/seam/standard_seam.hpp"

namespace rlw::cli {

/// --seam NAME: a standard seam (line, corner, sine, curved, curved-sine), checked when parsed.
inline constexpr OptionSpec kSeamNameOption = OptionSpec::text(
    "seam", "a standard seam: line, corner, sine, curved or curved-sine", checkWith<standardSeamFromName>);

/// --seam-file FILE: a seam file in the format `rlw seam points` prints.
inline constexpr OptionSpec kSeamFileOption =
    OptionSpec::inputFile("seam-file", "a seam file in the format `rlw seam points` prints");

/// The rule of the two: exactly one.
inline constexpr OptionRule kOneSeamSource = {OptionRule::Kind::kExactlyOne, "seam", "seam-file"};

/// Builds the SeamModel that --seam NAME or --seam-file FILE names (the option layer has checked
/// that exactly one is given). The errors of reading the file and of SeamModel::create.
Result<std::shared_ptr<const SeamModel>> loadSeam(const Arguments& args);

}  // namespace rlw::cli
