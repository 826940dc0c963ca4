#include "net/opcheck/gather_inputs.h"
#include "net/opcheck/harness.h"
#include "net/ops/correlation.h"
#include "net/ops/warp.h"
#include "net/reference/correlation.h"

namespace bidacl::opcheck {
namespace {

// Feature maps with the spread of the networks' encoder outputs (std ≈ 1.4, as the
// golden fnet maps), so sums over 256 channels have realistic magnitudes.
HostTensor features(std::mt19937& rng, ocl::Shape s) { return randomHost(rng, std::move(s), -2.5f, 2.5f); }

const char* windowName(ops::CorrWindow w) { return w == ops::CorrWindow::Row1x9 ? "1x9" : "3x3"; }

HostTensor levelsToHost(ocl::Runtime& rt, const std::vector<ocl::Tensor>& levels) {
  HostTensor all({0});
  for (const auto& t : levels) {
    const auto v = t.download(rt.queue(0));
    all.data.insert(all.data.end(), v.begin(), v.end());
  }
  all.shape = {static_cast<int64_t>(all.data.size())};
  return all;
}

HostTensor flatten(const std::vector<HostTensor>& levels) {
  HostTensor all({0});
  for (const auto& t : levels) all.data.insert(all.data.end(), t.data.begin(), t.data.end());
  all.shape = {static_cast<int64_t>(all.data.size())};
  return all;
}

// The worse of two results (a case checks the pyramid and the lookup).
CaseResult worse(CaseResult a, const CaseResult& b) { return b.maxError > a.maxError ? b : a; }

void addLocalCases(std::vector<OpCase>& cases) {
  struct Size {
    ocl::Shape left;
    int64_t maps;
  };
  // Rows shorter than, equal to and longer than a vector block of 16 pixels.
  const std::vector<Size> sizes = {
      {{1, 1, 1, 1}, 1}, {{2, 3, 5, 7}, 3}, {{1, 5, 9, 16}, 1}, {{1, 2, 4, 37}, 2}, {{2, 256, 5, 40}, 3}};
  for (auto window : {ops::CorrWindow::Row1x9, ops::CorrWindow::Box3x3})
    for (const auto& s : sizes) {
      const std::string name = ocl::shapeString(s.left) + " x" + std::to_string(s.maps) + " " + windowName(window);
      const ocl::Shape rs = {s.left[0] * s.maps, s.left[1], s.left[2], s.left[3]};
      const ocl::Shape os = {s.left[0], 9 * s.maps, s.left[2], s.left[3]};
      cases.push_back({"localCorrelation", name, [s, rs, os, window](ocl::Runtime& rt, std::mt19937& rng) {
                         auto l = features(rng, s.left), r = features(rng, rs);
                         ocl::Tensor dl = toDevice(rt, l), dr = toDevice(rt, r), out(rt, os);
                         ops::localCorrelation(rt.queue(0), dl, dr, out, window);
                         return compare(toHost(rt.queue(0), out), ref::localCorrelation(l, r, window));
                       },
                       s.left[1] < 100});
      for (int64_t dc : {1, 2})
        cases.push_back({"warpLocalCorrelation", name + " disp channels " + std::to_string(dc),
                         [s, rs, os, window, dc](ocl::Runtime& rt, std::mt19937& rng) {
                           auto l = features(rng, s.left), r = features(rng, rs);
                           auto d = awkwardFlow(rng, {s.left[0], dc, s.left[2], s.left[3]});
                           ocl::Tensor dl = toDevice(rt, l), dr = toDevice(rt, r), dd = toDevice(rt, d), out(rt, os);
                           ops::warpLocalCorrelation(rt.queue(0), dl, dr, dd, out, window);
                           return compare(toHost(rt.queue(0), out), ref::warpLocalCorrelation(l, r, d, window));
                         },
                         s.left[1] < 100});
    }
  // Smooth disparities over rows of several 16-pixel blocks: the fused op's shifted-load
  // sampling path (the awkward disparities above take its per-lane path).
  for (auto window : {ops::CorrWindow::Row1x9, ops::CorrWindow::Box3x3})
    cases.push_back(
        {"warpLocalCorrelation", std::string("smooth disparity ") + windowName(window),
         [window](ocl::Runtime& rt, std::mt19937& rng) {
           const ocl::Shape ls = {2, 24, 5, 70}, rs = {4, 24, 5, 70};
           auto l = features(rng, ls), r = features(rng, rs), d = smoothField(rng, {2, 1, 5, 70}, 25.f, 0.1f, 0.3f);
           ocl::Tensor dl = toDevice(rt, l), dr = toDevice(rt, r), dd = toDevice(rt, d), out(rt, {2, 18, 5, 70});
           ops::warpLocalCorrelation(rt.queue(0), dl, dr, dd, out, window);
           return compare(toHost(rt.queue(0), out), ref::warpLocalCorrelation(l, r, d, window));
         },
         window == ops::CorrWindow::Row1x9});
  // The fused op against its two-pass form on the device (warpHorizontal + localCorrelation),
  // all tensors views: left = channels 2.. of a wider map, out = channels 27..53 of 60.
  cases.push_back(
      {"warpLocalCorrelation", "views, equals warpHorizontal + localCorrelation",
       [](ocl::Runtime& rt, std::mt19937& rng) {
         const ocl::Shape ls = {2, 64, 7, 19}, rs = {6, 64, 7, 19};
         auto l = features(rng, ls), r = features(rng, rs), d = awkwardFlow(rng, {2, 2, 7, 19});
         auto dl = toDeviceView(rt, l, 2, 70), dd = toDeviceView(rt, d, 1, 3);
         ocl::Tensor dr = toDevice(rt, r), sampled(rt, rs), twoPass(rt, {2, 27, 7, 19});
         auto out = toDeviceView(rt, HostTensor({2, 27, 7, 19}), 27, 60);
         auto& q = rt.queue(0);
         ops::warpLocalCorrelation(q, dl.view, dr, dd.view, out.view, ops::CorrWindow::Box3x3);
         ops::warpHorizontal(q, dr, dd.view, sampled);
         ops::localCorrelation(q, dl.view, sampled, twoPass, ops::CorrWindow::Box3x3);
         const auto fused = toHost(q, out.wide);
         return worse(
             compare(fused, embedChannels(toHost(q, twoPass), 27, 60)),
             compare(fused, embedChannels(ref::warpLocalCorrelation(l, r, d, ops::CorrWindow::Box3x3), 27, 60)));
       }});
}

void addPyramidCases(std::vector<OpCase>& cases) {
  // f1 and f2 sizes (N, C, H, W); f2 must keep ≥ 1 pixel at level 3.
  struct Size {
    ocl::Shape f1, f2;
  };
  const std::vector<Size> sizes = {{{1, 1, 8, 8}, {1, 1, 8, 8}},
                                   {{2, 3, 9, 11}, {2, 3, 9, 11}},
                                   {{1, 21, 5, 7}, {1, 21, 17, 19}},
                                   {{2, 256, 7, 10}, {2, 256, 9, 8}}};
  for (const auto& s : sizes) {
    const std::string name = ocl::shapeString(s.f1) + " x " + ocl::shapeString(s.f2);
    for (bool seaRaft : {false, true})
      cases.push_back(
          {"corrLookup", name + (seaRaft ? " stored and on the fly vs SEA-RAFT" : " stored and on the fly vs RAFT"),
           [s, seaRaft](ocl::Runtime& rt, std::mt19937& rng) {
             auto f1 = features(rng, s.f1), f2 = features(rng, s.f2);
             auto flow = awkwardFlow(rng, {s.f1[0], 2, s.f1[2], s.f1[3]});
             ocl::Tensor d1 = toDevice(rt, f1), d2 = toDevice(rt, f2), df = toDevice(rt, flow);
             auto out = toDeviceView(rt, HostTensor({s.f1[0], 324, s.f1[2], s.f1[3]}), 3, 330);
             auto& q = rt.queue(0);
             const auto pyr = ops::allPairsPyramid(q, d1, d2, 4);
             ops::corrLookup(q, pyr, df, out.view);
             const auto ref = seaRaft ? ref::seaRaftPyramid(f1, f2, 4) : ref::raftPyramid(f1, f2, 4);
             const auto lookup = embedChannels(ref::corrLookup(ref, flow, s.f1[2], s.f1[3]), 3, 330);
             // The volume-free path on the same inputs.
             auto direct = toDeviceView(rt, HostTensor({s.f1[0], 324, s.f1[2], s.f1[3]}), 3, 330);
             ops::corrLookup(q, ops::corrFeatures(q, d1, d2, 4), df, direct.view);
             return worse(
                 worse(compare(levelsToHost(rt, pyr.levels), flatten(ref)), compare(toHost(q, out.wide), lookup)),
                 compare(toHost(q, direct.wide), lookup));
           }});
  }
  // The encoders run on both images as one batch: f1 and f2 are item views of one
  // tensor, here additionally channel views of a wider one.
  cases.push_back({"corrLookup", "f1, f2 views of one batched feature map", [](ocl::Runtime& rt, std::mt19937& rng) {
                     auto f = features(rng, {4, 7, 6, 11});
                     auto wide = toDeviceView(rt, f, 1, 9);
                     const ocl::Tensor f1 = wide.view.items(0, 2), f2 = wide.view.items(2, 2);
                     HostTensor h1({2, 7, 6, 11}), h2({2, 7, 6, 11});
                     std::copy(f.data.begin(), f.data.begin() + h1.count(), h1.data.begin());
                     std::copy(f.data.begin() + h1.count(), f.data.end(), h2.data.begin());
                     auto flow = awkwardFlow(rng, {2, 2, 6, 11});
                     ocl::Tensor df = toDevice(rt, flow), out(rt, {2, 324, 6, 11}), direct(rt, {2, 324, 6, 11});
                     auto& q = rt.queue(0);
                     ops::corrLookup(q, ops::allPairsPyramid(q, f1, f2, 3), df, out.channels(0, 243));
                     ops::corrLookup(q, ops::corrFeatures(q, f1, f2, 3), df, direct.channels(0, 243));
                     const auto expect = ref::corrLookup(ref::raftPyramid(h1, h2, 3), flow, 6, 11);
                     return worse(compare(toHost(q, out.channels(0, 243)), expect),
                                  compare(toHost(q, direct.channels(0, 243)), expect));
                   },
                   true});
  cases.push_back(
      {"rowLookup", "left, right views of one batched feature map", [](ocl::Runtime& rt, std::mt19937& rng) {
         auto f = features(rng, {2, 5, 4, 19});
         auto wide = toDeviceView(rt, f, 2, 8);
         HostTensor hl({1, 5, 4, 19}), hr({1, 5, 4, 19});
         std::copy(f.data.begin(), f.data.begin() + hl.count(), hl.data.begin());
         std::copy(f.data.begin() + hl.count(), f.data.end(), hr.data.begin());
         auto flow = awkwardFlow(rng, {1, 1, 4, 19});
         ocl::Tensor df = toDevice(rt, flow), out(rt, {1, 36, 4, 19});
         auto& q = rt.queue(0);
         ops::rowLookup(q, ops::rowPyramid(q, wide.view.items(0, 1), wide.view.items(1, 1), 4), df, out);
         return compare(toHost(q, out), ref::rowLookup(ref::rowPyramid(hl, hr, 4), flow));
       },
       true});
  struct RowSize {
    ocl::Shape left;
    int64_t w2;
  };
  const std::vector<RowSize> rows = {{{1, 1, 1, 8}, 8}, {{2, 3, 5, 17}, 17}, {{1, 2, 3, 9}, 23}, {{2, 256, 3, 21}, 21}};
  for (const auto& s : rows)
    cases.push_back({"rowLookup", ocl::shapeString(s.left) + " x2 " + std::to_string(s.w2),
                     [s](ocl::Runtime& rt, std::mt19937& rng) {
                       const ocl::Shape rs = {s.left[0], s.left[1], s.left[2], s.w2};
                       auto l = features(rng, s.left), r = features(rng, rs);
                       // A vertical flow channel the lookup must ignore.
                       auto flow = awkwardFlow(rng, {s.left[0], 2, s.left[2], s.left[3]});
                       ocl::Tensor dl = toDevice(rt, l), dr = toDevice(rt, r), df = toDevice(rt, flow);
                       auto out = toDeviceView(rt, HostTensor({s.left[0], 36, s.left[2], s.left[3]}), 1, 40);
                       auto& q = rt.queue(0);
                       const auto pyr = ops::rowPyramid(q, dl, dr, 4);
                       ops::rowLookup(q, pyr, df, out.view);
                       const auto ref = ref::rowPyramid(l, r, 4);
                       return worse(compare(levelsToHost(rt, pyr.levels), flatten(ref)),
                                    compare(toHost(q, out.wide), embedChannels(ref::rowLookup(ref, flow), 1, 40)));
                     },
                     s.left[1] == 2});
}

}  // namespace

std::vector<OpCase> correlationCases() {
  std::vector<OpCase> cases;
  addLocalCases(cases);
  addPyramidCases(cases);
  return cases;
}

}  // namespace bidacl::opcheck
