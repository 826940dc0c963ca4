#pragma once
#include <array>
#include <vector>

#include "net/raft_family/basic_encoder.h"
#include "net/raft_family/multi_basic_encoder.h"
#include "net/raftstereo/basic_multi_update_block.h"
#include "net/taps.h"

namespace bidacl::net {

// RAFT-Stereo, release configuration (third_party/RAFT-Stereo/core/raft_stereo.py): `fnet` BasicEncoder
// (instance, stride-1 stem) on both images → 1/4, `cnet` MultiBasicEncoder (batch, eval) on the left
// image, `context_zqr_convs` once per call, 1-D correlation pyramid of 4 levels, radius 4,
// `update_block` iterated, ×4 convex upsampling of the x-flow.
class RaftStereo {
 public:
  static constexpr int kDivisor = 32;

  RaftStereo(ocl::Runtime& rt, const ParamScope& scope);

  // left/right (1,3,H,W) RGB 0..255 → (1,1,H,W) x-flow left→right (negative = −disparity).
  // Taps (golden/raftstereo): fnet_left, fnet_right, cnet_l<level>_<0 hidden init,
  // 1 context> (before tanh / ReLU), flow_low.
  ocl::Tensor forward(ocl::Queue& q, const ocl::Tensor& left, const ocl::Tensor& right, int iters = 32,
                      Tap tap = {}) const;

 private:
  BasicEncoder fnet_;
  MultiBasicEncoder cnet_;
  std::vector<ops::Conv2d> contextZqrConvs_;
  BasicMultiUpdateBlock updateBlock_;
};

}  // namespace bidacl::net
