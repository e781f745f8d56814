#include "image.h"

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>


namespace a3::render {

bool writePng(const std::string& path, const Image& img) {
  if (img.width <= 0 || img.height <= 0) return false;
  return stbi_write_png(path.c_str(), img.width, img.height, 4, img.rgba.data(),
                        img.width * 4) != 0;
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
