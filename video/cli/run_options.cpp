#include "video/cli/run_options.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "cl/graph.h"
#include "cl/host_memory.h"
#include "video/cli/progress.h"
#include "video/io/atomic_file.h"
#include "video/io/output_guard.h"
#include "video/output/camera.h"
#include "video/synth/dataset_writer.h"

namespace bidacl::cli {
namespace {

std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

}  // namespace

std::vector<Option> inputOptions() {
  const std::vector<std::string> videos = {"sbs", "left-video", "right-video"};
  return {
      {"left", true, "", "directory of left frames (png/jpg…, natural order)", nonEmpty(), {"right"}, videos},
      {"right", true, "", "directory of right frames", nonEmpty(), {"left"}, videos},
      {"sbs", true, "", "a side-by-side stereo video (left half | right half), instead of --left/--right", nonEmpty(), {},
       {"left-video", "right-video"}},
      {"left-video", true, "", "a left video file, with --right-video", nonEmpty(), {"right-video"}},
      {"right-video", true, "", "a right video file", nonEmpty(), {"left-video"}},
      {"frames", true, "", "process frames A:B only (B exclusive; either may be empty)", nonEmpty()},
      {"resize", true, "", "process at HxW; outputs are written at the input resolution", nonEmpty()},
  };
}

std::vector<Option> outputOptions() {
  return {
      {"out", true, "", "output directory (appears only when the run completes; never an input or inside one)", nonEmpty()},
      overwriteOption(),
      {"format", true, "pfm", "disparity formats, comma-separated: pfm (float), png16 (KITTI ×256), npy (one (T,H,W) stack), none", nonEmpty()},
      {"depth", false, "", "also write depth/<frame>.pfm in metres (needs the camera)"},
      {"focal", true, "", "focal length in pixels at the input resolution", positive(), {"baseline"}, {"calibration"}},
      {"baseline", true, "", "stereo baseline in metres", positive(), {"focal"}, {"calibration"}},
      {"calibration", true, "", "OpenCV calibration YAML/XML (P1/P2 or Q) giving focal length and baseline", nonEmpty()},
      {"calibration-units", true, "", "translation units of the calibration: m or mm (default: guessed)", nonEmpty(), {"calibration"}},
      {"preview", false, "", "write preview.mp4 with one colour scale for the whole video"},
      {"preview-fps", true, "10", "frame rate of the preview", positive(1000), {"preview"}},
      {"range", true, "", "fixed colour range LO:HI of the preview and slices (default: 1st–99th percentile)", nonEmpty()},
      {"slice-rows", true, "", "rows whose x–t slice (the row over time) is written as slice_row<r>.png", nonEmpty()},
      {"confidence", false, "", "write confidence/<frame>.png, the per-pixel confidence (forward–backward flow and left–right checks)"},
      {"ply", false, "", "write cloud/<frame>.ply point clouds (needs the camera)"},
      {"ply-edge", true, "0.05", "drop points whose disparity jumps by more than this fraction to a neighbour", positive(1e6), {"ply"}},
  };
}

std::vector<Option> runtimeOptions() {
  return {
      {"device", true, "", "OpenCL device: 'P:D' or part of its name (default: BIDACL_DEVICE, first GPU, first device)", nonEmpty()},
      {"max-memory", true, "", "device memory budget in MB for live tensors (a run that needs more retries with smaller chunks or windows)", positive(1e9)},
      {"trace", true, "", "write a Chrome trace (chrome://tracing, Perfetto) of every node to this file", nonEmpty()},
      {"summary", true, "", "write the JSON summary to this file instead of stdout", nonEmpty()},
      {"quiet", false, "", "no progress on stderr"},
  };
}

Option overwriteOption() {
  return {"overwrite", false, "", "replace an existing non-empty --out as a whole (its files are never merged)"};
}

std::vector<std::string> inputPaths(const Args& args) {
  std::vector<std::string> paths;
  for (const char* name : {"left", "right", "sbs", "left-video", "right-video", "calibration", "disparity", "weights",
                           "stabilizer-weights"})
    if (args.declares(name) && args.has(name)) paths.push_back(args.get(name));
  return paths;
}

void checkOutputPaths(const Args& args, const std::vector<std::string>& inputs) {
  if (!args.has("out")) throw std::invalid_argument("--out DIR is required");
  io::checkOutputDir("--out", args.get("out"), inputs, args.flag("overwrite"));
  for (const char* file : {"summary", "trace"})
    if (args.has(file)) io::checkOutputFile(std::string("--") + file, args.get(file), inputs);
}

std::unique_ptr<input::StereoSource> openInput(const Args& args, InputSize& original) {
  std::unique_ptr<input::StereoSource> source;
  // Which of the three goes with which, and that they exclude each other, the parser checks.
  if (args.has("left")) source = input::openDirectories(args.get("left"), args.get("right"));
  else if (args.has("sbs")) source = input::openSideBySide(args.get("sbs"));
  else if (args.has("left-video")) source = input::openVideoPair(args.get("left-video"), args.get("right-video"));
  else throw std::invalid_argument("give the input as --left DIR --right DIR, or --sbs VIDEO, or --left-video/--right-video");
  original = {source->height(), source->width()};
  input::FrameRange range;
  if (args.has("frames")) range = input::FrameRange::parse(args.get("frames"));
  int h = 0, w = 0;
  if (args.has("resize")) std::tie(h, w) = synth::parseSize(args.get("resize"), "--resize");
  return input::select(std::move(source), range, h, w);
}

output::OutputOptions outputSettings(const Args& args) {
  output::OutputOptions o;
  if (!args.has("out")) throw std::invalid_argument("--out DIR is required");
  o.dir = args.get("out");
  o.overwrite = args.flag("overwrite");
  o.pfm = false;
  const auto formats = splitList(args.get("format"));
  if (formats.empty()) throw std::invalid_argument("--format '" + args.get("format") + "' names no format (pfm, png16, npy, none)");
  for (const auto& f : formats) {
    if (f == "pfm") o.pfm = true;
    else if (f == "png16") o.png16 = true;
    else if (f == "npy") o.npy = true;
    else if (f != "none") throw std::invalid_argument("--format: unknown disparity format '" + f + "' (pfm, png16, npy, none)");
  }
  if (args.has("calibration")) o.camera = output::readCalibration(args.get("calibration"), args.get("calibration-units"));
  if (args.has("focal")) o.camera.focal = args.getDouble("focal");
  if (args.has("baseline")) o.camera.baseline = args.getDouble("baseline");
  o.depth = args.flag("depth");
  o.ply = args.flag("ply");
  o.confidence = args.flag("confidence");
  o.plyEdgeThreshold = args.getDouble("ply-edge");
  o.preview = args.flag("preview");
  o.previewFps = args.getDouble("preview-fps");
  const bool camera = args.has("focal") || args.has("calibration");
  if (camera && !o.depth && !o.ply)
    throw std::invalid_argument(std::string(args.has("focal") ? "--focal and --baseline" : "--calibration") +
                                " give the camera of --depth and --ply; without one of them they do nothing");
  if ((o.depth || o.ply) && !o.camera.valid())
    throw std::invalid_argument(std::string(o.depth ? "--depth" : "--ply") +
                                " needs the camera: --focal and --baseline, or --calibration");
  if (args.has("range") && !o.preview && !args.has("slice-rows"))
    throw std::invalid_argument("--range sets the colours of --preview and --slice-rows; give one of them");
  if (args.has("range")) {
    double lo = 0, hi = 0;
    char colon = 0;
    if (std::sscanf(args.get("range").c_str(), "%lf%c%lf", &lo, &colon, &hi) != 3 || colon != ':' || !(lo < hi) ||
        !std::isfinite(lo) || !std::isfinite(hi))
      throw std::invalid_argument("--range expects LO:HI, finite numbers with LO < HI, got '" + args.get("range") + "'");
    o.rangeLow = lo;
    o.rangeHigh = hi;
  }
  for (const auto& r : splitList(args.get("slice-rows"))) {
    size_t used = 0;
    int row = -1;
    try {
      row = std::stoi(r, &used);
    } catch (const std::exception&) {
    }
    if (row < 0 || used != r.size()) throw std::invalid_argument("--slice-rows expects row numbers (0 or more), got '" + r + "'");
    o.sliceRows.push_back(row);
  }
  return o;
}

void reportRun(const Args& args, const std::string& method, const pipeline::RunReport& r) {
  std::ostringstream j;
  j << "{\n  \"method\": \"" << method << "\",\n  \"frames\": " << r.frames << ",\n  \"wall_seconds\": " << r.wallMs / 1000
    << ",\n  \"fps\": " << (r.wallMs > 0 ? r.frames * 1000.0 / r.wallMs : 0) << ",\n  \"overlap\": " << r.overlap()
    << ",\n  \"peak_device_bytes\": " << r.peakDeviceBytes
    << ",\n  \"peak_device_reserved_bytes\": " << r.peakDeviceReservedBytes << ",\n  \"peak_host_bytes\": " << ocl::peakHostBytes()
    << ",\n  \"stages\": {";
  bool first = true;
  for (const auto& [kind, k] : r.byKind) {
    j << (first ? "\n" : ",\n") << "    \"" << kind << "\": {\"count\": " << k.count << ", \"busy_ms\": " << k.busyMs << "}";
    first = false;
  }
  j << "\n  }\n}\n";
  if (args.has("summary")) {
    io::AtomicFile f(args.get("summary"));
    f.stream() << j.str();
    f.commit();
  } else {
    std::fputs(j.str().c_str(), stdout);
  }
  if (args.has("trace")) {
    ocl::GraphStats stats;
    stats.nodes = r.nodes;
    ocl::writeChromeTrace(stats, args.get("trace"));
  }
}

namespace {
ref::HostTensor toInputSize(const ref::HostTensor& t, InputSize original, float valueScale) {
  if (t.shape[1] == original.height && t.shape[2] == original.width) return t;
  auto back = input::resizeImage(t, original.height, original.width);
  if (valueScale != 1.f)
    for (auto& v : back.data) v *= valueScale;
  return back;
}
}  // namespace

pipeline::FrameSink resizingSink(output::OutputSet& outputs, const input::StereoSource& source, InputSize original,
                                 Progress& progress) {
  return [&outputs, &source, original, &progress](int f, const ref::HostTensor& left, const ref::HostTensor& d) {
    const float scale = static_cast<float>(original.width) / static_cast<float>(d.shape[2]);
    outputs.write(f, source.frameName(f), toInputSize(left, original, 1.f), toInputSize(d, original, scale));
    progress.advance();
  };
}

std::function<void(int, const ref::HostTensor&)> confidenceSink(output::OutputSet& outputs,
                                                                const input::StereoSource& source, InputSize original) {
  if (!outputs.options().confidence) return {};
  return [&outputs, &source, original](int f, const ref::HostTensor& c) {
    outputs.writeConfidence(source.frameName(f), toInputSize(c, original, 1.f));
  };
}

}  // namespace bidacl::cli
