// png_image.cpp — camera images as PNG through libpng (png_image.hpp). libpng reports errors by
// longjmp to the setjmp in encodeWithLibpng: nothing there needs a destructor run, and no local is
// changed after the setjmp. Rows are filtered with Sub only and deflated at level 3: the camera's
// noise leaves little to gain from libpng's adaptive filters, which cost five times the time.
#include "png_image.hpp"

#include <csetjmp>
#include <vector>

#include <png.h>

namespace rlw::cli {
namespace {

void appendToString(png_structp png, png_bytep data, png_size_t length) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), length);
}

void flushNothing(png_structp /*png*/) {}

// Keeps libpng's message; the longjmp that follows returns to encodeWithLibpng.
void keepMessage(png_structp png, png_const_charp message) {
  *static_cast<std::string*>(png_get_error_ptr(png)) = message;
  png_longjmp(png, 1);
}

void ignoreWarning(png_structp /*png*/, png_const_charp /*message*/) {}

// false with `message` set when libpng fails.
bool encodeWithLibpng(const Image& image, png_bytepp rows, std::string& out, std::string& message) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &message, keepMessage, ignoreWarning);
  if (png == nullptr) {
    message = "cannot allocate the PNG writer";
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    message = "cannot allocate the PNG header";
    return false;
  }
  if (setjmp(png_jmpbuf(png)) != 0) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, &out, appendToString, flushNothing);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width_px), static_cast<png_uint_32>(image.height_px), 8,
               PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
  png_set_compression_level(png, 3);
  png_write_info(png, info);
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

Result<std::string> encodePng(const Image& image) {
  if (image.width_px <= 0 || image.height_px <= 0 ||
      image.pixels.size() != static_cast<std::size_t>(image.width_px) * static_cast<std::size_t>(image.height_px)) {
    return Error::format(ErrorKind::kInvalidArgument, "an image of {} x {} px with {} pixels cannot be saved",
                         image.width_px, image.height_px, image.pixels.size());
  }
  // libpng takes non-const rows but only reads them when writing.
  std::vector<png_bytep> rows(static_cast<std::size_t>(image.height_px));
  for (std::size_t v = 0; v < rows.size(); ++v) {
    rows[v] = const_cast<png_bytep>(image.pixels.data() + v * static_cast<std::size_t>(image.width_px));
  }
  std::string out;
  out.reserve(image.pixels.size() / 2);
  std::string message;
  if (!encodeWithLibpng(image, rows.data(), out, message)) {
    return Error::format(ErrorKind::kInternal, "libpng: {}", message);
  }
  return out;
}

}  // namespace rlw::cli
