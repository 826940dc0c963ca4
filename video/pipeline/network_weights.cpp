#include "video/pipeline/network_weights.h"

#include <cstdio>
#include <stdexcept>

#include "net/checkpoint/error.h"
#include "net/detweights.h"
#include "net/model_registry.h"

namespace bidacl::pipeline {
namespace {

// A fit this close names the network a file belongs to (cmd_inspect's threshold).
constexpr double kPlausible = 0.9;

}  // namespace

NetworkWeights::NetworkWeights(ocl::Runtime& rt, WeightChoice choice, std::string network)
    : rt_(rt), choice_(std::move(choice)), network_(std::move(network)) {
  if (choice_.deterministic) {
    if (!choice_.file.empty())
      throw std::invalid_argument(choice_.option + " " + choice_.file + " and --deterministic-weights exclude each other");
    source_ = std::make_unique<detweights::DeterministicWeights>();
    return;
  }
  if (choice_.file.empty())
    throw std::invalid_argument(network_ + " needs its checkpoint: give " + choice_.option +
                                " FILE (or --deterministic-weights for the test recipe)");
  sd_ = std::make_unique<checkpoint::StateDict>(checkpoint::loadStateDict(choice_.file));
  source_ = std::make_unique<checkpoint::CheckpointWeights>(*sd_, choice_.strict, network_);
}

checkpoint::LoadReport NetworkWeights::finish() {
  if (!sd_) return {};
  auto& weights = static_cast<checkpoint::CheckpointWeights&>(*source_);
  try {
    const auto report = weights.finish();
    if (!report.ok())
      std::fprintf(stderr, "bidacl: %s (%s, --non-strict): loading anyway, missing and mis-shaped tensors are zeros:\n%s\n",
                   choice_.file.c_str(), choice_.option.c_str(), report.describe().c_str());
    return report;
  } catch (const checkpoint::CheckpointError& e) {
    const auto matches = net::ModelRegistry::builtin().match(*sd_, rt_);
    for (const auto& m : matches)
      if (m.network->name != network_ && m.score() >= kPlausible)
        throw checkpoint::CheckpointError(
            choice_.file, "a checkpoint of " + m.network->name + " (" + std::to_string(m.report.matched) + " of " +
                              std::to_string(m.report.declared) + " keys fit), but " + choice_.option + " expects " +
                              network_);
    throw checkpoint::CheckpointError(choice_.file, "does not fit " + network_ + " (" + choice_.option +
                                                        "); --non-strict loads it anyway. " + e.what());
  }
}

}  // namespace bidacl::pipeline
