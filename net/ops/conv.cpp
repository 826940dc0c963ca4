#include "net/ops/conv.h"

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

ConvGeometry geometry2d(const ref::HostTensor& w, const Conv2dOptions& o, bool flat) {
  ConvGeometry g;
  g.groups = o.groups;
  if (flat) return g;
  g.kh = static_cast<int>(w.dim(2));
  g.kw = static_cast<int>(w.dim(3));
  g.sh = o.sh;
  g.sw = o.sw;
  g.ph = o.ph;
  g.pw = o.pw;
  return g;
}

Conv2dOptions resolved(Conv2dOptions o, const ref::HostTensor& w) {
  o.ph = padOr(o.ph, w.dim(2));
  o.pw = padOr(o.pw, w.dim(3));
  return o;
}
}  // namespace

Conv2d::Conv2d(ocl::Runtime& rt, const ref::HostTensor& weight, const ref::HostTensor& bias, Conv2dOptions opt)
    : in_(asInt(checkedWeight(weight, 4, "Conv2d").dim(1) * opt.groups, "Conv2d")),
      out_(asInt(weight.dim(0), "Conv2d")),
      kh_(asInt(weight.dim(2), "Conv2d")),
      kw_(asInt(weight.dim(3), "Conv2d")),
      opt_(resolved(opt, weight)),
      flat_(kh_ == 1 && kw_ == 1 && opt_.sh == 1 && opt_.sw == 1 && opt_.ph == 0 && opt_.pw == 0),
      core_(rt, "Conv2d", out_, in_, geometry2d(weight, opt_, flat_), weight.data, checkedBias(bias, out_, "Conv2d"),
            opt.plan) {}

Conv2d Conv2d::fromLinear(ocl::Runtime& rt, const ref::HostTensor& weight, const ref::HostTensor& bias,
                          std::optional<ConvPlan> plan) {
  require(weight.shape.size() == 2, "Conv2d::fromLinear",
          "weight must be (out, in), got " + ocl::shapeString(weight.shape));
  Conv2dOptions o;
  o.plan = plan;
  return Conv2d(rt, ref::HostTensor({weight.dim(0), weight.dim(1), 1, 1}, weight.data), bias, o);
}

ocl::Shape Conv2d::outputShape(const ocl::Shape& in) const {
  require(in.size() == 4, "Conv2d", "input must be NCHW, got " + ocl::shapeString(in));
  return {in[0], out_, outSize("Conv2d", in[2], kh_, opt_.sh, opt_.ph),
          outSize("Conv2d", in[3], kw_, opt_.sw, opt_.pw)};
}

Conv2d::Folded Conv2d::fold(const ocl::Shape& in, const Tensor* x, const Tensor* out) const {
  const ocl::Shape os = outputShape(in);
  const int64_t n = in[0], c = in[1], h = in[2], w = in[3], ho = os[2], wo = os[3];
  const char* op = "Conv2d";
  Folded f;
  f.x = images(op, n, c, 1, flat_ ? 1 : h, flat_ ? h * w : w, strideOf(x, c * h * w), h * w, 0);
  f.out = images(op, n, out_, 1, flat_ ? 1 : ho, flat_ ? ho * wo : wo, strideOf(out, out_ * ho * wo), ho * wo, 0);
  return f;
}

ConvPlan Conv2d::plan(const ocl::Shape& input) const { return core_.plan(fold(input, nullptr, nullptr).out.h); }

::cl::Event Conv2d::forward(Queue& q, const Tensor& x, const Tensor& out, Act act, const Tensor* residual,
                            const Events& wait) const {
  requireRank("Conv2d", x, 4, "input");
  checkForward("Conv2d", x, out, residual, 4, in_, outputShape(x.shape()));
  const Folded f = fold(x.shape(), &x, &out);
  return core_.run(q, x, f.x, out, f.out, act, residual,
                   residual ? asInt(residual->batchStride(), "Conv2d") : 0, wait);
}

