#include "net/ops/norm.h"

#include "net/ops/planes.h"
#include "net/ops/shape_check.h"

namespace bidacl::ops {
namespace {
constexpr size_t kNormGroup = 256;  // NORM_WG of kernels/norm.cl
constexpr size_t kPixelRun = 16;     // pixels per work-item in kernels/channels.cl
constexpr size_t kPixelLocal = 64;

struct NormShape {
  int n, c, plane;
};

NormShape checkNorm(const char* op, const Tensor& x, const Tensor& out) {
  requireRank(op, x, 4, "input");
  requireSameShape(op, x, out);
  requireIntIndexable(op, x);
  requireIntIndexable(op, out);
  return {asInt(x.dim(0), op), asInt(x.dim(1), op), asInt(x.dim(2) * x.dim(3), op)};
}

std::string normOptions(const char* op, Act act) {
  require(act == Act::None || act == Act::ReLU || act == Act::LeakyReLU001, op,
          "only ReLU and LeakyReLU 0.01 can be fused into a norm");
  return actOption(act);
}

void checkAffine(const char* op, const Tensor& t, int channels, const char* name) {
  requireRank(op, t, 1, name);
  require(t.dim(0) == channels, op,
          std::string(name) + " has shape " + ocl::shapeString(t.shape()) + ", expected " + std::to_string(channels) +
              " values (one per channel)");
}
}  // namespace

::cl::Event instanceNorm(Queue& q, const Tensor& x, const Tensor& out, Act act, float eps, const Events& wait) {
  const NormShape s = checkNorm("instanceNorm", x, out);
  auto k = q.runtime->kernel("norm", "instance_norm", normOptions("instanceNorm", act));
  return k.launch(q, ocl::Range(kNormGroup * s.c, static_cast<size_t>(s.n)), ocl::Range(kNormGroup, 1), wait, x,
                  cl_int(x.batchStride()), out, cl_int(out.batchStride()), cl_int(s.plane), eps);
}

::cl::Event batchNormBatchStats(Queue& q, const Tensor& x, const Tensor& weight, const Tensor& bias,
                                const Tensor& out, Act act, float eps, const Events& wait) {
  const char* op = "batchNormBatchStats";
  const NormShape s = checkNorm(op, x, out);
  checkAffine(op, weight, s.c, "weight");
  checkAffine(op, bias, s.c, "bias");
  auto k = q.runtime->kernel("norm", "batch_norm_batch_stats", normOptions(op, act));
  return k.launch(q, ocl::Range(kNormGroup * s.c), ocl::Range(kNormGroup), wait, x, cl_int(x.batchStride()),
                  weight, bias, out, cl_int(out.batchStride()), cl_int(s.n), cl_int(s.plane), eps);
}

::cl::Event layerNormChannels(Queue& q, const Tensor& x, const Tensor& weight, const Tensor& bias,
                              const Tensor& out, float eps, const Events& wait) {
  const char* op = "layerNormChannels";
  const NormShape s = checkNorm(op, x, out);
  checkAffine(op, weight, s.c, "weight");
  checkAffine(op, bias, s.c, "bias");
  auto k = q.runtime->kernel("channels", "layer_norm_channels");
  const size_t runs = (static_cast<size_t>(s.plane) + kPixelRun - 1) / kPixelRun;
  return k.launch(q, ocl::Range(runs, static_cast<size_t>(s.n)), ocl::Range(kPixelLocal, 1),
                  wait, x, cl_int(x.batchStride()), weight, bias, out, cl_int(out.batchStride()), cl_int(s.c),
                  cl_int(s.plane), eps);
}

}  // namespace bidacl::ops
