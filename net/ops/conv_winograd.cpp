#include "net/ops/conv_winograd.h"

#include "net/ops/conv_panels.h"

#include <algorithm>
#include <array>
#include <optional>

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
int roundUp(int a, int b) { return (a + b - 1) / b * b; }

// A chunk of one item: output frames t0 … t0+frames−1, tile rows ty0 … ty0+rows−1.
struct Chunk {
  int frames, rows;
};

// The largest chunk within kPanelChunkFloats: whole frames while one fits, else rows of one.
// tw: tiles per row, rounded up to whole blocks of 16.
Chunk chunkFor(int C, int O, int kt, int tw, int th, int outFrames) {
  const int64_t perRow = int64_t{kPositions} * tw, budget = kPanelChunkFloats / perRow;
  const int64_t frames = budget / (static_cast<int64_t>(C + O) * th) - (kt - 1);
  if (frames >= 1) return {static_cast<int>(std::min<int64_t>(frames, outFrames)), th};
  const int64_t rows = budget / (static_cast<int64_t>(C) * kt + O);
  return {1, static_cast<int>(std::clamp<int64_t>(rows, 1, th))};
}

// The products of one chunk (v: its panels of vc channels, from the first channel read)
// and their output transform into the chunk's tiles of l.out.
struct ChunkPass {
  ocl::Kernel products, output;
  const ConvLaunch& l;
  cl_int C, nob, kt;

  ChunkPass(ocl::Runtime& rt, const ConvPlan& p, Act act, const ConvLaunch& launch, int taps, int channels)
      : products(panelProducts(rt, p.ob, taps, Act::None, false, PanelLayout::Winograd)),
        output(rt.kernel("conv_winograd", "winograd_output", epilogueOptions(act, launch.res != nullptr))),
        l(launch),
        C(channels),
        nob((launch.oi.c + p.ob - 1) / p.ob),
        kt(taps) {}

  ::cl::Event run(ocl::Queue& q, const ocl::Tensor& v, cl_int vc, const ocl::Tensor& m, cl_int n, cl_int t0,
                  cl_int ty0, cl_int nf, cl_int nty, cl_int blocks) {
    const cl_int O = l.oi.c, out = nf * nty;
    products.launch(q, ocl::Range(nob, blocks, kPositions * nf), ocl::Range(1, 1, 1), {}, v, l.weights, m, C, C,
                    cl_int{0}, O, blocks, vc, nf + kt - 1, nf, l.bias, l.bias, cl_int{0}, l.oi, cl_int{0},
                    cl_int{0}, cl_int{0}, cl_int{1}, cl_int{1});
    const ocl::Tensor& r = l.res ? *l.res : l.bias;
    return output.launch(q, ocl::Range(out, O), ocl::Range(1, 1), {}, m, l.oi, l.bias, l.out, r, l.resNs, n, t0,
                         ty0, nty, out);
  }
};
}  // namespace

bool eligible(const ConvShape& s) {
  return s.groups == 1 && s.kh == 3 && s.kw == 3 && s.st == 1 && s.sh == 1 && s.sw == 1;
}

bool fusable(const ConvShape& s, size_t localBytes) {
  return eligible(s) && s.kt == 1 && fusedLocalBytes(s.inChannels) <= localBytes;
}

size_t fusedLocalBytes(int inChannels) { return size_t{kPositions} * 16 * sizeof(float) * inChannels; }

std::vector<float> transformWeights(const std::vector<float>& weight, int outChannels, int inChannels, int kt,
                                    int ob) {
  const int blocks = (outChannels + ob - 1) / ob;
  const size_t perItem = static_cast<size_t>(blocks) * inChannels * kt * ob;
  std::vector<float> packed(perItem * kPositions, 0.f);
  for (int o = 0; o < outChannels; ++o)
    for (int c = 0; c < inChannels; ++c)
      for (int f = 0; f < kt; ++f) {
        const float* g = &weight[((static_cast<size_t>(o) * inChannels + c) * kt + f) * 9];
        std::array<std::array<double, 3>, 6> gg{};  // G·g
        for (int i = 0; i < 6; ++i)
          for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 3; ++k) gg[i][j] += kG[i][k] * g[k * 3 + j];
        const size_t at = ((static_cast<size_t>(o / ob) * inChannels + c) * kt + f) * ob + o % ob;
        for (int i = 0; i < 6; ++i)
          for (int j = 0; j < 6; ++j) {
            double u = 0;  // (G·g·Gᵀ)[i][j]
            for (int k = 0; k < 3; ++k) u += gg[i][k] * kG[j][k];
            packed[(i * 6 + j) * perItem + at] = static_cast<float>(u);
          }
      }
  return packed;
}

