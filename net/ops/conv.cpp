#include "net/ops/conv.h"

#include <array>

#include "net/ops/shape_check.h"

namespace bidacl::ops {
namespace {

const ref::HostTensor& checkedWeight(const ref::HostTensor& w, int rank, const char* op) {
  require(static_cast<int>(w.shape.size()) == rank, op,
          "weight must have rank " + std::to_string(rank) + ", got " + ocl::shapeString(w.shape));
  for (auto d : w.shape) require(d > 0, op, "weight shape " + ocl::shapeString(w.shape) + " has an empty dimension");
  require(w.count() == ocl::shapeCount(w.shape), op, "weight data does not match its shape");
  return w;
}

std::vector<float> checkedBias(const ref::HostTensor& b, int64_t outChannels, const char* op) {
  require(b.data.empty() || (b.shape.size() == 1 && b.shape[0] == outChannels), op,
          "bias shape " + ocl::shapeString(b.shape) + " for " + std::to_string(outChannels) + " output channels");
  return b.data;
}

int padOr(int pad, int64_t k) { return pad < 0 ? static_cast<int>(k / 2) : pad; }

int outSize(const char* op, int64_t in, int k, int s, int p) {
  const int64_t o = (in + 2 * p - k) / s + 1;
  require(in + 2 * p >= k && o > 0, op,
          "input size " + std::to_string(in) + " is smaller than the kernel " + std::to_string(k) + " with padding " +
              std::to_string(p));
  return asInt(o, op);
}

// The checks every forward shares: shapes, and that the output overwrites nothing it reads.
void checkForward(const char* op, const Tensor& x, const Tensor& out, const Tensor* res, int rank, int channels,
                  const ocl::Shape& expected) {
  requireRank(op, x, rank, "input");
  requireRank(op, out, rank, "output");
  require(x.dim(1) == channels, op,
          "input " + ocl::shapeString(x.shape()) + " has " + std::to_string(x.dim(1)) + " channels, the layer takes " +
              std::to_string(channels));
  require(out.shape() == expected, op,
          "output " + ocl::shapeString(out.shape()) + " for input " + ocl::shapeString(x.shape()) + ", expected " +
              ocl::shapeString(expected));
  require(!sharesElements(x, out), op, "output overlaps the input");
  for (const Tensor* t : {&x, &out, res})
    if (t && !t->empty()) asInt(t->offset() + (t->dim(0) - 1) * t->batchStride() + t->itemCount(), op);
  if (res) {
    require(!res->empty() && res->shape() == out.shape(), op,
            "residual " + (res->empty() ? std::string("empty") : ocl::shapeString(res->shape())) + " vs output " +
                ocl::shapeString(out.shape()));
    require(!sharesElements(*res, out) || (res->offset() == out.offset() && res->batchStride() == out.batchStride()),
            op, "residual partially overlaps the output");
  }
}

ConvImages images(const char* op, int64_t n, int64_t c, int64_t t, int64_t h, int64_t w, int64_t ns, int64_t cs,
                  int64_t ts) {
  return {asInt(n, op), asInt(c, op), asInt(t, op), asInt(h, op), asInt(w, op),
          asInt(ns, op), asInt(cs, op), asInt(ts, op)};
}

int64_t strideOf(const Tensor* t, int64_t dense) { return t ? t->batchStride() : dense; }

// The (t, h, w) extents of an NCHW or N,C,T,H,W shape.
std::array<int64_t, 3> spatial(const ocl::Shape& s) {
  return s.size() == 4 ? std::array<int64_t, 3>{1, s[2], s[3]} : std::array<int64_t, 3>{s[2], s[3], s[4]};
}
}  // namespace

// Picks how the kernel folds onto the kernels' (t, h, w) geometry (see ConvLayer).
ConvLayer::Setup ConvLayer::setup(const char* op, const ref::HostTensor& w, Dims d, int groups) {
  const int rank = static_cast<int>(w.shape.size());
  Setup s{op, rank, d, Fold::Images, {}};
  for (int i = 0; i < 3; ++i) {
    s.d.k[i] = i + rank < 5 ? 1 : asInt(w.dim(i + rank - 3), op);
    s.d.p[i] = padOr(d.p[i], s.d.k[i]);
  }
  const int* k = s.d.k;
  const int* p = s.d.p;
  const bool strided = d.s[0] != 1 || d.s[1] != 1 || d.s[2] != 1;
  const bool spatialPoint = !strided && k[1] == 1 && k[2] == 1 && p[1] == 0 && p[2] == 0;
  const bool framePoint = !strided && k[0] == 1 && p[0] == 0;
  s.g.groups = groups;
  if (spatialPoint && framePoint) {
    s.fold = Fold::Flat;
  } else if (spatialPoint) {
    s.fold = Fold::TimePlane;
    s.g.kh = k[0];
    s.g.ph = p[0];
  } else {
    s.g.kt = k[0];
    s.g.kh = k[1];
    s.g.kw = k[2];
    s.g.pt = p[0];
    s.g.ph = p[1];
    s.g.pw = p[2];
    s.g.st = d.s[0];
    s.g.sh = d.s[1];
    s.g.sw = d.s[2];
  }
  return s;
}

ConvLayer::ConvLayer(ocl::Runtime& rt, const char* op, int rank, const ref::HostTensor& weight,
                     const ref::HostTensor& bias, Dims d, int groups, std::optional<ConvPlan> plan)
    : ConvLayer(rt, weight, bias, setup(op, checkedWeight(weight, rank, op), d, groups), plan) {}

ConvLayer::ConvLayer(ocl::Runtime& rt, const ref::HostTensor& weight, const ref::HostTensor& bias, Setup s,
                     std::optional<ConvPlan> plan)
    : in_(asInt(weight.dim(1) * s.g.groups, s.op)),
      out_(asInt(weight.dim(0), s.op)),
      s_(s),
      core_(rt, s.op, out_, in_, s.g, weight.data, checkedBias(bias, out_, s.op), plan) {}

ocl::Shape ConvLayer::outputShape(const ocl::Shape& in) const {
  require(static_cast<int>(in.size()) == s_.rank, s_.op,
          std::string("input must be ") + (s_.rank == 4 ? "NCHW" : "N,C,T,H,W") + ", got " + ocl::shapeString(in));
  const auto x = spatial(in);
  ocl::Shape out = {in[0], out_};
  for (int i = 3 - (s_.rank - 2); i < 3; ++i) out.push_back(outSize(s_.op, x[i], s_.d.k[i], s_.d.s[i], s_.d.p[i]));
  return out;
}

ConvLayer::Folded ConvLayer::fold(const ocl::Shape& in, const Tensor* x, const Tensor* out) const {
  const char* op = s_.op;
  const auto view = [&](const ocl::Shape& shape, const Tensor* tensor) {
    const auto [t, h, w] = spatial(shape);
    const int64_t n = shape[0], c = shape[1], ns = strideOf(tensor, c * t * h * w), cs = t * h * w;
    switch (s_.fold) {
      case Fold::Flat: return images(op, n, c, 1, 1, t * h * w, ns, cs, 0);
      case Fold::TimePlane: return images(op, n, c, 1, t, h * w, ns, cs, 0);
      case Fold::Images: break;
    }
    return images(op, n, c, t, h, w, ns, cs, h * w);
  };
  return {view(in, x), view(outputShape(in), out)};
}

ConvPlan ConvLayer::plan(const ocl::Shape& input) const {
  const Folded f = fold(input, nullptr, nullptr);
  return core_.plan(f.x, f.out);
}

::cl::Event ConvLayer::forward(Queue& q, const Tensor& x, const Tensor& out, Act act, const Tensor* residual,
                               const Events& wait) const {
  requireRank(s_.op, x, s_.rank, "input");
  checkForward(s_.op, x, out, residual, s_.rank, in_, outputShape(x.shape()));
  const Folded f = fold(x.shape(), &x, &out);
  return core_.run(q, x, f.x, out, f.out, act, residual, residual ? asInt(residual->batchStride(), s_.op) : 0,
                   wait);
}

::cl::Event ConvLayer::forwardBeside(Queue& q, const Tensor& x, const Tensor& out, Act act, const Tensor* residual,
                                     const ConvLayer& other, int c0, const Tensor& otherOut, Act otherAct,
                                     const Tensor* otherResidual, const Events& wait) const {
  require(c0 > 0 && c0 < in_ && x.rank() == s_.rank && x.dim(1) == in_, s_.op,
          "a layer beside one of " + std::to_string(in_) + " input channels reads channels c0 … of its input, c0 " +
              std::to_string(c0) + ", input " + ocl::shapeString(x.shape()));
  const Tensor rest = x.channels(c0, in_ - c0);
  checkForward(s_.op, x, out, residual, s_.rank, in_, outputShape(x.shape()));
  checkForward(other.s_.op, rest, otherOut, otherResidual, other.s_.rank, other.in_, other.outputShape(rest.shape()));
  const Folded f = fold(x.shape(), &x, &out), f2 = other.fold(rest.shape(), &rest, &otherOut);
  if (s_.fold != other.s_.fold || !core_.sharesInput(other.core_, f.x, f.out, f2.out)) {
    forward(q, x, out, act, residual, wait);
    return other.forward(q, rest, otherOut, otherAct, otherResidual);
  }
  const auto stride = [&](const Tensor* t) { return t ? asInt(t->batchStride(), s_.op) : 0; };
  return core_.runBeside(q, x, f.x, out, f.out, act, residual, stride(residual),
                         {other.core_, c0, otherOut, f2.out, otherAct, otherResidual, stride(otherResidual)}, wait);
}

Conv2d::Conv2d(ocl::Runtime& rt, const ref::HostTensor& weight, const ref::HostTensor& bias, Conv2dOptions opt)
    : ConvLayer(rt, "Conv2d", 4, weight, bias, {{1, 1, 1}, {1, opt.sh, opt.sw}, {0, opt.ph, opt.pw}}, opt.groups,
                opt.plan) {}

Conv2d Conv2d::fromLinear(ocl::Runtime& rt, const ref::HostTensor& weight, const ref::HostTensor& bias,
                          std::optional<ConvPlan> plan) {
  require(weight.shape.size() == 2, "Conv2d::fromLinear",
          "weight must be (out, in), got " + ocl::shapeString(weight.shape));
  Conv2dOptions o;
  o.plan = plan;
  return Conv2d(rt, ref::HostTensor({weight.dim(0), weight.dim(1), 1, 1}, weight.data), bias, o);
}

Conv3d::Conv3d(ocl::Runtime& rt, const ref::HostTensor& weight, const ref::HostTensor& bias, Conv3dOptions opt)
    : ConvLayer(rt, "Conv3d", 5, weight, bias, {{1, 1, 1}, {opt.st, opt.sh, opt.sw}, {opt.pt, opt.ph, opt.pw}}, 1,
                opt.plan) {}

}  // namespace bidacl::ops
