// The network methods end to end with the deterministic weights on tiny rendered
// videos: what the pipeline emits equals what the networks' own forward and
// forwardBatch compute on the same frames; a checkpoint of another network is refused.
#include <doctest/doctest.h>

#include <cmath>
#include <functional>
#include <mutex>

#include "net/bidastabilizer/bida_stabilizer.h"
#include "net/bidastereo/bida_stereo.h"
#include "net/checkpoint/safetensors.h"
#include "net/detweights.h"
#include "net/igev/igev_stereo.h"
#include "net/model_registry.h"
#include "net/raftstereo/raft_stereo.h"
#include "tests/golden.h"
#include "tests/support.h"
#include "video/classic/sgbm.h"
#include "video/pipeline/network_methods.h"
#include "video/pipeline/stabilizer_stages.h"
#include "video/synth/rendered_source.h"

using namespace bidacl;

namespace {

constexpr int kH = 64, kW = 128;

pipeline::NetworkSettings deterministic(int iters) {
  pipeline::NetworkSettings s;
  s.weights.deterministic = s.stabilizerWeights.deterministic = true;
  s.iters = iters;
  return s;
}

// Every emitted frame, (T, 1, H, W) positive, checking each comes once.
ref::HostTensor runMethod(const std::string& name, const pipeline::NetworkSettings& settings, input::StereoSource& source,
                          int window, pipeline::RunReport* report = nullptr) {
  auto& rt = test::runtime();
  const auto* method = pipeline::findNetworkMethod(name);
  REQUIRE(method != nullptr);
  const auto run = method->build(rt, settings);
  const int T = source.frameCount(), H = source.height(), W = source.width();
  ref::HostTensor all({T, 1, H, W});
  std::vector<int> count(T, 0);
  std::mutex mutex;
  pipeline::NetworkRunOptions o;
  o.frames = [&](int f, const ref::HostTensor&, const ref::HostTensor& d) {
    std::lock_guard<std::mutex> lock(mutex);
    REQUIRE(d.shape == ocl::Shape{1, H, W});
    std::copy(d.data.begin(), d.data.end(), all.data.begin() + static_cast<size_t>(f) * H * W);
    count[f]++;
  };
  const auto r = pipeline::runNetwork(rt, H, W, run->loader(source), run->stages(T, H, W, window), o);
  for (int f = 0; f < T; ++f) CHECK(count[f] == 1);
  if (report) *report = r;
  return all;
}

// (T, C, H, W) of the source's left (or right) frames, on the device.
ocl::Tensor video(input::StereoSource& source, bool left) {
  auto& rt = test::runtime();
  const int T = source.frameCount(), H = source.height(), W = source.width();
  std::vector<float> data;
  for (int t = 0; t < T; ++t) {
    const auto pair = source.read(t);
    const auto& img = left ? pair.first : pair.second;
    data.insert(data.end(), img.data.begin(), img.data.end());
  }
  ocl::Tensor v(rt, {T, 3, H, W});
  v.upload(rt.queue(0), data);
  return v;
}

ref::HostTensor negated(const std::vector<float>& values, ocl::Shape shape) {
  ref::HostTensor t(std::move(shape), values);
  for (auto& v : t.data) v = -v;
  return t;
}

template <class Net>
std::unique_ptr<Net> deterministicNetwork() {
  detweights::DeterministicWeights w;
  return std::make_unique<Net>(test::runtime(), checkpoint::ParamScope(w));
}

}  // namespace

TEST_CASE("raftstereo: each frame's disparity is RaftStereo::forward's, negated") {
  auto& rt = test::runtime();
  synth::RenderedSource source(kH, kW, 3);
  const int iters = 3;
  pipeline::RunReport report;
  const auto ours = runMethod("raftstereo", deterministic(iters), source, 2, &report);
  CHECK(report.byKind.at("raftstereo").count == 3);
  const auto net = deterministicNetwork<net::RaftStereo>();
  ref::HostTensor reference({3, 1, kH, kW});
  for (int t = 0; t < 3; ++t) {
    const auto [l, r] = source.read(t);
    ocl::Tensor left(rt, {1, 3, kH, kW}), right(rt, {1, 3, kH, kW});
    left.upload(rt.queue(0), l.data);
    right.upload(rt.queue(0), r.data);
    const auto d = net->forward(rt.queue(0), left, right, iters).download(rt.queue(0));
    for (size_t i = 0; i < d.size(); ++i) reference.data[t * kH * kW + i] = -d[i];
  }
  test::checkParity("raftstereo pipeline", ours, reference);
}

