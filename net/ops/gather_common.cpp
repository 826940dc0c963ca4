#include "net/ops/gather_common.h"

#include "net/ops/shape_check.h"

namespace bidacl::ops {

Dims4 dims4(const char* op, const ocl::Tensor& t, const char* name) {
  requireRank(op, t, 4, name);
  return {asInt(t.dim(0), op), asInt(t.dim(1), op), asInt(t.dim(2), op), asInt(t.dim(3), op)};
}

void requireNoOverlap(const char* op, const ocl::Tensor& in, const ocl::Tensor& out, const char* inName) {
  if (&in.storage() != &out.storage()) return;
  // Item by item, so disjoint channel views of one batched tensor pass.
  for (int64_t a = 0; a < in.dim(0); ++a)
    for (int64_t b = 0; b < out.dim(0); ++b) {
      const int64_t i0 = in.offset() + a * in.batchStride(), o0 = out.offset() + b * out.batchStride();
      require(i0 + in.itemCount() <= o0 || o0 + out.itemCount() <= i0, op,
              std::string("out overlaps ") + inName + " in the same buffer");
    }
}

cl_int strideArg(const ocl::Tensor& t, const char* op) { return asInt(t.batchStride(), op); }

size_t rowLocal(int width) {
  if (width >= 64) return 64;
  return ocl::roundUp(static_cast<size_t>(width), 8);
}

size_t pixelBlocks(int width) { return (static_cast<size_t>(width) + 15) / 16; }

}  // namespace bidacl::ops
