// The network pipelines' executor: per-frame, per-pair and per-window stages over the
// release's window plans, each frame emitted once from the window that keeps it.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <mutex>

#include "net/detweights.h"
#include "net/ops/elementwise.h"
#include "tests/support.h"
#include "video/input/disparity_frames.h"
#include "video/io/image.h"
#include "video/io/pfm.h"
#include "video/pipeline/network_pipeline.h"
#include "video/pipeline/network_weights.h"

using namespace bidacl;

namespace {

constexpr int kH = 6, kW = 10;

// Frame f: left = f + 1 + 0.01·pixel (every channel), right = twice the left.
float leftValue(int f, int pixel) { return static_cast<float>(f + 1) + 0.01f * static_cast<float>(pixel); }

pipeline::LoadedFrame loadFrame(int f, bool withDisparity) {
  pipeline::LoadedFrame frame;
  frame.left = ref::HostTensor({3, kH, kW});
  frame.right = ref::HostTensor({3, kH, kW});
  for (int c = 0; c < 3; ++c)
    for (int i = 0; i < kH * kW; ++i) {
      frame.left.data[c * kH * kW + i] = leftValue(f, i);
      frame.right.data[c * kH * kW + i] = 2 * leftValue(f, i);
    }
  if (withDisparity) {
    frame.disparity = ref::HostTensor({1, kH, kW});
    for (int i = 0; i < kH * kW; ++i) frame.disparity.data[i] = -3.f * leftValue(f, i);
  }
  return frame;
}

// Stages made of real device ops, simple enough to recompute on the host:
//   frame:  d_f = −(right − left) = −left                    (negative, like RAFT-Stereo)
//   pair:   forward = left_{f+1} − left_f, backward = −forward  (2 channels)
//   window: out_l = d_l + mean of the window's d + forward_{l−1} (channel 0) for l ≥ 1
// so a frame's output depends on which window provides it.
pipeline::NetworkStages opStages(ocl::Runtime& rt, net::WindowPlan plan) {
  pipeline::NetworkStages s;
  s.plan = std::move(plan);
  // Shapes follow the inputs, so a stage never fails on its own when a test feeds frames
  // of another size: the read that finds them must say so.
  s.frame = [&rt](ocl::Queue& q, const pipeline::FrameTensors& f) {
    ocl::Tensor d(rt, {1, 1, f.left.dim(2), f.left.dim(3)});
    ops::axpby(q, f.left.channels(0, 1), f.right.channels(0, 1), d, 1.f, -1.f);
    return d;
  };
  s.pair = [&rt](ocl::Queue& q, const pipeline::FrameTensors& a, const pipeline::FrameTensors& b) {
    const ocl::Shape flow = {1, 2, a.left.dim(2), a.left.dim(3)};
    pipeline::PairTensors p{ocl::Tensor(rt, flow), ocl::Tensor(rt, flow)};
    ops::axpby(q, b.left.channels(0, 2), a.left.channels(0, 2), p.forward, 1.f, -1.f);
    ops::affine(q, p.forward, p.backward, -1.f);
    return p;
  };
  s.window = [&rt](ocl::Queue& q, const pipeline::WindowTensors& w) {
    const int L = static_cast<int>(w.frames.size());
    const int64_t h = w.frames[0].left.dim(2), wd = w.frames[0].left.dim(3);
    ocl::Tensor mean(rt, {1, 1, h, wd}), out(rt, {L, 1, h, wd});
    ops::fill(q, mean, 0.f);
    for (const auto& f : w.frames) ops::axpby(q, mean, f.disparity, mean, 1.f, 1.f / static_cast<float>(L));
    for (int l = 0; l < L; ++l) {
      ops::axpby(q, w.frames[l].disparity, mean, out.items(l, 1));
      if (l > 0 && !w.pairs.empty()) ops::axpby(q, out.items(l, 1), w.pairs[l - 1].forward.channels(0, 1), out.items(l, 1));
    }
    return out;
  };
  return s;
}

// The host's version of what opStages computes for frame f (positive, as emitted).
std::vector<float> expected(const net::WindowPlan& plan, int f, bool pairs, bool temporal) {
  const int T = plan.frames;
  std::vector<float> out(kH * kW);
  for (const auto& w : plan.windows)
    for (size_t k = 0; k < w.emit.size(); ++k) {
      if (w.emit[k] != f) continue;
      const int l = w.local[k];
      for (int i = 0; i < kH * kW; ++i) {
        double v = -leftValue(f, i);
        if (temporal && w.run) {
          double mean = 0;
          for (int j = 0; j < w.length; ++j) mean += -leftValue(std::min(w.start + j, T - 1), i);
          v += mean / w.length;
          if (l > 0 && pairs) v += leftValue(w.start + l, i) - leftValue(w.start + l - 1, i);
        }
        out[i] = static_cast<float>(-v);
      }
    }
  return out;
}

struct Emitted {
  std::mutex mutex;
  std::vector<std::vector<float>> disparity;
  std::vector<int> count;
  explicit Emitted(int T) : disparity(T), count(T, 0) {}
  pipeline::FrameSink sink() {
    return [this](int f, const ref::HostTensor& left, const ref::HostTensor& d) {
      std::lock_guard<std::mutex> lock(mutex);
      REQUIRE(left.shape == ocl::Shape{3, kH, kW});
      REQUIRE(std::abs(left.data[0] - leftValue(f, 0)) < 1e-6);  // the frame's own left image
      REQUIRE(d.shape == ocl::Shape{1, kH, kW});
      disparity.at(f) = d.data;
      count.at(f)++;
    };
  }
};

double worstDifference(const Emitted& e, const net::WindowPlan& plan, bool pairs, bool temporal) {
  double worst = 0;
  for (int f = 0; f < plan.frames; ++f) {
    CHECK(e.count[f] == 1);
    const auto want = expected(plan, f, pairs, temporal);
    for (size_t i = 0; i < want.size() && i < e.disparity[f].size(); ++i)
      worst = std::max(worst, std::abs(double(want[i]) - e.disparity[f][i]));
  }
  return worst;
}

pipeline::FrameLoader loader(bool withDisparity = false) {
  return [withDisparity](int f) { return loadFrame(f, withDisparity); };
}

}  // namespace

