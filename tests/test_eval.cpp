// bidacl eval's library: methods side by side on a tiny synthetic dataset, the numbers
// against a direct evaluateSequence, shards merged back into the unsharded report, and
// saved predictions scored to the same numbers as the run that wrote them.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <mutex>

#include "net/detweights.h"
#include "tests/support.h"
#include "video/datasets/synthetic.h"
#include "video/eval/evaluation.h"
#include "video/eval/report.h"
#include "video/metrics/dis_flow_source.h"
#include "video/metrics/evaluate.h"
#include "video/metrics/raft_flow_source.h"
#include "video/metrics/report.h"
#include "video/pipeline/classic_pipeline.h"
#include "video/pipeline/network_methods.h"

using namespace bidacl;
namespace fs = std::filesystem;

namespace {

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// Three sequences of five 48×96 frames, written once per process.
const std::string& syntheticRoot() {
  static const test::RenderedDataset data(48, 96, 5, 3, 11);
  static const std::string root = data.root.string();
  return root;
}

std::unique_ptr<datasets::Dataset> synthetic() { return datasets::openDataset("synthetic", syntheticRoot(), {}); }

eval::EvalOptions methods(const std::vector<std::string>& names) {
  eval::EvalOptions o;
  for (const auto& n : names) o.candidates.push_back({n, &eval::findMethod(n), ""});
  o.flow = eval::MetricFlow::GroundTruth;
  o.context.runtime = [] () -> ocl::Runtime& { return test::runtime(); };
  return o;
}

// The unsharded two-method report, computed once.
const eval::EvalReport& fullReport() {
  static const eval::EvalReport report = eval::evaluate(*synthetic(), methods({"sgbm", "sgbm+filter"}));
  return report;
}

std::unique_ptr<input::StereoSource> sequenceSource(int index) {
  const std::string dir = syntheticRoot() + "/seq000" + std::to_string(index);
  return input::openDirectories(dir + "/left", dir + "/right");
}

pipeline::FrameSink gatherInto(ref::HostTensor& prediction, std::mutex& mutex) {
  return [&](int f, const ref::HostTensor&, const ref::HostTensor& d) {
    std::lock_guard<std::mutex> lock(mutex);
    std::copy(d.data.begin(), d.data.end(), prediction.data.begin() + static_cast<std::ptrdiff_t>(f) * d.count());
  };
}

// An eval row holds exactly what the metrics give for sequence `index` and a prediction,
// with the given flows (default: the ground-truth flow for OPW/RTC, DIS for TCM).
void checkRow(const metrics::SequenceResult& row, int index, const ref::HostTensor& prediction,
              metrics::FlowSource* imageFlow = nullptr, metrics::FlowSource* depthFlow = nullptr) {
  const datasets::SyntheticSequence seq(syntheticRoot() + "/seq000" + std::to_string(index));
  const auto left = seq.readAll(datasets::SyntheticSequence::Stream::Left);
  const auto gt = seq.readAll(datasets::SyntheticSequence::Stream::Disparity);
  const auto valid = seq.validDisparity();
  metrics::ReplayFlowSource exact(seq.readAll(datasets::SyntheticSequence::Stream::FlowForward));
  metrics::DisFlowSource dis;
  const metrics::MetricSet direct =
      metrics::evaluateSequence({left, prediction, gt, valid, seq.camera().focalBaseline()},
                                imageFlow ? *imageFlow : exact, depthFlow ? *depthFlow : dis);
  CHECK(row.name == "seq000" + std::to_string(index));
  for (const auto& [name, value] : direct.entries()) CHECK_MESSAGE(row.metrics.at(name) == value, name);
}

eval::EvalReport roundTrip(const eval::EvalReport& r, const std::string& name) {
  return eval::parseReport(eval::formatJson(r), name);
}

}  // namespace

