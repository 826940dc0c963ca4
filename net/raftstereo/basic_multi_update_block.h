#pragma once
#include <array>

#include "net/raft_family/conv_gru.h"
#include "net/raft_family/flow_head.h"
#include "net/raft_family/motion_encoder.h"

namespace bidacl::net {

// RAFT-Stereo's BasicMultiUpdateBlock, release configuration
// (third_party/RAFT-Stereo/core/update.py): 3 GRU levels of
// 128 at 1/4, 1/8, 1/16 of the image (`gru08`, `gru16`, `gru32`, named after the
// n_downsample 3 layout), updated coarse to fine each iteration; motion encoder on the
// 1-D correlation; `flow_head` and `mask` on the finest state.
class BasicMultiUpdateBlock {
 public:
  static constexpr int kHidden = 128, kMotion = 128;

  // The GRUs' buffers [scratch | x] at each level: level 0 x = concat(motion, up(h1)),
  // level 1 x = concat(pool(h0), up(h2)), level 2 x = pool(h1).
  struct Buffers {
    std::array<ocl::Tensor, 3> hx;
    static Buffers make(ocl::Runtime& rt, const std::array<ocl::Tensor, 3>& hidden);
  };

  BasicMultiUpdateBlock(ocl::Runtime& rt, const ParamScope& scope, int corrChannels = 36);

  // One iteration: hidden[l] (1,128,·,·) updated in place, context[l] (1,384,·,·) the
  // precomputed cz|cr|cq of level l, corr (1,corrChannels,h,w), flow (1,2,h,w) whose x
  // channel gets Δx (Δy is 0: its channel is left as it is).
  ::cl::Event forward(ocl::Queue& q, const std::array<ocl::Tensor, 3>& hidden, const Buffers& buffers,
                      const std::array<ocl::Tensor, 3>& context, const ocl::Tensor& corr,
                      const ocl::Tensor& flow) const;
  // 0.25·mask(hidden[0]), (1,144,h,w), for ×4 convex upsampling.
  ocl::Tensor upsampleMask(ocl::Queue& q, const ocl::Tensor& h0) const { return mask_.forward(q, h0); }

 private:
  BasicMotionEncoder encoder_;
  ConvGRU gru08_, gru16_, gru32_;
  FlowHead flowHead_;
  MaskHead mask_;
};

}  // namespace bidacl::net
