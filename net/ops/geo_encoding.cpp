#include "net/ops/geo_encoding.h"

#include "net/ops/gather_common.h"
#include "net/ops/planes.h"
#include "net/ops/pool.h"
#include "net/ops/shape_check.h"

namespace bidacl::ops {
namespace {
constexpr int kTaps = 9;  // radius 4, kernels/geo_encoding.cl
}  // namespace

GeoEncodingPyramid geoEncodingPyramid(Queue& q, const Tensor& geoVolume, const Tensor& left, const Tensor& right,
                                      int levels, const Events& wait) {
  const char* op = "geoEncodingPyramid";
  requireRank(op, geoVolume, 5, "geo volume");
  const Dims4 l = dims4(op, left, "left");
  require(geoVolume.contiguous() && geoVolume.dim(0) == l.n && geoVolume.dim(3) == l.h && geoVolume.dim(4) == l.w,
          op, "geo volume " + ocl::shapeString(geoVolume.shape()) + " must be dense (N,C,D,h,w) for features " +
                  ocl::shapeString(left.shape()));
  require(levels >= 1 && (geoVolume.dim(2) >> (levels - 1)) >= 1, op,
          std::to_string(levels) + " levels for " + std::to_string(geoVolume.dim(2)) + " disparities");
  GeoEncodingPyramid p;
  p.corr = rowPyramid(q, left, right, levels, wait, CorrScale::None);
  p.geo.push_back(geoVolume);
  const int64_t n = geoVolume.dim(0), c = geoVolume.dim(1), hw = geoVolume.dim(3) * geoVolume.dim(4);
  const PoolParams pairs{2, 1, 2, 1, 0, 0, true};
  ::cl::Event e = p.corr.ready;
  for (int i = 1; i < levels; ++i) {
    const Tensor& prev = p.geo.back();
    Tensor next(*q.runtime, {n, c, prev.dim(2) / 2, prev.dim(3), prev.dim(4)});
    e = avgPool(q, prev.reshaped({n, c, prev.dim(2), hw}), next.reshaped({n, c, next.dim(2), hw}), pairs, wait);
    p.geo.push_back(next);
  }
  p.ready = e;
  return p;
}

::cl::Event geoEncodingLookup(Queue& q, const GeoEncodingPyramid& pyramid, const Tensor& disp, const Tensor& out,
                              const Events& wait) {
  const char* op = "geoEncodingLookup";
  require(!pyramid.geo.empty() && pyramid.geo.size() == pyramid.corr.levels.size(), op, "incomplete pyramid");
  const Tensor& g0 = pyramid.geo[0];
  const int levels = static_cast<int>(pyramid.geo.size()), C = asInt(g0.dim(1), op);
  const int n = asInt(g0.dim(0), op), h = asInt(g0.dim(3), op), w = asInt(g0.dim(4), op);
  const Dims4 d = dims4(op, disp, "disp"), o = dims4(op, out, "out");
  require(d.n == n && d.c == 1 && d.h == h && d.w == w, op,
          "disp " + ocl::shapeString(disp.shape()) + " must be (N,1,h,w) of the volume " + ocl::shapeString(g0.shape()));
  require(o.n == n && o.c == levels * kTaps * (C + 1) && o.h == h && o.w == w, op,
          "out " + ocl::shapeString(out.shape()) + " must have " + std::to_string(levels * kTaps * (C + 1)) +
              " channels and the disparity's size");
  requireNoOverlap(op, disp, out, "disp");
  for (const Tensor& t : pyramid.geo) requireIntIndexable(op, t);
  auto k = q.runtime->kernel("geo_encoding", "geo_lookup", "-DRADIUS=4 -DGEO_C=" + std::to_string(C));
  ::cl::Event e;
  for (int i = 0; i < levels; ++i) {
    const Tensor& corr = pyramid.corr.levels[i];
    e = k.launch(q, ocl::Range(pixelBlocks(w), h, n), ocl::Range(1, 1, 1), i == 0 ? wait : Events{}, pyramid.geo[i],
                 asInt(pyramid.geo[i].dim(2), op), corr, asInt(corr.dim(3), op), disp, strideArg(disp, op), out,
                 strideArg(out, op), cl_int(h), cl_int(w), cl_int(i));
  }
  return e;
}

}  // namespace bidacl::ops
