#include "antialias.h"

#include <stdexcept>

namespace a3::render {

View jittered(const View& view, double dx, double dy) {
  View v = view;
  Eigen::Matrix4d shift = Eigen::Matrix4d::Identity();
  shift(0, 3) = 2.0 * dx / view.width;
  shift(1, 3) = 2.0 * dy / view.height;
  v.projection = shift * view.projection;
  return v;
}

void Accumulator::add(const Image& img) {
  if (count_ == 0) {
    width_ = img.width;
    height_ = img.height;
    sum_.assign(img.rgba.size(), 0);
  } else if (img.width != width_ || img.height != height_) {
    throw std::invalid_argument("Accumulator: pictures of different sizes");
  }
  for (std::size_t k = 0; k < sum_.size(); ++k) sum_[k] += img.rgba[k];
  ++count_;
}

Image Accumulator::average() const {
  Image img;
  img.width = width_;
  img.height = height_;
  img.rgba.resize(sum_.size());
  const std::uint32_t half = std::uint32_t(count_ / 2), n = std::uint32_t(count_ > 0 ? count_ : 1);
  for (std::size_t k = 0; k < sum_.size(); ++k) img.rgba[k] = std::uint8_t((sum_[k] + half) / n);
  return img;
}

}  // namespace a3::render
