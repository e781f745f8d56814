#include "checker_texture.h"

#include <GL/gl.h>

#include <cstdint>
#include <vector>

namespace a3::render {

namespace {
constexpr int kTexels = 32;  // per square; a power of two, as GL 1.x wants
}

CheckerTexture::~CheckerTexture() {
  // The context may be gone already (a window closed): only a live name is deleted.
  if (id_ != 0 && glIsTexture(id_)) glDeleteTextures(1, &id_);
}

void CheckerTexture::bind() {
  if (id_ != 0) {
    glBindTexture(GL_TEXTURE_2D, id_);
    return;
  }
  // Two squares per period: the texture covers 2 × 2 squares and repeats kCells / 2 times.
  const int size = 2 * kTexels;
  std::vector<std::uint8_t> rgb(std::size_t(size) * size * 3);
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const bool odd = (x / kTexels + y / kTexels) % 2 != 0;
      const bool edge = x % kTexels == 0 || y % kTexels == 0;
      // Warm and cool light tints, so that the squares read under any shading.
      const std::uint8_t c[3] = {std::uint8_t(odd ? 150 : 240), std::uint8_t(odd ? 170 : 236),
                                 std::uint8_t(odd ? 215 : 222)};
      for (int k = 0; k < 3; ++k)
        rgb[3 * (std::size_t(y) * size + x) + k] = std::uint8_t(edge ? c[k] * 3 / 5 : c[k]);
    }
  }
  glGenTextures(1, &id_);
  glBindTexture(GL_TEXTURE_2D, id_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, size, size, 0, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
}

}  // namespace a3::render
