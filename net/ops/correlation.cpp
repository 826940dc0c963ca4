#include "net/ops/correlation.h"

#include <algorithm>
#include <cmath>

#include "net/ops/gather_common.h"
#include "net/ops/shape_check.h"

namespace bidacl::ops {
namespace {

constexpr int kRadius = 4;
constexpr int kTaps = 2 * kRadius + 1;
constexpr int kTileP = 8, kTileQ = 32;  // GP, GQ of kernels/correlation.cl

const std::string kOptions = "-DRADIUS=" + std::to_string(kRadius);

std::string shapes(const Tensor& a, const Tensor& b) {
  return ocl::shapeString(a.shape()) + " and " + ocl::shapeString(b.shape());
}

// Shared checks of the two TFCL ops; returns (left dims, right maps per left item).
std::pair<Dims4, int> checkLocal(const char* op, const Tensor& left, const Tensor& right, const Tensor& out) {
  const Dims4 l = dims4(op, left, "left"), r = dims4(op, right, "right"), o = dims4(op, out, "out");
  require(r.c == l.c && r.h == l.h && r.w == l.w, op, "left and right differ: " + shapes(left, right));
  require(r.n % l.n == 0, op,
          "right batch " + std::to_string(r.n) + " is not a multiple of left batch " + std::to_string(l.n));
  const int maps = r.n / l.n;
  require(o.n == l.n && o.c == 9 * maps && o.h == l.h && o.w == l.w, op,
          "out " + ocl::shapeString(out.shape()) + " must be (" + std::to_string(l.n) + "," + std::to_string(9 * maps) +
              "," + std::to_string(l.h) + "," + std::to_string(l.w) + ")");
  requireNoOverlap(op, left, out, "left");
  requireNoOverlap(op, right, out, "right");
  return {l, maps};
}

// The window is a build option of kernels/local_correlation.cl (constant loops).
std::string windowOption(CorrWindow w) {
  return w == CorrWindow::Row1x9 ? "-DWIN_H=1 -DWIN_W=9" : "-DWIN_H=3 -DWIN_W=3";
}

// Every level must keep at least one position along each pooled extent.
void requireLevels(const char* op, int levels, int extent, const char* what) {
  require(levels >= 1 && levels <= 8, op, "levels must be 1..8, got " + std::to_string(levels));
  require((extent >> (levels - 1)) >= 1, op,
          std::string(what) + " " + std::to_string(extent) + " is too small for " + std::to_string(levels) +
              " levels of 2x pooling");
}

// The pooled planes of one level; kh = 2 pools rows and columns, 1 columns only.
// vol[b][p][q] = scale·Σ_c A[b][c][p]·B[b][c][q], b = outer·inner + i, operand offsets
// outer·ns + i·step, channel strides cs.
struct Operand {
  const Tensor& t;
  cl_int ns, step, cs;
};
::cl::Event volume(Queue& q, const Operand& a, const Operand& b, const Tensor& vol, int batches, int inner, int C,
                   int P, int Q, const Events& wait, CorrScale scale = CorrScale::InvSqrtC) {
  auto k = q.runtime->kernel("correlation", "volume_gemm", kOptions);
  const int tilesQ = (Q + kTileQ - 1) / kTileQ, tilesP = (P + kTileP - 1) / kTileP;
  return k.launch(q, ocl::Range(tilesQ, tilesP, batches), ocl::Range(1, std::min(tilesP, 8), 1), wait, a.t, a.ns,
                  a.step, a.cs, b.t, b.ns, b.step, b.cs, vol, cl_int(inner), cl_int(C), cl_int(P), cl_int(Q),
                  cl_float(scale == CorrScale::None ? 1.0 : 1.0 / std::sqrt(double(C))));
}

::cl::Event pool(Queue& q, const Tensor& src, const Tensor& dst, int planes, int kh) {
  const int h = asInt(src.dim(2), "pool"), w = asInt(src.dim(3), "pool");
  const int oh = asInt(dst.dim(2), "pool"), ow = asInt(dst.dim(3), "pool");
  auto k = q.runtime->kernel("correlation", "pool_planes", kOptions);
  return k.launch(q, ocl::Range(ow, oh, planes), ocl::Range(rowLocal(ow), 1, 1), {}, src, dst, cl_int(h), cl_int(w),
                  cl_int(oh), cl_int(ow), cl_int(kh));
}

// The checks every lookup makes: flow shaped as the pyramid's queries (queries.c = 1: the
// lookup reads channel 0 only and takes a disparity as well as a flow), out with
// `channels` channels and flow's batch and size. `source` names the pyramid.
Dims4 checkLookup(const char* op, const Tensor& flow, const Tensor& out, const Dims4& queries, int channels,
                  const char* source) {
  const Dims4 f = dims4(op, flow, "flow"), o = dims4(op, out, "out");
  const std::string c = queries.c == 1 ? "1|2" : "2";
  require(f.n == queries.n && (f.c == 2 || f.c == queries.c) && f.h == queries.h && f.w == queries.w, op,
          "flow " + ocl::shapeString(flow.shape()) + " does not match " + source + " queries (" +
              std::to_string(queries.n) + "," + c + "," + std::to_string(queries.h) + "," + std::to_string(queries.w) + ")");
  require(o.n == f.n && o.c == channels && o.h == f.h && o.w == f.w, op,
          "out " + ocl::shapeString(out.shape()) + " must have " + std::to_string(channels) +
              " channels and flow's batch and size");
  requireNoOverlap(op, flow, out, "flow");
  return f;
}

// One launch per pyramid level; the first waits for `wait`, the launch API orders the rest.
template <class Launch>
::cl::Event eachLevel(int levels, const Events& wait, Launch launch) {
  ::cl::Event e;
  for (int i = 0; i < levels; ++i) e = launch(i, i == 0 ? wait : Events{});
  return e;
}

}  // namespace

::cl::Event localCorrelation(Queue& q, const Tensor& left, const Tensor& right, const Tensor& out, CorrWindow window,
                             const Events& wait) {
  const char* op = "localCorrelation";
  const auto [l, maps] = checkLocal(op, left, right, out);
  auto k = q.runtime->kernel("local_correlation", "local_correlation", windowOption(window));
  const int blocks = static_cast<int>(pixelBlocks(l.w));
  return k.launch(q, ocl::Range(blocks, l.h, l.n * maps), ocl::Range(std::min(blocks, 4), 1, 1), wait, left,
                  strideArg(left, op), right, strideArg(right, op), out, strideArg(out, op), cl_int(l.n), cl_int(l.c),
                  cl_int(l.h), cl_int(l.w));
}

::cl::Event warpLocalCorrelation(Queue& q, const Tensor& left, const Tensor& right, const Tensor& disp,
                                 const Tensor& out, CorrWindow window, const Events& wait) {
  const char* op = "warpLocalCorrelation";
  const auto [l, maps] = checkLocal(op, left, right, out);
  const Dims4 d = dims4(op, disp, "disp");
  require(d.n == l.n && (d.c == 1 || d.c == 2) && d.h == l.h && d.w == l.w, op,
          "disp " + ocl::shapeString(disp.shape()) + " must be (" + std::to_string(l.n) + ",1|2," +
              std::to_string(l.h) + "," + std::to_string(l.w) + ")");
  requireNoOverlap(op, disp, out, "disp");
  auto k = q.runtime->kernel("local_correlation", "warp_local_correlation", windowOption(window));
  const int blocks = static_cast<int>(pixelBlocks(l.w));
  return k.launch(q, ocl::Range(blocks, l.h, l.n * maps), ocl::Range(std::min(blocks, 4), 1, 1), wait, left,
                  strideArg(left, op), right, strideArg(right, op), disp, strideArg(disp, op), out, strideArg(out, op),
                  cl_int(l.n), cl_int(l.c), cl_int(l.h), cl_int(l.w));
}

CorrPyramid allPairsPyramid(Queue& q, const Tensor& f1, const Tensor& f2, int levels, const Events& wait) {
  const char* op = "allPairsPyramid";
  const Dims4 a = dims4(op, f1, "f1"), b = dims4(op, f2, "f2");
  require(a.n == b.n && a.c == b.c, op, "f1 and f2 differ in batch or channels: " + shapes(f1, f2));
  requireLevels(op, levels, b.h, "f2 height");
  requireLevels(op, levels, b.w, "f2 width");
  const int P = a.h * a.w, Q = b.h * b.w;
  asInt(int64_t(a.n) * P * Q, op);
  CorrPyramid pyr;
  pyr.h1 = a.h;
  pyr.w1 = a.w;
  pyr.levels.emplace_back(*q.runtime, ocl::Shape{a.n, P, b.h, b.w});
  pyr.ready = volume(q, {f1, strideArg(f1, op), 0, cl_int(P)}, {f2, strideArg(f2, op), 0, cl_int(Q)}, pyr.levels[0],
                     a.n, 1, a.c, P, Q, wait);
  for (int i = 1; i < levels; ++i) {
    const Tensor& prev = pyr.levels.back();
    Tensor next(*q.runtime, {a.n, P, prev.dim(2) / 2, prev.dim(3) / 2});
    pyr.ready = pool(q, prev, next, a.n * P, 2);
    pyr.levels.push_back(next);
  }
  return pyr;
}

::cl::Event corrLookup(Queue& q, const CorrPyramid& pyramid, const Tensor& flow, const Tensor& out,
                       const Events& wait) {
  const char* op = "corrLookup";
  require(!pyramid.levels.empty(), op, "empty pyramid");
  const int levels = static_cast<int>(pyramid.levels.size());
  const Dims4 queries{asInt(pyramid.levels[0].dim(0), op), 2, pyramid.h1, pyramid.w1};
  const Dims4 f = checkLookup(op, flow, out, queries, kTaps * kTaps * levels, "the pyramid's");
  auto k = q.runtime->kernel("correlation", "corr_lookup", kOptions);
  return eachLevel(levels, wait, [&](int i, const Events& w) {
    const Tensor& v = pyramid.levels[i];
    return k.launch(q, ocl::Range(pixelBlocks(f.w), f.h, f.n), ocl::Range(1, 1, 1), w, v, flow, strideArg(flow, op),
                    out, strideArg(out, op), cl_int(f.h), cl_int(f.w), asInt(v.dim(2), op), asInt(v.dim(3), op),
                    cl_int(i));
  });
}

CorrFeatures corrFeatures(Queue& q, const Tensor& f1, const Tensor& f2, int levels, const Events& wait) {
  const char* op = "corrFeatures";
  const Dims4 a = dims4(op, f1, "f1"), b = dims4(op, f2, "f2");
  require(a.n == b.n && a.c == b.c, op, "f1 and f2 differ in batch or channels: " + shapes(f1, f2));
  requireLevels(op, levels, b.h, "f2 height");
  requireLevels(op, levels, b.w, "f2 width");
  CorrFeatures cf;
  cf.scale = static_cast<float>(1.0 / std::sqrt(double(a.c)));
  auto transpose = q.runtime->kernel("correlation", "to_channel_last", kOptions);
  auto toChannelLast = [&](const Tensor& src, const Dims4& d, const Events& w) {
    Tensor dst(*q.runtime, {d.n, d.h, d.w, d.c});
    cf.ready = transpose.launch(q, ocl::Range(d.c, size_t(d.h) * d.w, d.n), ocl::Range(std::min(d.c, 64), 1, 1), w, src,
                                strideArg(src, op), dst, cl_int(d.c), cl_int(d.h * d.w));
    return dst;
  };
  cf.f1 = toChannelLast(f1, a, wait);
  cf.f2.push_back(toChannelLast(f2, b, {}));
  auto pool = q.runtime->kernel("correlation", "pool_channel_last", kOptions);
  for (int i = 1; i < levels; ++i) {
    const Tensor& prev = cf.f2.back();
    const int h = asInt(prev.dim(1), op), w = asInt(prev.dim(2), op);
    Tensor next(*q.runtime, {a.n, h / 2, w / 2, a.c});
    cf.ready = pool.launch(q, ocl::Range(a.c, size_t(h / 2) * (w / 2), a.n), ocl::Range(std::min(a.c, 64), 1, 1), {},
                           prev, next, cl_int(a.c), cl_int(h), cl_int(w), cl_int(h / 2), cl_int(w / 2));
    cf.f2.push_back(next);
  }
  return cf;
}

::cl::Event corrLookup(Queue& q, const CorrFeatures& features, const Tensor& flow, const Tensor& out,
                       const Events& wait) {
  const char* op = "corrLookup";
  require(!features.f2.empty(), op, "empty feature pyramid");
  const Tensor& f1 = features.f1;
  const int levels = static_cast<int>(features.f2.size());
  const Dims4 queries{asInt(f1.dim(0), op), 2, asInt(f1.dim(1), op), asInt(f1.dim(2), op)};
  const Dims4 f = checkLookup(op, flow, out, queries, kTaps * kTaps * levels, "the features'");
  auto k = q.runtime->kernel("correlation", "corr_lookup_features", kOptions);
  return eachLevel(levels, wait, [&](int i, const Events& w) {
    const Tensor& f2 = features.f2[i];
    return k.launch(q, ocl::Range(f.w, f.h, f.n), ocl::Range(std::min(f.w, 8), 1, 1), w, f1, f2, flow,
                    strideArg(flow, op), out, strideArg(out, op), cl_int(f.h), cl_int(f.w), asInt(f2.dim(1), op),
                    asInt(f2.dim(2), op), asInt(f1.dim(3), op), cl_int(i), cl_float(features.scale));
  });
}

RowCorrPyramid rowPyramid(Queue& q, const Tensor& left, const Tensor& right, int levels, const Events& wait,
                          CorrScale scale) {
  const char* op = "rowPyramid";
  const Dims4 a = dims4(op, left, "left"), b = dims4(op, right, "right");
  require(a.n == b.n && a.c == b.c && a.h == b.h, op,
          "left and right differ in batch, channels or rows: " + shapes(left, right));
  requireLevels(op, levels, b.w, "right width");
  asInt(int64_t(a.n) * a.h * a.w * b.w, op);
  RowCorrPyramid pyr;
  pyr.levels.emplace_back(*q.runtime, ocl::Shape{a.n, a.h, a.w, b.w});
  pyr.ready = volume(q, {left, strideArg(left, op), cl_int(a.w), cl_int(a.h * a.w)},
                     {right, strideArg(right, op), cl_int(b.w), cl_int(b.h * b.w)}, pyr.levels[0], a.n * a.h, a.h, a.c,
                     a.w, b.w, wait, scale);
  for (int i = 1; i < levels; ++i) {
    const Tensor& prev = pyr.levels.back();
    Tensor next(*q.runtime, {a.n, a.h, a.w, prev.dim(3) / 2});
    pyr.ready = pool(q, prev.reshaped({1, 1, a.n * a.h * a.w, prev.dim(3)}),
                     next.reshaped({1, 1, a.n * a.h * a.w, next.dim(3)}), 1, 1);
    pyr.levels.push_back(next);
  }
  return pyr;
}

::cl::Event rowLookup(Queue& q, const RowCorrPyramid& pyramid, const Tensor& flow, const Tensor& out,
                      const Events& wait) {
  const char* op = "rowLookup";
  require(!pyramid.levels.empty(), op, "empty pyramid");
  const int levels = static_cast<int>(pyramid.levels.size());
  const Tensor& l0 = pyramid.levels[0];
  const Dims4 queries{asInt(l0.dim(0), op), 1, asInt(l0.dim(1), op), asInt(l0.dim(2), op)};
  const Dims4 f = checkLookup(op, flow, out, queries, kTaps * levels, "the pyramid's");
  auto k = q.runtime->kernel("correlation", "row_lookup", kOptions);
  return eachLevel(levels, wait, [&](int i, const Events& w) {
    const Tensor& v = pyramid.levels[i];
    return k.launch(q, ocl::Range(pixelBlocks(f.w), f.h, f.n), ocl::Range(1, 1, 1), w, v, flow, strideArg(flow, op),
                    out, strideArg(out, op), cl_int(f.h), cl_int(f.w), asInt(v.dim(3), op), cl_int(i));
  });
}

}  // namespace bidacl::ops
