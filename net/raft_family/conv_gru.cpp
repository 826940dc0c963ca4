#include "net/raft_family/conv_gru.h"

#include <stdexcept>

#include "net/ops/elementwise.h"

namespace bidacl::net {
namespace {

// convz and convr stacked along the output channels: one launch reads hx once.
ops::Conv2d stackedGates(ocl::Runtime& rt, const ParamScope& scope, const ocl::Shape& weight, const std::string& suffix) {
  ref::HostTensor w({2 * weight[0], weight[1], weight[2], weight[3]}), b({2 * weight[0]});
  size_t wAt = 0, bAt = 0;
  for (const char* gate : {"convz", "convr"}) {
    const ParamScope conv = scope.sub(gate + suffix);
    const ref::HostTensor gw = conv.get("weight", weight), gb = conv.get("bias", {weight[0]});
    std::copy(gw.data.begin(), gw.data.end(), w.data.begin() + wAt);
    std::copy(gb.data.begin(), gb.data.end(), b.data.begin() + bAt);
    wAt += gw.data.size();
    bAt += gb.data.size();
  }
  return ops::Conv2d(rt, w, b);
}

// Input channels [c0, c0 + count) of a (O, C, kh, kw) weight.
ref::HostTensor inputChannels(const ref::HostTensor& w, int c0, int count) {
  const int64_t O = w.dim(0), C = w.dim(1), taps = w.dim(2) * w.dim(3);
  ref::HostTensor part({O, count, w.dim(2), w.dim(3)});
  for (int64_t o = 0; o < O; ++o)
    std::copy_n(w.data.begin() + (o * C + c0) * taps, count * taps, part.data.begin() + o * count * taps);
  return part;
}

}  // namespace

ConvGRU::ConvGRU(ocl::Runtime& rt, const ParamScope& scope, int hidden, int input, int kh, int kw,
                 const std::string& suffix)
    : ConvGRU(rt, scope, hidden, input, kh, kw, suffix,
              scope.sub("convq" + suffix).get("weight", {hidden, hidden + input, kh, kw})) {}

ConvGRU::ConvGRU(ocl::Runtime& rt, const ParamScope& scope, int hidden, int input, int kh, int kw,
                 const std::string& suffix, const ref::HostTensor& q)
    : hidden_(hidden),
      zr_(stackedGates(rt, scope, {hidden, hidden + input, kh, kw}, suffix)),
      qx_(rt, inputChannels(q, hidden, input)),
      qh_(rt, inputChannels(q, 0, hidden), scope.sub("convq" + suffix).get("bias", {hidden})) {}

::cl::Event ConvGRU::forward(ocl::Queue& q, const ocl::Tensor& h, const ocl::Tensor& hx, const ocl::Tensor* context,
                             const ocl::Events& wait) const {
  const ocl::Shape hs = h.shape();
  if (hs.size() != 4 || hs[1] != hidden_ || hx.rank() != 4 || hx.dim(1) != zr_.inChannels() || hx.dim(0) != hs[0] ||
      hx.dim(2) != hs[2] || hx.dim(3) != hs[3] ||
      (context && (context->rank() != 4 || context->dim(1) != 3 * hidden_ || context->dim(2) != hs[2] ||
                   context->dim(3) != hs[3])))
    throw std::invalid_argument("ConvGRU: h " + ocl::shapeString(hs) + ", hx " + ocl::shapeString(hx.shape()) +
                                (context ? ", context " + ocl::shapeString(context->shape()) : std::string()) +
                                " do not fit a GRU of " + std::to_string(hidden_) + " hidden and " +
                                std::to_string(zr_.inChannels() - hidden_) + " input channels");
  const ocl::Tensor scratch = hx.channels(0, hidden_);
  ops::copy(q, h, scratch, wait);
  ocl::Tensor zr(*q.runtime, {hs[0], 2 * hidden_, hs[2], hs[3]}), qv(*q.runtime, hs);
  const ocl::Tensor czr = context ? context->channels(0, 2 * hidden_) : ocl::Tensor();
  const ocl::Tensor cq = context ? context->channels(2 * hidden_, hidden_) : ocl::Tensor();
  // qv = convq's x half + cq, from the transformed hx of convz and convr where it can.
  zr_.forwardBeside(q, hx, zr, ops::Act::Sigmoid, context ? &czr : nullptr, qx_, hidden_, qv, ops::Act::None,
                    context ? &cq : nullptr);
  ops::mul(q, zr.channels(hidden_, hidden_), h, scratch);
  qh_.forward(q, scratch, qv, ops::Act::Tanh, &qv);
  return ops::gruCombine(q, h, zr.channels(0, hidden_), qv);
}

}  // namespace bidacl::net
