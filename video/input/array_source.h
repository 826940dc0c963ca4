#pragma once
#include <cstdint>
#include <memory>
#include <string>

#include "net/reference/host_tensor.h"
#include "video/input/stereo_source.h"

namespace bidacl::input {

// Frames the caller holds in memory (bidacl from Python): T × H × W × 3 RGB, row-major,
// uint8 or float32 on the uint8 scale (0..255). The memory is the caller's and must
// outlive every source and read made from it.
struct FrameArray {
  const std::uint8_t* bytes = nullptr;  // one of these two is set
  const float* floats = nullptr;
  int frames = 0, height = 0, width = 0;
  std::string name = "frames";  // for messages ("left", "right")

  // Throws naming the array and frame unless it holds frames whose values are finite
  // and within 0..255.
  void check() const;
  // Frame i as (3, H, W).
  ref::HostTensor frame(int i) const;
};

// Left and right arrays of one shape as a stereo video; frame i is named by its index
// (000000, 000001, …). Checks both (FrameArray::check).
std::unique_ptr<StereoSource> openArrays(FrameArray left, FrameArray right);

}  // namespace bidacl::input
