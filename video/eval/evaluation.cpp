#include "video/eval/evaluation.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>

#include "video/io/disparity_file.h"
#include "video/io/frame_list.h"
#include "video/io/image.h"
#include "video/io/output_dir.h"
#include "video/io/pfm.h"
#include "video/metrics/dis_flow_source.h"
#include "video/metrics/evaluate.h"
#include "video/metrics/raft_flow_source.h"
#include "video/pipeline/network_weights.h"

namespace bidacl::eval {
namespace fs = std::filesystem;

namespace {

// The dataset's exact flow t → t+1, read when the metrics ask for pair t (they ask in order).
class GroundTruthFlowSource : public metrics::FlowSource {
 public:
  explicit GroundTruthFlowSource(const datasets::Sequence& s) : sequence_(s) {}
  ref::HostTensor flow(const ref::HostTensor&, const ref::HostTensor&) override {
    ref::HostTensor f = sequence_.groundTruthFlow(next_++);
    f.shape.insert(f.shape.begin(), 1);
    return f;
  }

 private:
  const datasets::Sequence& sequence_;
  int next_ = 0;
};

// Frame t of every (1 or 3, H, W) map into the T,C,H,W tensor `all`.
void place(ref::HostTensor& all, int t, const ref::HostTensor& frame) {
  const size_t size = frame.data.size();
  std::copy(frame.data.begin(), frame.data.end(), all.data.begin() + static_cast<std::ptrdiff_t>(size * t));
}

struct Truth {
  ref::HostTensor left, disparity, valid;
};

Truth loadTruth(const datasets::Sequence& seq, input::StereoSource& source) {
  const int t = seq.frames(), h = source.height(), w = source.width();
  Truth truth{ref::HostTensor({t, 3, h, w}), ref::HostTensor({t, 1, h, w}), ref::HostTensor({t, 1, h, w})};
  for (int i = 0; i < t; ++i) {
    place(truth.left, i, source.read(i).first);
    const datasets::DisparityTruth d = seq.groundTruth(i);
    place(truth.disparity, i, d.disparity);
    place(truth.valid, i, d.valid);
  }
  return truth;
}

}  // namespace

MetricFlow parseMetricFlow(const std::string& text, const datasets::Dataset& dataset) {
  if (text.empty()) return dataset.hasGroundTruthFlow() ? MetricFlow::GroundTruth : MetricFlow::Dis;
  if (text == "dis") return MetricFlow::Dis;
  if (text == "gt") {
    if (!dataset.hasGroundTruthFlow())
      throw std::invalid_argument("--metric-flow gt: the " + dataset.name() + " dataset has no ground-truth flow (use dis)");
    return MetricFlow::GroundTruth;
  }
  if (text == "raft") return MetricFlow::Raft;
  throw std::invalid_argument("--metric-flow must be gt, dis or raft, got '" + text + "'");
}

const char* metricFlowKey(MetricFlow f) {
  return f == MetricFlow::GroundTruth ? "gt" : f == MetricFlow::Raft ? "raft" : "dis";
}
const char* metricFlowName(MetricFlow f) {
  return f == MetricFlow::GroundTruth ? "ground truth" : f == MetricFlow::Raft ? "RAFT" : "DIS";
}

Shard Shard::parse(const std::string& text) {
  Shard s;
  char slash = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &s.index, &slash, &s.count, &extra) != 3 || slash != '/' || s.count < 1 ||
      s.index < 0 || s.index >= s.count)
    throw std::invalid_argument("--shard expects k/N with 0 <= k < N (e.g. 0/4), got '" + text + "'");
  return s;
}

std::vector<metrics::SequenceResult> EvalReport::summary() const {
  std::vector<metrics::SequenceResult> out;
  for (const auto& method : setup.methods) {
    std::vector<metrics::SequenceResult> results;
    for (const auto& r : rows)
      if (r.method == method) results.push_back(r.result);
    if (results.empty()) continue;
    int64_t frames = 0;
    for (const auto& r : results) frames += r.frames;
    out.push_back({method, metrics::aggregate(results), frames});
  }
  return out;
}

Candidate predictionsCandidate(const std::string& dir) {
  fs::path p(dir);
  if (!p.has_filename()) p = p.parent_path();
  if (!fs::is_directory(p)) throw std::runtime_error(dir + ": no such predictions directory");
  return {p.filename().string(), nullptr, p.string()};
}

ref::HostTensor readPredictions(const std::string& dir, const std::string& sequence, int frames, int height, int width) {
  const std::string folder = (fs::path(dir) / sequence).string();
  const auto files = io::listFrames(folder, {".pfm", ".png"});
  if (static_cast<int>(files.size()) < frames)
    throw std::runtime_error(folder + ": holds " + std::to_string(files.size()) + " predictions, the sequence has " +
                             std::to_string(frames) + " frames");
  ref::HostTensor all({frames, 1, height, width});
  for (int t = 0; t < frames; ++t) {
    const ref::HostTensor d = io::readDisparityMap(files[static_cast<size_t>(t)], t);
    if (d.shape != ocl::Shape{1, height, width})
      throw std::runtime_error(files[static_cast<size_t>(t)] + ": a prediction of " + ocl::shapeString(d.shape) +
                               ", the sequence's frames are 1x" + std::to_string(height) + "x" + std::to_string(width));
    place(all, t, d);
  }
  return all;
}

