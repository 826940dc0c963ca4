// The shared RAFT-family encoders against the release's tensors: RAFT's fnet (instance
// norm) and cnet (batch norm, eval), RAFT-Stereo's stride-1 fnet and its multi-level cnet.
#include <doctest/doctest.h>

#include "net/detweights.h"
#include "net/ops/elementwise.h"
#include "net/raft_family/basic_encoder.h"
#include "net/raft_family/multi_basic_encoder.h"
#include "tests/golden.h"
#include "tests/support.h"

using namespace bidacl;

namespace {

// An image as the networks see it: 2·(x/255) − 1.
ocl::Tensor normalised(const ref::HostTensor& image) {
  ocl::Runtime& rt = test::runtime();
  ocl::Tensor raw(rt, image.shape), out(rt, image.shape);
  raw.upload(rt.queue(0), image.data);
  ops::affine(rt.queue(0), raw, out, 2.f / 255.f, -1.f);
  return out;
}

ref::HostTensor host(const ocl::Tensor& t) { return {t.shape(), t.download(test::runtime().queue(0))}; }

}  // namespace

TEST_CASE("BasicEncoder: RAFT's fnet and cnet") {
  const ref::HostTensor image1 = test::golden("raft", "image1.npy"), fnet1 = test::golden("raft", "fnet1.npy");
  const ref::HostTensor cnet = test::golden("raft", "cnet.npy");
  if (image1.data.empty() || fnet1.data.empty() || cnet.data.empty()) return;
  ocl::Runtime& rt = test::runtime();
  detweights::DeterministicWeights weights;
  const net::ParamScope root(weights);
  const net::BasicEncoder fnet(rt, root.sub("fnet"), {net::NormKind::Instance});
  const net::BasicEncoder cnetEncoder(rt, root.sub("cnet"), {net::NormKind::BatchEval});
  const ocl::Tensor x = normalised(image1);
  test::checkParity("raft fnet1", host(fnet.forward(rt.queue(0), x)), fnet1);
  test::checkParity("raft cnet", host(cnetEncoder.forward(rt.queue(0), x)), cnet);
}

TEST_CASE("BasicEncoder and MultiBasicEncoder: RAFT-Stereo's fnet and cnet") {
  const ref::HostTensor left = test::golden("raftstereo", "image_left.npy");
  const ref::HostTensor fnetLeft = test::golden("raftstereo", "fnet_left.npy");
  if (left.data.empty() || fnetLeft.data.empty()) return;
  ocl::Runtime& rt = test::runtime();
  detweights::DeterministicWeights weights;
  const net::ParamScope root(weights);
  const ocl::Tensor x = normalised(left);
  const net::BasicEncoder fnet(rt, root.sub("fnet"), {net::NormKind::Instance, 1});
  test::checkParity("raftstereo fnet_left", host(fnet.forward(rt.queue(0), x)), fnetLeft);

  const net::MultiBasicEncoder cnet(rt, root.sub("cnet"), net::MultiEncoderLayout::RaftStereo);
  const auto levels = cnet.forward(rt.queue(0), x);
  for (int l = 0; l < 3; ++l)
    for (int k = 0; k < 2; ++k) {
      const std::string name = "cnet_l" + std::to_string(l) + "_" + std::to_string(k) + ".npy";
      const ref::HostTensor g = test::golden("raftstereo", name);
      if (!g.data.empty()) test::checkParity("raftstereo " + name, host(levels[l][k]), g);
    }
}
