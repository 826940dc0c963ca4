#include "net/ops/pool.h"

#include "net/ops/planes.h"
#include "net/ops/shape_check.h"

namespace bidacl::ops {

ocl::Shape avgPoolShape(const ocl::Shape& in, const PoolParams& p) {
  const char* op = "avgPool";
  const std::string params = "kernel " + std::to_string(p.kh) + "x" + std::to_string(p.kw) + ", stride " +
                             std::to_string(p.sh) + "x" + std::to_string(p.sw) + ", padding " +
                             std::to_string(p.ph) + "x" + std::to_string(p.pw);
  require(in.size() == 4 || in.size() == 5, op, "input must be NCHW or N,C,T,H,W, got " + ocl::shapeString(in));
  require(p.kh > 0 && p.kw > 0 && p.sh > 0 && p.sw > 0 && p.ph >= 0 && p.pw >= 0, op, "invalid " + params);
  require(2 * p.ph <= p.kh && 2 * p.pw <= p.kw, op, "padding exceeds half the kernel: " + params);
  ocl::Shape out = in;
  const int64_t h = in[in.size() - 2], w = in[in.size() - 1];
  const int64_t oh = (h + 2 * p.ph - p.kh) / p.sh + 1, ow = (w + 2 * p.pw - p.kw) / p.sw + 1;
  require(h + 2 * p.ph >= p.kh && w + 2 * p.pw >= p.kw && oh > 0 && ow > 0, op,
          "input " + ocl::shapeString(in) + " is smaller than the window (" + params + ")");
  out[out.size() - 2] = oh;
  out[out.size() - 1] = ow;
  return out;
}

::cl::Event avgPool(Queue& q, const Tensor& x, const Tensor& out, const PoolParams& p, const Events& wait) {
  const char* op = "avgPool";
  planesOf(op, x, "input");
  planesOf(op, out, "output");
  const ocl::Shape expect = avgPoolShape(x.shape(), p);
  require(out.shape() == expect, op,
          "output " + ocl::shapeString(out.shape()) + " for input " + ocl::shapeString(x.shape()) + ", expected " +
              ocl::shapeString(expect));
  const bool blocks = p.kh == p.sh && p.kw == p.sw && p.ph == 0 && p.pw == 0 && (p.kw == 2 || p.kw == 4);
  auto k = q.runtime->kernel("pool", blocks ? "avg_pool_blocks" : "avg_pool");
  return forDensePlanes(x, out, [&](const Tensor& xi, const Tensor& oi) {
    const Planes in = planesOf(op, xi, "input"), o = planesOf(op, oi, "output");
    if (blocks)
      return k.launch(q, o.grid(16), o.local(16), wait, xi, oi, cl_int(in.h), cl_int(in.w), cl_int(o.h), cl_int(o.w),
                      cl_int(p.kh), cl_int(p.kw));
    return k.launch(q, o.grid(16), o.local(16), wait, xi, oi, cl_int(in.h), cl_int(in.w), cl_int(o.h), cl_int(o.w),
                    cl_int(p.kh), cl_int(p.kw), cl_int(p.sh), cl_int(p.sw), cl_int(p.ph), cl_int(p.pw),
                    cl_int(p.countIncludePad ? 1 : 0));
  });
}

}  // namespace bidacl::ops
