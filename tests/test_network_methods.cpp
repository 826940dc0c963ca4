// The network methods end to end with the deterministic weights on tiny rendered
// videos: what the pipeline emits equals what the networks' own forward and
// forwardBatch compute on the same frames; a checkpoint of another network is refused.
#include <doctest/doctest.h>

#include <cmath>
#include <mutex>

#include "net/checkpoint/safetensors.h"
#include "net/detweights.h"
#include "net/model_registry.h"
#include "net/raftstereo/raft_stereo.h"
#include "tests/golden.h"
#include "tests/support.h"
#include "video/pipeline/network_methods.h"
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
