// The tiled implicit-GEMM convolution (kernels/conv_tiled.cl, a GPU's plan), forced on
// whatever device runs the check, against the double-accumulating reference. Sizes are
// awkward on purpose: pixel counts, output channels and reductions that are not
// multiples of the tile (partial tiles in every dimension), batches, strides 1–3,
// groups, channel views and residuals, and each tile shape the GPU planner offers.
#include "net/opcheck/conv_case.h"

namespace bidacl::opcheck {
namespace {
using ops::Act;

// A spec forcing the tiled path with tile t.
struct TiledSpec : ConvSpec {
  ops::ConvTile tile;
  TiledSpec(ocl::Shape x, ocl::Shape w, ops::ConvTile t, Act act = Act::None) : ConvSpec(std::move(x), std::move(w), act), tile(t) {
    ops::ConvPlan p;
    p.path = ops::ConvPlan::Path::Tiled;
    p.tile = t;
    force(p);
  }
};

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

TiledSpec spec(ocl::Shape x, ocl::Shape w, ops::ConvTile t, Act act = Act::None) { return TiledSpec(std::move(x), std::move(w), t, act); }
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
    cases.push_back(convCase(s.x.size() == 5 ? "Conv3dTiled" : "Conv2dTiled", describe(s), s));
  return allSmall(std::move(cases));
}

}  // namespace bidacl::opcheck