TEST_CASE("sgbm and sgbm+filter side by side on a synthetic dataset, each number as evaluateSequence gives it") {
  const auto& report = fullReport();
  CHECK(report.setup.dataset == "synthetic");
  CHECK(report.setup.sequences == 3);
  CHECK(report.setup.methods == std::vector<std::string>{"sgbm", "sgbm+filter"});
  REQUIRE(report.rows.size() == 6);
  for (size_t i = 0; i < 6; ++i) {
    CHECK(report.rows[i].method == (i < 3 ? "sgbm" : "sgbm+filter"));
    CHECK(report.rows[i].index == static_cast<int>(i % 3));
    CHECK(report.rows[i].result.frames == 5);
  }

  // Sequence 1 with sgbm, straight from the pipeline and the metrics.
  ref::HostTensor prediction({5, 1, 48, 96});
  std::mutex mutex;
  pipeline::ClassicOptions classic;
  classic.filter = false;
  pipeline::runClassic(test::runtime(), *sequenceSource(1), classic, gatherInto(prediction, mutex));
  checkRow(report.rows[1].result, 1, prediction);

  // The table: one row per method, the frame-weighted mean of its sequences.
  const auto summary = report.summary();
  REQUIRE(summary.size() == 2);
  CHECK(summary[0].name == "sgbm");
  CHECK(summary[1].frames == 15);
  for (const auto& key : {"disp_epe_mean", "disp_TCC", "disp_OPW_30"}) {
    double mean = 0;
    for (int i = 3; i < 6; ++i) mean += report.rows[static_cast<size_t>(i)].result.metrics.at(key) / 3;
    CHECK(summary[1].metrics.at(key) == doctest::Approx(mean).epsilon(1e-14));
  }
  // The filter fills SGBM's holes: no zero disparities whose depth explodes OPW.
  CHECK(summary[1].metrics.at("disp_OPW_100") < 10);
  CHECK(summary[0].metrics.at("disp_OPW_100") > 1e6);
  for (const auto& s : summary) CHECK(s.metrics.at("disp_epe_mean") < 2);

  const std::string table = eval::formatTable(report, true);
  CHECK(contains(table, "dataset synthetic: 3 of 3 sequences, 15 frames, whole sequences"));
  CHECK(contains(table, "flow for OPW/RTC: ground truth; for TCM: DIS"));
  CHECK(contains(table, "method       frames"));
  CHECK(contains(table, "\nsgbm   "));
  CHECK(contains(table, "\nsgbm+filter   "));
  CHECK(contains(table, "OPW_100"));
  CHECK(contains(table, "\nsgbm+filter:\nsequence"));
  CHECK(contains(table, metrics::formatText(summary, metrics::paperColumns(), "method")));
  const std::string csv = eval::formatCsv(report);
  CHECK(contains(csv, "method,sequence,frames,disp_epe_mean,"));
  CHECK(contains(csv, "sgbm+filter,(mean),15," + metrics::exactNumber(summary[1].metrics.at("disp_epe_mean")) + ","));
}

TEST_CASE("shards merged equal the unsharded run exactly") {
  const auto& full = fullReport();
  auto shardOptions = [](int k, int n) {
    eval::EvalOptions o = methods({"sgbm", "sgbm+filter"});
    o.shard = {k, n};
    return o;
  };
  const auto ds = synthetic();
  const eval::EvalReport a = eval::evaluate(*ds, shardOptions(0, 2)), b = eval::evaluate(*ds, shardOptions(1, 2));
  CHECK(a.rows.size() == 4);  // sequences 0 and 2
  CHECK(b.rows.size() == 2);
  CHECK(contains(eval::formatTable(b, false), "1 of 3 sequences (shard 1/2)"));
  const auto merged = eval::mergeReports({roundTrip(b, "b.json"), roundTrip(a, "a.json")}, {"b.json", "a.json"});
  CHECK(eval::formatJson(merged) == eval::formatJson(full));
  CHECK(eval::formatTable(merged, true) == eval::formatTable(full, true));
  CHECK(eval::formatCsv(merged) == eval::formatCsv(full));

  // More shards than sequences: the empty shard merges too.
  std::vector<eval::EvalReport> four;
  for (int k = 0; k < 4; ++k) four.push_back(roundTrip(eval::evaluate(*ds, shardOptions(k, 4)), "s" + std::to_string(k)));
  CHECK(four[3].rows.empty());
  CHECK(contains(eval::formatTable(four[3], false), "(no results in this shard)"));
  CHECK(eval::formatJson(eval::mergeReports(four, {"s0", "s1", "s2", "s3"})) == eval::formatJson(full));

  // Shards that do not belong together.
  CHECK(contains(test::errorOf([&] { eval::mergeReports({roundTrip(a, "a.json")}, {"a.json"}); }), "shard(s) 1/2 missing"));
  CHECK(contains(test::errorOf([&] { eval::mergeReports({roundTrip(a, "a.json"), roundTrip(a, "c.json")}, {"a.json", "c.json"}); }),
                 "c.json and a.json are both shard 0/2"));
  eval::EvalReport other = roundTrip(b, "b.json");
  other.setup.flow = eval::MetricFlow::Dis;
  const std::string e = test::errorOf([&] { eval::mergeReports({roundTrip(a, "a.json"), other}, {"a.json", "b.json"}); });
  CHECK(contains(e, "b.json"));
  CHECK(contains(e, "is not a shard of the same evaluation as a.json"));
  eval::EvalReport partial = roundTrip(b, "b.json");
  partial.rows.pop_back();
  CHECK(contains(test::errorOf([&] { eval::mergeReports({roundTrip(a, "a.json"), partial}, {"a.json", "b.json"}); }),
                 "sgbm+filter has results for 2 of 3 sequences"));
}

