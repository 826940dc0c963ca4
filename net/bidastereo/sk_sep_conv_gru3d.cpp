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

// Output channels [o0, o0+n) of a weight (O, …) or a bias (O).
ref::HostTensor outputChannels(const ref::HostTensor& t, int64_t o0, int64_t n) {
  const int64_t per = t.count() / t.dim(0);
  ocl::Shape shape = t.shape;
  shape[0] = n;
  return {shape, std::vector<float>(t.data.begin() + o0 * per, t.data.begin() + (o0 + n) * per)};
}

}  // namespace

SKSepConvGRU3D::Gate SKSepConvGRU3D::gate(ocl::Runtime& rt, const ParamScope& scope, const std::string& name,
                                          int kernelTaps, int axis, bool large, int part) {
  if (!large) {
    const ParamScope s = scope.sub(name);
    return {ops::Conv3d(rt, s.get("weight", kernel(kHidden, kIn, kernelTaps, axis)), s.get("bias", {kHidden})), {}};
  }
  const ParamScope a = scope.sub(name + ".0"), b = scope.sub(name + ".2");
  Gate g{ops::Conv3d(rt, a.get("weight", kernel(kHidden, kIn, kLargeTaps, axis)), a.get("bias", {kHidden})), {}};
  const ref::HostTensor w = b.get("weight", kernel(kHidden, kHidden, kTaps, axis)), bias = b.get("bias", {kHidden});
  for (int o0 = 0; o0 < kHidden; o0 += part)
    g.second.emplace_back(rt, outputChannels(w, o0, part), outputChannels(bias, o0, part));
  return g;
}

SKSepConvGRU3D::Step SKSepConvGRU3D::step(ocl::Runtime& rt, const ParamScope& scope, int index, int axis) {
  const std::string i = std::to_string(index);
  const bool large = index == 1;
  Gate z = gate(rt, scope, "convz" + i, kTaps, axis, large, kZPart);
  Gate r = gate(rt, scope, "convr" + i, kTaps, axis, large, kHidden);
  const ParamScope qs = scope.sub("convq" + i);
  ops::Conv3d qc(rt, xFirst(qs.get("weight", kernel(kHidden, kIn, kTaps, axis))), qs.get("bias", {kHidden}));
  return {std::move(z), std::move(r), std::move(qc)};
}

SKSepConvGRU3D::SKSepConvGRU3D(ocl::Runtime& rt, const ParamScope& scope) {
  steps_.push_back(step(rt, scope, 1, 2));
  steps_.push_back(step(rt, scope, 2, 1));
  steps_.push_back(step(rt, scope, 3, 0));
}

void SKSepConvGRU3D::forward(ocl::Queue& q, const ocl::Tensor& gru, const ocl::Tensor& zPart) const {
  const ocl::Tensor h = gru.channels(0, kHidden), hx = gru.channels(0, kIn), xr = gru.channels(kGruInp, kIn);
  const ocl::Tensor gated = gru.channels(kGruGated, kHidden), qs = gru.channels(kGruQ, kHidden);
  for (const Step& s : steps_) {
    if (s.r.second.empty()) {
      s.r.first.forward(q, hx, gated, ops::Act::Sigmoid);
    } else {
      s.r.first.forward(q, hx, qs, ops::Act::GELU);
      s.r.second.front().forward(q, qs, gated, ops::Act::Sigmoid);
    }
    ops::mul(q, gated, h, gated);
    s.q.forward(q, xr, qs, ops::Act::Tanh);
    if (s.z.second.empty()) {
      s.z.first.forward(q, hx, gated, ops::Act::Sigmoid);
      ops::gruCombine(q, h, gated, qs);
      continue;
    }
    s.z.first.forward(q, hx, gated, ops::Act::GELU);
    for (size_t p = 0; p < s.z.second.size(); ++p) {
      const int c0 = static_cast<int>(p) * kZPart;
      s.z.second[p].forward(q, gated, zPart, ops::Act::Sigmoid);
      ops::gruCombine(q, h.channels(c0, kZPart), zPart, qs.channels(c0, kZPart));
    }
  }
}

}  // namespace bidacl::net
