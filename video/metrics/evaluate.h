#pragma once
#include "net/reference/host_tensor.h"
#include "video/metrics/flow_source.h"
#include "video/metrics/metric_set.h"

namespace bidacl::metrics {

// One test sequence as the release's evaluator hands it to eval_batch. All maps are at
// the original resolution; the tensors are referenced, not copied.
struct Sequence {
  const ref::HostTensor& left;         // T,3,H,W left RGB frames, 0..255 (OPW/RTC flows)
  const ref::HostTensor& prediction;   // T,1,H,W predicted disparity, pixels (positive)
  const ref::HostTensor& groundTruth;  // T,1,H,W GT disparity, pixels (its sign is dropped)
  const ref::HostTensor& valid;        // T,1,H,W the dataset's valid-disparity mask
  double scaleFB;                      // f·B: depth = f·B / disparity
};

// Every metric of the release's eval_batch (docs/release-conventions.md#metrics), under its names and in its order
// (releaseMetricNames()). imageFlow is asked T−1 times (left frames t → t+1, for OPW/RTC),
// depthFlow 2(T−1) times (TCM: per pair the prediction, then the GT). Needs T ≥ 2.
MetricSet evaluateSequence(const Sequence& sequence, FlowSource& imageFlow, FlowSource& depthFlow);

}  // namespace bidacl::metrics