TEST_CASE("saved predictions score to the numbers of the run that wrote them") {
  test::TempDir dir;
  const auto ds = synthetic();
  eval::EvalOptions write = methods({"sgbm", "sgbm+filter"});
  write.savePredictions = dir / "predictions";
  const eval::EvalReport direct = eval::evaluate(*ds, write);
  CHECK(eval::formatJson(direct) == eval::formatJson(fullReport()));
  CHECK(fs::exists(dir / "predictions/sgbm+filter/seq0002/000004.pfm"));

  eval::EvalOptions score;
  score.flow = eval::MetricFlow::GroundTruth;
  score.candidates = {eval::predictionsCandidate(dir / "predictions/sgbm"),
                      eval::predictionsCandidate(dir / "predictions/sgbm+filter/")};
  CHECK(score.candidates[1].label == "sgbm+filter");
  const eval::EvalReport scored = eval::evaluate(*ds, score);  // no device needed
  CHECK(eval::formatJson(scored) == eval::formatJson(direct));

  // Errors name the folder or file.
  fs::remove(dir / "predictions/sgbm/seq0001/000003.pfm");
  std::string e = test::errorOf([&] { eval::evaluate(*ds, score); });
  CHECK(contains(e, dir / "predictions/sgbm/seq0001"));
  CHECK(contains(e, "holds 4 predictions, the sequence has 5 frames"));
  CHECK(contains(test::errorOf([&] { eval::predictionsCandidate(dir / "nothing"); }), "no such predictions directory"));
}

TEST_CASE("the metric flow, shards and what cannot be evaluated") {
  const auto ds = synthetic();
  CHECK(eval::parseMetricFlow("", *ds) == eval::MetricFlow::GroundTruth);
  CHECK(eval::parseMetricFlow("dis", *ds) == eval::MetricFlow::Dis);
  CHECK(eval::parseMetricFlow("raft", *ds) == eval::MetricFlow::Raft);
  CHECK(contains(test::errorOf([&] { eval::parseMetricFlow("farneback", *ds); }), "gt, dis or raft"));
  const auto dr = datasets::openDataset("dynamic_replica", test::fixturePath("datasets/dynamic_replica"), {});
  CHECK(eval::parseMetricFlow("", *dr) == eval::MetricFlow::Dis);  // one sequence has no flow
  CHECK(contains(test::errorOf([&] { eval::parseMetricFlow("gt", *dr); }), "has no ground-truth flow"));

  CHECK(eval::Shard::parse("2/5").index == 2);
  CHECK(eval::Shard::parse("2/5").count == 5);
  for (const auto* bad : {"5/5", "-1/3", "1/0", "1-3", "1/3x"})
    CHECK_MESSAGE(contains(test::errorOf([&] { eval::Shard::parse(bad); }), "k/N"), bad);

  const auto sk = datasets::openDataset("southkensington", test::fixturePath("datasets/southkensington"), {});
  CHECK(contains(test::errorOf([&] { eval::evaluate(*sk, methods({"sgbm"})); }), "give --save-predictions"));
  CHECK(contains(test::errorOf([&] { eval::evaluate(*ds, {}); }), "give --method or --predictions"));
  CHECK(contains(test::errorOf([&] { eval::evaluate(*ds, methods({"sgbm", "sgbm"})); }), "'sgbm' is given twice"));
  CHECK(contains(test::errorOf([] { eval::findMethod("psmnet"); }), "available: sgbm, sgbm+fill, sgbm+filter, raftstereo,"));
  eval::EvalOptions weighted = methods({"sgbm"});
  weighted.context.network.weights.file = "model.pth";
  CHECK(contains(test::errorOf([&] { eval::evaluate(*ds, weighted); }), "takes no --weights"));

  const std::string e = test::errorOf([] { eval::parseReport("{\"bidacl_eval\": 1, \"dataset\": 3}", "r.json"); });
  CHECK(e == "r.json: \"dataset\" is not a string");
  CHECK(contains(test::errorOf([] { eval::parseReport("[1, 2", "r.json"); }), "r.json: JSON:"));
  CHECK(test::errorOf([] { eval::parseReport("{}", "r.json"); }) == "r.json: not a bidacl eval report");
}