namespace {

// A "+stabilizer" method against BiDAStabilizer::forward on the per-frame network's
// NEGATIVE disparities, which `negative` gives for frame t's (1,3,H,W) images.
void checkStabilized(const std::string& method,
                     const std::function<std::vector<float>(const ocl::Tensor&, const ocl::Tensor&, int iters)>& negative) {
  auto& rt = test::runtime();
  const int T = 3, iters = 2;
  synth::RenderedSource source(kH, kW, T);
  const auto ours = runMethod(method, deterministic(iters), source, 50);
  const auto l = video(source, true), r = video(source, false);
  ocl::Tensor disp(rt, {T, 1, kH, kW});
  for (int t = 0; t < T; ++t) disp.items(t, 1).upload(rt.queue(0), negative(l.items(t, 1), r.items(t, 1), iters));
  const auto stabilizer = deterministicNetwork<net::BiDAStabilizer>();
  const auto reference = stabilizer->forward(rt.queue(0), l, disp).download(rt.queue(0));
  test::checkParity(method + " pipeline", ours, negated(reference, {T, 1, kH, kW}));
}

}  // namespace

TEST_CASE("raftstereo+stabilizer: the stabilizer's forward on RAFT-Stereo's frames") {
  const auto stereo = deterministicNetwork<net::RaftStereo>();
  checkStabilized("raftstereo+stabilizer", [&](const ocl::Tensor& l, const ocl::Tensor& r, int iters) {
    return stereo->forward(test::runtime().queue(0), l, r, iters).download(test::runtime().queue(0));
  });
}

TEST_CASE("igevstereo+stabilizer: the stabilizer's forward on IGEV-Stereo's negated frames") {
  const auto stereo = deterministicNetwork<net::IgevStereo>();
  checkStabilized("igevstereo+stabilizer", [&](const ocl::Tensor& l, const ocl::Tensor& r, int iters) {
    return negated(stereo->forward(test::runtime().queue(0), l, r, iters).download(test::runtime().queue(0)),
                   {1, 1, kH, kW}).data;
  });
}

TEST_CASE("sgbm+stabilizer: BiDAStabilizer.forward_batch on SGBM's filled disparities, over several windows") {
  auto& rt = test::runtime();
  const int T = 5, K = 3;  // windows at 0, 1, 2, 3 (the last two frames pass through)
  synth::RenderedSource source(kH, kW, T);
  pipeline::RunReport report;
  const auto ours = runMethod("sgbm+stabilizer", deterministic(0), source, K, &report);
  CHECK(report.byKind.at("searaft").count == T - 1);  // each pair's flows once, though windows overlap
  std::vector<float> disp;
  for (int t = 0; t < T; ++t) {
    const auto [l, r] = source.read(t);
    const auto m = classic::sgbm(l, r);
    const auto filled = classic::fillInvalid(m.disparity, m.valid);
    for (float v : filled.data) disp.push_back(-v);
  }
  ocl::Tensor d(rt, {T, 1, kH, kW});
  d.upload(rt.queue(0), disp);
  const auto net = deterministicNetwork<net::BiDAStabilizer>();
  const auto reference = net->forwardBatch(rt.queue(0), video(source, true), d, K).download(rt.queue(0));
  test::checkParity("sgbm+stabilizer pipeline", ours, negated(reference, {T, 1, kH, kW}));
}

