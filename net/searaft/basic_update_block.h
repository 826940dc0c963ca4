#pragma once
#include <vector>

#include "net/raft_family/motion_encoder.h"
#include "net/searaft/conv_next_block.h"

namespace bidacl::net {

// SEA-RAFT's BasicUpdateBlock (`update_block`, third_party/SEA-RAFT/core/update.py): the motion encoder, then two
// ConvNeXt blocks (`refine.0/1`) each replacing the hidden state from
// concat(net, context, motion).
class BasicUpdateBlock {
 public:
  static constexpr int kHidden = 128, kContext = 128, kMotion = 128;
  BasicUpdateBlock(ocl::Runtime& rt, const ParamScope& scope);
  // state (N, 384, h, w) holds [net | context | motion] so that the blocks read their
  // concat in place: the motion part is written from corr (N, 324, h, w) and flow
  // (N, 2, h, w, in 1/8 pixels), then each block overwrites the net part.
  void forward(ocl::Queue& q, const ocl::Tensor& state, const ocl::Tensor& corr, const ocl::Tensor& flow) const;

 private:
  BasicMotionEncoder encoder_;
  std::vector<ConvNextBlock> refine_;
};

}  // namespace bidacl::net
