#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <mutex>

#include "cl/runtime.h"
#include "video/cli/args.h"
#include "video/cli/commands.h"
#include "video/cli/progress.h"
#include "video/classic/sgbm.h"
#include "video/datasets/synthetic.h"
#include "video/io/atomic_file.h"
#include "video/metrics/dis_flow_source.h"
#include "video/metrics/evaluate.h"
#include "video/metrics/report.h"
#include "video/output/output_set.h"
#include "video/pipeline/classic_pipeline.h"
#include "video/synth/dataset_writer.h"

namespace bidacl::cli {
namespace {
namespace fs = std::filesystem;

const std::vector<Option> kOptions = {
    {"out", true, "bidacl-demo", "where the demo writes its data, outputs and metrics", nonEmpty()},
    {"frames", true, "12", "length of the built-in sequence", integer(2, 10000)},
    {"size", true, "160x320", "its size HxW", nonEmpty()},
    {"seed", true, "1", "its random scene", integer(0, 2147483647.0)},
    {"device", true, "", "OpenCL device: 'P:D' or part of its name", nonEmpty()},
    {"quiet", false, "", "no progress on stderr"},
};

// Runs one method over the demo sequence, writing its outputs and returning the
// disparities (T,1,H,W) for scoring.
ref::HostTensor runMethod(ocl::Runtime& rt, const datasets::SyntheticSequence& seq, const std::string& method,
                          const std::string& outDir, bool quiet, pipeline::RunReport& report) {
  using Stream = datasets::SyntheticSequence::Stream;
  auto source = input::openDirectories(fs::path(seq.path(Stream::Left, 0)).parent_path().string(),
                                       fs::path(seq.path(Stream::Right, 0)).parent_path().string());
  const int T = source->frameCount(), H = source->height(), W = source->width();
  output::OutputOptions o;
  o.dir = outDir;
  o.overwrite = true;  // the demo's own outputs of an earlier run
  o.preview = true;
  o.sliceRows = {H / 2};
  output::OutputSet outputs(o, T, H, W);
  ref::HostTensor all({T, 1, H, W});
  std::mutex mutex;
  Progress progress(method, T, quiet);
  pipeline::ClassicOptions options;
  options.filter = method == "sgbm+filter";
  report = pipeline::runClassic(rt, *source, options, [&](int f, const ref::HostTensor& left, const ref::HostTensor& d) {
    outputs.write(f, source->frameName(f), left, d);
    {
      std::lock_guard<std::mutex> lock(mutex);
      std::copy(d.data.begin(), d.data.end(), all.data.begin() + static_cast<size_t>(f) * H * W);
    }
    progress.advance();
  });
  progress.done();
  outputs.finish();
  return all;
}

// Before anything is rendered: SGBM needs room for its block and search range, and the
// metrics' DIS flow 12 pixels each way.
void requireDemoSize(int height, int width, const std::string& size) {
  const classic::SgbmParams sgbm;
  constexpr int kDisMinimum = 12;
  if (width > classic::sgbmDisparityRange(width, sgbm) + sgbm.blockSize && height >= std::max(sgbm.blockSize, kDisMinimum) &&
      width >= kDisMinimum)
    return;
  int minWidth = kDisMinimum;
  while (minWidth <= classic::sgbmDisparityRange(minWidth, sgbm) + sgbm.blockSize) ++minWidth;
  throw std::invalid_argument("--size " + size + ": the demo needs frames of at least " +
                              std::to_string(std::max(sgbm.blockSize, kDisMinimum)) + "x" + std::to_string(minWidth) +
                              " (HxW): SGBM's block and search range, and the metrics' DIS flow");
}

int run(const std::vector<std::string>& argv) {
  Args args("demo", kOptions, argv);
  const fs::path out = args.get("out");
  synth::DatasetOptions data;
  data.out = (out / "data").string();
  data.seed = static_cast<uint64_t>(args.getInt("seed"));
  std::tie(data.scene.height, data.scene.width) = synth::parseSize(args.get("size"));
  data.scene.frames = args.getInt("frames");
  synth::validate(data);
  requireDemoSize(data.scene.height, data.scene.width, args.get("size"));
  // The demo replaces its own earlier sequence, and only that.
  const fs::path previous = out / "data" / "seq0000";
  if (fs::exists(previous / "render.json")) fs::remove_all(previous);
  else if (fs::exists(previous)) throw std::runtime_error(previous.string() + " exists and was not written by bidacl demo");
  if (!args.flag("quiet")) std::fprintf(stderr, "rendering a %dx%d stereo sequence of %d frames with ground truth…\n",
                                        data.scene.height, data.scene.width, data.scene.frames);
  synth::writeDataset(data);
  const datasets::SyntheticSequence seq((out / "data" / "seq0000").string());

  ocl::Runtime rt(args.get("device"));
  std::printf("device: %s\n", rt.device().name.c_str());
  const auto left = seq.readAll(datasets::SyntheticSequence::Stream::Left);
  const auto gt = seq.readAll(datasets::SyntheticSequence::Stream::Disparity);
  const auto valid = seq.validDisparity();
  std::vector<metrics::SequenceResult> rows;
  for (const std::string method : {"sgbm", "sgbm+filter"}) {
    pipeline::RunReport report;
    const auto prediction = runMethod(rt, seq, method, (out / method).string(), args.flag("quiet"), report);
    // OPW and RTC align frames with the exact ground-truth flow; TCM's flows of depth
    // maps come from DIS.
    metrics::ReplayFlowSource imageFlow(seq.readAll(datasets::SyntheticSequence::Stream::FlowForward));
    metrics::DisFlowSource depthFlow;
    metrics::Sequence s{left, prediction, gt, valid, seq.camera().focalBaseline()};
    rows.push_back({method, metrics::evaluateSequence(s, imageFlow, depthFlow), seq.frames()});
    std::printf("%-12s %d frames in %.2f s (%.1f fps), overlap %.2f, peak device memory %.1f MB\n", method.c_str(),
                report.frames, report.wallMs / 1000, report.frames * 1000.0 / report.wallMs, report.overlap(),
                report.peakDeviceBytes / 1e6);
  }
  std::printf("\nagainst the exact ground truth (OPW/RTC aligned by ground-truth flow, TCM by DIS):\n%s",
              metrics::formatText(rows, metrics::paperColumns()).c_str());
  io::AtomicFile json((out / "metrics.json").string());
  json.stream() << metrics::formatJson(rows, metrics::releaseColumns());
  json.commit();
  std::printf("\noutputs: %s/{sgbm,sgbm+filter}/ (PFM disparities, preview.mp4, slice_row%d.png), metrics.json\n",
              out.string().c_str(), data.scene.height / 2);
  return 0;
}

}  // namespace

Command demoCommand() {
  return {"demo", "render a stereo sequence with ground truth, run the default pipeline, score it",
          helpText("demo",
                   "The built-in default: renders a short procedural stereo video with exact ground\n"
                   "truth, runs raw SGBM and SGBM with the bidirectional alignment filter on it, writes\n"
                   "their disparities, previews and x–t slices, and prints the paper's metrics for both.",
                   kOptions),
          run};
}

}  // namespace bidacl::cli
