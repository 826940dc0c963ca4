#include "video/demo/demo.h"

#include <algorithm>
#include <filesystem>
#include <mutex>

#include "cl/runtime.h"
#include "video/classic/sgbm.h"
#include "video/datasets/synthetic.h"
#include "video/demo/compare_image.h"
#include "video/demo/headline.h"
#include "video/io/atomic_file.h"
#include "video/io/image.h"
#include "video/metrics/dis_flow_source.h"
#include "video/metrics/evaluate.h"
#include "video/metrics/report.h"
#include "video/output/output_set.h"
#include "video/pipeline/classic_pipeline.h"
#include "video/synth/dataset_writer.h"

namespace bidacl::demo {
namespace {
namespace fs = std::filesystem;
using Stream = datasets::SyntheticSequence::Stream;

// Before anything is written: SGBM needs room for its block, and the metrics' DIS flow
// 12 pixels each way (SGBM's search range is padded on the left, so it sets no minimum).
void requireDemoSize(int height, int width) {
  const int minimum = std::max(classic::SgbmParams{}.blockSize, 12);
  if (height >= minimum && width >= minimum) return;
  throw std::invalid_argument("--size " + std::to_string(height) + "x" + std::to_string(width) +
                              ": the demo needs frames of at least " + std::to_string(minimum) + "x" +
                              std::to_string(minimum) + " (HxW): SGBM's block and the metrics' DIS flow");
}

// Writes OUT/data/seq0000, replacing the demo's own earlier sequence and nothing else.
datasets::SyntheticSequence render(const DemoOptions& o) {
  synth::DatasetOptions data;
  data.out = (fs::path(o.out) / "data").string();
  data.seed = o.seed;
  data.scene.height = o.height;
  data.scene.width = o.width;
  data.scene.frames = o.frames;
  synth::validate(data);
  requireDemoSize(o.height, o.width);
  const fs::path previous = fs::path(data.out) / "seq0000";
  if (fs::exists(previous / "render.json")) fs::remove_all(previous);
  else if (fs::exists(previous)) throw std::runtime_error(previous.string() + " exists and was not written by bidacl demo");
  if (!o.quiet)
    std::fprintf(stderr, "rendering a %dx%d stereo sequence of %d frames with ground truth…\n", o.height, o.width, o.frames);
  synth::writeDataset(data);
  return datasets::SyntheticSequence(previous.string());
}

// Runs a weight-free method over the sequence, writing its outputs (PFM, preview, the
// middle row's x–t slice) to `dir`; returns its disparities (T, 1, H, W).
ref::HostTensor runMethod(ocl::Runtime& rt, const datasets::SyntheticSequence& seq, bool filter, const std::string& dir,
                          std::FILE* report) {
  auto source = input::openDirectories(fs::path(seq.path(Stream::Left, 0)).parent_path().string(),
                                       fs::path(seq.path(Stream::Right, 0)).parent_path().string());
  const int T = source->frameCount(), H = source->height(), W = source->width();
  output::OutputOptions o;
  o.dir = dir;
  o.overwrite = true;  // the demo's own outputs of an earlier run
  o.preview = true;
  o.sliceRows = {H / 2};
  output::OutputSet outputs(o, T, H, W);
  ref::HostTensor all({T, 1, H, W});
  std::mutex mutex;
  pipeline::ClassicOptions options;
  options.filter = filter;
  const auto r = pipeline::runClassic(rt, *source, options, [&](int f, const ref::HostTensor& left, const ref::HostTensor& d) {
    outputs.write(f, source->frameName(f), left, d);
    std::lock_guard<std::mutex> lock(mutex);
    std::copy(d.data.begin(), d.data.end(), all.data.begin() + static_cast<size_t>(f) * H * W);
  });
  outputs.finish();
  std::fprintf(report, "%-12s %d frames in %.2f s (%.1f fps), peak device memory %.1f MB\n", filter ? "sgbm+filter" : "sgbm",
               r.frames, r.wallMs / 1000, r.frames * 1000.0 / r.wallMs, r.peakDeviceBytes / 1e6);
  return all;
}

// Raw SGBM marks what it could not match with 0; the filter's input has those pixels
// filled (classic::fillInvalid), and so has the SGBM it is compared with.
ref::HostTensor filled(const ref::HostTensor& raw, double* invalidShare) {
  const int64_t T = raw.shape[0], H = raw.shape[2], W = raw.shape[3], n = H * W;
  ref::HostTensor out(raw.shape);
  int64_t invalid = 0;
  for (int64_t t = 0; t < T; ++t) {
    const auto begin = raw.data.begin() + static_cast<std::ptrdiff_t>(t * n);
    ref::HostTensor d({1, H, W}, std::vector<float>(begin, begin + n)), valid({1, H, W});
    for (int64_t i = 0; i < n; ++i) {
      valid.data[i] = d.data[i] > 0 ? 1.f : 0.f;
      invalid += d.data[i] > 0 ? 0 : 1;
    }
    const auto f = classic::fillInvalid(d, valid);
    std::copy(f.data.begin(), f.data.end(), out.data.begin() + static_cast<std::ptrdiff_t>(t * n));
  }
  *invalidShare = static_cast<double>(invalid) / static_cast<double>(raw.count());
  return out;
}

void writeText(const fs::path& path, const std::string& text) {
  io::AtomicFile file(path.string());
  file.stream() << text;
  file.commit();
}

}  // namespace

DemoSummary runDemo(const DemoOptions& o, std::FILE* report) {
  const fs::path out = o.out;
  const auto seq = render(o);
  ocl::Runtime rt(o.device);
  std::fprintf(report, "device: %s\n", rt.device().name.c_str());
  const auto raw = runMethod(rt, seq, false, (out / "sgbm").string(), report);
  const auto filtered = runMethod(rt, seq, true, (out / "sgbm+filter").string(), report);
  DemoSummary summary;
  const auto sgbm = filled(raw, &summary.invalidShare);

  const auto left = seq.readAll(Stream::Left), gt = seq.readAll(Stream::Disparity), valid = seq.validDisparity();
  std::vector<metrics::SequenceResult> rows;
  for (const auto& [name, prediction] : {std::pair<std::string, const ref::HostTensor*>{"sgbm+fill", &sgbm},
                                         {"sgbm+filter", &filtered}}) {
    // OPW and RTC align frames with the exact ground-truth flow; TCM's flows of depth
    // maps come from DIS.
    metrics::ReplayFlowSource imageFlow(seq.readAll(Stream::FlowForward));
    metrics::DisFlowSource depthFlow;
    metrics::Sequence s{left, *prediction, gt, valid, seq.camera().focalBaseline()};
    rows.push_back({name, metrics::evaluateSequence(s, imageFlow, depthFlow), seq.frames()});
  }
  writeText(out / "metrics.json", metrics::formatJson(rows, metrics::releaseColumns()));
  writeText(out / "metrics.csv", metrics::formatCsv(rows, metrics::releaseColumns(), "method"));
  const int frame = o.frames / 2, row = o.height / 2;
  io::writeEncoded((out / "compare.png").string(),
                   compareImage(left, {{"ground truth", &gt}, {"SGBM, holes filled", &sgbm}, {"SGBM + filter", &filtered}},
                                frame, row));

  summary.headline = formatHeadline(rows[0].metrics, rows[1].metrics, "sgbm+fill", "sgbm+filter");
  std::fprintf(report,
               "\nraw SGBM leaves %.1f %% of the pixels invalid (left-right check, no texture, outside the right "
               "image);\nsgbm+fill fills them along rows as the filter's input is, so both rows below score every "
               "pixel.\nAgainst the exact ground truth (OPW aligned by ground-truth flow, TCC on depth):\n\n%s",
               100 * summary.invalidShare, summary.headline.c_str());
  std::fprintf(report,
               "\nevery metric of the release (%zu), both rows: %s, %s\n"
               "outputs: %s/{sgbm,sgbm+filter}/ (PFM disparities, preview.mp4, slice_row%d.png; sgbm as matched, "
               "holes grey)\npicture: %s (input, ground truth, both methods at frame %d, and row %d over time)\n",
               metrics::releaseMetricNames().size(), (out / "metrics.json").c_str(), (out / "metrics.csv").c_str(), out.c_str(), row,
               (out / "compare.png").c_str(), frame, row);
  return summary;
}

}  // namespace bidacl::demo
