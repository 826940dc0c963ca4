#pragma once
#include "net/raft/sep_conv_gru.h"
#include "net/raft_family/flow_head.h"
#include "net/raft_family/motion_encoder.h"

namespace bidacl::net::raft {

// RAFT's BasicUpdateBlock (third_party/RAFT/core/update.py; SEA-RAFT has its own of the same name,
// hence the namespace): motion encoder, SepConvGRU on concat(inp, motion), flow head; the upsampling
// mask on request (only the last iteration's is used).
class BasicUpdateBlock {
 public:
  static constexpr int kHidden = 128, kContext = 128, kMotion = 128;
  // The GRU's buffer: [scratch (kHidden) | inp (kContext) | motion (kMotion)].
  static constexpr int kInputChannels = kHidden + kContext + kMotion;

  BasicUpdateBlock(ocl::Runtime& rt, const ParamScope& scope, int corrChannels = 324);

  // One iteration. h (1,128,h,w) and flow (1,2,h,w) are updated in place; hx is the GRU
  // buffer above with inp in place; corr (1,corrChannels,h,w) looked up at flow.
  ::cl::Event forward(ocl::Queue& q, const ocl::Tensor& h, const ocl::Tensor& hx, const ocl::Tensor& corr,
                      const ocl::Tensor& flow, const ocl::Events& wait = {}) const;
  // 0.25·mask(h), (1,576,h,w), for ×8 convex upsampling.
  ocl::Tensor upsampleMask(ocl::Queue& q, const ocl::Tensor& h) const { return mask_.forward(q, h); }

 private:
  BasicMotionEncoder encoder_;
  SepConvGRU gru_;
  FlowHead flowHead_;
  MaskHead mask_;
};

}  // namespace bidacl::net::raft
