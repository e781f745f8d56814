#pragma once
// A GL context that draws into memory (OSMesa, software), for a3-headless and the snapshot
// tests. Only this class knows OSMesa: an EGL context could replace it behind the same calls.

#include <memory>
#include <vector>

#include "image.h"

namespace a3::app {

class OffscreenContext {
 public:
  /// Creates a width × height RGBA context with a 24-bit depth buffer and makes it current;
  /// throws std::runtime_error when OSMesa cannot.
  OffscreenContext(int width, int height);
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  /// Finishes drawing and returns the picture (rows from the top).
  render::Image image() const;
  /// Replaces the picture in the buffer (an averaged frame, for a HUD to be drawn over).
  void setImage(const render::Image& img);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int width_, height_;
};

}  // namespace a3::app
