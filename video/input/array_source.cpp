#include "video/input/array_source.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace bidacl::input {
namespace {

std::string shapeOf(const FrameArray& a) {
  return "(" + std::to_string(a.frames) + ", " + std::to_string(a.height) + ", " + std::to_string(a.width) + ", 3)";
}

class ArraySource : public StereoSource {
 public:
  ArraySource(FrameArray left, FrameArray right) : left_(std::move(left)), right_(std::move(right)) {
    left_.check();
    right_.check();
    if (left_.frames != right_.frames || left_.height != right_.height || left_.width != right_.width)
      throw std::invalid_argument(left_.name + " is " + shapeOf(left_) + " but " + right_.name + " is " +
                                  shapeOf(right_) + "; they must be alike");
    height_ = left_.height;
    width_ = left_.width;
  }
  int frameCount() const override { return left_.frames; }
  std::pair<ref::HostTensor, ref::HostTensor> read(int i) override { return {left_.frame(i), right_.frame(i)}; }
  std::string frameName(int i) const override {
    char name[16];
    std::snprintf(name, sizeof name, "%06d", i);
    return name;
  }

 private:
  FrameArray left_, right_;
};

}  // namespace

void FrameArray::check() const {
  if (frames < 1 || height < 1 || width < 1)
    throw std::invalid_argument(name + " is " + shapeOf(*this) + "; it must hold at least one frame of one pixel");
  if (!floats) return;
  const size_t n = static_cast<size_t>(frames) * height * width * 3;
  for (size_t k = 0; k < n; ++k)
    if (!(floats[k] >= 0.f && floats[k] <= 255.f))  // NaN fails both
      throw std::invalid_argument(name + ": frame " + std::to_string(k / (n / frames)) + " holds " +
                                  std::to_string(floats[k]) + "; images are RGB on the uint8 scale, 0..255");
}

ref::HostTensor FrameArray::frame(int i) const {
  if (i < 0 || i >= frames) throw std::out_of_range(name + ": no frame " + std::to_string(i));
  const size_t plane = static_cast<size_t>(height) * width, first = static_cast<size_t>(i) * plane * 3;
  ref::HostTensor t({3, height, width});
  for (size_t p = 0; p < plane; ++p)
    for (size_t c = 0; c < 3; ++c)
      t.data[c * plane + p] = floats ? floats[first + 3 * p + c] : static_cast<float>(bytes[first + 3 * p + c]);
  return t;
}

std::unique_ptr<StereoSource> openArrays(FrameArray left, FrameArray right) {
  return std::make_unique<ArraySource>(std::move(left), std::move(right));
}

}  // namespace bidacl::input
