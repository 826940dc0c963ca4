#pragma once
#include <string>
#include <vector>

#include "net/reference/host_tensor.h"

namespace bidacl::input {

// Per-frame disparities a user brings to `bidacl stabilize` from their own stereo method:
// a directory of PFM (float pixels) or 16-bit KITTI PNG (disparity·256, 0 = invalid)
// files, frame i the i-th in natural order.
class DisparityFrames {
 public:
  explicit DisparityFrames(const std::string& dir);
  int frameCount() const { return static_cast<int>(files_.size()); }
  const std::string& path(int i) const { return files_.at(i); }
  // Frame i as (1, H, W) positive pixels, refused (naming the file) when its size is not
  // H×W or it holds negative or NaN values. Invalid pixels (KITTI's 0, PFM's ±inf:
  // io::readDisparityMap) are filled as SGBM's holes are (classic::fillInvalid): the stabilizer needs a
  // dense map.
  ref::HostTensor read(int i, int height, int width) const;

 private:
  std::vector<std::string> files_;
};

// A (1, H, W) disparity map as the stabilizer takes it: refused (naming `what`) when it
// holds negative, infinite or NaN values; invalid pixels (0) filled (classic::fillInvalid).
ref::HostTensor denseDisparity(ref::HostTensor disparity, const std::string& what);

}  // namespace bidacl::input
