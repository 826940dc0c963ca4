#include "net/ops/conv_gemm.h"

#include <algorithm>
#include <string>

#include "net/ops/conv_panels.h"

namespace bidacl::ops::gemm {
namespace {
// The reduction depth (channels × taps) of one im2col pass: 2048 × 16 lanes × 4 bytes = 128 kB.
constexpr int kPassDepth = 2048;
// A block's row segments of one pass: 16 kB, half the L1 data cache. Measured on the
// 1×1×15 384→128 conv of BiDAStereo (T 4, 64×128, Zen 2): 128 channels a pass ran it
// in 395–400 ms, all 384 in 460–500 ms, 48 in 446–450 ms.
constexpr int kSegmentPassFloats = 4096;
constexpr int kPackBlocks = 8;  // blocks of 16 pixels per work-item of pack_panels
constexpr int kStripRows = 16;  // output rows of a column strip

// How one convolution's panels are laid out and cut: channels per pass, blocks of 16
// output pixels, and the units the panels are packed by (blocks each, floats per
// channel): a block, or for column strips a strip of `unit` blocks.
struct Panels {
  PanelLayout layout;
  int channels, blocks, unit, unitFloats;
};

// One row of taps reads row segments (16 + kw − 1 values per channel, not 16·kw), one
// column of taps strips (16 + kh − 1 rows of 16 for 16 blocks, not 16·kh).
Panels panelsFor(const ConvGeometry& g, const ConvImages& xi, const ConvImages& oi) {
  const int taps = g.kh * g.kw, rowBlocks = (oi.w + 15) / 16;
  if (g.kh == 1 && g.kw > 1 && g.sw == 1) {
    const int seg = 16 + g.kw - 1;
    return {PanelLayout::RowSegments, std::clamp(kSegmentPassFloats / seg, 1, xi.c), oi.h * rowBlocks, 1, seg};
  }
  // Channels per pass: a work-item's panel (taps × channels × 16 floats) within a
  // quarter of the L2 cache, so the next work-item still finds it there.
  const int channels = std::clamp(kPassDepth / taps, 1, xi.c);
  if (g.kw == 1 && g.kh > 1 && g.sh == 1) {
    const int strip = std::min(kStripRows, oi.h), strips = (oi.h + strip - 1) / strip * rowBlocks;
    return {PanelLayout::ColumnStrips, channels, strips * strip, strip, (strip + g.kh - 1) * 16};
  }
  return {PanelLayout::Im2col, channels, (oi.h * oi.w + 15) / 16, 1, taps * 16};
}
}  // namespace

bool eligible(const ConvShape& s) {
  if (s.groups != 1 || s.kt != 1 || s.st != 1) return false;
  return (s.sh == 1 && s.sw == 1 && (s.kh == 1 || s.kw == 1)) || (s.sh == 2 && s.sw == 2);
}

::cl::Event run(ocl::Queue& q, const ConvPlan& p, const ConvGeometry& g, Act act, const ConvLaunch& l,
                const ocl::Events& wait) {
  const int C = l.xi.c, O = l.oi.c;
  const Panels pl = panelsFor(g, l.xi, l.oi);
  const int64_t perUnit = int64_t{pl.channels} * pl.unitFloats;
  const int units = pl.blocks / pl.unit;
  const int chunk = static_cast<int>(std::clamp<int64_t>(kPanelChunkFloats / perUnit, 1, units)) * pl.unit;
  ocl::Runtime& rt = *q.runtime;
  const ocl::Tensor panels(rt, {1, std::max(kPanelChunkFloats, perUnit * (chunk / pl.unit))});
  const std::string shape = "-DKH=" + std::to_string(g.kh) + " -DKW=" + std::to_string(g.kw) + " -DSH=" +
                            std::to_string(g.sh) + " -DSW=" + std::to_string(g.sw) + " -DSTRIP=" +
                            std::to_string(pl.unit);
  const char* packer = pl.layout == PanelLayout::Im2col        ? "pack_panels"
                       : pl.layout == PanelLayout::RowSegments ? "pack_segments"
                                                               : "pack_strips";
  auto pack = rt.kernel("conv_panels", packer, shape + " -DPACK_BLOCKS=" + std::to_string(kPackBlocks));
  // Passes before the last one only add: built without the epilogue, whose code (GELU's
  // above all) costs the loop registers even where it does not run.
  auto inner = panelProducts(rt, p.ob, g.kh * g.kw, Act::None, false, pl.layout, pl.unit);
  auto last = panelProducts(rt, p.ob, g.kh * g.kw, act, l.res != nullptr, pl.layout, pl.unit);
  const ocl::Tensor& r = l.res ? *l.res : l.bias;
  const cl_int nob = (O + p.ob - 1) / p.ob;
  ::cl::Event done;
  ocl::Events first = wait;
  for (cl_int n = 0; n < l.oi.n; ++n)
    for (cl_int t = 0; t < l.oi.t; ++t)
      for (cl_int b0 = 0; b0 < pl.blocks; b0 += chunk)
        for (cl_int c0 = 0; c0 < C; c0 += pl.channels) {
          const cl_int nb = std::min(chunk, pl.blocks - b0), nc = std::min(pl.channels, C - c0);
          const cl_int items =
              pl.layout == PanelLayout::ColumnStrips ? nb / pl.unit : (nb + kPackBlocks - 1) / kPackBlocks;
          pack.launch(q, ocl::Range(nc, items), ocl::Range(1, 1), first, l.x, l.xi, l.oi, g, panels, c0, nc, n, t, b0,
                      nb);
          first.clear();
          const bool final = c0 + nc == C;
          done = (final ? last : inner)
                     .launch(q, ocl::Range(nob, nb, 1), ocl::Range(1, 1, 1), {}, panels, l.weights, l.out, nc,
                             cl_int{C}, c0, cl_int{O}, nb, nc, cl_int{1}, cl_int{1}, l.bias, r, l.resNs, l.oi, n, t, b0,
                             cl_int{c0 == 0}, cl_int{final});
        }
  return done;
}

}  // namespace bidacl::ops::gemm
