#include "net/bidastereo/scale_state.h"

namespace bidacl::net {

ScaleState::ScaleState(ocl::Runtime& rt, int frames_, int h_, int w_)
    : frames(frames_),
      h(h_),
      w(w_),
      gru(rt, {1, kGruChannels, frames_, h_, w_}),
      zPart(rt, {1, kZPart, frames_, h_, w_}),
      delta(rt, {1, 2, frames_, h_, w_}),
      disp(rt, {frames_, 2, h_, w_}),
      mhs(rt, {frames_, kHiddenState, h_, w_}) {
}

ocl::Tensor frameRange(const ocl::Tensor& bcthw, int t0, int n) {
  const ocl::Shape& s = bcthw.shape();
  return bcthw.reshaped({s[1], s[2], s[3], s[4]}).channels(t0, n);
}

}  // namespace bidacl::net