TEST_CASE("every frame comes once from the window that keeps it, under the stabilizer's and BiDAStereo's plans") {
  auto& rt = test::runtime();
  struct Case {
    std::string what;
    net::WindowPlan plan;
    bool pairs;
  };
  // T=9, K=4: several full windows and a short last one; T=6, K=4: the pass-through
  // window of 2 frames; BiDAStereo T=7, K=4: the appended copy of the last frame.
  const std::vector<Case> cases = {{"stabilizer T=9 K=4", net::stabilizerWindows(9, 4), true},
                                   {"stabilizer T=6 K=4", net::stabilizerWindows(6, 4), true},
                                   {"stabilizer T=5 K=50", net::stabilizerWindows(5, 50), true},
                                   {"bidastereo T=7 K=4", net::bidastereoWindows(7, 4), false},
                                   {"bidastereo T=12 K=5", net::bidastereoWindows(12, 5), false}};
  for (const auto& c : cases) {
    CAPTURE(c.what);
    auto stages = opStages(rt, c.plan);
    if (!c.pairs) stages.pair = nullptr;
    Emitted e(c.plan.frames);
    pipeline::NetworkRunOptions o;
    o.frames = e.sink();
    const auto report = pipeline::runNetwork(rt, kH, kW, loader(), stages, o);
    const double worst = worstDifference(e, c.plan, c.pairs, true);
    MESSAGE(c.what << ": max |pipeline − host| = " << worst);
    CHECK(worst < 1e-4);
    // Frames and pairs shared by windows are computed once.
    CHECK(report.byKind.at("stereo").count == c.plan.frames);
    if (c.pairs) CHECK(report.byKind.at("flow").count == c.plan.frames - 1);
    int run = 0;
    for (const auto& w : c.plan.windows) run += w.run;
    CHECK(report.byKind.at("temporal").count == run);
    CHECK(report.byKind.at("read").count == c.plan.frames);
  }
}

TEST_CASE("window k's temporal stage shares a graph with window k+1's frames, which take the other queues") {
  auto& rt = test::runtime();
  const auto plan = net::stabilizerWindows(9, 4);  // windows at 0, 2, 4, 6
  Emitted e(9);
  pipeline::NetworkRunOptions o;
  o.frames = e.sink();
  const auto report = pipeline::runNetwork(rt, kH, kW, loader(), opStages(rt, plan), o);
  // Window 0 holds frames 0–3, window 2 adds frames 4 and 5: the trace holds the nodes
  // in graph order, and "temporal 0" comes between the frames of window 0 and theirs.
  std::vector<std::string> order;
  for (const auto& n : report.nodes) order.push_back(n.name);
  auto at = [&](const std::string& name) {
    return std::find(order.begin(), order.end(), name) - order.begin();
  };
  CHECK(at("stereo 3") < at("temporal 0"));
  CHECK(at("temporal 0") < at("stereo 4"));
  CHECK(at("stereo 5") < at("temporal 2"));
  for (const auto& n : report.nodes) {
    if (n.kind == "temporal") CHECK(n.queue == 0);
    if ((n.kind == "stereo" || n.kind == "flow") && rt.queueCount() > 1) CHECK(n.queue > 0);
  }
  CHECK(worstDifference(e, plan, true, true) < 1e-4);
}

