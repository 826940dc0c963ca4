#pragma once
#include <string>

#include "net/reference/host_tensor.h"

namespace bidacl::io {

// Throws naming `what` (the file, and the frame where it helps), the first position and
// how many there are, when a (C, H, W) tensor holds NaN (requireNoNaN) or any
// non-finite value (requireFinite).
void requireNoNaN(const ref::HostTensor& t, const std::string& what);
void requireFinite(const ref::HostTensor& t, const std::string& what);

// A per-frame disparity map a user brings (eval's --predictions, stabilize's
// --disparity): PFM or KITTI 16-bit PNG by extension, (1, H, W). Where the format marks
// invalid pixels, they come back as 0, the value KITTI gives them: a PNG's 0, and a
// PFM's ±inf, which some tools write for pixels they have no disparity for. NaN marks
// nothing and is refused (README "Invalid values"). `frame` (≥ 0) is named in errors.
ref::HostTensor readDisparityMap(const std::string& path, int frame = -1);

}  // namespace bidacl::io