TEST_CASE("the stabilizer's stages over the release's windows on golden/stabilizer_windows' inputs equal forwardBatch") {
  const auto inputVideo = test::golden("stabilizer_windows", "input_video.npy");
  const auto inputDisp = test::golden("stabilizer_windows", "input_disp.npy");
  if (inputVideo.data.empty() || inputDisp.data.empty()) return;
  auto& rt = test::runtime();
  const int T = 9, H = 128, W = 256, K = 4;
  const auto stabilizer = deterministicNetwork<net::BiDAStabilizer>();
  pipeline::NetworkStages stages;
  stages.usesRight = false;
  stages.loadsDisparity = true;
  stages.plan = net::stabilizerWindows(T, K);
  pipeline::addStabilizer(stages, rt, *stabilizer, H, W);
  const size_t plane = static_cast<size_t>(H) * W;
  const pipeline::FrameLoader load = [&](int f) {
    pipeline::LoadedFrame frame;
    frame.left = ref::HostTensor({3, H, W}, std::vector<float>(inputVideo.data.begin() + 3 * plane * f,
                                                               inputVideo.data.begin() + 3 * plane * (f + 1)));
    frame.disparity = ref::HostTensor({1, H, W}, std::vector<float>(inputDisp.data.begin() + plane * f,
                                                                    inputDisp.data.begin() + plane * (f + 1)));
    return frame;
  };
  ref::HostTensor ours({T, 1, 1, H, W});
  std::mutex mutex;
  pipeline::NetworkRunOptions o;
  o.frames = [&](int f, const ref::HostTensor&, const ref::HostTensor& d) {
    std::lock_guard<std::mutex> lock(mutex);
    // Emitted positive; the golden output is the network's negative.
    for (size_t i = 0; i < plane; ++i) ours.data[plane * f + i] = -d.data[i];
  };
  pipeline::runNetwork(rt, H, W, load, stages, o);
  // The pipeline's job is the network's forward_batch, window by window. (BiDAStabilizer's
  // own forwardBatch is 2.9e-4·max|golden| off golden/stabilizer_windows at this commit,
  // test_bidastabilizer; the pipeline reproduces forwardBatch exactly.)
  auto& q = rt.queue(0);
  ocl::Tensor video(rt, {T, 3, H, W}), disp(rt, {T, 1, H, W});
  video.upload(q, inputVideo.data);
  disp.upload(q, inputDisp.data);
  const auto batch = stabilizer->forwardBatch(q, video, disp, K).download(q);
  test::checkParity("stabilizer_windows through the pipeline", ours, ref::HostTensor({T, 1, 1, H, W}, batch));
}

TEST_CASE("bidastereo: BiDAStereo.forward_batch_test over windows with the appended last frame") {
  auto& rt = test::runtime();
  const int T = 5, K = 4, iters = 2;  // (T − K) mod K/2 = 1: the release appends frame 4 once more
  synth::RenderedSource source(kH, kW, T);
  pipeline::RunReport report;
  const auto ours = runMethod("bidastereo", deterministic(iters), source, K, &report);
  CHECK(report.byKind.at("bidastereo").count == 2);  // the third window would keep only the copy
  // Each frame's features and each pair's flows are one node, shared by the windows; the
  // appended copy reuses frame 4's features, and its pair joins frame 4 with itself.
  CHECK(report.byKind.at("fnet").count == T);
  CHECK(report.byKind.at("raft").count == T);
  const auto net = deterministicNetwork<net::BiDAStereo>();
  const auto reference =
      net->forwardBatchTest(rt.queue(0), video(source, true), video(source, false), iters, K).download(rt.queue(0));
  test::checkParity("bidastereo pipeline", ours, ref::HostTensor({T, 1, kH, kW}, reference));
}

TEST_CASE("a checkpoint of another network is refused, naming the file and both networks") {
  auto& rt = test::runtime();
  test::TempDir dir;
  auto write = [&](const std::string& network) {
    const auto* n = net::ModelRegistry::builtin().find(network);
    REQUIRE(n != nullptr);
    const std::string file = dir / (network + ".safetensors");
    checkpoint::writeSafetensors(detweights::synthesize(net::declaredParams(*n, rt).specs), file);
    return file;
  };
  const std::string raft = write("raft");
  auto settings = deterministic(2);
  settings.weights = {raft, false, true, "--weights"};
  const auto error = test::errorOf([&] { pipeline::findNetworkMethod("raftstereo")->build(rt, settings); });
  CHECK(error.find(raft + ": a checkpoint of raft") != std::string::npos);
  CHECK(error.find("but --weights expects raftstereo") != std::string::npos);
  // Non-strict loading goes on (listing the problems on stderr); the file where it
  // belongs loads strictly.
  settings.weights.strict = false;
  CHECK(pipeline::findNetworkMethod("raftstereo")->build(rt, settings) != nullptr);
  settings.weights = {write("raftstereo"), false, true, "--weights"};
  CHECK(pipeline::findNetworkMethod("raftstereo")->build(rt, settings) != nullptr);
}
