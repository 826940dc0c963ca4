#include "video/pipeline/run_report.h"

namespace bidacl::pipeline {

void RunReport::add(ocl::GraphStats stats, double offsetMs) {
  for (auto& n : stats.nodes) {
    n.startMs += offsetMs;
    n.endMs += offsetMs;
    for (auto& k : n.kernels) {
      k.second.first += offsetMs;
      k.second.second += offsetMs;
    }
  }
  busyMs += stats.busyMs;
  for (const auto& [kind, k] : stats.byKind) {
    byKind[kind].count += k.count;
    byKind[kind].busyMs += k.busyMs;
  }
  nodes.insert(nodes.end(), stats.nodes.begin(), stats.nodes.end());
}

}  // namespace bidacl::pipeline
