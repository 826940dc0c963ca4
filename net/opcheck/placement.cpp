#include "net/opcheck/placement.h"

#include <cmath>

#include "net/reference/copy.h"

namespace bidacl::opcheck {
namespace {
ocl::Shape widened(ocl::Shape s, int64_t extra) {
  s[1] += extra;
  return s;
}

// `middle` between channels of `around` before and after it.
HostTensor embed(const HostTensor& around, const HostTensor& middle, int64_t before, int64_t after) {
  std::vector<HostTensor> parts;
  if (before) parts.push_back(ref::channelSlice(around, 0, before));
  parts.push_back(middle);
  if (after) parts.push_back(ref::channelSlice(around, around.dim(1) - after, after));
  return ref::concatChannels(parts);
}
}  // namespace

Placed placeInput(ocl::Runtime& rt, std::mt19937& rng, const HostTensor& h, const Arg& a) {
  Placed p;
  p.before = a.before;
  p.after = a.after;
  p.initial = a.before || a.after ? embed(randomHost(rng, widened(h.shape, a.before + a.after)), h, a.before, a.after) : h;
  p.wide = toDevice(rt, p.initial);
  p.view = a.before || a.after ? p.wide.channels(a.before, h.dim(1)) : p.wide;
  return p;
}

Placed placeOutput(ocl::Runtime& rt, std::mt19937& rng, const Arg& a) {
  if (!a.before && !a.after) {
    Placed p;
    p.wide = p.view = ocl::Tensor(rt, a.shape);
    return p;
  }
  return placeInput(rt, rng, randomHost(rng, a.shape, -7, 7), a);
}

CaseResult checkPlaced(ocl::Queue& q, const Placed& p, const HostTensor& expected, double tol, bool flat) {
  if (expected.shape != p.view.shape() && !(flat && expected.count() == p.view.count())) {
    CaseResult r;
    r.tolerance = tol;
    r.maxError = INFINITY;
    r.detail = "shape " + ocl::shapeString(p.view.shape()) + " vs reference " + ocl::shapeString(expected.shape);
    return r;
  }
  if (p.initial.data.empty()) return compare(toHost(q, p.wide), HostTensor(p.wide.shape(), expected.data), tol);
  return compare(toHost(q, p.wide), embed(p.initial, expected, p.before, p.after), tol);
}

}  // namespace bidacl::opcheck
