#include "net/ops/warp.h"

#include <algorithm>

#include "net/ops/gather_common.h"
#include "net/ops/shape_check.h"

namespace bidacl::ops {
namespace {

constexpr int kChannelBlock = 16;  // WARP_BLOCK of kernels/warp.cl

::cl::Event launchWarp(const char* op, const char* kernel, bool horizontal, Queue& q, const Tensor& x,
                       const Tensor& flow, const Tensor& out, const Events& wait) {
  const Dims4 xd = dims4(op, x, "x"), fd = dims4(op, flow, horizontal ? "disp" : "flow");
  requireSameShape(op, x, out);
  requireRank(op, out, 4, "out");
  require(fd.h == xd.h && fd.w == xd.w, op,
          "flow " + ocl::shapeString(flow.shape()) + " does not cover x " + ocl::shapeString(x.shape()));
  require(horizontal ? (fd.c == 1 || fd.c == 2) : fd.c == 2, op,
          std::string(horizontal ? "disp needs 1 or 2 channels" : "flow needs 2 channels") + ", got " +
              ocl::shapeString(flow.shape()));
  require(xd.n % fd.n == 0, op,
          "flow batch " + std::to_string(fd.n) + " does not divide x batch " + std::to_string(xd.n));
  requireNoOverlap(op, x, out, "x");
  auto k = q.runtime->kernel("warp", kernel);
  const int blocks = static_cast<int>(pixelBlocks(xd.w));
  const ocl::Range local(std::min(blocks, 4), 1, 1);
  if (horizontal)
    return k.launch(q, ocl::Range(blocks, xd.h, xd.n), local, wait, x, strideArg(x, op), flow, strideArg(flow, op),
                    cl_int(fd.n), out, strideArg(out, op), cl_int(xd.c), cl_int(xd.h), cl_int(xd.w));
  const int channelBlocks = (xd.c + kChannelBlock - 1) / kChannelBlock;
  return k.launch(q, ocl::Range(blocks, xd.h, size_t(xd.n) * channelBlocks), local, wait, x, strideArg(x, op), flow,
                  strideArg(flow, op), cl_int(fd.n), out, strideArg(out, op), cl_int(xd.c), cl_int(xd.h),
                  cl_int(xd.w));
}

}  // namespace

::cl::Event warp(Queue& q, const Tensor& x, const Tensor& flow, const Tensor& out, const Events& wait) {
  return launchWarp("warp", "warp_bilinear", false, q, x, flow, out, wait);
}

::cl::Event warpHorizontal(Queue& q, const Tensor& x, const Tensor& disp, const Tensor& out, const Events& wait) {
  return launchWarp("warpHorizontal", "warp_horizontal", true, q, x, disp, out, wait);
}

}  // namespace bidacl::ops
