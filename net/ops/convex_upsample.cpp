#include "net/ops/convex_upsample.h"

#include "net/ops/gather_common.h"
#include "net/ops/shape_check.h"

namespace bidacl::ops {
namespace {
constexpr int kChannelBlock = 4;  // UP_CHANNELS of kernels/upsample.cl
}  // namespace

::cl::Event convexUpsample(Queue& q, const Tensor& flow, const Tensor& mask, const Tensor& out, int rate,
                           float valueScale, const Events& wait) {
  const char* op = "convexUpsample";
  require(rate >= 1 && rate <= 16, op, "rate must be 1..16, got " + std::to_string(rate));
  const Dims4 f = dims4(op, flow, "flow"), m = dims4(op, mask, "mask"), o = dims4(op, out, "out");
  require(m.n == f.n && m.c == 9 * rate * rate && m.h == f.h && m.w == f.w, op,
          "mask " + ocl::shapeString(mask.shape()) + " must be (" + std::to_string(f.n) + "," +
              std::to_string(9 * rate * rate) + "," + std::to_string(f.h) + "," + std::to_string(f.w) + ") for flow " +
              ocl::shapeString(flow.shape()) + " at rate " + std::to_string(rate));
  require(o.n == f.n && o.c == f.c && int64_t(o.h) == int64_t(f.h) * rate && int64_t(o.w) == int64_t(f.w) * rate, op,
          "out " + ocl::shapeString(out.shape()) + " must be flow " + ocl::shapeString(flow.shape()) + " with H, W x" +
              std::to_string(rate));
  requireNoOverlap(op, flow, out, "flow");
  requireNoOverlap(op, mask, out, "mask");
  auto k = q.runtime->kernel("upsample", "convex_upsample");
  const int blocks = (f.c + kChannelBlock - 1) / kChannelBlock;
  return k.launch(q, ocl::Range(o.w, o.h, size_t(o.n) * blocks), ocl::Range(rowLocal(o.w), 1, 1), wait, flow,
                  strideArg(flow, op), mask, strideArg(mask, op), out, strideArg(out, op), cl_int(f.c), cl_int(f.h),
                  cl_int(f.w), cl_int(rate), cl_float(valueScale));
}

::cl::Event contextUpsample(Queue& q, const Tensor& disp, const Tensor& logits, const Tensor& out, int rate,
                            float valueScale, const Events& wait) {
  const char* op = "contextUpsample";
  require(rate >= 1 && rate <= 16, op, "rate must be 1..16, got " + std::to_string(rate));
  const Dims4 d = dims4(op, disp, "disp"), m = dims4(op, logits, "logits"), o = dims4(op, out, "out");
  require(d.c == 1, op, "disp " + ocl::shapeString(disp.shape()) + " must have one channel");
  require(m.n == d.n && m.c == 9 && int64_t(m.h) == int64_t(d.h) * rate && int64_t(m.w) == int64_t(d.w) * rate, op,
          "logits " + ocl::shapeString(logits.shape()) + " must be (N,9,rH,rW) for disp " +
              ocl::shapeString(disp.shape()) + " at rate " + std::to_string(rate));
  require(o.n == d.n && o.c == 1 && o.h == m.h && o.w == m.w, op,
          "out " + ocl::shapeString(out.shape()) + " must be (N,1) at the logits' size");
  requireNoOverlap(op, disp, out, "disp");
  requireNoOverlap(op, logits, out, "logits");
  auto k = q.runtime->kernel("upsample", "context_upsample");
  return k.launch(q, ocl::Range(o.w, o.h, o.n), ocl::Range(rowLocal(o.w), 1, 1), wait, disp, strideArg(disp, op),
                  logits, strideArg(logits, op), out, strideArg(out, op), cl_int(d.h), cl_int(d.w), cl_int(rate),
                  cl_float(valueScale));
}

}  // namespace bidacl::ops
