#include <cstdio>
#include <memory>

#include "video/cli/args.h"
#include "video/cli/commands.h"
#include "video/cli/network_options.h"
#include "video/cli/progress.h"
#include "video/cli/run_options.h"
#include "video/input/disparity_frames.h"
#include "video/io/frame_list.h"
#include "video/io/image.h"
#include "video/pipeline/run_settings.h"
#include "video/pipeline/stabilizer_run.h"

namespace bidacl::cli {
namespace {

std::vector<Option> options() {
  std::vector<Option> o = {
      {"left", true, "", "directory of left frames (png/jpg…, natural order)", nonEmpty()},
      {"disparity", true, "", "directory of per-frame POSITIVE disparities, one per left frame in the same order: "
                              "PFM (float pixels; ±inf = invalid) or 16-bit KITTI PNG (disparity·256, 0 = invalid); "
                              "invalid pixels are filled", nonEmpty()},
      {"weights", true, "", "BiDAStabilizer checkpoint (.pth or .safetensors)", nonEmpty(), {}, {"deterministic-weights"}},
      {"window", true, "50", "frames per window (the release's forward_batch kernel_size)",
       integer(pipeline::kStabilizeWindowRange.low, pipeline::kStabilizeWindowRange.high)},
      {"non-strict", false, "", "load a checkpoint that does not fit the network exactly, listing the problems", {}, {},
       {"deterministic-weights"}},
      {"deterministic-weights", false, "", "use the deterministic test weights instead of a checkpoint"},
      {"out", true, "", "output directory (appears only when the run completes): <disparity stem>.pfm, positive", nonEmpty()},
      overwriteOption(),
  };
  for (const auto& r : runtimeOptions()) o.push_back(r);
  return o;
}

int run(const std::vector<std::string>& argv) {
  Args args("stabilize", options(), argv);
  for (const char* required : {"left", "disparity", "out"})
    if (!args.has(required)) throw std::invalid_argument(std::string("--") + required + " is required");
  checkOutputPaths(args, inputPaths(args));
  const auto left = io::listFrames(args.get("left"));
  const input::DisparityFrames disparities(args.get("disparity"));
  const int T = static_cast<int>(left.size());
  if (disparities.frameCount() != T)
    throw std::runtime_error(args.get("left") + " holds " + std::to_string(T) + " frames but " + args.get("disparity") +
                             " holds " + std::to_string(disparities.frameCount()) + " disparity maps");
  const auto first = io::readRgb(left[0]);
  const int H = static_cast<int>(first.shape[1]), W = static_cast<int>(first.shape[2]);
  ocl::Runtime rt(args.get("device"));
  if (args.has("max-memory")) rt.pool().setLimit(static_cast<size_t>(args.getDouble("max-memory") * 1e6));
  const pipeline::FrameLoader load = [&](int f) {
    pipeline::LoadedFrame frame;
    frame.left = io::readRgb(left[f]);
    if (frame.left.shape != ocl::Shape{3, H, W})
      throw std::runtime_error(left[f] + ": size " + std::to_string(frame.left.shape[2]) + "x" +
                               std::to_string(frame.left.shape[1]) + " differs from the first frame's " +
                               std::to_string(W) + "x" + std::to_string(H));
    frame.disparity = disparities.read(f, H, W);
    for (auto& v : frame.disparity.data) v = -v;
    return frame;
  };
  output::OutputOptions outputs;
  outputs.dir = args.get("out");
  outputs.overwrite = args.flag("overwrite");
  std::unique_ptr<output::OutputSet> out;
  std::unique_ptr<Progress> progress;
  pipeline::RunCallbacks callbacks;
  callbacks.start = [&] {
    out.reset();  // its partial directory goes before the next attempt's is made
    out = std::make_unique<output::OutputSet>(outputs, T, H, W);
    progress = std::make_unique<Progress>("stabilize", T, args.flag("quiet"));
    return pipeline::RunAttempt{[&](int f, const ref::HostTensor& l, const ref::HostTensor& d) {
      out->write(f, io::stem(disparities.path(f)), l, d);
      progress->advance();
    }, {}};
  };
  callbacks.retrying = [](const std::string& note) { std::fprintf(stderr, "bidacl stabilize: %s\n", note.c_str()); };
  const pipeline::StabilizeSettings settings{
      {args.get("weights"), args.flag("deterministic-weights"), !args.flag("non-strict"), "--weights"},
      args.getInt("window")};
  const auto report = pipeline::runStabilizer(rt, T, H, W, load, settings, callbacks);
  progress->done();
  out->finish();
  reportRun(args, "stabilize", report);
  return 0;
}

}  // namespace

Command stabilizeCommand() {
  return {"stabilize", "BiDAStabilizer on disparities from your own stereo method",
          helpText("stabilize",
                   "Runs BiDAStabilizer alone (SEA-RAFT flows of the left frames, then the temporal\n"
                   "part over the release's windows) on per-frame disparities you bring, and writes\n"
                   "the stabilized positive disparities as <disparity stem>.pfm.",
                   options()),
          run};
}

}  // namespace bidacl::cli
