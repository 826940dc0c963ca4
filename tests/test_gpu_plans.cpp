// The networks with every op on its GPU plan (a runtime on the test device that plans as
// for a GPU, BIDACL_PLAN_AS's setting) against the same networks on the device's own
// plans: one small forward each, within 1e-4·max|CPU plans| per output.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdlib>
#include <cmath>
#include <functional>
#include <memory>

#include "net/bidastabilizer/bida_stabilizer.h"
#include "net/bidastereo/bida_stereo.h"
#include "net/detweights.h"
#include "net/igev/igev_stereo.h"
#include "net/raft/raft.h"
#include "net/raftstereo/raft_stereo.h"
#include "net/searaft/sea_raft.h"
#include "tests/network_checks.h"
#include "tests/support.h"

using namespace bidacl;

namespace {

// The test device (BIDACL_DEVICE or the default), planning as for a GPU.
ocl::Runtime& gpuPlans() {
  static const std::unique_ptr<ocl::Runtime> rt = [] {
    setenv("BIDACL_PLAN_AS", "GPU", 1);
    auto made = std::make_unique<ocl::Runtime>("", 1);
    unsetenv("BIDACL_PLAN_AS");
    return made;
  }();
  return *rt;
}

// T frames of a textured RGB video 0..255 (T,3,h,w), frame t shifted by ox + t·(dx, dy).
ref::HostTensor video(int frames, int h, int w, float dx, float dy, float ox = 0) {
  ref::HostTensor v({frames, 3, h, w});
  for (int t = 0; t < frames; ++t)
    for (int c = 0; c < 3; ++c)
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
          const float u = x + ox + t * dx, s = y + t * dy;
          v(t, c, y, x) = 127.5f + 60.f * std::sin(0.21f * u + 0.11f * s + c) + 50.f * std::sin(0.05f * u * (1 + 0.3f * c) - 0.09f * s);
        }
  return v;
}

// `forward` on the test runtime and on the GPU-planned one, the same deterministic
// weights on both; the results agree within 1e-4 of the CPU plans' largest magnitude.
using Forward = std::function<ocl::Tensor(ocl::Runtime&, const checkpoint::ParamScope&)>;
void checkPlansAgree(const Forward& forward) {
  REQUIRE(gpuPlans().device().type == "GPU");
  detweights::DeterministicWeights weights;
  const checkpoint::ParamScope scope(weights);
  ocl::Runtime& cpu = test::runtime();
  const ref::HostTensor a = test::toHost(cpu.queue(0), forward(cpu, scope));
  const ref::HostTensor b = test::toHost(gpuPlans().queue(0), forward(gpuPlans(), scope));
  REQUIRE(a.shape == b.shape);
  REQUIRE(test::allFinite(a));
  double peak = 0, worst = 0;
  for (size_t i = 0; i < a.data.size(); ++i) {
    peak = std::max(peak, double(std::abs(a.data[i])));
    worst = std::max(worst, double(std::abs(a.data[i] - b.data[i])));
  }
  CHECK(peak > 0);
  INFO("max |GPU plans − CPU plans| " << worst << ", max |CPU plans| " << peak);
  CHECK(worst <= 1e-4 * peak);
}

ocl::Tensor upload(ocl::Runtime& rt, const ref::HostTensor& h) { return test::toDevice(rt.queue(0), h); }

// Frame t of a video as (1,3,h,w).
ocl::Tensor frame(ocl::Runtime& rt, const ref::HostTensor& v, int t) {
  const int64_t n = v.count() / v.dim(0);
  return test::toDevice(rt.queue(0), ref::HostTensor({1, 3, v.dim(2), v.dim(3)},
                                                     std::vector<float>(v.data.begin() + t * n, v.data.begin() + (t + 1) * n)));
}

}  // namespace

TEST_CASE("RAFT: GPU plans agree with the CPU plans") {
  const auto v = video(2, 128, 136, 2.5f, 1.f);
  checkPlansAgree([&](ocl::Runtime& rt, const checkpoint::ParamScope& s) {
    return net::Raft(rt, s).forward(rt.queue(0), frame(rt, v, 0), frame(rt, v, 1), 2);
  });
}

TEST_CASE("RAFT-Stereo: GPU plans agree with the CPU plans") {
  const auto v = video(2, 64, 96, -3.f, 0.f);
  checkPlansAgree([&](ocl::Runtime& rt, const checkpoint::ParamScope& s) {
    return net::RaftStereo(rt, s).forward(rt.queue(0), frame(rt, v, 0), frame(rt, v, 1), 2);
  });
}

TEST_CASE("SEA-RAFT-S: GPU plans agree with the CPU plans") {
  const auto v = video(2, 64, 72, 1.5f, -1.f);
  checkPlansAgree([&](ocl::Runtime& rt, const checkpoint::ParamScope& s) {
    return net::SeaRaft(rt, s).forward(rt.queue(0), frame(rt, v, 0), frame(rt, v, 1), 2);
  });
}

// The stabilizer is held to the bar on its flows and on given flows, not end to end: video
// → SEA-RAFT-S flows → stabilizer is conditioned at the rounding level (test_bidastabilizer's
// rounding-spread case: 1-ulp input flips move its output by ~3e-4), so the flows' own
// summation-order differences alone move the end-to-end output by more than 1e-4.
TEST_CASE("BiDAStabilizer: GPU plans agree with the CPU plans, on its flows and on given flows") {
  const auto v = video(3, 64, 64, 1.f, 0.5f);
  ref::HostTensor disp({3, 1, 64, 64});
  for (int64_t i = 0; i < disp.count(); ++i) disp.data[i] = -8.f - 4.f * std::sin(0.01f * float(i));
  for (const bool backward : {false, true})
    checkPlansAgree([&](ocl::Runtime& rt, const checkpoint::ParamScope& s) {
      const auto flows = net::BiDAStabilizer(rt, s).flows(rt.queue(0), upload(rt, v));
      return backward ? flows.backward : flows.forward;
    });
  detweights::DeterministicWeights weights;
  ocl::Runtime& cpu = test::runtime();
  const auto flows = net::BiDAStabilizer(cpu, checkpoint::ParamScope(weights)).flows(cpu.queue(0), upload(cpu, v));
  const auto forward = test::toHost(cpu.queue(0), flows.forward), backward = test::toHost(cpu.queue(0), flows.backward);
  checkPlansAgree([&](ocl::Runtime& rt, const checkpoint::ParamScope& s) {
    const net::BiDAStabilizer::Flows given{upload(rt, forward), upload(rt, backward)};
    return net::BiDAStabilizer(rt, s).stabilize(rt.queue(0), upload(rt, disp), given);
  });
}

TEST_CASE("BiDAStereo: GPU plans agree with the CPU plans") {
  const auto left = video(2, 64, 64, 1.f, 0.f), right = video(2, 64, 64, 1.f, 0.f, 4.f);
  checkPlansAgree([&](ocl::Runtime& rt, const checkpoint::ParamScope& s) {
    return net::BiDAStereo(rt, s).forward(rt.queue(0), upload(rt, left), upload(rt, right), 2);
  });
}

TEST_CASE("IGEV-Stereo: GPU plans agree with the CPU plans") {
  const auto v = video(2, 64, 96, -2.f, 0.f);
  checkPlansAgree([&](ocl::Runtime& rt, const checkpoint::ParamScope& s) {
    return net::IgevStereo(rt, s).forward(rt.queue(0), frame(rt, v, 0), frame(rt, v, 1), 1);
  });
}
