// seam_commands.cpp — `rlw seam points`: the base points of a standard seam in the robot base
// frame (sdk seam area; thesis 3.5.1, 5.4).
#include "batch.hpp"
#include "rlw/io/seam_file.hpp"
#include "rlw/seam/standard_seam.hpp"

namespace rlw::cli {
namespace seam_points_command {

constexpr OptionSpec kOptions[] = {
    {"seam", true, "line, corner, sine, curved or curved-sine"},
    {"spacing-mm", true, "largest distance between base points (default 2)"},
};

int run(const Arguments& args, Io& io) {
  const auto name = args.value("seam");
  if (!name) return reportError(io, "seam points", Error(ErrorKind::kInvalidArgument, "--seam NAME is required; names: line, corner, sine, curved, curved-sine"));
  const Result<StandardSeam> seam = standardSeamFromName(*name);
  if (!seam.ok()) return reportError(io, "seam points", seam.error(), true);
  StandardSeamParameters params;
  const Result<double> spacing = args.number("spacing-mm", params.spacing_mm);
  if (!spacing.ok()) return reportError(io, "seam points", spacing.error(), true);
  params.spacing_mm = *spacing;
  const Result<std::vector<SeamBasePoint>> points = standardSeamPoints(*seam, params);
  if (!points.ok()) return reportError(io, "seam points", points.error(), true);
  return runSingle(io, "seam points", seamPointsToJson(*points));
}

}  // namespace seam_points_command

const Command kSeamPointsCommand = {
    "seam points", "base points of a standard seam in the robot base frame",
    "rlw seam points --seam line|corner|sine|curved|curved-sine [--spacing-mm S]",
    "Prints {\"points\":[{\"position_mm\":[x,y,z],\"normal\":[nx,ny,nz]}, ...]} in the robot base\n"
    "frame: the seam's base points and unit outward surface normals. The dimensions and the\n"
    "placement of each seam are in docs/seam.md. The output is a valid --seam-file.",
    seam_points_command::kOptions, seam_points_command::run};

}  // namespace rlw::cli
