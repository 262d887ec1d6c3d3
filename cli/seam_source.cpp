// seam_source.cpp — --seam / --seam-file (seam_source.hpp).
#include "seam_source.hpp"

#include "rlw/io/seam_file.hpp"

namespace rlw::cli {

Result<std::shared_ptr<const SeamModel>> loadSeam(const Arguments& args) {
  Result<std::vector<SeamBasePoint>> points = Error(ErrorKind::kInternal, "neither --seam nor --seam-file");
  if (const auto name = args.value("seam")) {
    const Result<StandardSeam> seam = standardSeamFromName(*name);
    if (!seam.ok()) return seam.error();
    points = standardSeamPoints(*seam, StandardSeamParameters{});
  } else if (const auto file = args.value("seam-file")) {
    points = readSeamFile(*file);
  }
  if (!points.ok()) return points.error();
  Result<SeamModel> model = SeamModel::create(std::move(*points));
  if (!model.ok()) return model.error();
  return std::make_shared<const SeamModel>(std::move(*model));
}

}  // namespace rlw::cli
