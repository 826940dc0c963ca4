// Conv2d / Conv3d against the double-accumulating reference. Inputs lie in [-1, 1] and
// weights in ±1/sqrt(fan_in) (as PyTorch initialises them), so outputs stay O(1) and the
// default 1e-5 bound holds even for the longest reductions here (3×3×160 = 1440 terms:
// float rounding grows like sqrt(K)·6e-8 ≈ 2e-6 on sums of magnitude ≤ 1).
#include <cmath>
#include <optional>

#include "net/opcheck/harness.h"
#include "net/ops/conv.h"
#include "net/ops/conv_batchnorm.h"
#include "net/ops/conv_transpose.h"
#include "net/reference/conv.h"

namespace bidacl::opcheck {
namespace {
using ops::Act;
using ops::ConvPlan;

struct Spec {
  ocl::Shape x;  // NCHW, or N,C,T,H,W for Conv3d
  ocl::Shape w;  // (O, C/groups, kh, kw) or (O, C, kt, kh, kw)
  Act act = Act::None;
  int stride = 1;  // every spatial (and, 3-D, frame) dimension
  int groups = 1;
  bool residual = false;
  bool views = false;  // input, output and residual as channel views of wider tensors
  std::optional<ConvPlan> plan;
  bool inSmall = false;  // in the small size class

