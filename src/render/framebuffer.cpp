#include <GL/gl.h>

#include <algorithm>

#include "image.h"

namespace a3::render {

Image readFramebuffer(int width, int height) {
  Image img;
  img.width = width;
  img.height = height;
  img.rgba.resize(std::size_t(width) * height * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
  // Blending also blends the alpha channel; the picture itself is opaque.
  for (std::size_t p = 3; p < img.rgba.size(); p += 4) img.rgba[p] = 255;
  // GL's first row is the bottom one.
  const std::size_t row = std::size_t(width) * 4;
  for (int y = 0; y < height / 2; ++y)
    std::swap_ranges(img.rgba.begin() + y * row, img.rgba.begin() + (y + 1) * row,
                     img.rgba.begin() + (height - 1 - y) * row);
  return img;
}

}  // namespace a3::render
