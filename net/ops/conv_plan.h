#pragma once
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace bidacl::ops {

// How a convolution runs: which kernel and, for the register-blocked ones, the block
// one work-item computes (vw pixels along x × rb rows × ob output channels) and the
// work-group width. Each distinct plan (with the kernel size, stride and epilogue) is
// one program build, so the choices below come from a small set.
// obFast: consecutive work-items take the output channel blocks of one pixel block
// (which then share their input in cache), rather than neighbouring pixel blocks (which
// suits a GPU's coalescing). prefetch: floats ahead of each input row segment to
// prefetch (the next pixel block's new cache line; 0 = none, needs a clang-based
// OpenCL compiler such as PoCL's).
// Tiled (kernels/conv_tiled.cl, for GPUs): a work-group computes tile.m output pixels ×
// tile.n output channels, each work-item tile.rm × tile.rn of them (the other fields
// go unused).
// Winograd (kernels/conv_winograd.cl, 3×3 stride-1 layers on a CPU) and Gemm (im2col,
// net/ops/conv_gemm.h): ob blocks their matrix products (kernels/conv_panels.cl); the
// other fields go unused. fused (Winograd, one frame tap): one kernel per block of tiles
// instead of three passes through global scratch (net/ops/conv_winograd.h), which
// prefetches each next channel's input rows where prefetch is not 0.
struct ConvTile {
  int m = 64, n = 64, rm = 4, rn = 4;
  int workGroup() const { return (m / rm) * (n / rn); }
  bool operator==(const ConvTile& o) const { return m == o.m && n == o.n && rm == o.rm && rn == o.rn; }
};

struct ConvPlan {
  enum class Path { Direct, Depthwise, Generic, Tiled, Winograd, Gemm };
  Path path = Path::Direct;
  int vw = 16, ob = 16, rb = 1, local = 1;
  bool obFast = true;
  int prefetch = 0;
  bool fused = false;
  ConvTile tile;
  std::string describe() const;  // "direct vw16 ob16 rb1 l1 obfast pf48", "tiled m64 n64 r4x4"
  bool operator==(const ConvPlan& o) const {
    if (path != o.path) return false;
    if (path == Path::Tiled) return tile == o.tile;
    if (path == Path::Generic) return local == o.local;
    return vw == o.vw && ob == o.ob && rb == o.rb && local == o.local && obFast == o.obFast &&
           prefetch == o.prefetch && fused == o.fused;
  }
};

const char* pathName(ConvPlan::Path p);

// What a convolution looks like to the planner, in the kernels' folded form (see
// net/ops/conv_core.h): channels, groups, kernel and strides.
struct ConvShape {
  int outChannels = 0, inChannels = 0, groups = 1;
  int kt = 1, kh = 1, kw = 1, st = 1, sh = 1, sw = 1;
};

// The plan of a layer for a device type ("CPU", "GPU", … as ocl::DeviceInfo::type). The
// output channel block fixes the weight packing, so it is chosen once per layer; the
// row block is then fitted to each output height (fitRows). On a GPU this is the
// direct plan; which plan a shape runs there is chosen per shape (gpuCandidates).
// paths: which of a CPU's own paths a layer may take (both, unless a path is forced),
// the device's native float vector width, which sizes their register blocks, and its
// local memory, which decides whether a Winograd layer runs fused.
// Winograd takes 3×3 stride-1 layers, Gemm those of one kernel row or column, both with
// at least kWinogradChannels input and output channels.
struct CpuPaths {
  bool winograd = true, gemm = true;
  int vectorFloats = 16;
  size_t localBytes = 0;
};
ConvPlan choosePlan(const std::string& deviceType, const ConvShape& s, CpuPaths paths = {});
constexpr int kWinogradChannels = 16;

// What a GPU-typed device can run a shape with, in order of preference when nothing is
// measured: the direct (or depthwise, or generic) plan of choosePlan, and the tiled
// plans whose work-group (≤ maxWorkGroup) and local memory (≤ localBytes) fit.
std::vector<ConvPlan> gpuCandidates(const ConvShape& s, size_t maxWorkGroup, size_t localBytes);
// The plan among them when measurement is off: tiled (the first candidate tile) for
// reductions of at least 64 terms into at least 16 output channels (where a staged
// value is reused enough to pay for the barriers), else the direct plan. outPixels:
// the output pixels of one launch (items × images × rows × columns).
ConvPlan gpuDefault(const std::vector<ConvPlan>& candidates, const ConvShape& s, int64_t outPixels);

// The plan as one line of integers and back (the tuning cache's format); parsePlan
// returns nothing for a line that is not a plan.
std::string encodePlan(const ConvPlan& p);
std::optional<ConvPlan> parsePlan(const std::string& line);

// The local memory a tiled plan's kernel declares.
size_t tiledLocalBytes(const ConvTile& t);
constexpr int kTiledDepth = 16;  // TK: the k extent of a staged tile

// The plan with its row block shrunk (to a power of two) to what outH rows can use.
ConvPlan fitRows(ConvPlan p, int outH);

}  // namespace bidacl::ops