  Spec(ocl::Shape xs, ocl::Shape ws, Act a = Act::None) : x(std::move(xs)), w(std::move(ws)), act(a) {}
  Spec& s(int v) { stride = v; return *this; }
  Spec& g(int v) { groups = v; return *this; }
  Spec& res() { residual = true; return *this; }
  Spec& view() { views = true; return *this; }
  Spec& force(ConvPlan p) { plan = p; return *this; }
  Spec& small() { inSmall = true; return *this; }
};

ConvPlan plan(ConvPlan::Path path, int vw, int ob, int rb, int local, bool obFast = true) {
  ConvPlan p;
  p.path = path;
  p.vw = vw;
  p.ob = ob;
  p.rb = rb;
  p.local = local;
  p.obFast = obFast;
  return p;
}

// Elements per (n, c) of a tensor.
int64_t plane(const HostTensor& t) { return t.count() / (t.dim(0) * t.dim(1)); }

HostTensor sliceChannels(const HostTensor& t, int64_t c0, int64_t n) {
  ocl::Shape s = t.shape;
  s[1] = n;
  HostTensor out(s);
  const int64_t p = plane(t);
  for (int64_t i = 0; i < t.dim(0); ++i)
    for (int64_t c = 0; c < n; ++c)
      for (int64_t k = 0; k < p; ++k) out.at((i * n + c) * p + k) = t.at((i * t.dim(1) + c0 + c) * p + k);
  return out;
}

void placeChannels(HostTensor& wide, const HostTensor& part, int64_t c0) {
  const int64_t p = plane(part), n = part.dim(1);
  for (int64_t i = 0; i < part.dim(0); ++i)
    for (int64_t c = 0; c < n; ++c)
      for (int64_t k = 0; k < p; ++k) wide.at((i * wide.dim(1) + c0 + c) * p + k) = part.at((i * n + c) * p + k);
}

ocl::Shape widened(ocl::Shape s, int64_t extra) {
  s[1] += extra;
  return s;
}

CaseResult runCase(const Spec& s, ocl::Runtime& rt, std::mt19937& rng) {
  const bool is3d = s.x.size() == 5;
  int64_t fan = s.w[1];
  for (size_t i = 2; i < s.w.size(); ++i) fan *= s.w[i];
  const float bound = 1.f / std::sqrt(static_cast<float>(fan));
  const HostTensor w = randomHost(rng, s.w, -bound, bound), b = randomHost(rng, {s.w[0]}, -0.5f, 0.5f);
  std::array<int, 3> stride{1, 1, 1}, pad{0, 0, 0};
  for (int i = 0; i < 3; ++i) {
    const size_t d = s.w.size() - 3 + i;
    if (d >= 2) pad[i] = static_cast<int>(s.w[d] / 2);
  }
  stride = {is3d ? s.stride : 1, s.stride, s.stride};

  std::optional<ops::Conv2d> c2;
  std::optional<ops::Conv3d> c3;
  ocl::Shape outShape;
  if (is3d) {
    ops::Conv3dOptions o = ops::Conv3dOptions{}.stride(s.stride);
    o.plan = s.plan;
    c3.emplace(rt, w, b, o);
    outShape = c3->outputShape(s.x);
  } else {
    ops::Conv2dOptions o = ops::Conv2dOptions{}.stride(s.stride).grouped(s.groups);
    o.plan = s.plan;
    c2.emplace(rt, w, b, o);
    outShape = c2->outputShape(s.x);
  }

  // Views: the input is channels [2, 2+C) of a wider tensor, the output channels
  // [1, 1+O) of a wider one whose other channels must survive, the residual
  // channels [3, 3+O).
  const int64_t C = s.x[1], O = s.w[0];
  const int64_t xc0 = s.views ? 2 : 0, oc0 = s.views ? 1 : 0, rc0 = s.views ? 3 : 0;
  const HostTensor xWide = randomHost(rng, widened(s.x, s.views ? 3 : 0));
  const HostTensor resWide = randomHost(rng, widened(outShape, s.views ? 4 : 0));
  HostTensor expect = randomHost(rng, widened(outShape, s.views ? 2 : 0), 5, 6);
  const HostTensor x = sliceChannels(xWide, xc0, C), res = sliceChannels(resWide, rc0, O);

  ocl::Tensor dxWide = toDevice(rt, xWide), dResWide = toDevice(rt, resWide), dOutWide = toDevice(rt, expect);
  const ocl::Tensor dx = dxWide.channels(xc0, C), dOut = dOutWide.channels(oc0, O), dRes = dResWide.channels(rc0, O);
  const ocl::Tensor* dr = s.residual ? &dRes : nullptr;
  if (is3d)
    c3->forward(rt.queue(0), dx, dOut, s.act, dr);
  else
    c2->forward(rt.queue(0), dx, dOut, s.act, dr);
  placeChannels(expect, ref::conv3d(x, w, b, stride, pad, s.groups, s.act, s.residual ? &res : nullptr), oc0);
  const ConvPlan used = is3d ? c3->plan(s.x) : c2->plan(s.x);
  // Winograd's transforms (coefficients up to 5 in Bᵀ and 8 in Aᵀ) scale the products'
  // rounding by about ten: 4e-5 still fails any wrong tap, tile or channel by far.
  CaseResult r = compare(toHost(rt.queue(0), dOutWide), expect, used.path == ConvPlan::Path::Winograd ? 4e-5 : 1e-5);
  r.detail = used.describe() + ": " + r.detail;
  return r;
}

std::string describe(const Spec& s) {
  std::string d = "x" + ocl::shapeString(s.x) + " w" + ocl::shapeString(s.w);
  if (s.stride != 1) d += " s" + std::to_string(s.stride);
  if (s.groups != 1) d += " g" + std::to_string(s.groups);
  if (s.act != Act::None) d += " act" + std::to_string(static_cast<int>(s.act));
  if (s.residual) d += " +res";
  if (s.views) d += " views";
  if (s.plan) d += " [" + s.plan->describe() + "]";
  return d;
}

// conv→BN against the folded conv, both on the host reference.
CaseResult foldCase(ocl::Runtime& rt, std::mt19937& rng) {
  const HostTensor x = randomHost(rng, {2, 5, 9, 11}), w = randomHost(rng, {7, 5, 3, 3}, -0.15f, 0.15f),
                   b = randomHost(rng, {7}, -0.5f, 0.5f), gamma = randomHost(rng, {7}, 0.5f, 2.f),
                   beta = randomHost(rng, {7}), mean = randomHost(rng, {7}), var = randomHost(rng, {7}, 0.1f, 3.f);
  const ops::FoldedConv f = ops::foldBatchNorm(w, b, gamma, beta, mean, var);
  ops::Conv2d conv(rt, f.weight, f.bias);
  ocl::Tensor dx = toDevice(rt, x), out(rt, conv.outputShape(x.shape));
  conv.forward(rt.queue(0), dx, out);
  const HostTensor expect =
      ref::batchNorm(ref::conv2d(x, w, b, {1, 1}, {1, 1}, 1, Act::None, nullptr), gamma, beta, mean, var, 1e-5);
  return compare(toHost(rt.queue(0), out), expect);
}
}  // namespace

// ConvTranspose2x (kernel 4, stride 2, padding 1): x (N,C,…), O output channels; views put
// the input in channels [1, 1+C) and the output in [2, 2+O) of wider tensors.
struct TransposeSpec {
  ocl::Shape x;
  int64_t outChannels;
  Act act;
  bool bias, views;
};

CaseResult transposeCase(const TransposeSpec& s, ocl::Runtime& rt, std::mt19937& rng) {
  ocl::Shape ws = {s.x[1], s.outChannels};
  for (size_t i = 2; i < s.x.size(); ++i) ws.push_back(4);
  const float bound = 1.f / std::sqrt(static_cast<float>(ocl::shapeCount(ws) / ws[1]));
  const HostTensor w = randomHost(rng, ws, -bound, bound);
  const HostTensor b = s.bias ? randomHost(rng, {s.outChannels}, -0.5f, 0.5f) : HostTensor();
  ops::ConvTranspose2x layer(rt, w, b);
  const ocl::Shape os = layer.outputShape(s.x);
  const int64_t xc0 = s.views ? 1 : 0, oc0 = s.views ? 2 : 0;
  const HostTensor xWide = randomHost(rng, widened(s.x, s.views ? 2 : 0));
  HostTensor expect = randomHost(rng, widened(os, s.views ? 3 : 0), 5, 6);
  ocl::Tensor dx = toDevice(rt, xWide), dOut = toDevice(rt, expect);
  layer.forward(rt.queue(0), dx.channels(xc0, s.x[1]), dOut.channels(oc0, s.outChannels), s.act);
  placeChannels(expect, ref::convTranspose(sliceChannels(xWide, xc0, s.x[1]), w, b, 2, 1, s.act), oc0);
  return compare(toHost(rt.queue(0), dOut), expect);
}

// Sizes are chosen so that each vectorised case has blocks in the interior, blocks
// with rows (or frames) in the padding and blocks with columns in it: conv_direct
// runs different code for each.
std::vector<OpCase> convCases() {
  using P = ConvPlan::Path;
  std::vector<Spec> specs = {
      // 2-D, the planner's own choices.
      Spec({2, 3, 7, 19}, {5, 3, 3, 3}, Act::ReLU).small(),
      Spec({1, 1, 5, 3}, {1, 1, 3, 3}),
      Spec({1, 2, 17, 33}, {20, 2, 3, 3}, Act::LeakyReLU01),
      Spec({1, 48, 9, 37}, {48, 48, 3, 3}).res(),
      Spec({1, 160, 6, 21}, {24, 160, 3, 3}, Act::ReLU),
      Spec({1, 3, 23, 75}, {16, 3, 7, 7}, Act::ReLU).s(2),
      Spec({2, 5, 18, 71}, {12, 5, 3, 3}, Act::ReLU).s(2).res(),
      Spec({1, 7, 9, 13}, {9, 7, 1, 1}).s(2).small(),
      Spec({3, 9, 5, 13}, {96, 9, 1, 1}, Act::GELU),
      Spec({1, 6, 11, 21}, {10, 6, 1, 5}, Act::Sigmoid),
      Spec({1, 6, 11, 21}, {10, 6, 5, 1}, Act::Tanh),
      Spec({1, 4, 5, 37}, {3, 4, 1, 15}, Act::ReLU6),
      Spec({2, 2, 13, 17}, {2, 2, 7, 7}),
      Spec({1, 10, 12, 20}, {10, 1, 7, 7}).g(10),
      Spec({2, 19, 13, 35}, {19, 1, 7, 7}, Act::GELU).g(19).res().view(),
      Spec({1, 6, 5, 9}, {6, 1, 3, 3}, Act::ReLU).s(2).g(6).small(),
      Spec({1, 4, 7, 9}, {6, 2, 3, 3}, Act::ReLU).g(2).small(),
      Spec({1, 3, 10, 11}, {4, 3, 3, 3}).s(3).small(),
      // Channel views in and out, with and without a residual.
      Spec({2, 5, 6, 21}, {17, 5, 3, 3}, Act::ReLU).res().view().small(),
      Spec({2, 4, 7, 18}, {6, 4, 3, 3}, Act::LeakyReLU01).s(2).view(),
      Spec({2, 8, 3, 7}, {5, 8, 1, 1}).res().view().small(),
      // Forced paths and blockings: the fallback, other CPU blockings, a GPU-style plan.
      Spec({2, 5, 6, 21}, {17, 5, 3, 3}, Act::ReLU).res().view().force(plan(P::Generic, 1, 1, 1, 8)),
      Spec({1, 6, 13, 29}, {21, 6, 3, 3}).res().force(plan(P::Direct, 16, 16, 2, 4)),
      Spec({1, 6, 13, 45}, {21, 6, 3, 3}, Act::ReLU).s(2).force(plan(P::Direct, 8, 4, 4, 2, false)),
      Spec({2, 3, 11, 15}, {9, 3, 7, 7}, Act::ReLU).s(2).res().view().force(plan(P::Direct, 1, 8, 1, 16, false)),
      Spec({1, 5, 9, 23}, {5, 1, 7, 7}).g(5).force(plan(P::Depthwise, 4, 1, 2, 8)),
      // Winograd F(4×4, 3×3): whole and partial tiles, output channels that do not fill a
      // block, views, batches, several chunks of tiles, (1,3,3) 3-D kernels, a forced plan.
      Spec({1, 16, 8, 16}, {16, 16, 3, 3}).small(),
      Spec({2, 20, 9, 37}, {24, 20, 3, 3}, Act::ReLU).res().view().small(),
      Spec({1, 32, 5, 7}, {17, 32, 3, 3}, Act::Sigmoid),
      Spec({1, 18, 1, 3}, {16, 18, 3, 3}),
      Spec({2, 64, 60, 64}, {64, 64, 3, 3}, Act::ReLU).res(),
      Spec({1, 16, 3, 6, 10}, {16, 16, 1, 3, 3}, Act::GELU).res().view(),
      Spec({1, 3, 7, 9}, {5, 3, 3, 3}).force(plan(P::Winograd, 16, 8, 1, 1)).small(),
      // 3-D: the GRU's separable kernels, the flow head's 3×3×3, a pointwise one.
      Spec({1, 5, 3, 5, 45}, {7, 5, 1, 1, 15}, Act::GELU),
      Spec({2, 8, 4, 6, 13}, {4, 8, 1, 1, 5}, Act::Sigmoid),
      Spec({1, 8, 4, 9, 10}, {4, 8, 1, 5, 1}, Act::Tanh).small(),
      Spec({1, 8, 6, 5, 7}, {4, 8, 5, 1, 1}, Act::ReLU),
      Spec({2, 3, 4, 6, 40}, {5, 3, 3, 3, 3}, Act::ReLU).view(),
      Spec({1, 7, 3, 4, 9}, {3, 7, 1, 1, 1}).res().view().small(),
      Spec({2, 6, 5, 4, 11}, {9, 6, 5, 1, 1}, Act::Sigmoid).res().view(),
      Spec({1, 4, 3, 5, 6}, {2, 4, 3, 3, 3}).res().view().force(plan(P::Generic, 1, 1, 1, 8)).small(),
      // IGEV's hourglass: 3×3×3 stride 2 (even and odd extents, frames and rows at the edges).
      Spec({1, 8, 8, 8, 40}, {16, 8, 3, 3, 3}, Act::LeakyReLU001).s(2),
      Spec({2, 3, 7, 5, 37}, {5, 3, 3, 3, 3}, Act::ReLU).s(2).view().small(),
      Spec({1, 4, 5, 6, 9}, {3, 4, 3, 3, 3}).s(2).res().force(plan(P::Generic, 1, 1, 1, 8)),
  };
  std::vector<OpCase> cases;
  for (const Spec& s : specs) {
    cases.push_back({s.x.size() == 5 ? "Conv3d" : "Conv2d", describe(s),
                     [s](ocl::Runtime& rt, std::mt19937& rng) { return runCase(s, rt, rng); }});
    cases.back().small = s.inSmall;
  }
  cases.push_back({"foldBatchNorm", "conv3x3 5->7 then BN", foldCase, true});
  // IGEV's: spx heads 2-D 64→9 with bias, hourglass 3-D 48→32, 16→8 (and one width, odd
  // channel counts, views).
  const std::vector<TransposeSpec> transposed = {
      {{1, 64, 5, 7}, 9, Act::None, true, false},       {{2, 6, 1, 1}, 3, Act::LeakyReLU001, false, true},
      {{1, 8, 3, 4, 5}, 16, Act::LeakyReLU001, false, false}, {{1, 5, 2, 3, 17}, 11, Act::None, true, true},
      {{2, 3, 1, 1, 1}, 2, Act::ReLU, true, false}};
  for (const auto& t : transposed) {
    std::string name = "x" + ocl::shapeString(t.x) + " O" + std::to_string(t.outChannels);
    if (t.act != Act::None) name += " act" + std::to_string(static_cast<int>(t.act));
    if (t.bias) name += " +bias";
    if (t.views) name += " views";
    cases.push_back({"ConvTranspose2x", name, [t](ocl::Runtime& rt, std::mt19937& rng) { return transposeCase(t, rt, rng); },
                     t.outChannels < 16});
  }
  return cases;
}

}  // namespace bidacl::opcheck
