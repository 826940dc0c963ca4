// IGEV-Stereo against the release's tensors (golden/igevstereo, deterministic weights,
// 128×256, 4 iterations): every intermediate the golden keeps, and checkpoint loading.
#include <doctest/doctest.h>

#include "net/checkpoint/checkpoint_weights.h"
#include "net/checkpoint/error.h"
#include "net/detweights.h"
#include "net/igev/igev_stereo.h"
#include "net/model_registry.h"
#include "net/raft_family/basic_encoder.h"
#include "tests/golden.h"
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

ref::HostTensor stacked(const std::vector<ocl::Tensor>& ts) {
  ref::HostTensor all;
  for (const auto& t : ts) {
    const auto v = t.download(test::runtime().queue(0));
    all.data.insert(all.data.end(), v.begin(), v.end());
  }
  all.shape = {static_cast<int64_t>(ts.size()), 1, 1, ts[0].dim(2), ts[0].dim(3)};
  return all;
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
  net::IgevTrace t;
  t.wantInitDispUp = true;
  t.geoProbeDisp = device(probe);
  const ocl::Tensor disp = model.forwardPadded(rt.queue(0), device(left), device(right), 4, &t);

  parity("mnv2_stem_left", host(t.backboneLeft.stem));
  for (int b = 0; b < 5; ++b) parity("mnv2_block" + std::to_string(b) + "_left", host(t.backboneLeft.block[b]));
  for (const auto& [side, f] : {std::pair{"left", &t.featureLeft}, std::pair{"right", &t.featureRight}}) {
    const std::string s = side;
    parity("feature_" + s + "_4", host(f->x4));
    parity("feature_" + s + "_8", host(f->x8));
    parity("feature_" + s + "_16", host(f->x16));
    parity("feature_" + s + "_32", host(f->x32));
  }
  parity("stem_2x", host(t.stem2x));
  parity("stem_4x", host(t.stem4x));
  parity("stem_2y", host(t.stem2y));
  parity("stem_4y", host(t.stem4y));
  parity("match_left", host(t.matchLeft));
  parity("match_right", host(t.matchRight));
  parity("gwc_volume_d32", firstPlanes(host(t.gwcVolume), 32));
  parity("hourglass_input_d32", firstPlanes(host(t.hourglassInput), 32));
  parity("geo_encoding_volume_d32", firstPlanes(host(t.geoEncodingVolume), 32));
  parity("classifier_logits", host(t.classifierLogits));
  parity("init_disp", host(t.initDisp));
  parity("init_disp_up", host(t.initDispUp));
  for (int l = 0; l < 3; ++l)
    for (int k = 0; k < 2; ++k)
      parity("cnet_l" + std::to_string(l) + "_" + std::to_string(k), host(t.cnet[l][k]));
  geoParity("geo_feat_iter0", host(t.geoFeatIter0));
  geoParity("geo_probe_out", host(t.geoProbeOut));
  for (int l = 0; l < 3; ++l) parity("net_l" + std::to_string(l) + "_iter1", host(t.netIter1[l]));
  parity("disp_low_iters", stacked(t.dispLow));
  parity("mask_feat_4", host(t.maskFeat));
  parity("spx_2_gru_out", host(t.spx2GruOut));
  parity("spx_gru_logits", host(t.spxGruLogits));
  parity("disp_up_iters", stacked(t.dispUp));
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
