#pragma once
#include <memory>
#include <string>

#include "cl/runtime.h"
#include "net/checkpoint/checkpoint_weights.h"
#include "net/checkpoint/state_dict.h"
#include "net/checkpoint/weight_source.h"

namespace bidacl::pipeline {

// Where a network's parameters come from, as the command line chose them.
struct WeightChoice {
  std::string file;            // a checkpoint (.pth zip or .safetensors)
  bool deterministic = false;  // docs/release-conventions.md#deterministic-weights, not a file
  bool strict = true;          // false: load a checkpoint that does not fit exactly, listing the problems
  std::string option = "--weights";  // the option that names the file, for messages
};

// Serves one network's parameters while it is built:
//   NetworkWeights w(rt, choice, "raftstereo");
//   net::RaftStereo net(rt, w.scope());
//   w.finish();
// finish() throws when a strict checkpoint does not fit, naming the file, the network
// the option expects and, when another registered network fits the file, that one
// (a BiDAStereo checkpoint given as stabilizer weights says so).
class NetworkWeights {
 public:
  NetworkWeights(ocl::Runtime& rt, WeightChoice choice, std::string network);
  NetworkWeights(const NetworkWeights&) = delete;
  NetworkWeights& operator=(const NetworkWeights&) = delete;
  checkpoint::ParamScope scope() { return checkpoint::ParamScope(*source_); }
  // Returns the load report (empty for deterministic weights); in non-strict mode the
  // problems are printed to stderr.
  checkpoint::LoadReport finish();

 private:
  ocl::Runtime& rt_;
  WeightChoice choice_;
  std::string network_;
  std::unique_ptr<checkpoint::StateDict> sd_;
  std::unique_ptr<checkpoint::WeightSource> source_;
};

// Builds network `Net` (registered as `name`) from the weights chosen.
template <class Net, class... Options>
std::unique_ptr<Net> loadNetwork(ocl::Runtime& rt, const WeightChoice& choice, const std::string& name,
                                 Options... options) {
  NetworkWeights weights(rt, choice, name);
  auto network = std::make_unique<Net>(rt, weights.scope(), options...);
  weights.finish();
  return network;
}

}  // namespace bidacl::pipeline
