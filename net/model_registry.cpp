#include "net/model_registry.h"

#include <algorithm>
#include <stdexcept>
#include <unordered_set>

#include "net/bidastabilizer/bida_stabilizer.h"
#include "net/bidastereo/bida_stereo.h"
#include "net/igev/igev_stereo.h"
#include "net/raft/raft.h"
#include "net/raftstereo/raft_stereo.h"
#include "net/searaft/sea_raft.h"

namespace bidacl::net {

ref::HostTensor ParamRecorder::fetch(const ParamSpec& spec) {
  specs_.push_back(spec);
  return spec.read ? ref::HostTensor(spec.shape) : ref::HostTensor();
}

size_t NetworkParams::keys() const {
  std::unordered_set<std::string> all;
  for (const auto& s : specs) all.insert(s.keys.begin(), s.keys.end());
  return all.size();
}

int64_t NetworkParams::learnable() const {
  int64_t n = 0;
  std::unordered_set<std::string> counted;
  for (const auto& s : specs)
    if (s.kind == checkpoint::ParamKind::Learnable && s.read && counted.insert(s.keys.front()).second)
      n += ocl::shapeCount(s.shape);
  return n;
}

const ParamSpec* NetworkParams::find(const std::string& key) const {
  for (const auto& s : specs)
    if (std::find(s.keys.begin(), s.keys.end(), key) != s.keys.end()) return &s;
  return nullptr;
}

NetworkParams declaredParams(const NetworkDescription& net, ocl::Runtime& rt) {
  ParamRecorder recorder;
  net.declare(rt, ParamScope(recorder));
  return {recorder.specs()};
}

double NetworkMatch::score() const {
  const double denominator = static_cast<double>(report.declared + report.unexpected.size());
  return denominator > 0 ? static_cast<double>(report.matched) / denominator : 0.0;
}

const ModelRegistry& ModelRegistry::builtin() {
  static const ModelRegistry registry = [] {
    ModelRegistry r;
    // Each network of net/ adds itself here as it lands: r.add({name, summary, declare}).
    r.add({"raft", "RAFT (large) optical flow, BiDAStereo's flow network",
           [](ocl::Runtime& rt, const ParamScope& s) { Raft(rt, s); }});
    r.add({"raftstereo", "RAFT-Stereo (release configuration), the per-frame stereo method",
           [](ocl::Runtime& rt, const ParamScope& s) { RaftStereo(rt, s); }});
    r.add({"searaft", "SEA-RAFT-S optical flow (eval-mode batch norm)",
           [](ocl::Runtime& rt, const ParamScope& s) { SeaRaft(rt, s); }});
    r.add({"bidastabilizer", "BiDAStabilizer: temporal stabilisation of per-frame disparities (SEA-RAFT-S flows)",
           [](ocl::Runtime& rt, const ParamScope& s) { BiDAStabilizer(rt, s); }});
    r.add({"bidastereo", "BiDAStereo (TFCL, 3-D update block, its RAFT under raft.model), the video stereo method",
           [](ocl::Runtime& rt, const ParamScope& s) { BiDAStereo(rt, s); }});
    r.add({"igevstereo", "IGEV-Stereo (release configuration): positive disparity",
           [](ocl::Runtime& rt, const ParamScope& s) { IgevStereo(rt, s); }});
    return r;
  }();
  return registry;
}

void ModelRegistry::add(NetworkDescription net) {
  if (find(net.name)) throw std::invalid_argument("network '" + net.name + "' is registered twice");
  networks_.push_back(std::move(net));
}

const NetworkDescription* ModelRegistry::find(const std::string& name) const {
  for (const auto& n : networks_)
    if (n.name == name) return &n;
  return nullptr;
}

std::vector<NetworkMatch> ModelRegistry::match(const checkpoint::StateDict& sd, ocl::Runtime& rt) const {
  std::vector<NetworkMatch> all;
  for (const auto& n : networks_) all.push_back({&n, checkpoint::compareKeys(declaredParams(n, rt).specs, sd, n.name)});
  std::stable_sort(all.begin(), all.end(), [](const NetworkMatch& a, const NetworkMatch& b) { return a.score() > b.score(); });
  return all;
}

}  // namespace bidacl::net
