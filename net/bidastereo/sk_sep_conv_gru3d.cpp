#include "net/bidastereo/sk_sep_conv_gru3d.h"

#include <algorithm>

#include "net/bidastereo/scale_state.h"
#include "net/ops/elementwise.h"

namespace bidacl::net {
namespace {

constexpr int kIn = kHidden + kGruInp + kMotion;  // 384: concat(h, x)
constexpr int kTaps = 5, kLargeTaps = 15;

// The kernel shape (kt, kh, kw) with `taps` along axis 0 (T), 1 (H) or 2 (W).
ocl::Shape kernel(int out, int in, int taps, int axis) {
  ocl::Shape s{out, in, 1, 1, 1};
  s[2 + axis] = taps;
  return s;
}

// The release's Cq weight reads concat(r·h, x); the GRU tensor holds (x, r·h).
ref::HostTensor xFirst(const ref::HostTensor& w) {
  ref::HostTensor r(w.shape);
  const int64_t out = w.dim(0), in = w.dim(1), taps = w.count() / (out * in);
  for (int64_t o = 0; o < out; ++o)
    for (int64_t c = 0; c < in; ++c) {
      const int64_t from = c < in - kHidden ? c + kHidden : c - (in - kHidden);
      std::copy_n(&w.data[(o * in + from) * taps], taps, &r.data[(o * in + c) * taps]);
    }
  return r;
}

}  // namespace

SKSepConvGRU3D::Gate SKSepConvGRU3D::gate(ocl::Runtime& rt, const ParamScope& scope, const std::string& name,
                                          int kernelTaps, int axis, bool large) {
  if (!large) {
    const ParamScope s = scope.sub(name);
    return {ops::Conv3d(rt, s.get("weight", kernel(kHidden, kIn, kernelTaps, axis)), s.get("bias", {kHidden})), {}};
  }
  const ParamScope a = scope.sub(name + ".0"), b = scope.sub(name + ".2");
  return {ops::Conv3d(rt, a.get("weight", kernel(kHidden, kIn, kLargeTaps, axis)), a.get("bias", {kHidden})),
          ops::Conv3d(rt, b.get("weight", kernel(kHidden, kHidden, kTaps, axis)), b.get("bias", {kHidden}))};
}

SKSepConvGRU3D::Step SKSepConvGRU3D::step(ocl::Runtime& rt, const ParamScope& scope, int index, int axis) {
  const std::string i = std::to_string(index);
  const bool large = index == 1;
  Gate z = gate(rt, scope, "convz" + i, kTaps, axis, large);
  Gate r = gate(rt, scope, "convr" + i, kTaps, axis, large);
  const ParamScope qs = scope.sub("convq" + i);
  ops::Conv3d qc(rt, xFirst(qs.get("weight", kernel(kHidden, kIn, kTaps, axis))), qs.get("bias", {kHidden}));
  return {std::move(z), std::move(r), std::move(qc)};
}

SKSepConvGRU3D::SKSepConvGRU3D(ocl::Runtime& rt, const ParamScope& scope) {
  steps_.push_back(step(rt, scope, 1, 2));
  steps_.push_back(step(rt, scope, 2, 1));
  steps_.push_back(step(rt, scope, 3, 0));
}

void SKSepConvGRU3D::forward(ocl::Queue& q, const Gate& g, const ocl::Tensor& hx, const ocl::Tensor& hidden,
                             const ocl::Tensor& out) const {
  if (!g.second) {
    g.first.forward(q, hx, out, ops::Act::Sigmoid);
    return;
  }
  g.first.forward(q, hx, hidden, ops::Act::GELU);
  g.second->forward(q, hidden, out, ops::Act::Sigmoid);
}

void SKSepConvGRU3D::forward(ocl::Queue& q, const ocl::Tensor& gru, const ocl::Tensor& scratch) const {
  const ocl::Tensor h = gru.channels(0, kHidden), hx = gru.channels(0, kIn), xr = gru.channels(kGruInp, kIn);
  const ocl::Tensor rh = gru.channels(kGruGated, kHidden);
  const ocl::Tensor tmp = scratch.channels(0, kHidden), z = scratch.channels(kHidden, kHidden);
  for (const Step& s : steps_) {
    forward(q, s.z, hx, tmp, z);
    forward(q, s.r, hx, tmp, rh);
    ops::mul(q, rh, h, rh);
    s.q.forward(q, xr, tmp, ops::Act::Tanh);
    ops::gruCombine(q, h, z, tmp);
  }
}

}  // namespace bidacl::net