TEST_CASE("reports: a field given twice and integers outside their field's range are refused") {
  auto error = [](const std::string& text) { return test::errorOf([&] { eval::parseReport(text, "r.json"); }); };
  CHECK(error(R"({"bidacl_eval": 1, "bidacl_eval": 1})") == "r.json: JSON: member \"bidacl_eval\" given twice in one object");
  CHECK(error(R"({"bidacl_eval": 1, "results": [{"metrics": {"EPE": 1, "EPE": 2}}]})") ==
        "r.json: JSON: member \"EPE\" given twice in one object");
  // Names repeat freely across objects.
  CHECK(error(R"({"bidacl_eval": 1, "x": {"a": 1, "b": {"a": 2}, "c": [{"a": 3}, {"a": 4}]}, "dataset": 3})") ==
        "r.json: \"dataset\" is not a string");
  for (const char* version : {"18446744073709551617", "1.0", "-1", "true"})
    CHECK_MESSAGE(error(std::string(R"({"bidacl_eval": )") + version + "}") ==
                      "r.json: \"bidacl_eval\" is not an integer in 0..2147483647", version);
  const std::string head = R"({"bidacl_eval": 1, "dataset": "d", "frames_limit": )";
  CHECK(error(head + "2147483648}") == "r.json: \"frames_limit\" is not an integer in 0..2147483647");
  for (const char* shard : {"[2, 2]", "[0, 0]", "[-1, 2]", "[0, 4294967297]", "[0.0, 2]", "[0]"})
    CHECK_MESSAGE(error(head + R"(0, "sequences": 3, "shard": )" + shard + "}") ==
                      "r.json: \"shard\" must be [k, N] with 0 <= k < N", shard);
}

TEST_CASE("a network method of bidacl run, with its options, scores what the pipeline predicts") {
  eval::EvalOptions o = methods({"raftstereo"});
  o.context.network.weights.deterministic = true;
  o.context.network.iters = 2;
  const eval::EvalReport report = eval::evaluate(*synthetic(), o);
  REQUIRE(report.rows.size() == 3);

  pipeline::NetworkSettings settings = o.context.network;
  auto& rt = test::runtime();
  const auto built = pipeline::findNetworkMethod("raftstereo")->build(rt, settings);
  const auto source = sequenceSource(2);
  ref::HostTensor prediction({5, 1, 48, 96});
  std::mutex mutex;
  pipeline::NetworkRunOptions run;
  run.frames = gatherInto(prediction, mutex);
  pipeline::runNetwork(rt, 48, 96, built->loader(*source), built->stages(5, 48, 96, 4), run);
  checkRow(report.rows[2].result, 2, prediction);
}

TEST_CASE("--metric-flow raft: RAFT (20 iterations) aligns frames for OPW/RTC and depth maps for TCM, as the release") {
  eval::EvalOptions o = methods({"sgbm"});
  o.flow = eval::MetricFlow::Raft;
  o.metricFlowWeights.deterministic = true;
  o.shard = eval::Shard::parse("1/3");
  const eval::EvalReport report = eval::evaluate(*synthetic(), o);
  REQUIRE(report.rows.size() == 1);
  CHECK(contains(eval::formatTable(report, false), "flow for OPW/RTC: RAFT; for TCM: RAFT (as the paper)"));
  CHECK(roundTrip(report, "r.json").setup.flow == eval::MetricFlow::Raft);

  detweights::DeterministicWeights weights;
  const net::Raft raft(test::runtime(), checkpoint::ParamScope(weights));
  metrics::RaftFlowSource flows(test::runtime(), raft);
  ref::HostTensor prediction({5, 1, 48, 96});
  std::mutex mutex;
  pipeline::ClassicOptions classic;
  classic.filter = false;
  pipeline::runClassic(test::runtime(), *sequenceSource(1), classic, gatherInto(prediction, mutex));
  checkRow(report.rows[0].result, 1, prediction, &flows, &flows);
}
