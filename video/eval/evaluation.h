#pragma once
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "video/datasets/dataset.h"
#include "video/eval/methods.h"
#include "video/metrics/aggregate.h"
#include "video/pipeline/network_weights.h"

namespace bidacl::eval {

// The optical flow of the flow-based metrics. Raft: the release's protocol, RAFT for
// OPW/RTC (left frames) and for TCM (depth maps). GroundTruth and Dis: the dataset's
// exact flow or OpenCV DIS for OPW/RTC, with TCM's flows of depth maps from DIS.
enum class MetricFlow { GroundTruth, Dis, Raft };
// "gt" | "dis" | "raft" | "" (the default: gt when every sequence has ground-truth flow,
// else dis). gt on a dataset without ground-truth flow is refused.
MetricFlow parseMetricFlow(const std::string& text, const datasets::Dataset& dataset);
const char* metricFlowKey(MetricFlow f);   // "gt", "dis", "raft"
const char* metricFlowName(MetricFlow f);  // "ground truth", "DIS", "RAFT"

// "k/N" with 0 ≤ k < N: this run takes sequences k, k+N, k+2N, … of the dataset.
struct Shard {
  int index = 0, count = 1;
  static Shard parse(const std::string& text);
  bool takes(int sequence) const { return sequence % count == index; }
};

// What a report is about; shards of one evaluation agree on all but `shard`.
struct EvalSetup {
  std::string dataset;
  int framesLimit = 0;     // first-N-frames limit applied (0: whole sequences)
  int sequences = 0;       // in the whole dataset
  Shard shard;
  MetricFlow flow = MetricFlow::Dis;
  std::vector<std::string> methods;  // labels, in table order
};

// One method on one sequence.
struct EvalRow {
  std::string method;
  int index = 0;  // the sequence's place in the dataset
  metrics::SequenceResult result;
};

struct EvalReport {
  EvalSetup setup;
  std::vector<EvalRow> rows;  // by method (setup order), then sequence index
  // Per method: the frame-weighted mean over its sequences (docs/release-conventions.md#averaging), named by the
  // method, frames = their total. Methods without rows are left out.
  std::vector<metrics::SequenceResult> summary() const;
};

// A column of the table: a method to run, or a directory of saved predictions
// (DIR/<sequence>/ one PFM or 16-bit PNG per frame, natural order; the first frames()
// are scored).
struct Candidate {
  std::string label;
  const Method* method = nullptr;
  std::string predictions;
};
// The label of --predictions DIR: DIR's last component.
Candidate predictionsCandidate(const std::string& dir);

struct EvalOptions {
  std::vector<Candidate> candidates;
  MetricFlow flow = MetricFlow::Dis;
  Shard shard;
  // When set, every candidate's disparities are written to SAVE/<label>/<sequence>/
  // 000000.pfm … (each sequence folder appears when complete).
  std::string savePredictions;
  bool overwritePredictions = false;  // replace a sequence's earlier saved predictions
  MethodContext context;
  // The RAFT checkpoint of MetricFlow::Raft (the release uses raft-things), or the
  // deterministic weights.
  pipeline::WeightChoice metricFlowWeights{"", false, true, "--metric-flow-weights"};
  // Told about each (candidate, sequence) before it runs.
  std::function<void(const std::string& label, const datasets::Sequence& sequence)> starting;
};

// Runs (or reads) every candidate on this shard's sequences and scores it with the
// release's metrics. A dataset without ground truth (SouthKensington) is refused unless
// predictions are being saved, and then yields no rows.
EvalReport evaluate(const datasets::Dataset& dataset, const EvalOptions& options);

// T,1,H,W disparities from DIR/<sequence> (see Candidate); throws naming the folder or
// file when there are fewer than `frames` or a size differs.
ref::HostTensor readPredictions(const std::string& dir, const std::string& sequence, int frames, int height, int width);
void writePredictions(const std::string& dir, const ref::HostTensor& disparities, bool overwrite = false);

}  // namespace bidacl::eval
