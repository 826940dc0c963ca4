// Deterministic weights (docs/release-conventions.md#deterministic-weights) and the model registry's key sets.
#include <doctest/doctest.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "net/checkpoint/checkpoint_weights.h"
#include "net/checkpoint/error.h"
#include "net/checkpoint/safetensors.h"
#include "net/detweights.h"
#include "net/model_registry.h"
#include "tests/support.h"

using namespace bidacl;
using checkpoint::ParamScope;
using checkpoint::ParamSpec;

namespace {

// The golden networks: folder, learnable parameters as its README states them.
const std::pair<const char*, int64_t> kGolden[] = {
    {"raft", 5257536},        {"raftstereo", 11116176}, {"searaft", 8883460},
    {"bidastabilizer", 9624309}, {"bidastereo", 12161552}, {"igevstereo", 12598114},
};

struct KeyLine {
  std::string key;
  ocl::Shape shape;
};

std::vector<KeyLine> readKeys(const std::string& path) {
  std::ifstream in(path);
  REQUIRE_MESSAGE(in, "cannot read " << path);
  std::vector<KeyLine> r;
  std::string key, shape, dtype;
  while (in >> key >> shape >> dtype) {
    KeyLine k{key, {}};
    if (shape != "scalar") {
      std::stringstream ss(shape);
      for (std::string d; std::getline(ss, d, 'x');) k.shape.push_back(std::stoll(d));
    }
    r.push_back(std::move(k));
  }
  return r;
}

// A digest of float32 tensors, computed alike by the snippet in the test below.
struct Digest {
  uint64_t value = 0;
  void add(const std::vector<float>& t) {
    uint64_t s = 0;
    for (size_t i = 0; i < t.size(); ++i) {
      uint32_t bits;
      std::memcpy(&bits, &t[i], 4);
      s += static_cast<uint64_t>(bits) * (2 * static_cast<uint64_t>(i) + 1);
    }
    value = value * 0x100000001b3ull ^ s;
  }
};

// TEST DATA ONLY: a network declared by replaying a keys.txt through a ParamScope, with
// the aliasing a residual block's layers declare (norm3/bn3 that is also downsample.1).
// The registry's real entries come from the layer definitions in net/.
net::NetworkDescription fromKeys(const std::string& name, std::vector<KeyLine> keys) {
  return {name, "replayed from golden keys.txt", [keys = std::move(keys)](ocl::Runtime&, const ParamScope& root) {
            std::set<std::string> all;
            for (const auto& k : keys) all.insert(k.key);
            // "<block>.<norm>.<leaf>" with "<block>.downsample.1.<leaf>" beside it: one module, two names.
            auto twinOf = [&](const std::string& block, const std::string& leaf) -> std::string {
              for (const char* norm : {"norm3", "bn3"})
                if (all.count(block + "." + norm + "." + leaf) && all.count(block + ".downsample.1." + leaf)) return norm;
              return "";
            };
            for (const auto& k : keys) {
              const std::string module = k.key.substr(0, k.key.rfind('.')), leaf = k.key.substr(k.key.rfind('.') + 1);
              const std::string block = module.substr(0, module.rfind('.')), local = module.substr(module.rfind('.') + 1);
              ParamScope scope = root.sub(module);
              if (checkpoint::keyEndsWith(module, ".downsample.1")) {
                if (!twinOf(module.substr(0, module.size() - 13), leaf).empty()) continue;  // declared with its twin
              } else if (twinOf(block, leaf) == local) {
                scope = root.sub(block).aliased({local, "downsample.1"});
              }
              if (leaf == "num_batches_tracked") scope.expectUnused(leaf, k.shape);
              else scope.get(leaf, k.shape);
            }
          }};
}

}  // namespace

TEST_CASE("the check values of the recipe, bit for bit") {
  const struct {
    const char* key;
    ocl::Shape shape;
    float first[4];
  } checks[] = {
      {"feat_extract.main.0.weight", {48, 3, 3, 3}, {0.324005574f, 0.314029604f, 0.106722794f, -0.148607373f}},
      {"fnet.norm1.running_var", {64}, {0.867148221f, 1.00556815f, 1.21466935f, 0.518840432f}},
      {"update_block.encoder.init_hidden_state", {1, 1, 48, 1, 1}, {-0.368768305f, 0.505772531f, -0.763137519f, 0.874252677f}},
      {"update_block.mask.2.bias", {144}, {-2.17718554f, 0.161571398f, -1.16895211f, 1.21029246f}},
  };
  for (const auto& c : checks) {
    CAPTURE(c.key);
    const std::vector<float> v = detweights::values(c.key, c.shape);
    REQUIRE(v.size() == static_cast<size_t>(ocl::shapeCount(c.shape)));
    for (int i = 0; i < 4; ++i) CHECK(v[i] == c.first[i]);  // %.9g round-trips a float32 exactly
  }
  CHECK(detweights::gainFor("update_block.mask.2.bias") == 25.0);
  CHECK(detweights::gainFor("x.classifier.weight") == 300.0);
  CHECK(detweights::gainFor("update_block.mask.0.bias") == 1.0);
  CHECK(detweights::values("a.num_batches_tracked", {}) == std::vector<float>{0.f});
  CHECK(detweights::fnv1a64("") == 0xcbf29ce484222325ull);
  CHECK(detweights::fnv1a64("a") == 0xaf63dc4c8601ec8cull);  // the published FNV-1a 64 test vector
}

