#include "net/ops/conv_plan.h"

#include "net/ops/conv_gemm.h"
#include "net/ops/conv_winograd.h"

#include <algorithm>
#include <sstream>

namespace bidacl::ops {
namespace {
int pow2AtLeast(int v) {
  int p = 1;
  while (p < v) p *= 2;
  return p;
}
int pow2AtMost(int v) {
  int p = 1;
  while (p * 2 <= v) p *= 2;
  return p;
}
}  // namespace

const char* pathName(ConvPlan::Path p) {
  switch (p) {
    case ConvPlan::Path::Direct: return "direct";
    case ConvPlan::Path::Depthwise: return "depthwise";
    case ConvPlan::Path::Generic: return "generic";
    case ConvPlan::Path::Tiled: return "tiled";
    case ConvPlan::Path::Winograd: return "winograd";
    case ConvPlan::Path::Gemm: return "gemm";
  }
  return "?";
}

std::string ConvPlan::describe() const {
  if (path == Path::Tiled)
    return "tiled m" + std::to_string(tile.m) + " n" + std::to_string(tile.n) + " r" + std::to_string(tile.rm) + "x" +
           std::to_string(tile.rn);
  if (path == Path::Generic) return std::string(pathName(path)) + " l" + std::to_string(local);
  if (path == Path::Gemm) return std::string(pathName(path)) + " ob" + std::to_string(ob);
  return std::string(pathName(path)) + " vw" + std::to_string(vw) + " ob" + std::to_string(ob) + " rb" +
         std::to_string(rb) + " l" + std::to_string(local) + (obFast ? " obfast" : "") +
         (prefetch ? " pf" + std::to_string(prefetch) : "") + (fused ? " fused" : "");
}

ConvPlan choosePlan(const std::string& deviceType, const ConvShape& s, CpuPaths paths) {
  const bool gpu = deviceType == "GPU";
  ConvPlan p;
  const bool depthwise = s.groups > 1 && s.groups == s.outChannels && s.inChannels == 1;
  if ((s.groups > 1 && !depthwise) || s.sh > 2 || s.sw > 2 || s.st > 2) {
    p.path = ConvPlan::Path::Generic;
    p.vw = p.ob = p.rb = 1;
    p.obFast = false;
    p.local = gpu ? 64 : 8;
    return p;
  }
  if (gpu) {
    // Scalar work-items in wide groups, neighbours along x (coalesced loads).
    p.vw = 1;
    p.local = 64;
    p.obFast = false;
    p.path = depthwise ? ConvPlan::Path::Depthwise : ConvPlan::Path::Direct;
    p.ob = depthwise ? 1 : std::min(8, pow2AtLeast(s.outChannels));
    p.rb = depthwise ? 2 : 1;
    return p;
  }
  // CPU (measured on PoCL, AVX-512): a work-item is 16 floats along x and about 16
  // accumulator vectors (ob·rb, half the register file). Work-groups of one: with more
  // work-items PoCL keeps every loop-carried value in a per-work-item array when the
  // loop body is too big to unroll, so each accumulator update becomes a store (2×
  // slower), while a group costs it only ~10 ns. Prefetching the next pixel block's
  // new cache line of each input row hides the memory latency that the row-by-row
  // traversal exposes (+15–45%).
  p.vw = 16;
  p.local = 1;
  p.prefetch = 3 * p.vw * s.sw;
  if (depthwise) {
    // Channels are independent: neighbours along x share input lines (obFast would
    // jump between channel planes). Four rows: eight spill the 49 broadcast weights.
    p.path = ConvPlan::Path::Depthwise;
    p.obFast = false;
    p.ob = 1;
    p.rb = 4;
    return p;
  }
  p.path = ConvPlan::Path::Direct;
  p.obFast = true;
  const bool wide = s.inChannels >= kWinogradChannels && s.outChannels >= kWinogradChannels;
  const bool avx2 = paths.vectorFloats < 16;
  // The products' register block: 16 tiles × ob output channels of accumulators, half
  // the register file: 16 vectors with AVX-512, 12 of AVX2's 16 (measured there: ob 6
  // is 20 % faster than 16, which spills).
  const int productBlock = avx2 ? 6 : std::min(16, pow2AtLeast(s.outChannels));
  if (paths.winograd && wide && winograd::eligible(s)) {
    p.path = ConvPlan::Path::Winograd;
    p.ob = productBlock;
    p.rb = 1;
    p.fused = winograd::fusable(s, paths.localBytes);
    return p;
  }
  // Measured on AVX2 only (1×5, 5×1, 1×1 and 1×15 layers of 128–384 channels:
  // 1.2–1.9× the direct kernel; the encoders' stride-2 3×3 and 1×1 layers of 64–128
  // channels: 1.5–1.7×); AVX-512 keeps the direct plans measured there. Strided ones
  // from 64 channels: IGEV's 32→48 stem, a fraction of a millisecond either way, meets
  // its golden with the direct kernel's order of summation (8e-5 of the bar 1e-4) and
  // not with im2col's (1.08e-4).
  const bool strided = s.sh > 1 || s.sw > 1;
  if (paths.gemm && wide && gemm::eligible(s) && avx2 && (!strided || s.inChannels >= 64)) {
    p.path = ConvPlan::Path::Gemm;
    p.ob = productBlock;
    p.rb = 1;
    return p;
  }
  // Accumulators of 16 floats: 16 with AVX-512's 32 registers; 6 (12 registers) of
  // AVX2's 16, where 16 spill (measured on 1×5, 5×1, 1×1 layers of 256–384 channels:
  // ob 6 runs 1.2–1.7× ob 16). A kernel row (1×k) reads k overlapping vectors per
  // row: there 8 pixels × 12 channels measured 1.2× 16 × 6.
  // 3-D kernels sum each input channel's taps apart (SUM_BLOCKS in kernels/conv.cl): the
  // partial sums double the accumulators, so half the block keeps them in registers.
  if (avx2 && s.kh == 1 && s.kw > 1 && s.kt == 1 && s.outChannels >= 12) {
    p.vw = 8;
    p.prefetch = 3 * p.vw * s.sw;
    p.ob = 12;
    return p;
  }
  const int accumulators = (avx2 ? 6 : 16) / (s.kt > 1 ? 2 : 1);
  p.ob = std::min(accumulators, pow2AtLeast(s.outChannels));
  p.rb = std::max(1, accumulators / p.ob);
  return p;
}

namespace {
ConvPlan tiled(int m, int n, int rm, int rn) {
  ConvPlan p;
  p.path = ConvPlan::Path::Tiled;
  p.tile = {m, n, rm, rn};
  return p;
}
}  // namespace

size_t tiledLocalBytes(const ConvTile& t) { return sizeof(float) * kTiledDepth * (t.m + t.n); }

std::vector<ConvPlan> gpuCandidates(const ConvShape& s, size_t maxWorkGroup, size_t localBytes) {
  std::vector<ConvPlan> c = {choosePlan("GPU", s)};
  // Wide layers, many pixels per channel (narrow layers), few pixels, and the largest
  // register block; each satisfies conv_tiled.cl's divisibility rules.
  for (const ConvPlan& t : {tiled(64, 64, 4, 4), tiled(128, 16, 8, 2), tiled(32, 32, 2, 2), tiled(128, 64, 8, 4)})
    if (static_cast<size_t>(t.tile.workGroup()) <= maxWorkGroup && tiledLocalBytes(t.tile) <= localBytes)
      c.push_back(t);
  return c;
}

ConvPlan gpuDefault(const std::vector<ConvPlan>& candidates, const ConvShape& s, int64_t outPixels) {
  const int64_t reduction = static_cast<int64_t>(s.inChannels) * s.kt * s.kh * s.kw;
  const bool reused = reduction >= 64 && s.outChannels / s.groups >= 16 && outPixels >= 64;
  if (reused && candidates.size() > 1 && candidates[0].path != ConvPlan::Path::Depthwise) return candidates[1];
  return candidates[0];
}

std::string encodePlan(const ConvPlan& p) {
  std::ostringstream o;
  o << static_cast<int>(p.path) << ' ' << p.vw << ' ' << p.ob << ' ' << p.rb << ' ' << p.local << ' '
    << (p.obFast ? 1 : 0) << ' ' << p.prefetch << ' ' << p.tile.m << ' ' << p.tile.n << ' ' << p.tile.rm << ' '
    << p.tile.rn << ' ' << (p.fused ? 1 : 0);
  return o.str();
}

std::optional<ConvPlan> parsePlan(const std::string& line) {
  std::istringstream in(line);
  int path = -1, obFast = 0, fused = 0;
  ConvPlan p;
  in >> path >> p.vw >> p.ob >> p.rb >> p.local >> obFast >> p.prefetch >> p.tile.m >> p.tile.n >> p.tile.rm >>
      p.tile.rn;
  if (!in || path < 0 || path > static_cast<int>(ConvPlan::Path::Gemm)) return std::nullopt;
  if (!(in >> fused)) fused = 0;  // lines written before the field existed
  p.path = static_cast<ConvPlan::Path>(path);
  p.obFast = obFast != 0;
  p.fused = fused != 0;
  return p;
}

ConvPlan fitRows(ConvPlan p, int outH) {
  p.rb = std::min(p.rb, pow2AtMost(std::max(1, outH)));
  return p;
}

}  // namespace bidacl::ops
