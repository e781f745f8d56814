#pragma once
// The cloth's checker texture: a GL texture object made on first use in the current context.

namespace a3::render {

/// Squares of two light greys (with a thin darker line on every edge), repeated `cells` times
/// across the unit (u, v) square: a square that turns into a rhombus shows shear, a longer one
/// shows stretch.
class CheckerTexture {
 public:
  static constexpr int kCells = 8;  ///< squares along each side of the cloth
  CheckerTexture() = default;
  CheckerTexture(const CheckerTexture&) = delete;
  CheckerTexture& operator=(const CheckerTexture&) = delete;
  ~CheckerTexture();

  /// Binds the texture to GL_TEXTURE_2D (creating it in the current context the first time).
  void bind();

 private:
  unsigned id_ = 0;
};

}  // namespace a3::render
