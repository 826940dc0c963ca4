#include "net/ops/cost_volume.h"

#include "net/ops/conv_core.h"
#include "net/ops/gather_common.h"
#include "net/ops/planes.h"
#include "net/ops/shape_check.h"

namespace bidacl::ops {

::cl::Event groupwiseCorrelation(Queue& q, const Tensor& left, const Tensor& right, const Tensor& out, int groups,
                                 const Events& wait) {
  const char* op = "groupwiseCorrelation";
  const Dims4 l = dims4(op, left, "left"), r = dims4(op, right, "right");
  require(l.n == r.n && l.c == r.c && l.h == r.h && l.w == r.w, op,
          "left " + ocl::shapeString(left.shape()) + " and right " + ocl::shapeString(right.shape()) + " differ");
  require(groups > 0 && l.c % groups == 0, op,
          std::to_string(groups) + " groups do not divide " + std::to_string(l.c) + " channels");
  requireRank(op, out, 5, "out");
  require(out.dim(0) == l.n && out.dim(1) == groups && out.dim(3) == l.h && out.dim(4) == l.w && out.contiguous(), op,
          "out " + ocl::shapeString(out.shape()) + " must be a dense (" + std::to_string(l.n) + "," +
              std::to_string(groups) + ",D," + std::to_string(l.h) + "," + std::to_string(l.w) + ")");
  requireIntIndexable(op, out);
  requireNoOverlap(op, left, out, "left");
  requireNoOverlap(op, right, out, "right");
  const int D = asInt(out.dim(2), op);
  auto k = q.runtime->kernel("cost_volume", "gwc_volume", "-DCPG=" + std::to_string(l.c / groups));
  return k.launch(q, ocl::Range(pixelBlocks(l.w), l.h, size_t(l.n) * groups), ocl::Range(1, 1, 1), wait, left,
                  strideArg(left, op), right, strideArg(right, op), out, cl_int(groups), cl_int(D), cl_int(l.h),
                  cl_int(l.w));
}

::cl::Event scaleFrames(Queue& q, const Tensor& volume, const Tensor& scale, const Tensor& out, const Events& wait) {
  const char* op = "scaleFrames";
  requireRank(op, volume, 5, "volume");
  requireRank(op, scale, 4, "scale");
  requireSameShape(op, volume, out);
  require(scale.dim(0) == volume.dim(0) && scale.dim(1) == volume.dim(1) && scale.dim(2) == volume.dim(3) &&
              scale.dim(3) == volume.dim(4),
          op, "scale " + ocl::shapeString(scale.shape()) + " does not match volume " + ocl::shapeString(volume.shape()));
  require(scale.contiguous(), op, "needs a dense scale map");
  requireIntIndexable(op, volume);
  requireIntIndexable(op, out);
  require(!sharesElements(scale, out), op, "scale overlaps the output");
  require(!sharesElements(volume, out) || (volume.offset() == out.offset() && volume.batchStride() == out.batchStride()),
          op, "volume partially overlaps the output");
  const int D = asInt(volume.dim(2), op), H = asInt(volume.dim(3), op), W = asInt(volume.dim(4), op);
  auto k = q.runtime->kernel("cost_volume", "scale_frames");
  return k.launch(q, ocl::Range(pixelBlocks(W), H, size_t(volume.dim(0) * volume.dim(1)) * D), ocl::Range(1, 1, 1), wait,
                  volume, strideArg(volume, op), scale, out, strideArg(out, op), asInt(volume.dim(1), op), cl_int(D),
                  cl_int(H), cl_int(W));
}

}  // namespace bidacl::ops
