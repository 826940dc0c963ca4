#include "video/metrics/raft_flow_source.h"

namespace bidacl::metrics {

ref::HostTensor RaftFlowSource::flow(const ref::HostTensor& from, const ref::HostTensor& to) {
  ocl::Queue& q = rt_.queue(0);
  ocl::Tensor a(rt_, from.shape), b(rt_, to.shape);
  a.upload(q, from.data);
  b.upload(q, to.data);
  const ocl::Tensor f = raft_.forward(q, a, b, kIters);
  return {f.shape(), f.download(q)};
}

}  // namespace bidacl::metrics
