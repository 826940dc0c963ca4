#include "net/opcheck/harness.h"

#include <cmath>

namespace bidacl::opcheck {

std::vector<OpCase> allCases() {
  std::vector<OpCase> all;
  for (auto* list : {&elementwiseCases, &convCases, &convTiledCases, &warpCases, &correlationCases, &convexUpsampleCases, &normCases,
                     &poolCases, &resizeCases, &padCases, &softmaxCases, &copyCases, &alignmentFilterCases,
                     &costVolumeCases}) {
    auto cases = (*list)();
    all.insert(all.end(), cases.begin(), cases.end());
  }
  return all;
}

HostTensor randomHost(std::mt19937& rng, ocl::Shape shape, float lo, float hi) {
  HostTensor h(std::move(shape));
  std::uniform_real_distribution<float> u(lo, hi);
  for (auto& v : h.data) v = u(rng);
  return h;
}

ocl::Tensor toDevice(ocl::Runtime& rt, const HostTensor& h) {
  ocl::Tensor t(rt, h.shape);
  t.upload(rt.queue(0), h.data);
  return t;
}

HostTensor toHost(ocl::Queue& q, const ocl::Tensor& t) { return HostTensor(t.shape(), t.download(q)); }

CaseResult compare(const HostTensor& device, const HostTensor& reference, double tol) {
  CaseResult r;
  r.tolerance = tol;
  if (device.shape != reference.shape) {
    r.maxError = INFINITY;
    r.detail = "shape " + ocl::shapeString(device.shape) + " vs reference " + ocl::shapeString(reference.shape);
    return r;
  }
  int64_t worst = -1;
  for (int64_t i = 0; i < device.count(); ++i) {
    const double d = device.at(i), e = reference.at(i);
    double err = std::abs(d - e) / std::max(1.0, std::abs(e));
    if (std::isnan(err)) err = INFINITY;
    if (worst < 0 || err > r.maxError) {
      r.maxError = err;
      worst = i;
    }
  }
  if (worst >= 0)
    r.detail = "worst at flat index " + std::to_string(worst) + ": device " + std::to_string(device.at(worst)) +
               ", reference " + std::to_string(reference.at(worst));
  return r;
}

}  // namespace bidacl::opcheck