TEST_CASE("per-frame methods run in groups; a loaded disparity can stand in for the per-frame stage") {
  auto& rt = test::runtime();
  SUBCASE("per-frame stage only") {
    const auto plan = pipeline::frameGroups(7, 3);
    CHECK(plan.windows.size() == 3);
    auto stages = opStages(rt, plan);
    stages.pair = nullptr;
    stages.window = nullptr;
    Emitted e(7);
    pipeline::NetworkRunOptions o;
    o.frames = e.sink();
    pipeline::runNetwork(rt, kH, kW, loader(), stages, o);
    CHECK(worstDifference(e, plan, false, false) < 1e-6);
  }
  SUBCASE("loaded disparities, pairs and windows (the stabilize command's shape)") {
    const auto plan = net::stabilizerWindows(5, 4);
    auto stages = opStages(rt, plan);
    stages.frame = nullptr;
    stages.usesRight = false;
    stages.loadsDisparity = true;
    Emitted e(5);
    pipeline::NetworkRunOptions o;
    o.frames = e.sink();
    pipeline::runNetwork(rt, kH, kW, loader(true), stages, o);
    // The loaded disparity is −3·left, three times the per-frame stage's.
    for (int f = 0; f < 5; ++f) {
      REQUIRE(e.count[f] == 1);
      for (const auto& w : plan.windows)
        for (size_t k = 0; k < w.emit.size(); ++k) {
          if (w.emit[k] != f) continue;
          const int l = w.local[k];
          double mean = 0;
          for (int j = 0; j < w.length; ++j) mean += -3.0 * leftValue(w.start + j, 7);
          double v = -3.0 * leftValue(f, 7) + mean / w.length;
          if (l > 0) v += leftValue(f, 7) - leftValue(f - 1, 7);
          CHECK(e.disparity[f][7] == doctest::Approx(-v).epsilon(1e-5));
        }
    }
  }
}

TEST_CASE("pair flows reach the pair sink in both directions") {
  auto& rt = test::runtime();
  const auto groups = pipeline::pairGroups(4, 2);  // [0, 2), [1, 3), [2, 4): every pair in one
  REQUIRE(groups.windows.size() == 3);
  CHECK(groups.windows[2].emit == std::vector<int>{2, 3});
  auto stages = opStages(rt, groups);
  stages.frame = nullptr;
  stages.window = nullptr;
  stages.usesRight = false;
  std::mutex mutex;
  std::vector<int> seen(3, 0);
  pipeline::NetworkRunOptions o;
  o.pairs = [&](int f, const ref::HostTensor& ahead, const ref::HostTensor& behind) {
    std::lock_guard<std::mutex> lock(mutex);
    REQUIRE(ahead.shape == ocl::Shape{2, kH, kW});
    // flow(f → f+1) is `backward` = left_f − left_{f+1} = −1; flow(f+1 → f) = +1.
    CHECK(ahead.data[5] == doctest::Approx(-1.f));
    CHECK(behind.data[kH * kW + 5] == doctest::Approx(1.f));
    seen.at(f)++;
  };
  pipeline::runNetwork(rt, kH, kW, loader(), stages, o);
  CHECK(seen == std::vector<int>{1, 1, 1});
}

