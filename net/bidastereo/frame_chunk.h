#pragma once
#include <algorithm>
#include <cstdint>

namespace bidacl::net {

// Frames per pass of BiDAStereo's per-frame parts (fnet, TFCL, the motion encoder, the
// masks): at most `limit`, and few enough that a pass covers about 2^17 pixels at the
// 1/4 resolution (its temporaries are several hundred channels per pixel). Small frames
// keep the whole limit (8192 pixels at 256×512); 720p passes take 2 frames.
inline int frameChunk(int limit, int64_t quarterPixels) {
  constexpr int64_t kPixels = int64_t(1) << 17;
  return static_cast<int>(std::clamp<int64_t>(kPixels / std::max<int64_t>(quarterPixels, 1), 1, limit));
}

}  // namespace bidacl::net
