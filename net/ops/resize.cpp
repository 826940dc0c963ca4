#include "net/ops/resize.h"

#include <cmath>

#include "net/ops/planes.h"
#include "net/ops/shape_check.h"

namespace bidacl::ops {
namespace {

// PyTorch's area_pixel_compute_scale for one axis, in float as its float kernels do.
float axisRatio(int in, int out, bool alignCorners, float scaleFactor) {
  if (alignCorners) return out > 1 ? static_cast<float>(in - 1) / static_cast<float>(out - 1) : 0.f;
  if (scaleFactor > 0) return static_cast<float>(1.0 / scaleFactor);
  return static_cast<float>(in) / static_cast<float>(out);
}

::cl::Event launch(const char* op, Queue& q, const Tensor& x, const Tensor& out, bool alignCorners, float scaleFactor,
                   float valueScale, const Events& wait) {
  planesOf(op, x, "input");
  planesOf(op, out, "output");
  requireSamePlanes(op, x, out);
  auto k = q.runtime->kernel("resize", "resize_bilinear");
  return forDensePlanes(x, out, [&](const Tensor& xi, const Tensor& oi) {
    const Planes in = planesOf(op, xi, "input"), o = planesOf(op, oi, "output");
    return k.launch(q, o.grid(16), o.local(16), wait, xi, oi, cl_int(in.h), cl_int(in.w), cl_int(o.h), cl_int(o.w),
                    axisRatio(in.h, o.h, alignCorners, scaleFactor), axisRatio(in.w, o.w, alignCorners, scaleFactor),
                    cl_float(alignCorners ? 0.f : 0.5f), valueScale);
  });
}
}  // namespace

::cl::Event resizeBilinear(Queue& q, const Tensor& x, const Tensor& out, bool alignCorners, float valueScale,
                           const Events& wait) {
  return launch("resizeBilinear", q, x, out, alignCorners, 0.f, valueScale, wait);
}

ocl::Shape scaledShape(const ocl::Shape& in, float scaleFactor) {
  const char* op = "resizeBilinearScale";
  require(in.size() == 4 || in.size() == 5, op, "input must be NCHW or N,C,T,H,W, got " + ocl::shapeString(in));
  require(std::isfinite(scaleFactor) && scaleFactor > 0, op, "scale factor " + std::to_string(scaleFactor));
  ocl::Shape out = in;
  for (size_t i = in.size() - 2; i < in.size(); ++i) {
    out[i] = static_cast<int64_t>(std::floor(static_cast<double>(in[i]) * scaleFactor));
    require(out[i] > 0, op, "scale factor " + std::to_string(scaleFactor) + " leaves no pixels of " +
                                ocl::shapeString(in));
  }
  return out;
}

::cl::Event resizeBilinearScale(Queue& q, const Tensor& x, const Tensor& out, float scaleFactor, bool alignCorners,
                                float valueScale, const Events& wait) {
  const char* op = "resizeBilinearScale";
  require(!x.empty() && !out.empty(), op, "empty tensor");
  const ocl::Shape expect = scaledShape(x.shape(), scaleFactor);
  require(out.shape() == expect, op,
          "output " + ocl::shapeString(out.shape()) + " for input " + ocl::shapeString(x.shape()) + " at scale " +
              std::to_string(scaleFactor) + ", expected " + ocl::shapeString(expect));
  return launch(op, q, x, out, alignCorners, scaleFactor, valueScale, wait);
}

}  // namespace bidacl::ops
