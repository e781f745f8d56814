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
  std::vector<GLubyte> upload;  ///< setImage's rows, bottom up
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
  // Through GL, not into the buffer: Mesa draws into a colour buffer of its own and copies it
  // to ours when it finishes, so a picture written there would be lost under what is drawn
  // next (the HUD). glDrawPixels fills rows from the bottom up; the image's run from the top.
  std::vector<GLubyte>& rows = impl_->upload;
  rows.resize(img.rgba.size());
  const std::size_t stride = std::size_t(width_) * 4;
  for (int y = 0; y < height_; ++y)
    std::copy_n(img.rgba.begin() + std::ptrdiff_t(stride * y), stride,
                rows.begin() + std::ptrdiff_t(stride * (height_ - 1 - y)));
  glPushAttrib(GL_ENABLE_BIT | GL_PIXEL_MODE_BIT | GL_COLOR_BUFFER_BIT | GL_VIEWPORT_BIT);
  glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
  for (GLenum cap : {GL_DEPTH_TEST, GL_STENCIL_TEST, GL_BLEND, GL_LIGHTING, GL_TEXTURE_2D, GL_FOG,
                     GL_ALPHA_TEST})
    glDisable(cap);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelZoom(1.0f, 1.0f);
  // The raster position at the lower left corner: (-1, -1) under identity matrices and a
  // viewport of the whole buffer (the scene's may leave room for a panel).
  glViewport(0, 0, width_, height_);
  glMatrixMode(GL_PROJECTION);
  glPushMatrix();
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glPushMatrix();
  glLoadIdentity();
  glRasterPos2f(-1.0f, -1.0f);
  glDrawPixels(width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
  glPopMatrix();
  glMatrixMode(GL_PROJECTION);
  glPopMatrix();
  glMatrixMode(GL_MODELVIEW);
  glPopClientAttrib();
  glPopAttrib();
}

}  // namespace a3::app
