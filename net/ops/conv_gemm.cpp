#include "net/ops/conv_gemm.h"

#include <algorithm>

#include "net/ops/conv_panels.h"

namespace bidacl::ops::gemm {
namespace {
// The reduction depth (channels × taps) of one pass: 2048 × 16 lanes × 4 bytes = 128 kB.
constexpr int kPassDepth = 2048;
constexpr int kPackBlocks = 8;  // blocks of 16 pixels per work-item of pack_panels
}  // namespace

bool eligible(const ConvShape& s) {
  return s.groups == 1 && s.kt == 1 && s.st == 1 && s.sh == 1 && s.sw == 1 && (s.kh == 1 || s.kw == 1);
}

::cl::Event run(ocl::Queue& q, const ConvPlan& p, const ConvGeometry& g, Act act, const ConvLaunch& l,
                const ocl::Events& wait) {
  const int C = l.xi.c, O = l.oi.c, taps = g.kh * g.kw;
  const int blocks = (l.oi.h * l.oi.w + 15) / 16;
  // Channels per pass: a work-item's panel (taps × channels × 16 floats) within a
  // quarter of the L2 cache, so the next work-item still finds it there.
  const int cc = std::clamp(kPassDepth / taps, 1, C);
  const int chunk = static_cast<int>(std::clamp<int64_t>(kPanelChunkFloats / (int64_t{taps} * cc * 16), 1, blocks));
  ocl::Runtime& rt = *q.runtime;
  const ocl::Tensor panels(rt, {1, std::max(kPanelChunkFloats, int64_t{taps} * cc * 16 * chunk)});
  auto pack = rt.kernel("conv_panels", "pack_panels",
                        "-DKH=" + std::to_string(g.kh) + " -DKW=" + std::to_string(g.kw) +
                            " -DPACK_BLOCKS=" + std::to_string(kPackBlocks));
  auto products = panelProducts(rt, p.ob, taps, act, l.res != nullptr, true);
  const ocl::Tensor& r = l.res ? *l.res : l.bias;
  const cl_int nob = (O + p.ob - 1) / p.ob;
  ::cl::Event last;
  ocl::Events first = wait;
  for (cl_int n = 0; n < l.oi.n; ++n)
    for (cl_int t = 0; t < l.oi.t; ++t)
      for (cl_int b0 = 0; b0 < blocks; b0 += chunk)
        for (cl_int c0 = 0; c0 < C; c0 += cc) {
          const cl_int nb = std::min(chunk, blocks - b0), p0 = 16 * b0, nc = std::min(cc, C - c0);
          pack.launch(q, ocl::Range(nc, (nb + kPackBlocks - 1) / kPackBlocks), ocl::Range(1, 1), first, l.x, l.xi,
                      l.oi, g, panels, c0, nc, n, t, p0, nb);
          first.clear();
          last = products.launch(q, ocl::Range(nob, nb, 1), ocl::Range(1, 1, 1), {}, panels, l.weights, l.out, nc,
                                 cl_int{C}, c0, cl_int{O}, nb, cl_int{taps}, cl_int{1}, l.bias, r, l.resNs, l.oi, n,
                                 t, p0, cl_int{c0 == 0}, cl_int{c0 + nc == C});
        }
  return last;
}

}  // namespace bidacl::ops::gemm