TEST_CASE("every tensor of every golden network is bit-identical to detweights.py") {
  // Digests printed by, in ../shared/golden with /usr/bin/python3 and numpy:
  //   for each keys.txt line (num_batches_tracked skipped): a = tensor_for(key, shape).ravel();
  //   s = sum(a.view(uint32).astype(uint64) * (2*arange(a.size) + 1)) mod 2^64;
  //   digest = (digest * 0x100000001b3 mod 2^64) ^ s
  const std::pair<const char*, uint64_t> digests[] = {
      {"raft", 0x395d8bf6b0c86f3cull},       {"raftstereo", 0xf7ef4a0cb5c9da8eull},
      {"searaft", 0x770599f3113ac35eull},    {"bidastabilizer", 0x1e302be4709eec78ull},
      {"bidastereo", 0x5a4819de71b82cfcull}, {"igevstereo", 0xdffabdf5794e1128ull},
  };
  for (const auto& [net, expected] : digests) {
    const std::string path = test::sharedPath(std::string("golden/") + net + "/keys.txt");
    if (path.empty()) return;
    CAPTURE(net);
    Digest d;
    for (const auto& k : readKeys(path))
      if (checkpoint::paramKindOfKey(k.key) != checkpoint::ParamKind::Counter) d.add(detweights::values(k.key, k.shape));
    CHECK(d.value == expected);
  }
}

TEST_CASE("the registry's networks declare the golden key sets and shapes") {
  const auto& registry = net::ModelRegistry::builtin();
  if (registry.networks().empty())
    std::printf("no network is registered yet: golden key sets are checked as each network lands\n");
  for (const auto& n : registry.networks()) {
    const std::string path = test::sharedPath("golden/" + n.name + "/keys.txt");
    if (path.empty()) continue;
    CAPTURE(n.name);
    const net::NetworkParams params = net::declaredParams(n, test::runtime());
    size_t known = 0;
    const auto golden = readKeys(path);
    for (const auto& k : golden)
      if (const ParamSpec* spec = params.find(k.key)) {
        ++known;
        CHECK_MESSAGE(spec->shape == k.shape, k.key << ": declared " << ocl::shapeString(spec->shape) << ", golden "
                                                    << ocl::shapeString(k.shape));
      }
    CHECK(known == golden.size());
    CHECK(params.keys() == golden.size());
  }
}

TEST_CASE("registry mechanism end to end on networks replayed from keys.txt (test data)") {
  net::ModelRegistry registry;
  for (const auto& [name, learnable] : kGolden) {
    const std::string path = test::sharedPath(std::string("golden/") + name + "/keys.txt");
    if (path.empty()) return;
    registry.add(fromKeys(name, readKeys(path)));
  }
  for (const auto& [name, learnable] : kGolden) {
    CAPTURE(name);
    const auto params = net::declaredParams(*registry.find(name), test::runtime());
    CHECK(params.learnable() == learnable);  // docs/release-conventions.md#parameter-counts
    CHECK(params.keys() == readKeys(test::sharedPath(std::string("golden/") + name + "/keys.txt")).size());
  }

  // RAFT's deterministic state dict, as the goldens were computed with (norm3 and
  // downsample.1 holding different values), through a safetensors file.
  const auto raft = net::declaredParams(*registry.find("raft"), test::runtime());
  const checkpoint::StateDict synthesized = detweights::synthesize(raft.specs);
  const std::string file = (std::filesystem::temp_directory_path() / "bidacl_test_raft.safetensors").string();
  checkpoint::writeSafetensors(synthesized, file);
  const checkpoint::StateDict sd = checkpoint::loadStateDict(file);
  std::filesystem::remove(file);
  REQUIRE(sd.size() == raft.keys());

  const auto matches = registry.match(sd, test::runtime());
  CHECK(matches.front().network->name == "raft");
  CHECK(matches.front().score() == 1.0);
  CHECK(matches.front().report.ok());
  CHECK(matches[1].score() < 0.5);

  // Strict loading serves exactly what the deterministic source does: downsample.1's
  // values for each shared norm.
  struct Compare : checkpoint::WeightSource {
    checkpoint::CheckpointWeights file;
    detweights::DeterministicWeights recipe;
    size_t compared = 0, aliased = 0;
    explicit Compare(const checkpoint::StateDict& s) : file(s, true, "raft") {}
    ref::HostTensor fetch(const ParamSpec& spec) override {
      ref::HostTensor a = file.fetch(spec), b = recipe.fetch(spec);
      if (spec.read) {
        CHECK_MESSAGE(a.data == b.data, spec.keys.back());
        ++compared;
        aliased += spec.keys.size() > 1;
      }
      return a;
    }
  } compare(sd);
  registry.find("raft")->declare(test::runtime(), ParamScope(compare));
  CHECK(compare.file.finish().ok());
  CHECK(compare.compared > 100);
  CHECK(compare.aliased == 8);  // cnet.layer{2,3}.0 norm3: weight, bias, running_mean, running_var

  // The stabilizer's checkpoint does not fit RAFT: its keys carry raft.model. and more.
  checkpoint::StateDict wrong = detweights::synthesize(net::declaredParams(*registry.find("bidastabilizer"), test::runtime()).specs);
  wrong.file = "stabilizer.pth";
  checkpoint::CheckpointWeights strict(wrong, true, "raft");
  registry.find("raft")->declare(test::runtime(), ParamScope(strict));
  CHECK_THROWS_WITH_AS(strict.finish(), doctest::Contains("stabilizer.pth: does not fit raft"), checkpoint::CheckpointError);
  CHECK(registry.match(wrong, test::runtime()).front().network->name == "bidastabilizer");
}
