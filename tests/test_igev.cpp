// IGEV-Stereo against the release's tensors (golden/igevstereo, deterministic weights,
// 128×256, 4 iterations): every intermediate the golden keeps, and checkpoint loading.
#include <doctest/doctest.h>

#include "net/checkpoint/checkpoint_weights.h"
#include "net/checkpoint/error.h"
#include "net/detweights.h"
#include "net/igev/igev_stereo.h"
#include "net/model_registry.h"
#include "net/ops/geo_encoding.h"
#include "net/raft_family/basic_encoder.h"
#include "tests/golden.h"
#include "tests/network_checks.h"
#include "tests/support.h"

using namespace bidacl;

namespace {
const char* kFolder = "igevstereo";

ref::HostTensor host(const ocl::Tensor& t) { return {t.shape(), t.download(test::runtime().queue(0))}; }

ocl::Tensor device(const ref::HostTensor& h) {
  ocl::Tensor t(test::runtime(), h.shape);
  t.upload(test::runtime().queue(0), h.data);
  return t;
}

// Checks ours against golden `file` when that file is available (a fresh clone has only
// the fixtures).
void parity(const std::string& file, const ref::HostTensor& ours) {
  const ref::HostTensor g = test::golden(kFolder, file + ".npy");
  if (!g.data.empty()) test::checkParity(file, ours, g);
}

// Channels [c0, c0 + n) of a (1, C, …) host tensor.
ref::HostTensor channels(const ref::HostTensor& t, int64_t c0, int64_t n) {
  const int64_t plane = t.count() / t.dim(1);
  ocl::Shape s = t.shape;
  s[1] = n;
  return {s, std::vector<float>(t.data.begin() + c0 * plane, t.data.begin() + (c0 + n) * plane)};
}

// The disparity planes 0 … d−1 of a (1, C, D, h, w) volume (the golden keeps 32 of 128).
ref::HostTensor firstPlanes(const ref::HostTensor& v, int64_t d) {
  const int64_t C = v.dim(1), D = v.dim(2), plane = v.dim(3) * v.dim(4);
  ref::HostTensor out({1, C, d, v.dim(3), v.dim(4)});
  for (int64_t c = 0; c < C; ++c)
    std::copy_n(v.data.begin() + c * D * plane, d * plane, out.data.begin() + c * d * plane);
  return out;
}

// The geo-encoding channel groups, each against its own scale (README): geo L0, corr L0,
// geo L1, corr L1.
void geoParity(const std::string& file, const ref::HostTensor& ours) {
  const ref::HostTensor g = test::golden(kFolder, file + ".npy");
  if (g.data.empty()) return;
  const std::pair<int64_t, int64_t> groups[] = {{0, 72}, {72, 9}, {81, 72}, {153, 9}};
  for (const auto& [c0, n] : groups)
    test::checkParity(file + "[" + std::to_string(c0) + ":" + std::to_string(c0 + n) + "]", channels(ours, c0, n),
                      channels(g, c0, n));
}

}  // namespace

TEST_CASE("IgevStereo reproduces the release's disparity (fixtures)") {
  const ref::HostTensor left = test::golden(kFolder, "image_left.npy"), right = test::golden(kFolder, "image_right.npy");
  const ref::HostTensor expected = test::golden(kFolder, "disp_up.npy");
  if (left.data.empty() || right.data.empty() || expected.data.empty()) return;
  ocl::Runtime& rt = test::runtime();
  detweights::DeterministicWeights weights;
  const net::IgevStereo model(rt, net::ParamScope(weights));
  test::checkParity("disp_up (forward)", host(model.forward(rt.queue(0), device(left), device(right), 4)), expected);
}

TEST_CASE("IgevStereo: every golden intermediate") {
  const ref::HostTensor left = test::golden(kFolder, "image_left.npy"), right = test::golden(kFolder, "image_right.npy");
  const ref::HostTensor probe = test::golden(kFolder, "geo_probe_disp.npy");
  if (left.data.empty() || right.data.empty() || probe.data.empty()) return;
  ocl::Runtime& rt = test::runtime();
  detweights::DeterministicWeights weights;
  const net::IgevStereo model(rt, net::ParamScope(weights));
  net::Taps taps;
  auto& q = rt.queue(0);
  const ocl::Tensor disp = model.forwardPadded(q, device(left), device(right), 4, taps);
  std::vector<std::string> names = {"mnv2_stem_left", "stem_2x", "stem_4x", "stem_2y", "stem_4y", "match_left",
                                    "match_right", "classifier_logits", "init_disp", "init_disp_up", "disp_low_iters",
                                    "mask_feat_4", "spx_2_gru_out", "spx_gru_logits", "disp_up_iters"};
  for (int b = 0; b < 5; ++b) names.push_back("mnv2_block" + std::to_string(b) + "_left");
  for (const std::string side : {"left", "right"})
    for (int scale : {4, 8, 16, 32}) names.push_back("feature_" + side + "_" + std::to_string(scale));
  for (int l = 0; l < 3; ++l) {
    names.push_back("net_l" + std::to_string(l) + "_iter1");
    for (int k = 0; k < 2; ++k) names.push_back("cnet_l" + std::to_string(l) + "_" + std::to_string(k));
  }
  for (const auto& name : names) test::checkTap(q, taps, kFolder, name);
  for (const std::string volume : {"gwc_volume", "hourglass_input", "geo_encoding_volume"})
    parity(volume + "_d32", firstPlanes(test::tapped(q, taps, volume), 32));
  geoParity("geo_feat_iter0", test::tapped(q, taps, "geo_feat_iter0"));
  // The geo-encoding lookup at the golden's probe disparity, on our volume and features.
  const ops::GeoEncodingPyramid geo = ops::geoEncodingPyramid(q, taps.extract(q, "geo_encoding_volume"),
                                                              taps.extract(q, "match_left"),
                                                              taps.extract(q, "match_right"), net::IgevStereo::kCorrLevels);
  const ocl::Tensor probeOut(rt, taps.extract(q, "geo_feat_iter0").shape());
  ops::geoEncodingLookup(q, geo, device(probe), probeOut);
  geoParity("geo_probe_out", host(probeOut));
  parity("disp_up", host(disp));
}

TEST_CASE("IgevStereo loads a synthesized checkpoint strictly and refuses another network's") {
  ocl::Runtime& rt = test::runtime();
  const auto* igev = net::ModelRegistry::builtin().find("igevstereo");
  REQUIRE(igev);
  const auto params = net::declaredParams(*igev, rt);
  CHECK(params.keys() == 770);
  // 12,598,114 in the release; cost_agg.conv1_up.bn's weight and bias (16) are never read.
  CHECK(params.learnable() + 16 == 12598114);
  {
    const checkpoint::StateDict sd = detweights::synthesize(params.specs);
    checkpoint::CheckpointWeights source(sd, true, "igevstereo");
    const net::IgevStereo model(rt, net::ParamScope(source));
    CHECK(source.finish().ok());
  }
  // RAFT's feature encoder as a whole checkpoint: nothing IGEV needs is there.
  net::ParamRecorder recorder;
  net::BasicEncoder(rt, net::ParamScope(recorder).sub("fnet"), {net::NormKind::Instance});
  const checkpoint::StateDict other = detweights::synthesize(recorder.specs());
  checkpoint::CheckpointWeights source(other, true, "igevstereo");
  const net::IgevStereo model(rt, net::ParamScope(source));
  const std::string error = test::errorOf([&] { source.finish(); });
  CHECK(error.find("feature.conv_stem.weight") != std::string::npos);
  CHECK(error.find("fnet.conv1.weight") != std::string::npos);
}