// Picks how a 3-D kernel folds onto the kernels' (t, h, w) geometry (see Conv3d).
Conv3d::Setup Conv3d::setup(const ref::HostTensor& w, const Conv3dOptions& o) {
  Setup s{};
  for (int i = 0; i < 3; ++i) s.k[i] = asInt(w.dim(2 + i), "Conv3d");
  s.s[0] = o.st;
  s.s[1] = o.sh;
  s.s[2] = o.sw;
  s.p[0] = padOr(o.pt, s.k[0]);
  s.p[1] = padOr(o.ph, s.k[1]);
  s.p[2] = padOr(o.pw, s.k[2]);
  const bool strided = o.st != 1 || o.sh != 1 || o.sw != 1;
  const bool spatialPoint = !strided && s.k[1] == 1 && s.k[2] == 1 && s.p[1] == 0 && s.p[2] == 0;
  const bool framePoint = !strided && s.k[0] == 1 && s.p[0] == 0;
  if (spatialPoint && framePoint) {
    s.fold = Fold::Flat;
  } else if (spatialPoint) {
    s.fold = Fold::TimePlane;
    s.g.kh = s.k[0];
    s.g.ph = s.p[0];
  } else {
    s.fold = framePoint ? Fold::Images : Fold::Full;
    s.g.kt = s.k[0];
    s.g.kh = s.k[1];
    s.g.kw = s.k[2];
    s.g.pt = s.p[0];
    s.g.ph = s.p[1];
    s.g.pw = s.p[2];
    s.g.st = s.s[0];
    s.g.sh = s.s[1];
    s.g.sw = s.s[2];
  }
  return s;
}

Conv3d::Conv3d(ocl::Runtime& rt, const ref::HostTensor& weight, const ref::HostTensor& bias, Conv3dOptions opt)
    : Conv3d(rt, weight, bias, opt, setup(checkedWeight(weight, 5, "Conv3d"), opt)) {}

Conv3d::Conv3d(ocl::Runtime& rt, const ref::HostTensor& weight, const ref::HostTensor& bias, Conv3dOptions opt,
               Setup s)
    : in_(asInt(weight.dim(1), "Conv3d")),
      out_(asInt(weight.dim(0), "Conv3d")),
      s_(s),
      core_(rt, "Conv3d", out_, in_, s.g, weight.data, checkedBias(bias, out_, "Conv3d"), opt.plan) {}

ocl::Shape Conv3d::outputShape(const ocl::Shape& in) const {
  require(in.size() == 5, "Conv3d", "input must be N,C,T,H,W, got " + ocl::shapeString(in));
  return {in[0], out_, outSize("Conv3d", in[2], s_.k[0], s_.s[0], s_.p[0]),
          outSize("Conv3d", in[3], s_.k[1], s_.s[1], s_.p[1]), outSize("Conv3d", in[4], s_.k[2], s_.s[2], s_.p[2])};
}

Conv3d::Folded Conv3d::fold(const ocl::Shape& in, const Tensor* x, const Tensor* out) const {
  const ocl::Shape os = outputShape(in);
  const char* op = "Conv3d";
  const auto view = [&](int64_t n, int64_t c, int64_t t, int64_t h, int64_t w, const Tensor* tensor) {
    const int64_t ns = strideOf(tensor, c * t * h * w), cs = t * h * w;
    switch (s_.fold) {
      case Fold::Flat: return images(op, n, c, 1, 1, t * h * w, ns, cs, 0);
      case Fold::TimePlane: return images(op, n, c, 1, t, h * w, ns, cs, 0);
      case Fold::Images:
      case Fold::Full: break;
    }
    return images(op, n, c, t, h, w, ns, cs, h * w);
  };
  return {view(in[0], in[1], in[2], in[3], in[4], x), view(os[0], os[1], os[2], os[3], os[4], out)};
}

ConvPlan Conv3d::plan(const ocl::Shape& input) const { return core_.plan(fold(input, nullptr, nullptr).out.h); }

::cl::Event Conv3d::forward(Queue& q, const Tensor& x, const Tensor& out, Act act, const Tensor* residual,
                            const Events& wait) const {
  requireRank("Conv3d", x, 5, "input");
  checkForward("Conv3d", x, out, residual, 5, in_, outputShape(x.shape()));
  const Folded f = fold(x.shape(), &x, &out);
  return core_.run(q, x, f.x, out, f.out, act, residual,
                   residual ? asInt(residual->batchStride(), "Conv3d") : 0, wait);
}

}  // namespace bidacl::ops