void writePredictions(const std::string& dir, const ref::HostTensor& disparities, bool overwrite) {
  io::OutputDir out(dir, overwrite);
  const int t = static_cast<int>(disparities.shape[0]), h = static_cast<int>(disparities.shape[2]),
            w = static_cast<int>(disparities.shape[3]);
  const size_t plane = static_cast<size_t>(h) * w;
  for (int i = 0; i < t; ++i) {
    char name[16];
    std::snprintf(name, sizeof name, "%06d.pfm", i);
    const auto first = disparities.data.begin() + static_cast<std::ptrdiff_t>(plane * i);
    io::writePfm(out.path(name), ref::HostTensor({1, h, w}, std::vector<float>(first, first + static_cast<std::ptrdiff_t>(plane))));
  }
  out.commit();
}

namespace {

// Every sequence of the shard against what the temporal metrics need, before any
// weights load or any method runs: a long evaluation must not fail on its last sequence.
void checkSequences(const datasets::Dataset& dataset, const EvalOptions& options) {
  constexpr int kDisMinimum = 12;  // OpenCV's DIS needs this much for its coarsest level
  for (int i = 0; i < dataset.size(); ++i) {
    if (!options.shard.takes(i)) continue;
    const datasets::Sequence& seq = dataset.sequence(i);
    if (seq.frames() < 2)
      throw std::runtime_error(seq.name() + ": " + std::to_string(seq.frames()) +
                               " frame(s); the temporal metrics need at least 2");
    if (options.flow == MetricFlow::Raft) continue;
    const auto source = seq.stereo();
    const int h = source->height(), w = source->width();
    if (std::min(h, w) < kDisMinimum)
      throw std::invalid_argument(dataset.name() + " sequence " + seq.name() + " has " + std::to_string(w) + "x" +
                                  std::to_string(h) + " frames, smaller than the " + std::to_string(kDisMinimum) + "x" +
                                  std::to_string(kDisMinimum) + " the metrics' DIS flow needs (TCM, and OPW/RTC with "
                                  "--metric-flow dis): use --metric-flow raft");
  }
}

}  // namespace

EvalReport evaluate(const datasets::Dataset& dataset, const EvalOptions& options) {
  if (options.candidates.empty()) throw std::invalid_argument("nothing to evaluate: give --method or --predictions");
  const bool scored = dataset.hasGroundTruth();
  if (!scored && options.savePredictions.empty())
    throw std::invalid_argument("the " + dataset.name() +
                                " dataset has no ground truth (qualitative results only): give --save-predictions DIR "
                                "to write the methods' disparities");
  EvalReport report;
  report.setup = {dataset.name(), dataset.framesLimit(), dataset.size(), options.shard, options.flow, {}};
  for (const auto& c : options.candidates) {
    for (const auto& m : report.setup.methods)
      if (m == c.label) throw std::invalid_argument("'" + c.label + "' is given twice");
    report.setup.methods.push_back(c.label);
  }
  if (scored) checkSequences(dataset, options);
  std::vector<std::vector<EvalRow>> byCandidate(options.candidates.size());
  std::unique_ptr<net::Raft> raft;
  std::optional<metrics::RaftFlowSource> byRaft;
  if (scored && options.flow == MetricFlow::Raft) {
    raft = pipeline::loadNetwork<net::Raft>(options.context.runtime(), options.metricFlowWeights, "raft");
    byRaft.emplace(options.context.runtime(), *raft);
  }
  for (int i = 0; i < dataset.size(); ++i) {
    if (!options.shard.takes(i)) continue;
    const datasets::Sequence& seq = dataset.sequence(i);
    auto source = seq.stereo();
    const int h = source->height(), w = source->width();
    const Truth truth = scored ? loadTruth(seq, *source) : Truth{};
    for (size_t c = 0; c < options.candidates.size(); ++c) {
      const Candidate& candidate = options.candidates[c];
      if (options.starting) options.starting(candidate.label, seq);
      ref::HostTensor prediction;
      if (candidate.method) {
        auto input = seq.stereo();
        prediction = candidate.method->run(options.context, *input);
      } else {
        prediction = readPredictions(candidate.predictions, seq.name(), seq.frames(), h, w);
      }
      if (!options.savePredictions.empty())
        writePredictions((fs::path(options.savePredictions) / candidate.label / seq.name()).string(), prediction,
                         options.overwritePredictions);
      if (!scored) continue;
      metrics::DisFlowSource dis, disDepth;
      GroundTruthFlowSource exact(seq);
      metrics::FlowSource& imageFlow = byRaft ? static_cast<metrics::FlowSource&>(*byRaft)
                                       : options.flow == MetricFlow::GroundTruth ? static_cast<metrics::FlowSource&>(exact)
                                                                                 : dis;
      metrics::FlowSource& depthFlow = byRaft ? static_cast<metrics::FlowSource&>(*byRaft) : disDepth;
      const metrics::Sequence s{truth.left, prediction, truth.disparity, truth.valid, seq.focalBaseline()};
      byCandidate[c].push_back({candidate.label, i, {seq.name(), metrics::evaluateSequence(s, imageFlow, depthFlow), seq.frames()}});
    }
  }
  for (auto& rows : byCandidate) report.rows.insert(report.rows.end(), rows.begin(), rows.end());
  return report;
}

}  // namespace bidacl::eval
