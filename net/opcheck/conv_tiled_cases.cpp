// The tiled implicit-GEMM convolution (kernels/conv_tiled.cl, a GPU's plan), forced on
// whatever device runs the check, against the double-accumulating reference. Sizes are
// awkward on purpose: pixel counts, output channels and reductions that are not
// multiples of the tile (partial tiles in every dimension), batches, strides 1–3,
// groups, channel views and residuals, and each tile shape the GPU planner offers.
#include <cmath>
#include <optional>

#include "net/opcheck/harness.h"
#include "net/ops/conv.h"
#include "net/reference/conv.h"

namespace bidacl::opcheck {
namespace {
using ops::Act;

constexpr float kOutside = 7.f;  // what the output tensor's channels outside the view hold

struct TiledSpec {
  ocl::Shape x, w;  // NCHW or N,C,T,H,W input; (O, C/groups, k…) weight
  ops::ConvTile tile;
  int stride = 1, groups = 1;
  Act act = Act::None;
  bool residual = false, views = false;
};

// t as channels [c0, c0 + t.dim(1)) of a wider device tensor whose other channels are
// `fill` (views), or as a tensor of its own.
struct Placed {
  ocl::Tensor wide, view;
};
Placed place(ocl::Runtime& rt, const HostTensor& t, bool views, int64_t c0, float fill) {
  if (!views) {
    ocl::Tensor d = toDevice(rt, t);
    return {d, d};
  }
  ocl::Shape s = t.shape;
  s[1] += c0 + 1;
  Placed p{toDevice(rt, HostTensor(s, std::vector<float>(static_cast<size_t>(ocl::shapeCount(s)), fill))), {}};
  p.view = p.wide.channels(c0, t.dim(1));
  p.view.upload(rt.queue(0), t.data);
  return p;
}

// Whether the channels of `wide` outside [c0, c0 + n) still hold kOutside.
bool outsideIntact(ocl::Queue& q, const ocl::Tensor& wide, int64_t c0, int64_t n) {
  for (const auto& [from, count] : {std::pair<int64_t, int64_t>{0, c0}, {c0 + n, wide.dim(1) - c0 - n}}) {
    if (count == 0) continue;
    for (float v : wide.channels(from, count).download(q))
      if (v != kOutside) return false;
  }
  return true;
}

CaseResult runTiled(const TiledSpec& s, ocl::Runtime& rt, std::mt19937& rng) {
  const bool is3d = s.x.size() == 5;
  int64_t fan = 1;
  for (size_t i = 1; i < s.w.size(); ++i) fan *= s.w[i];
  const float bound = 1.f / std::sqrt(static_cast<float>(fan));
  const HostTensor w = randomHost(rng, s.w, -bound, bound), b = randomHost(rng, {s.w[0]}, -0.5f, 0.5f);
  ops::ConvPlan plan;
  plan.path = ops::ConvPlan::Path::Tiled;
  plan.tile = s.tile;
  std::optional<ops::Conv2d> c2;
  std::optional<ops::Conv3d> c3;
  if (is3d)
    c3.emplace(rt, w, b, ops::Conv3dOptions{}.stride(s.stride).forcePlan(plan));
  else
    c2.emplace(rt, w, b, ops::Conv2dOptions{}.stride(s.stride).grouped(s.groups).forcePlan(plan));
  const ops::ConvLayer& layer = is3d ? static_cast<const ops::ConvLayer&>(*c3) : *c2;

  const ocl::Shape os = layer.outputShape(s.x);
  const HostTensor x = randomHost(rng, s.x), res = randomHost(rng, os);
  const Placed dx = place(rt, x, s.views, 2, 0.f), dres = place(rt, res, s.views, 3, 0.f);
  const Placed dout = place(rt, HostTensor(os, std::vector<float>(static_cast<size_t>(ocl::shapeCount(os)), kOutside)),
                            s.views, 1, kOutside);
  layer.forward(rt.queue(0), dx.view, dout.view, s.act, s.residual ? &dres.view : nullptr);

  std::array<int, 3> stride{is3d ? s.stride : 1, s.stride, s.stride}, pad{0, 0, 0};
  for (int i = 0; i < 3; ++i)
    if (const size_t d = s.w.size() - 3 + i; d >= 2) pad[i] = static_cast<int>(s.w[d] / 2);
  const HostTensor expect = ref::conv3d(x, w, b, stride, pad, s.groups, s.act, s.residual ? &res : nullptr);
  CaseResult r = compare(toHost(rt.queue(0), dout.view), expect);
  if (s.views && !outsideIntact(rt.queue(0), dout.wide, 1, os[1])) {
    r.maxError = INFINITY;
    r.detail = "wrote outside the output's channels; " + r.detail;
  }
  r.detail = layer.plan(s.x).describe() + ": " + r.detail;
  return r;
}

std::string describe(const TiledSpec& s) {
  std::string d = "x" + ocl::shapeString(s.x) + " w" + ocl::shapeString(s.w) + " m" + std::to_string(s.tile.m) +
                  "n" + std::to_string(s.tile.n) + "r" + std::to_string(s.tile.rm) + "x" + std::to_string(s.tile.rn);
  if (s.stride != 1) d += " s" + std::to_string(s.stride);
  if (s.groups != 1) d += " g" + std::to_string(s.groups);
  if (s.act != Act::None) d += " act" + std::to_string(static_cast<int>(s.act));
  if (s.residual) d += " +res";
  if (s.views) d += " views";
  return d;
}

TiledSpec spec(ocl::Shape x, ocl::Shape w, ops::ConvTile t, Act act = Act::None) {
  TiledSpec s;
  s.x = std::move(x);
  s.w = std::move(w);
  s.tile = t;
  s.act = act;
  return s;
}
TiledSpec strided(TiledSpec s, int v) { s.stride = v; return s; }
TiledSpec grouped(TiledSpec s, int g) { s.groups = g; return s; }
TiledSpec withRes(TiledSpec s) { s.residual = true; return s; }
TiledSpec viewed(TiledSpec s) { s.views = true; return s; }
}  // namespace

std::vector<OpCase> convTiledCases() {
  const ops::ConvTile wide{64, 64, 4, 4}, tall{128, 16, 8, 2}, small{32, 32, 2, 2}, big{128, 64, 8, 4};
  const std::vector<TiledSpec> specs = {
      // 2-D: K = 27 (one partial k step), 80 pixels (a partial pixel tile), 5 channels.
      spec({2, 3, 5, 8}, {5, 3, 3, 3}, wide, Act::ReLU),
      spec({1, 20, 9, 13}, {70, 20, 3, 3}, wide, Act::LeakyReLU01),  // K 180, 2 channel tiles
      withRes(viewed(spec({2, 9, 7, 11}, {17, 9, 3, 3}, tall, Act::GELU))),
      strided(spec({1, 3, 15, 21}, {16, 3, 7, 7}, small, Act::ReLU), 2),
      withRes(strided(spec({2, 6, 11, 14}, {12, 6, 3, 3}, wide), 2)),
      strided(spec({1, 4, 10, 11}, {6, 4, 3, 3}, tall), 3),
      spec({3, 24, 5, 7}, {40, 24, 1, 1}, big, Act::Sigmoid),  // flat 1×1
      viewed(spec({2, 8, 3, 7}, {5, 8, 1, 1}, small)),
      spec({1, 6, 11, 21}, {10, 6, 1, 5}, wide, Act::Tanh),
      spec({1, 6, 11, 21}, {10, 6, 5, 1}, tall, Act::ReLU6),
      grouped(spec({1, 8, 7, 9}, {6, 4, 3, 3}, wide, Act::ReLU), 2),
      withRes(grouped(spec({1, 6, 5, 9}, {6, 1, 3, 3}, small), 6)),  // depthwise
      // 3-D: the GRU's separable kernels (time plane and images), 3×3×3 at strides 1, 2.
      spec({1, 5, 3, 5, 19}, {7, 5, 1, 1, 15}, wide, Act::GELU),
      withRes(viewed(spec({2, 6, 5, 4, 11}, {9, 6, 5, 1, 1}, tall, Act::Sigmoid))),
      viewed(spec({2, 3, 4, 6, 10}, {5, 3, 3, 3, 3}, small, Act::ReLU)),
      strided(spec({1, 8, 7, 6, 9}, {16, 8, 3, 3, 3}, big, Act::LeakyReLU001), 2),
      withRes(spec({1, 7, 3, 4, 9}, {3, 7, 1, 1, 1}, wide)),
  };
  std::vector<OpCase> cases;
  for (const TiledSpec& s : specs)
    cases.push_back({s.x.size() == 5 ? "Conv3dTiled" : "Conv2dTiled", describe(s),
                     [s](ocl::Runtime& rt, std::mt19937& rng) { return runTiled(s, rt, rng); },
                     /*small=*/true});
  return cases;
}

}  // namespace bidacl::opcheck
