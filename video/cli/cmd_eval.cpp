#include <cstdio>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>

#include "cl/runtime.h"
#include "video/cli/args.h"
#include "video/cli/commands.h"
#include "video/cli/network_options.h"
#include "video/cli/progress.h"
#include "video/datasets/dataset.h"
#include "video/eval/evaluation.h"
#include "video/eval/report.h"
#include "video/io/atomic_file.h"
#include "video/io/output_guard.h"

namespace bidacl::cli {
namespace {

std::string methodList() {
  std::string s;
  for (const auto& m : eval::methods()) s += (s.empty() ? "" : ", ") + std::string(m.name);
  return s;
}

std::string datasetList() {
  std::string s;
  for (const auto& n : datasets::datasetNames()) s += (s.empty() ? "" : ", ") + n;
  return s;
}

std::vector<Option> options() {
  std::vector<Option> o = {
      {"dataset", true, "", "the dataset: " + datasetList(), nonEmpty()},
      {"root", true, "", "its folder (layouts: README.md, Evaluation)", nonEmpty()},
      {"method", true, "", "a method to run and score (repeat for a side-by-side table): " + methodList(), nonEmpty(), {}, {}, true},
      {"predictions", true, "", "score saved disparities instead: DIR/<sequence>/ one PFM or 16-bit PNG per frame (repeatable)", nonEmpty(), {}, {}, true},
      {"metric-flow", true, "", "flow of the metrics: raft (the paper's, for OPW/RTC and TCM; needs --metric-flow-weights), gt or dis (OPW/RTC; TCM then uses DIS) (default: gt where the dataset has ground-truth flow, else dis)", nonEmpty()},
      {"metric-flow-weights", true, "", "RAFT checkpoint of --metric-flow raft (the release uses raft-things.pth)", nonEmpty()},
      {"frames-limit", true, "", "score the first N frames of each sequence (default: the paper's, 0 = all)", integer(0, 1e9)},
      {"shard", true, "0/1", "take sequences k, k+N, k+2N, … only (cluster job arrays; combine with --merge)"},
      {"merge", false, "", "combine the JSON reports named after the options (shards) into one table"},
      {"json", true, "", "write the full report (every sequence, exact values) as JSON", nonEmpty()},
      {"csv", true, "", "write every sequence's metrics as CSV", nonEmpty()},
      {"per-sequence", false, "", "also print each method's per-sequence table"},
      {"save-predictions", true, "", "write each method's disparities to DIR/<method>/<sequence>/000000.pfm …", nonEmpty()},
      {"pass", true, "clean", "Sintel: clean or final", nonEmpty()},
      {"split", true, "test", "Dynamic Replica, Infinigen SV: split folder; KITTI: test, val, train or all", nonEmpty()},
      {"exclude-outofframe", false, "", "Sintel: also drop out-of-frame pixels (the release keeps them)"},
      {"device", true, "", "OpenCL device: 'P:D' or part of its name", nonEmpty()},
      {"quiet", false, "", "no progress on stderr"},
      {"overwrite", false, "", "replace existing saved predictions of the same method and sequence"},
  };
  for (Option& n : networkOptions()) o.push_back(std::move(n));
  return o;
}

void writeText(const std::string& path, const std::string& text) {
  io::AtomicFile f(path);
  f.stream() << text;
  f.commit();
}

// Before any work: the report files and the predictions directory can be written and
// are none of the inputs (the dataset, saved predictions, shard reports, checkpoints).
void checkOutputs(const Args& args) {
  std::vector<std::string> inputs = args.positional();
  for (const char* in : {"root", "weights", "stabilizer-weights", "metric-flow-weights"})
    if (args.has(in)) inputs.push_back(args.get(in));
  for (const auto& p : args.getAll("predictions")) inputs.push_back(p);
  for (const char* file : {"json", "csv"})
    if (args.has(file)) io::checkOutputFile(std::string("--") + file, args.get(file), inputs);
  if (args.has("save-predictions"))
    io::checkOutputDir("--save-predictions", args.get("save-predictions"), inputs, args.flag("overwrite"));
}

void output(const Args& args, const eval::EvalReport& report) {
  std::fputs(eval::formatTable(report, args.flag("per-sequence")).c_str(), stdout);
  if (args.has("json")) writeText(args.get("json"), eval::formatJson(report));
  if (args.has("csv")) writeText(args.get("csv"), eval::formatCsv(report));
}

int merge(const Args& args) {
  if (args.positional().empty()) throw std::invalid_argument("--merge needs the shards' JSON reports: --merge A.json B.json …");
  for (const char* o : {"dataset", "root", "method", "predictions", "shard", "save-predictions"})
    if (args.has(o)) throw std::invalid_argument(std::string("--merge combines saved reports; --") + o + " does not apply");
  std::vector<eval::EvalReport> shards;
  for (const auto& file : args.positional()) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw std::runtime_error(file + ": cannot open");
    std::ostringstream text;
    text << in.rdbuf();
    shards.push_back(eval::parseReport(text.str(), file));
  }
  output(args, eval::mergeReports(shards, args.positional()));
  return 0;
}

int run(const std::vector<std::string>& argv) {
  Args args("eval", options(), argv, true);
  checkOutputs(args);
  if (args.flag("merge")) return merge(args);
  if (!args.positional().empty()) throw std::invalid_argument("eval: unexpected argument '" + args.positional()[0] + "'");
  if (!args.has("dataset") || !args.has("root")) throw std::invalid_argument("give --dataset NAME and --root DIR");

  datasets::DatasetOptions dataOptions;
  if (args.has("frames-limit")) dataOptions.framesLimit = args.getInt("frames-limit");
  dataOptions.pass = args.get("pass");
  dataOptions.split = args.get("split");
  dataOptions.excludeOutOfFrame = args.flag("exclude-outofframe");
  const auto dataset = datasets::openDataset(args.get("dataset"), args.get("root"), dataOptions);

  eval::EvalOptions o;
  for (const auto& m : args.getAll("method")) o.candidates.push_back({m, &eval::findMethod(m), ""});
  for (const auto& p : args.getAll("predictions")) o.candidates.push_back(eval::predictionsCandidate(p));
  o.flow = eval::parseMetricFlow(args.get("metric-flow"), *dataset);
  o.shard = eval::Shard::parse(args.get("shard"));
  o.savePredictions = args.get("save-predictions");
  o.overwritePredictions = args.flag("overwrite");

  std::optional<ocl::Runtime> runtime;
  const std::string device = args.get("device");
  o.context.runtime = [&]() -> ocl::Runtime& {
    if (!runtime) runtime.emplace(device);
    return *runtime;
  };
  o.context.network = networkSettings(args);
  o.metricFlowWeights.file = args.get("metric-flow-weights");
  o.metricFlowWeights.deterministic = args.flag("deterministic-weights");
  o.metricFlowWeights.strict = !args.flag("non-strict");
  if (o.flow != eval::MetricFlow::Raft && args.has("metric-flow-weights"))
    throw std::invalid_argument("--metric-flow-weights is for --metric-flow raft");
  std::unique_ptr<Progress> progress;
  const bool quiet = args.flag("quiet");
  o.starting = [&](const std::string& label, const datasets::Sequence& seq) {
    if (progress) progress->done();
    progress = std::make_unique<Progress>(label + " " + seq.name(), seq.frames(), quiet);
  };
  o.context.frameDone = [&] { progress->advance(); };
  const eval::EvalReport report = eval::evaluate(*dataset, o);
  if (progress) progress->done();
  if (!dataset->hasGroundTruth()) {
    std::printf("%s has no ground truth: the disparities are in %s/<method>/<sequence>/\n", dataset->name().c_str(),
                o.savePredictions.c_str());
    return 0;
  }
  output(args, report);
  return 0;
}

}  // namespace

Command evalCommand() {
  return {"eval", "score methods on a dataset with the paper's metrics",
          helpText("eval",
                   "Runs methods (or reads saved predictions) over a dataset's test sequences and prints\n"
                   "the paper's table: one row per method, each metric the frame-weighted mean over the\n"
                   "sequences. --shard k/N splits the sequences over cluster jobs, --merge A.json B.json …\n"
                   "combines their --json reports into the table one run prints.",
                   options()),
          run};
}

}  // namespace bidacl::cli
