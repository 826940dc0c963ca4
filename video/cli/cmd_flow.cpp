#include <filesystem>

#include "video/cli/args.h"
#include "video/cli/commands.h"
#include "video/cli/network_options.h"
#include "video/cli/progress.h"
#include "video/cli/run_options.h"
#include "video/io/flo.h"
#include "video/io/frame_list.h"
#include "video/io/image.h"
#include "video/io/output_dir.h"
#include "video/pipeline/flow_run.h"

namespace bidacl::cli {
namespace {

std::vector<Option> options() {
  std::vector<Option> o = {
      {"method", true, "searaft", "searaft (SEA-RAFT-S, eval-mode batch norm) or raft (RAFT large)", nonEmpty()},
      {"weights", true, "", "checkpoint of the flow network (.pth or .safetensors)", nonEmpty(), {}, {"deterministic-weights"}},
      {"iters", true, "", "refinement iterations (default: 4 for searaft, 20 for raft)", integer(1, 1000)},
      {"non-strict", false, "", "load a checkpoint that does not fit the network exactly, listing the problems", {}, {},
       {"deterministic-weights"}},
      {"deterministic-weights", false, "", "use the deterministic test weights instead of a checkpoint"},
      {"left", true, "", "directory of frames (png/jpg…, natural order)", nonEmpty()},
      {"out", true, "", "output directory (appears only when the run completes)", nonEmpty()},
      overwriteOption(),
  };
  for (const auto& r : runtimeOptions()) o.push_back(r);
  return o;
}

int run(const std::vector<std::string>& argv) {
  Args args("flow", options(), argv);
  for (const char* required : {"left", "out"})
    if (!args.has(required)) throw std::invalid_argument(std::string("--") + required + " is required");
  const std::string method = args.get("method");
  if (method != "searaft" && method != "raft")
    throw std::invalid_argument("--method '" + method + "' is not a flow method (searaft, raft)");
  checkOutputPaths(args, inputPaths(args));
  const int iters = args.has("iters") ? args.getInt("iters") : 0;
  const auto frames = io::listFrames(args.get("left"));
  const int T = static_cast<int>(frames.size());
  if (T < 2) throw std::runtime_error(args.get("left") + " holds " + std::to_string(T) + " frame; optical flow needs at least 2");
  const auto first = io::readRgb(frames[0]);
  const int H = static_cast<int>(first.shape[1]), W = static_cast<int>(first.shape[2]);
  ocl::Runtime rt(args.get("device"));
  if (args.has("max-memory")) rt.pool().setLimit(static_cast<size_t>(args.getDouble("max-memory") * 1e6));
  const pipeline::FrameLoader load = [&](int f) {
    pipeline::LoadedFrame frame;
    frame.left = io::readRgb(frames[f]);
    if (frame.left.shape != ocl::Shape{3, H, W})
      throw std::runtime_error(frames[f] + ": size " + std::to_string(frame.left.shape[2]) + "x" +
                               std::to_string(frame.left.shape[1]) + " differs from the first frame's " +
                               std::to_string(W) + "x" + std::to_string(H));
    return frame;
  };
  io::OutputDir out(args.get("out"), args.flag("overwrite"));
  std::filesystem::create_directory(out.path("forward"));
  std::filesystem::create_directory(out.path("backward"));
  Progress progress(method, T - 1, args.flag("quiet"));
  const pipeline::PairSink pairs = [&](int f, const ref::HostTensor& ahead, const ref::HostTensor& behind) {
    io::writeFlo(out.path("forward/" + io::stem(frames[f]) + ".flo"), ahead);
    io::writeFlo(out.path("backward/" + io::stem(frames[f + 1]) + ".flo"), behind);
    progress.advance();
  };
  const pipeline::FlowSettings settings{
      method, {args.get("weights"), args.flag("deterministic-weights"), !args.flag("non-strict"), "--weights"}, iters};
  const auto report = pipeline::runFlow(rt, T, H, W, load, settings, pairs);
  progress.done();
  out.commit();
  reportRun(args, "flow " + method, report);
  return 0;
}

}  // namespace

Command flowCommand() {
  return {"flow", "optical flow of consecutive frames, both directions (.flo)",
          helpText("flow",
                   "Computes the optical flow between consecutive frames in both directions and\n"
                   "writes Middlebury .flo files named after the frame each flow starts from:\n"
                   "  forward/<frame i>.flo   flow from frame i to frame i+1 (all frames but the last)\n"
                   "  backward/<frame i>.flo  flow from frame i to frame i-1 (all frames but the first)\n"
                   "A flow of frame a to b maps pixel p of a to p + flow(p) in b.",
                   options()),
          run};
}

}  // namespace bidacl::cli
