#pragma once
#include "cl/runtime.h"
#include "net/raft/raft.h"
#include "video/metrics/flow_source.h"

namespace bidacl::metrics {

// The metrics' optical flow as the release computes it: RAFT (large; the release loads
// raft-things) with 20 iterations, on RGB frames for OPW/RTC and on depth maps
// normalised to 0..255 for TCM. Padding and RAFT's 128-pixel minimum are the network's.
class RaftFlowSource : public FlowSource {
 public:
  static constexpr int kIters = 20;
  RaftFlowSource(ocl::Runtime& rt, const net::Raft& raft) : rt_(rt), raft_(raft) {}
  ref::HostTensor flow(const ref::HostTensor& from, const ref::HostTensor& to) override;

 private:
  ocl::Runtime& rt_;
  const net::Raft& raft_;
};

}  // namespace bidacl::metrics
