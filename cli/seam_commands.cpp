// seam_commands.cpp — `rlw seam points`: the base points of a standard seam in the robot base
// frame (sdk seam area; thesis 3.5.1, 5.4).
#include "batch.hpp"
#include "rlw/io/seam_file.hpp"
#include "seam_source.hpp"

namespace rlw::cli {
namespace seam_points_command {

constexpr OptionSpec kOptions[] = {
    kSeamNameOption.mandatory(),
    OptionSpec::number("spacing-mm", "largest distance between base points")
        .within(Range::closed(0.01, 10.0), "mm",
                "finer than the sensor's 12.5 µm resolution adds nothing; coarser than a tenth of the sine "
                "seams' 100 mm wavelength loses their shape")
        .byDefault("2"),
};

int run(const Arguments& args, Io& io) {
  const Result<StandardSeam> seam = standardSeamFromName(*args.value("seam"));
  if (!seam.ok()) return reportError(io, "seam points", seam.error());
  StandardSeamParameters params;
  params.spacing_mm = args.number("spacing-mm");
  const Result<std::vector<SeamBasePoint>> points = standardSeamPoints(*seam, params);
  if (!points.ok()) return reportError(io, "seam points", points.error());
  return runSingle(io, "seam points", seamPointsToJson(*points));
}

}  // namespace seam_points_command

const Command kSeamPointsCommand = {
    "seam points", "base points of a standard seam in the robot base frame",
    "rlw seam points --seam line|corner|sine|curved|curved-sine [--spacing-mm S]",
    "Prints {\"points\":[{\"position_mm\":[x,y,z],\"normal\":[nx,ny,nz]}, ...]} in the robot base\n"
    "frame: the seam's base points and unit outward surface normals. The dimensions and the\n"
    "placement of each seam are in docs/seam.md. The output is a valid --seam-file (at 0.01 mm,\n"
    "the finest spacing, up to 2.8 MiB and about a second).",
    seam_points_command::kOptions, seam_points_command::run};

}  // namespace rlw::cli
