// 16-bit grey PNG through libpng's classic API. libpng reports errors by
// longjmp; the decoding and encoding run in small functions that hold no C++
// objects across setjmp and return the message, which the callers turn into
// an InputError naming the file.

#include "engine/io/png16.h"

#include <png.h>

#include <bit>
#include <csetjmp>
#include <cstring>

#include "engine/core/error.h"
#include "engine/io/io_detail.h"

namespace headscan {

namespace {

struct PngState {
  const unsigned char* data = nullptr;
  std::size_t size = 0;
  std::size_t pos = 0;
  std::string* out = nullptr;  // writing
  char message[256] = {0};
};

void onError(png_structp png, png_const_charp msg) {
  auto* st = static_cast<PngState*>(png_get_error_ptr(png));
  std::snprintf(st->message, sizeof st->message, "%s", msg);
  png_longjmp(png, 1);
}

void onWarning(png_structp, png_const_charp) {}

void readBytes(png_structp png, png_bytep dst, png_size_t n) {
  auto* st = static_cast<PngState*>(png_get_io_ptr(png));
  if (st->size - st->pos < n) png_error(png, "truncated PNG data");
  std::memcpy(dst, st->data + st->pos, n);
  st->pos += n;
}

void writeBytes(png_structp png, png_bytep src, png_size_t n) {
  auto* st = static_cast<PngState*>(png_get_io_ptr(png));
  st->out->append(reinterpret_cast<const char*>(src), n);
}

void flushNothing(png_structp) {}

// Images above this many pixels are not depth frames; refusing them keeps a
// corrupt header from allocating gigabytes.
constexpr std::uint64_t kMaxPixels = 64ULL * 1024 * 1024;

// Returns "" on success, else the reason.
std::string decode(PngState& st, Gray16Image& img, std::vector<png_bytep>& rows) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &st, onError, onWarning);
  if (!png) return "out of memory";
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    return "out of memory";
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return std::string("corrupt or truncated PNG (") + st.message + ")";
  }
  png_set_read_fn(png, &st, readBytes);
  png_read_info(png, info);
  const png_uint_32 w = png_get_image_width(png, info);
  const png_uint_32 h = png_get_image_height(png, info);
  const int depth = png_get_bit_depth(png, info);
  const int type = png_get_color_type(png, info);
  if (type != PNG_COLOR_TYPE_GRAY || (depth != 8 && depth != 16)) {
    png_destroy_read_struct(&png, &info, nullptr);
    return "not a one-channel 8- or 16-bit grey image (colour type " + std::to_string(type) + ", " +
           std::to_string(depth) + " bits)";
  }
  if (static_cast<std::uint64_t>(w) * h > kMaxPixels || w == 0 || h == 0) {
    png_destroy_read_struct(&png, &info, nullptr);
    return "implausible image size " + std::to_string(w) + " x " + std::to_string(h);
  }
  if (depth == 16 && std::endian::native == std::endian::little) png_set_swap(png);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  img.width = static_cast<int>(w);
  img.height = static_cast<int>(h);
  img.pixels.assign(static_cast<std::size_t>(w) * h, 0);
  rows.resize(h);
  if (depth == 16) {
    for (png_uint_32 y = 0; y < h; ++y)
      rows[y] = reinterpret_cast<png_bytep>(img.pixels.data() + static_cast<std::size_t>(y) * w);
    png_read_image(png, rows.data());
  } else {
    // 8-bit: read into the upper half of the buffer, then widen in place
    // from the front (each 16-bit slot is written after its byte is read).
    auto* bytes = reinterpret_cast<png_bytep>(img.pixels.data());
    const std::size_t n = static_cast<std::size_t>(w) * h;
    png_bytep base = bytes + n;
    for (png_uint_32 y = 0; y < h; ++y)
      rows[y] = base + static_cast<std::size_t>(y) * w;
    png_read_image(png, rows.data());
    for (std::size_t i = 0; i < n; ++i)
      img.pixels[i] = base[i];
  }
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return "";
}

std::string encode(PngState& st, int width, int height, int depth, int colorType,
                   const unsigned char* data, std::size_t rowBytes, std::vector<png_bytep>& rows) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &st, onError, onWarning);
  if (!png) return "out of memory";
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    return "out of memory";
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return std::string("PNG encoding failed (") + st.message + ")";
  }
  png_set_write_fn(png, &st, writeBytes, flushNothing);
  // Depth frames are written at 30 Hz: the fastest zlib level compresses
  // them nearly as well as the default at a fraction of the time.
  png_set_compression_level(png, 1);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), depth,
               colorType, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  if (depth == 16 && std::endian::native == std::endian::little) png_set_swap(png);
  rows.resize(static_cast<std::size_t>(height));
  for (int y = 0; y < height; ++y)
    rows[static_cast<std::size_t>(y)] =
        const_cast<png_bytep>(data + static_cast<std::size_t>(y) * rowBytes);
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return "";
}

}  // namespace

Gray16Image readPng16(const std::filesystem::path& file) {
  const std::string bytes = io_detail::readFileBytes(file);
  if (bytes.size() < 8 || png_sig_cmp(reinterpret_cast<png_const_bytep>(bytes.data()), 0, 8) != 0)
    throw InputError(file, "not a PNG file (bad signature)");
  PngState st;
  st.data = reinterpret_cast<const unsigned char*>(bytes.data());
  st.size = bytes.size();
  Gray16Image img;
  std::vector<png_bytep> rows;
  const std::string err = decode(st, img, rows);
  if (!err.empty()) throw InputError(file, err);
  return img;
}

void writePng16(const std::filesystem::path& file, const Gray16Image& image, bool durable) {
  if (image.width <= 0 || image.height <= 0 ||
      image.pixels.size() != static_cast<std::size_t>(image.width) * image.height)
    throw InputError(file, "image size " + std::to_string(image.width) + " x " +
                               std::to_string(image.height) + " does not match its " +
                               std::to_string(image.pixels.size()) + " pixels");
  std::string out;
  out.reserve(image.pixels.size());
  PngState st;
  st.out = &out;
  std::vector<png_bytep> rows;
  const std::string err = encode(st, image.width, image.height, 16, PNG_COLOR_TYPE_GRAY,
                                 reinterpret_cast<const unsigned char*>(image.pixels.data()),
                                 static_cast<std::size_t>(image.width) * 2, rows);
  if (!err.empty()) throw InputError(file, err);
  io_detail::writeFileAtomic(file, out, durable);
}

void writePngRgb8(const std::filesystem::path& file, int width, int height,
                  const std::vector<std::uint8_t>& rgb) {
  if (width <= 0 || height <= 0 || rgb.size() != static_cast<std::size_t>(width) * height * 3)
    throw InputError(file, "image size " + std::to_string(width) + " x " + std::to_string(height) +
                               " does not match its " + std::to_string(rgb.size()) + " bytes");
  std::string out;
  PngState st;
  st.out = &out;
  std::vector<png_bytep> rows;
  const std::string err = encode(st, width, height, 8, PNG_COLOR_TYPE_RGB, rgb.data(),
                                 static_cast<std::size_t>(width) * 3, rows);
  if (!err.empty()) throw InputError(file, err);
  io_detail::writeFileAtomic(file, out, false);
}

}  // namespace headscan
