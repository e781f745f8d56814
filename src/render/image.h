#pragma once
// An RGBA image in memory, rows from the top, and its PNG file.

#include <cstdint>
#include <string>
#include <vector>

namespace a3::render {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  ///< width × height × 4 bytes, first row = top of the picture

  const std::uint8_t* pixel(int x, int y) const { return &rgba[4 * (std::size_t(y) * width + x)]; }
};

/// Reads the current GL framebuffer (glReadPixels, whose rows go up) into a top-down image.
/// (In framebuffer.cpp: the only GL call here, so PNG files can be used without GL.)
Image readFramebuffer(int width, int height);

/// Writes img as a PNG file, whole or not at all (io::OutputFile); throws io::OutputError
/// "cannot write WHAT 'PATH': REASON" when it cannot.
void savePng(const std::string& path, const Image& img, const std::string& what = "PNG file");
/// savePng, reporting failure as false.
bool writePng(const std::string& path, const Image& img);

/// Reads a PNG as RGBA; an empty image when the file is missing or not a PNG.
Image readPng(const std::string& path);

}  // namespace a3::render
