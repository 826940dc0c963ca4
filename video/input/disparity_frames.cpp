#include "video/input/disparity_frames.h"

#include <cmath>
#include <stdexcept>

#include "video/classic/sgbm.h"
#include "video/io/disparity_file.h"
#include "video/io/frame_list.h"

namespace bidacl::input {

DisparityFrames::DisparityFrames(const std::string& dir) : files_(io::listFrames(dir, {".pfm", ".png"})) {}

ref::HostTensor DisparityFrames::read(int i, int height, int width) const {
  const std::string& file = path(i);
  ref::HostTensor d = io::readDisparityMap(file, i);
  if (d.shape != ocl::Shape{1, height, width})
    throw std::runtime_error(file + ": a disparity map of " + ocl::shapeString(d.shape) + ", the left frames are " +
                             ocl::shapeString({1, height, width}));
  return denseDisparity(std::move(d), file);
}

ref::HostTensor denseDisparity(ref::HostTensor d, const std::string& what) {
  ref::HostTensor valid(d.shape);
  for (size_t k = 0; k < d.data.size(); ++k) {
    const float v = d.data[k];
    if (!std::isfinite(v)) throw std::runtime_error(what + ": holds infinite or NaN disparities");
    if (v < 0)
      throw std::runtime_error(what + ": holds negative disparities (" + std::to_string(v) +
                               "); bidacl stabilize takes positive ones");
    valid.data[k] = v > 0 ? 1.f : 0.f;
  }
  return classic::fillInvalid(d, valid);
}

}  // namespace bidacl::input
