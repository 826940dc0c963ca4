#pragma once
#include "net/raft_family/basic_encoder.h"

namespace bidacl::net {

// BiDAStereo's `fnet` (models/core/extractor.py, BasicEncoder): the BasicEncoder with instance norm, a stride-2 stem,
// layer3 at stride 1 (features at 1/4), 256 channels, and residual blocks that always
// project their skip. Normalises RGB 0..255 to 2·(x/255) − 1 as the release does.
class Fnet {
 public:
  // frameChunk: at most this many frames are encoded together, fewer for large frames
  // (frame_chunk.h); instance norm is per frame, so this only bounds the temporaries.
  Fnet(ocl::Runtime& rt, const ParamScope& scope, int frameChunk = 4);
  // images (T,3,H,W) RGB 0..255, H and W divisible by 4 → (T,256,H/4,W/4).
  ocl::Tensor forward(ocl::Queue& q, const ocl::Tensor& images) const;

 private:
  BasicEncoder encoder_;
  int chunk_;
};

}  // namespace bidacl::net
