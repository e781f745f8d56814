#include "image.h"

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include <string>

#include "output_file.h"

namespace a3::render {

namespace {
// stb hands the encoded bytes to this C callback: nothing may throw through it.
struct Encoded {
  std::string bytes;
  bool failed = false;
};
extern "C" void appendEncoded(void* context, void* data, int size) {
  auto* out = static_cast<Encoded*>(context);
  try {
    out->bytes.append(static_cast<const char*>(data), static_cast<std::size_t>(size));
  } catch (...) {
    out->failed = true;
  }
}
}  // namespace

void savePng(const std::string& path, const Image& img, const std::string& what) {
  const std::size_t expected =
      4 * std::size_t(img.width > 0 ? img.width : 0) * std::size_t(img.height > 0 ? img.height : 0);
  if (expected == 0 || img.rgba.size() != expected)
    throw io::OutputError("cannot write " + what + " '" + path + "': the image is empty");
  // Encoded in memory first, then written through one checked file (stbi_write_png would
  // ignore write errors and leave a truncated file).
  Encoded png;
  if (!stbi_write_png_to_func(appendEncoded, &png, img.width, img.height, 4, img.rgba.data(),
                              img.width * 4) ||
      png.failed)
    throw io::OutputError("cannot write " + what + " '" + path + "': out of memory");
  io::OutputFile file(path, what);
  file.write(png.bytes.data(), png.bytes.size());
  file.commit();
}

bool writePng(const std::string& path, const Image& img) {
  try {
    savePng(path, img);
    return true;
  } catch (const io::OutputError&) {
    return false;
  }
}

Image readPng(const std::string& path) {
  Image img;
  int w = 0, h = 0, channels = 0;
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &channels, 4);
  if (!data) return img;
  img.width = w;
  img.height = h;
  img.rgba.assign(data, data + std::size_t(w) * h * 4);
  stbi_image_free(data);
  return img;
}

}  // namespace a3::render
