#include "net/ops/conv_winograd.h"

#include <algorithm>
#include <array>

namespace bidacl::ops::winograd {
namespace {
constexpr int kPositions = 36;  // the 6×6 transformed tile
// G of F(4×4, 3×3) at the points 0, ±1, ±2, ∞.
constexpr std::array<std::array<double, 3>, 6> kG = {{{1.0 / 4, 0, 0},
                                                      {-1.0 / 6, -1.0 / 6, -1.0 / 6},
                                                      {-1.0 / 6, 1.0 / 6, -1.0 / 6},
                                                      {1.0 / 24, 1.0 / 12, 1.0 / 6},
                                                      {1.0 / 24, -1.0 / 12, 1.0 / 6},
                                                      {0, 0, 1}}};
// Scratch per chunk of tiles (transformed inputs and products together), so that a
// chunk's values are still in the last-level cache when the next stage reads them.
constexpr int64_t kChunkFloats = int64_t{2} << 20;
int roundUp(int a, int b) { return (a + b - 1) / b * b; }

std::string options(Act act, bool residual) {
  return actOption(act) + " -DHAS_RES=" + (residual ? "1" : "0");
}
std::string productOptions(const ConvPlan& p) {
  return actOption(Act::None) + " -DHAS_RES=0 -DVW=" + std::to_string(p.vw) + " -DOB=" + std::to_string(p.ob) +
         " -DRB=1 -DKT=1 -DKH=1 -DKW=1 -DST=1 -DSH=1 -DSW=1 -DDEPTHWISE=0 -DSUM_BLOCKS=0 -DOB_FAST=1" +
         " -DWEIGHT_ITEMS=1" + (p.prefetch ? " -DPREFETCH=" + std::to_string(p.prefetch) : "");
}
}  // namespace

bool eligible(const ConvShape& s) {
  return s.groups == 1 && s.kt == 1 && s.kh == 3 && s.kw == 3 && s.st == 1 && s.sh == 1 && s.sw == 1;
}

std::vector<float> transformWeights(const std::vector<float>& weight, int outChannels, int inChannels, int ob) {
  const int blocks = (outChannels + ob - 1) / ob;
  const size_t perItem = static_cast<size_t>(blocks) * inChannels * ob;
  std::vector<float> packed(perItem * kPositions, 0.f);
  for (int o = 0; o < outChannels; ++o)
    for (int c = 0; c < inChannels; ++c) {
      const float* g = &weight[(static_cast<size_t>(o) * inChannels + c) * 9];
      std::array<std::array<double, 3>, 6> gg{};  // G·g
      for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 3; ++j)
          for (int k = 0; k < 3; ++k) gg[i][j] += kG[i][k] * g[k * 3 + j];
      for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) {
          double u = 0;  // (G·g·Gᵀ)[i][j]
          for (int k = 0; k < 3; ++k) u += gg[i][k] * kG[j][k];
          packed[(i * 6 + j) * perItem + (static_cast<size_t>(o / ob) * inChannels + c) * ob + o % ob] =
              static_cast<float>(u);
        }
    }
  return packed;
}

::cl::Event run(ocl::Queue& q, const ConvPlan& p, const ConvGeometry& g, Act act, const Launch& l,
                const ocl::Events& wait) {
  const int C = l.xi.c, O = l.oi.c, tw = (l.oi.w + 3) / 4, th = (l.oi.h + 3) / 4;
  const int64_t rows = static_cast<int64_t>(l.oi.n) * l.oi.t * th;  // rows of tiles
  const int64_t fit = kChunkFloats / (kPositions * static_cast<int64_t>(C + O)) / tw;
  const int chunk = static_cast<int>(std::clamp<int64_t>(fit, 1, rows));
  ocl::Runtime& rt = *q.runtime;
  const ocl::Tensor v(rt, {int64_t{kPositions} * C * chunk * tw}), m(rt, {int64_t{kPositions} * O * chunk * tw});
  // The staged input row: every block of 16 tiles reads 68 columns from 4·(its first tile).
  const int segw = roundUp(std::max(4 * roundUp(tw, 16) + 4, l.xi.w + g.pw), 16);
  auto input = rt.kernel("conv_winograd", "winograd_input", options(Act::None, false) + " -DSEGW=" + std::to_string(segw));
  auto products = rt.kernel("conv", "conv_direct", productOptions(p));
  auto output = rt.kernel("conv_winograd", "winograd_output", options(act, l.res != nullptr));
  const ocl::Tensor& r = l.res ? *l.res : l.bias;
  const ConvGeometry one;
  const cl_int nob = (O + p.ob - 1) / p.ob;
  ::cl::Event last;
  for (int64_t r0 = 0; r0 < rows; r0 += chunk) {
    const cl_int nr = static_cast<cl_int>(std::min<int64_t>(chunk, rows - r0)), n = nr * tw;
    // A chunk of n tiles is laid out with n as its stride (the last one is shorter).
    const ConvImages vi{kPositions, C, 1, 1, n, C * n, n, 0}, mi{kPositions, O, 1, 1, n, O * n, n, 0};
    input.launch(q, ocl::Range(nr, C), ocl::Range(1, 1), r0 ? ocl::Events{} : wait, l.x, l.xi, l.oi, g, v,
                 static_cast<cl_int>(r0), nr);
    products.launch(q, ocl::Range(nob, (n + p.vw - 1) / p.vw, kPositions), ocl::Range(1, 1, 1), {}, v, vi,
                    l.weights, l.zeros, m, mi, l.zeros, 0, one, nob, cl_int{1});
    last = output.launch(q, ocl::Range(nr, O), ocl::Range(1, 1), {}, m, l.oi, l.bias, l.out, r, l.resNs,
                         static_cast<cl_int>(r0), nr);
  }
  return last;
}

}  // namespace bidacl::ops::winograd
