// png_image.hpp — a camera image (rlw::Image, 8-bit grayscale) as a PNG file's bytes, for
// `rlw sim calibrate --save-images` (thesis 4.2.2, 4.4.2: the coaxial camera's images). The
// encoding is libpng's (Debian libpng-dev), a well-kept library: nothing of PNG is written by hand.
#pragma once

#include <string>

#include "rlw/core/result.hpp"
#include "rlw/interfaces/i_camera.hpp"

namespace rlw::cli {

/// The PNG of `image`, one gray channel. kInvalidArgument for an empty image or one whose pixels do
/// not fill width × height; kInternal when libpng refuses it (its message).
Result<std::string> encodePng(const Image& image);

}  // namespace rlw::cli