// One launch: work-item (block, tile row, item·frame) as winograd_fused reads them.
::cl::Event runFused(ocl::Queue& q, const ConvPlan& p, const ConvGeometry& g, Act act, const ConvLaunch& l,
                     const ocl::Events& wait) {
  const int tw = (l.oi.w + 3) / 4, th = (l.oi.h + 3) / 4, nblk = (tw + 15) / 16;
  auto fused = q.runtime->kernel("conv_winograd", "winograd_fused",
                                 epilogueOptions(act, l.res != nullptr) + " -DCIN=" + std::to_string(l.xi.c) +
                                     " -DOB=" + std::to_string(p.ob) + (p.prefetch ? " -DPREFETCH" : ""));
  const ocl::Tensor& r = l.res ? *l.res : l.bias;
  return fused.launch(q, ocl::Range(nblk, th, l.oi.n * l.oi.t), ocl::Range(1, 1, 1), wait, l.x, l.xi, l.oi, g,
                      l.weights, l.bias, l.out, r, l.resNs);
}

bool takesCompanion(const ConvPlan& p) { return p.path == ConvPlan::Path::Winograd && !p.fused; }

::cl::Event run(ocl::Queue& q, const ConvPlan& p, const ConvGeometry& g, Act act, const ConvLaunch& l,
                const ocl::Events& wait, const Companion* companion) {
  if (p.fused) return runFused(q, p, g, act, l, wait);
  const int C = l.xi.c, O = l.oi.c, tw = (l.oi.w + 3) / 4, th = (l.oi.h + 3) / 4, kt = g.kt;
  const int O2 = companion ? companion->launch.oi.c : 0;
  const int nblk = (tw + 15) / 16;
  const Chunk chunk = chunkFor(C, O + O2, kt, 16 * nblk, th, l.oi.t);
  ocl::Runtime& rt = *q.runtime;
  // V, then M (and the companion's M), in one scratch of the shared size.
  const int64_t most = int64_t{kPositions} * chunk.rows * 16 * nblk;
  const int64_t vCount = most * C * (chunk.frames + kt - 1), mCount = most * O * chunk.frames,
                m2Count = most * O2 * chunk.frames;
  const ocl::Tensor scratch = ocl::Tensor(rt, {1, std::max(kPanelChunkFloats, vCount + mCount + m2Count)});
  const ocl::Tensor v = scratch.channels(0, vCount), m = scratch.channels(vCount, mCount);
  // The staged input row: every block of 16 tiles reads 68 columns from 4·(its first tile).
  const int segw = roundUp(std::max(64 * nblk + 4, l.xi.w + g.pw), 16);
  auto input = rt.kernel("conv_winograd", "winograd_input",
                         epilogueOptions(Act::None, false) + " -DSEGW=" + std::to_string(segw) +
                             (p.prefetch ? " -DPREFETCH" : ""));
  ChunkPass main(rt, p, act, l, kt, C);
  std::optional<ChunkPass> second;
  if (companion) second.emplace(rt, companion->plan, companion->act, companion->launch, kt, C - companion->c0);
  ::cl::Event last;
  ocl::Events first = wait;
  for (cl_int n = 0; n < l.oi.n; ++n)
    for (cl_int t0 = 0; t0 < l.oi.t; t0 += chunk.frames)
      for (cl_int ty0 = 0; ty0 < th; ty0 += chunk.rows) {
        const cl_int nf = std::min(chunk.frames, l.oi.t - t0), nty = std::min(chunk.rows, th - ty0);
        const cl_int in = (nf + kt - 1) * nty, blocks = nty * nblk;
        input.launch(q, ocl::Range(in, C), ocl::Range(1, 1), first, l.x, l.xi, l.oi, g, v, n, t0 - g.pt, ty0, nty, in);
        first.clear();
        last = main.run(q, v, C, m, n, t0, ty0, nf, nty, blocks);
        if (second)
          last = second->run(q, scratch.channels(int64_t{16} * companion->c0, vCount - int64_t{16} * companion->c0),
                             C, scratch.channels(vCount + mCount, m2Count), n, t0, ty0, nf, nty, blocks);
      }
  return last;
}

}  // namespace bidacl::ops::winograd
