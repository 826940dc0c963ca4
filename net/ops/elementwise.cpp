#include "net/ops/elementwise.h"

#include <initializer_list>

#include "net/ops/shape_check.h"

namespace bidacl::ops {
namespace {
constexpr size_t kLocal = 64;

// The (item, batch) grid of an elementwise map over tensors of one shape: when all are
// contiguous it is one item of count() elements (one long row keeps PoCL's
// work-groups full); when any is a strided view, dim(0) items of itemCount(). A
// work-item maps a run of 16 elements of an item (kernels/elementwise.cl).
struct Grid {
  bool flat;
  cl_int item;
  size_t items;
  ocl::Range range() const { return ocl::Range((static_cast<size_t>(item) + 15) / 16, items); }
  cl_int stride(const Tensor& t) const { return static_cast<cl_int>(flat ? t.count() : t.batchStride()); }
};

Grid grid(const char* op, std::initializer_list<const Tensor*> ts) {
  bool flat = true;
  for (const Tensor* t : ts) flat = flat && t->contiguous();
  const Tensor& t = **ts.begin();
  if (flat) return {true, asInt(t.count(), op), 1};
  return {false, asInt(t.itemCount(), op), static_cast<size_t>(t.dim(0))};
}

// A kernel of elementwise.cl over three tensors of one shape, passed in argument order.
::cl::Event mapThree(Queue& q, const char* op, const char* kernel, const Tensor& a, const Tensor& b, const Tensor& c,
                     const Events& wait) {
  requireSameShape(op, a, b);
  requireSameShape(op, a, c);
  const Grid g = grid(op, {&a, &b, &c});
  auto k = q.runtime->kernel("elementwise", kernel);
  return k.launch(q, g.range(), ocl::Range(kLocal, 1), wait, a, g.stride(a), b, g.stride(b), c, g.stride(c), g.item);
}
}  // namespace

::cl::Event axpby(Queue& q, const Tensor& a, const Tensor& b, const Tensor& out, float alpha, float beta,
                  Act act, const Events& wait) {
  requireSameShape("axpby", a, b);
  requireSameShape("axpby", a, out);
  const Grid g = grid("axpby", {&a, &b, &out});
  auto k = q.runtime->kernel("elementwise", "axpby", actOption(act));
  return k.launch(q, g.range(), ocl::Range(kLocal, 1), wait, a, g.stride(a), b, g.stride(b), out, g.stride(out),
                  g.item, alpha, beta);
}

::cl::Event affine(Queue& q, const Tensor& a, const Tensor& out, float alpha, float beta, Act act,
                   const Events& wait) {
  requireSameShape("affine", a, out);
  const Grid g = grid("affine", {&a, &out});
  auto k = q.runtime->kernel("elementwise", "affine", actOption(act));
  return k.launch(q, g.range(), ocl::Range(kLocal, 1), wait, a, g.stride(a), out, g.stride(out), g.item, alpha,
                  beta);
}

::cl::Event mul(Queue& q, const Tensor& a, const Tensor& b, const Tensor& out, const Events& wait) {
  return mapThree(q, "mul", "mul", a, b, out, wait);
}

::cl::Event gruCombine(Queue& q, const Tensor& h, const Tensor& z, const Tensor& qv, const Events& wait) {
  return mapThree(q, "gruCombine", "gru_combine", h, z, qv, wait);
}

::cl::Event fill(Queue& q, const Tensor& out, float value, const Events& wait) {
  require(!out.empty(), "fill", "empty tensor");
  const Grid g = grid("fill", {&out});
  auto k = q.runtime->kernel("elementwise", "fill");
  return k.launch(q, g.range(), ocl::Range(kLocal, 1), wait, out, g.stride(out), g.item, value);
}

}  // namespace bidacl::ops
