#include "net/ops/conv_transpose.h"

#include "net/ops/conv_core.h"
#include "net/ops/shape_check.h"

namespace bidacl::ops {
namespace {
constexpr int kOb = 2;  // OB of kernels/conv_transpose.cl
const char* kOp = "ConvTranspose2x";

const ref::HostTensor& checked(const ref::HostTensor& w) {
  const bool ok = (w.shape.size() == 4 || w.shape.size() == 5) && w.dim(0) > 0 && w.dim(1) > 0 &&
                  w.count() == ocl::shapeCount(w.shape);
  require(ok, kOp, "weight must be (C, O, 4, 4) or (C, O, 4, 4, 4), got " + ocl::shapeString(w.shape));
  for (size_t i = 2; i < w.shape.size(); ++i)
    require(w.shape[i] == 4, kOp,
            "only kernel 4 (stride 2, padding 1) is implemented, weight " + ocl::shapeString(w.shape));
  return w;
}

// (C, O, kt, 4, 4) → [O/OB][C][kt][4][4][OB], zeros for the padded output channels.
std::vector<float> pack(const ref::HostTensor& w, int kt) {
  const int C = static_cast<int>(w.dim(0)), O = static_cast<int>(w.dim(1)), taps = kt * 16;
  const int blocks = (O + kOb - 1) / kOb;
  std::vector<float> packed(static_cast<size_t>(blocks) * C * taps * kOb, 0.f);
  for (int c = 0; c < C; ++c)
    for (int o = 0; o < O; ++o)
      for (int k = 0; k < taps; ++k)
        packed[((static_cast<size_t>(o / kOb) * C + c) * taps + k) * kOb + o % kOb] =
            w.data[(static_cast<size_t>(c) * O + o) * taps + k];
  return packed;
}
}  // namespace

ConvTranspose2x::ConvTranspose2x(ocl::Runtime& rt, const ref::HostTensor& weight, const ref::HostTensor& bias)
    : rank_(static_cast<int>(checked(weight).shape.size())),
      in_(asInt(weight.dim(0), kOp)),
      out_(asInt(weight.dim(1), kOp)) {
  require(bias.data.empty() || (bias.shape.size() == 1 && bias.dim(0) == out_), kOp,
          "bias shape " + ocl::shapeString(bias.shape) + " for " + std::to_string(out_) + " output channels");
  const std::vector<float> w = pack(weight, rank_ == 5 ? 4 : 1);
  weight_ = Tensor(rt, {static_cast<int64_t>(w.size())});
  weight_.upload(rt.queue(0), w);
  std::vector<float> b(static_cast<size_t>((out_ + kOb - 1) / kOb * kOb), 0.f);
  std::copy(bias.data.begin(), bias.data.end(), b.begin());
  bias_ = Tensor(rt, {static_cast<int64_t>(b.size())});
  bias_.upload(rt.queue(0), b);
}

ocl::Shape ConvTranspose2x::outputShape(const ocl::Shape& in) const {
  require(static_cast<int>(in.size()) == rank_, kOp,
          "input " + ocl::shapeString(in) + " for a weight of rank " + std::to_string(rank_));
  require(in[1] == in_, kOp,
          "input " + ocl::shapeString(in) + " has " + std::to_string(in[1]) + " channels, the layer takes " +
              std::to_string(in_));
  ocl::Shape out = in;
  out[1] = out_;
  for (size_t i = 2; i < in.size(); ++i) out[i] = 2 * in[i];
  return out;
}

::cl::Event ConvTranspose2x::forward(Queue& q, const Tensor& x, const Tensor& out, Act act,
                                     const Events& wait) const {
  requireRank(kOp, x, rank_, "input");
  const ocl::Shape expected = outputShape(x.shape());
  require(!out.empty() && out.shape() == expected, kOp,
          "output " + (out.empty() ? std::string("empty") : ocl::shapeString(out.shape())) + " for input " +
              ocl::shapeString(x.shape()) + ", expected " + ocl::shapeString(expected));
  require(!sharesElements(x, out), kOp, "output overlaps the input");
  for (const Tensor* t : {&x, &out}) asInt(t->offset() + (t->dim(0) - 1) * t->batchStride() + t->itemCount(), kOp);
  const bool is3d = rank_ == 5;
  const int n = asInt(x.dim(0), kOp), T = is3d ? asInt(x.dim(2), kOp) : 1;
  const int H = asInt(x.dim(rank_ - 2), kOp), W = asInt(x.dim(rank_ - 1), kOp);
  const int nob = (out_ + kOb - 1) / kOb, To = is3d ? 2 * T : 1;
  auto k = q.runtime->kernel("conv_transpose", "conv_transpose_x2",
                             actOption(act) + " -DKT=" + std::string(is3d ? "4" : "1"));
  return k.launch(q, ocl::Range((W + 7) / 8, 2 * H, static_cast<size_t>(n) * To * nob), ocl::Range(1, 1, 1), wait, x,
                  asInt(x.batchStride(), kOp), cl_int(in_), cl_int(T), cl_int(H), cl_int(W), weight_, bias_, out,
                  asInt(out.batchStride(), kOp), cl_int(out_), cl_int(nob));
}

}  // namespace bidacl::ops
