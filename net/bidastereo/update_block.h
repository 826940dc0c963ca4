#pragma once
#include "net/bidastereo/flow_head3d.h"
#include "net/bidastereo/multi_motion_encoder.h"
#include "net/bidastereo/scale_state.h"
#include "net/bidastereo/sk_sep_conv_gru3d.h"

namespace bidacl::net {

// BiDAStereo's `update_block` (models/core/update.py, MultiSequenceUpdateBlock3D), shared by the three
// scales. One call of the release's update block is motion() over the frames (in chunks), then
// update(); the upsampling mask, only needed where a prediction is made, comes from mask().
class UpdateBlock {
 public:
  UpdateBlock(ocl::Runtime& rt, const ParamScope& scope);

  // The encoder on frames [t0, t0+n) (corr (n,27,h,w)), chunks in increasing t0: their
  // motion features and disparity-flow go to the GRU's input, their new M to s.mhs
  // (through s.pendingM, so later chunks still read the old M of their neighbours).
  void motion(ocl::Queue& q, ScaleState& s, const ocl::Tensor& corr, int t0) const;
  // After motion() covered every frame: the last new M goes in, the GRU updates net, the
  // flow head gives s.delta, and disp.x += Δx (disp.y stays 0, as the release zeroes it
  // before each iteration).
  void update(ocl::Queue& q, ScaleState& s) const;
  // 0.25·mask(net) of frames [t0, t0+n): (n,144,h,w), the ×4 convex upsampling weights.
  ocl::Tensor mask(ocl::Queue& q, const ScaleState& s, int t0, int n) const;

  const MultiMotionEncoder& encoder() const { return encoder_; }

 private:
  static void writePendingM(ocl::Queue& q, ScaleState& s);
  MultiMotionEncoder encoder_;
  SKSepConvGRU3D gru_;
  FlowHead3D flowHead_;
  ops::Conv2d mask0_, mask2_;
};

}  // namespace bidacl::net
