#pragma once
#include <vector>

#include "net/checkpoint/weight_source.h"
#include "net/ops/conv.h"

namespace bidacl::net {
using checkpoint::ParamScope;

// BiDAStereo's `update_block.encoder` (models/core/update.py, MultiMotionEncoder): the motion encoder over the three
// correlation groups of TFCL, with the motion hidden state M carried across iterations
// and aligned from the neighbouring frames.
//   cor = ReLU(convc2(GELU(concat_m convc1(corr group m))))   (convc1 shared by the 3 groups)
//   flo = ReLU(convf2(ReLU(convf1(disp))))
//   out = ReLU(conv(concat(cor, flo, Mfwd, Mbwd, M)))  → motion (126) | new M (48)
// Mfwd[t] = A(M[t−1], flow_forward[t−1]), Mbwd[t] = A(M[t+1], flow_backward[t]); the
// first / last frame takes its own M.
class MultiMotionEncoder {
 public:
  MultiMotionEncoder(ocl::Runtime& rt, const ParamScope& scope);

  // Frames [t0, t0+n) of a T-frame window: corr (n,27,h,w), disp (n,2,h,w); mhs (T,48,h,w)
  // and the flows (T−1,2,h,w) of the whole window (empty when T = 1). out (n,174,h,w).
  void forward(ocl::Queue& q, const ocl::Tensor& corr, const ocl::Tensor& disp, const ocl::Tensor& mhs,
               const ocl::Tensor& flowsForward, const ocl::Tensor& flowsBackward, int t0,
               const ocl::Tensor& out) const;

  // `init_hidden_state`, the M of every frame and pixel before the first iteration.
  const std::vector<float>& initialHiddenState() const { return init_; }

 private:
  std::vector<float> init_;
  ops::Conv2d convc1_, convc2_, convf1_, convf2_, conv_;
};

}  // namespace bidacl::net
