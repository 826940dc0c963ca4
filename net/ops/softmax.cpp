#include "net/ops/softmax.h"

#include "net/ops/planes.h"
#include "net/ops/shape_check.h"

namespace bidacl::ops {

::cl::Event softmaxChannels(Queue& q, const Tensor& x, const Tensor& out, const Events& wait) {
  const char* op = "softmaxChannels";
  requireRank(op, x, 4, "input");
  requireSameShape(op, x, out);
  requireIntIndexable(op, x);
  requireIntIndexable(op, out);
  const int plane = asInt(x.dim(2) * x.dim(3), op);
  // 16 pixels per work-item (kernels/channels.cl).
  const size_t runs = (static_cast<size_t>(plane) + 15) / 16;
  auto k = q.runtime->kernel("channels", "softmax_channels");
  return k.launch(q, ocl::Range(runs, static_cast<size_t>(x.dim(0))), ocl::Range(64, 1), wait,
                  x, cl_int(x.batchStride()), out, cl_int(out.batchStride()), cl_int(x.dim(1)), cl_int(plane));
}

::cl::Event disparityRegression(Queue& q, const Tensor& x, const Tensor& out, const Events& wait) {
  const char* op = "disparityRegression";
  requireRank(op, x, 4, "input");
  requireRank(op, out, 4, "output");
  require(out.dim(0) == x.dim(0) && out.dim(1) == 1 && out.dim(2) == x.dim(2) && out.dim(3) == x.dim(3), op,
          "output " + ocl::shapeString(out.shape()) + " must be (N,1,H,W) of the logits " + ocl::shapeString(x.shape()));
  requireIntIndexable(op, x);
  requireIntIndexable(op, out);
  const int plane = asInt(x.dim(2) * x.dim(3), op);
  const size_t runs = (static_cast<size_t>(plane) + 15) / 16;
  auto k = q.runtime->kernel("channels", "disparity_regression");
  return k.launch(q, ocl::Range(runs, static_cast<size_t>(x.dim(0))), ocl::Range(64, 1), wait, x,
                  cl_int(x.batchStride()), out, cl_int(out.batchStride()), cl_int(x.dim(1)), cl_int(plane));
}

}  // namespace bidacl::ops
