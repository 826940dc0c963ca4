// SEA-RAFT-S (eval-mode batch norm) against golden/searaft, computed by the release with
// the deterministic weights (docs/release-conventions.md#deterministic-weights).
#include <doctest/doctest.h>

#include "net/detweights.h"
#include "net/searaft/sea_raft.h"
#include "tests/golden.h"
#include "tests/network_checks.h"
#include "tests/support.h"

using namespace bidacl;

namespace {

// Item k of a golden tensor stacked along its first dimension.
ref::HostTensor item(const ref::HostTensor& all, int64_t k) {
  const int64_t n = all.count() / all.dim(0);
  ocl::Shape shape(all.shape.begin() + 1, all.shape.end());
  return {shape, std::vector<float>(all.data.begin() + k * n, all.data.begin() + (k + 1) * n)};
}

}  // namespace

TEST_CASE("SEA-RAFT-S reproduces golden/searaft: every iteration's flow, the info, the final flow") {
  const auto image1 = test::golden("searaft", "image1.npy"), image2 = test::golden("searaft", "image2.npy");
  const auto flow = test::golden("searaft", "flow.npy");
  if (image1.data.empty() || image2.data.empty() || flow.data.empty()) return;
  auto& rt = test::runtime();
  auto& q = rt.queue(0);
  detweights::DeterministicWeights weights;
  // At 128×256 Auto holds the volume; the 720p path (Features) must give the same numbers.
  for (net::CorrPath path : {net::CorrPath::Volume, net::CorrPath::Features}) {
    const std::string pathName = path == net::CorrPath::Volume ? "volume" : "features";
    CAPTURE(pathName);
    const net::SeaRaft model(rt, checkpoint::ParamScope(weights), net::NormKind::BatchEval, path);
    net::Taps taps;
    const ocl::Tensor out = model.forward(q, test::toDevice(q, image1), test::toDevice(q, image2), 4, taps);
    test::checkParity("flow", test::toHost(q, out), flow);
    const auto all = test::golden("searaft", "flow_all.npy");
    if (all.data.empty()) continue;
    const ocl::Tensor flows = taps.extract(q, "flow_all");
    REQUIRE(flows.shape() == ocl::Shape{5, 2, image1.dim(-2), image1.dim(-1)});
    for (int k = 0; k < 5; ++k)
      test::checkParity("flow_all[" + std::to_string(k) + "]", test::toHost(q, flows.items(k, 1)), item(all, k));
    test::checkTap(q, taps, "searaft", "info");
  }
}

TEST_CASE("SEA-RAFT-S refuses what it cannot compute, naming the tensor") {
  auto& rt = test::runtime();
  auto& q = rt.queue(0);
  detweights::DeterministicWeights weights;
  const net::SeaRaft model(rt, checkpoint::ParamScope(weights));
  const ocl::Tensor small(rt, {1, 3, 48, 96}), image(rt, {1, 3, 64, 96}), other(rt, {1, 3, 64, 104});
  CHECK_THROWS_WITH_AS(model.forward(q, small, small), doctest::Contains("below the 64×64"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(model.forward(q, image, other), doctest::Contains("different shapes"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(model.forward(q, ocl::Tensor(rt, {1, 1, 64, 64}), image), doctest::Contains("image1 must be (1,3,H,W)"),
                       std::invalid_argument);
}