TEST_CASE("the network pipeline's failures name what failed") {
  auto& rt = test::runtime();
  const auto plan = net::stabilizerWindows(4, 50);
  pipeline::NetworkRunOptions o;
  Emitted e(4);
  o.frames = e.sink();
  SUBCASE("an unreadable frame") {
    pipeline::FrameLoader bad = [](int f) -> pipeline::LoadedFrame {
      if (f == 2) throw std::runtime_error("right/0002.png: not a readable image");
      return loadFrame(f, false);
    };
    const auto error = test::errorOf([&] { pipeline::runNetwork(rt, kH, kW, bad, opStages(rt, plan), o); });
    CHECK(error.find("read 2") != std::string::npos);
    CHECK(error.find("right/0002.png: not a readable image") != std::string::npos);
  }
  SUBCASE("a frame of another size") {
    const auto error = test::errorOf([&] { pipeline::runNetwork(rt, kH, kW + 1, loader(), opStages(rt, plan), o); });
    // Two workers read frames 0 and 1 at once: either may fail first.
    CHECK_MESSAGE(error.find(": the left image is (3,6,10), expected (3,6,11)") != std::string::npos, error);
  }
  SUBCASE("fewer than 2 frames") {
    const auto error =
        test::errorOf([&] { pipeline::runNetwork(rt, kH, kW, loader(), opStages(rt, net::stabilizerWindows(1, 50)), o); });
    CHECK(error.find("needs at least 2 frames, the input holds 1") != std::string::npos);
  }
  SUBCASE("a plan that emits a frame twice") {
    auto twice = plan;
    twice.windows.push_back(twice.windows.front());
    CHECK(test::errorOf([&] { pipeline::runNetwork(rt, kH, kW, loader(), opStages(rt, twice), o); })
              .find("frame 0 is in two windows' keep ranges") != std::string::npos);
  }
  SUBCASE("a device memory budget too small for a window") {
    rt.pool().setLimit(4096);
    bool outOfMemory = false;
    std::string error;
    try {
      pipeline::runNetwork(rt, kH, kW, loader(), opStages(rt, plan), o);
    } catch (const std::exception& ex) {
      outOfMemory = pipeline::isOutOfMemory(ex);
      error = ex.what();
    }
    rt.pool().setLimit(0);
    INFO(error);
    CHECK(outOfMemory);
    CHECK(error.find("memory limit") != std::string::npos);
  }
}

TEST_CASE("the stabilize command's disparities: PFM or KITTI PNG, positive, holes filled, refusals naming the file") {
  test::TempDir dir;
  std::filesystem::create_directories(dir / "d");
  ref::HostTensor d({1, 4, 6});
  for (int i = 0; i < 24; ++i) d.data[i] = 2.f + 0.25f * static_cast<float>(i % 6);
  d.data[8] = 0.f;  // a hole between 2.25 (x=1) and 2.75 (x=3): the farther (smaller) one fills it
  io::writePfm(dir / "d/frame10.pfm", d);
  io::writeDisparityPng16(dir / "d/frame9.png", d);
  input::DisparityFrames frames(dir / "d");
  REQUIRE(frames.frameCount() == 2);
  CHECK(frames.path(0).find("frame9.png") != std::string::npos);  // natural order
  for (int i = 0; i < 2; ++i) {
    const auto r = frames.read(i, 4, 6);
    CHECK(r.data[7] == doctest::Approx(2.25f));
    CHECK(r.data[8] == doctest::Approx(2.25f));
    CHECK(r.data[23] == doctest::Approx(3.25f));
  }
  CHECK(test::errorOf([&] { frames.read(0, 4, 7); }).find("frame9.png: a disparity map of (1,4,6), the left frames are (1,4,7)") !=
        std::string::npos);
  d.data[3] = -1.f;
  io::writePfm(dir / "d/frame10.pfm", d);
  CHECK(test::errorOf([&] { frames.read(1, 4, 6); }).find("frame10.pfm: holds negative disparities") != std::string::npos);
  CHECK(test::errorOf([&] { input::DisparityFrames(dir / "none"); }).find("none: no such directory") != std::string::npos);
}

TEST_CASE("network weights: a checkpoint or the deterministic recipe, and the errors in between") {
  auto& rt = test::runtime();
  test::TempDir dir;
  pipeline::WeightChoice none;
  CHECK(test::errorOf([&] { pipeline::NetworkWeights(rt, none, "raftstereo"); })
            .find("raftstereo needs its checkpoint: give --weights FILE") != std::string::npos);
  pipeline::WeightChoice both{"x.pth", true, true, "--stabilizer-weights"};
  CHECK(test::errorOf([&] { pipeline::NetworkWeights(rt, both, "bidastabilizer"); })
            .find("--stabilizer-weights x.pth and --deterministic-weights exclude each other") != std::string::npos);
  std::ofstream(dir / "broken.pth") << "not a checkpoint";
  pipeline::WeightChoice broken{dir / "broken.pth", false, true, "--weights"};
  CHECK(test::errorOf([&] { pipeline::NetworkWeights(rt, broken, "raftstereo"); }).find("broken.pth") != std::string::npos);
  // The recipe serves what is asked: the recipe's values, a key's own.
  pipeline::WeightChoice deterministic;
  deterministic.deterministic = true;
  pipeline::NetworkWeights w(rt, deterministic, "raftstereo");
  const auto t = w.scope().sub("fnet.conv1").get("weight", {4, 3, 7, 7});
  CHECK(t.data == detweights::values("fnet.conv1.weight", {4, 3, 7, 7}));
  CHECK(w.finish().ok());
}
