#include "offscreen_context.h"

#include <GL/osmesa.h>
#include <sys/mman.h>

#include <algorithm>
#include <cstddef>
#include <new>
#include <stdexcept>
#include <string>

namespace a3::app {

namespace {

// Mesa does not check every allocation of its own: short of address space (ulimit -v) it
// crashes in the first draw. So the address space a picture will take, Mesa's fixed part and
// a share per pixel of the buffers it and the frame's passes use (measured from 64 x 64 to
// 8192 x 8192, docs/usage.md), is reserved for a moment before the context is made: a refusal
// is std::bad_alloc, which the programs report as out of memory, with what to try.
constexpr std::size_t kFixedBytes = std::size_t(512) << 20;
constexpr std::size_t kBytesPerPixel = 40;

void checkAddressSpace(int width, int height) {
  const std::size_t bytes = kFixedBytes + kBytesPerPixel * std::size_t(width) * height;
  // PROT_NONE and MAP_NORESERVE: counted against the address-space limit, never touched.
  void* p = ::mmap(nullptr, bytes, PROT_NONE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
  if (p == MAP_FAILED) throw std::bad_alloc();
  ::munmap(p, bytes);
}

}  // namespace

struct OffscreenContext::Impl {
  OSMesaContext context = nullptr;
  std::vector<GLubyte> buffer;
};

OffscreenContext::OffscreenContext(int width, int height)
    : impl_(std::make_unique<Impl>()), width_(width), height_(height) {
  if (width < 1 || height < 1) throw std::runtime_error("offscreen image must be at least 1x1");
  checkAddressSpace(width, height);
  // RGBA colour, 24-bit depth, an 8-bit stencil (the shadows darken each floor pixel once), no
  // accumulation buffer, no shared context.
  impl_->context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!impl_->context) throw std::runtime_error("cannot create an OSMesa context");
  impl_->buffer.resize(std::size_t(width) * height * 4);
  if (!OSMesaMakeCurrent(impl_->context, impl_->buffer.data(), GL_UNSIGNED_BYTE, width, height)) {
    OSMesaDestroyContext(impl_->context);
    throw std::runtime_error("cannot make the OSMesa context current at " + std::to_string(width) +
                             "x" + std::to_string(height));
  }
  // Rows of the buffer from the top of the picture down, as PNG stores them.
  OSMesaPixelStore(OSMESA_Y_UP, 0);
}

OffscreenContext::~OffscreenContext() {
  OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
  if (impl_->context) OSMesaDestroyContext(impl_->context);
}

render::Image OffscreenContext::image() const {
  glFinish();
  render::Image img;
  img.width = width_;
  img.height = height_;
  img.rgba.assign(impl_->buffer.begin(), impl_->buffer.end());
  // Blending (shadows, trails, HUD panels) also blends the alpha channel; the picture itself
  // is opaque.
  for (std::size_t p = 3; p < img.rgba.size(); p += 4) img.rgba[p] = 255;
  return img;
}

void OffscreenContext::setImage(const render::Image& img) {
  if (img.width != width_ || img.height != height_ || img.rgba.size() != impl_->buffer.size())
    throw std::runtime_error("offscreen image of the wrong size");
  glFinish();
  std::copy(img.rgba.begin(), img.rgba.end(), impl_->buffer.begin());
}

}  // namespace a3::app
