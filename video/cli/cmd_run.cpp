#include <algorithm>
#include <cstdio>

#include "cl/runtime.h"
#include "video/cli/args.h"
#include "video/cli/commands.h"
#include "video/cli/network_options.h"
#include "video/cli/progress.h"
#include "video/cli/run_options.h"
#include "video/pipeline/network_methods.h"

namespace bidacl::cli {
namespace {

std::string methodList() {
  std::string list = "sgbm, sgbm+filter";
  for (const auto& m : pipeline::networkMethods()) list += std::string(", ") + m.name;
  return list;
}

std::vector<Option> options() {
  std::vector<Option> o = {
      {"method", true, "sgbm+filter", "one of: " + methodList() + " (listed below)", nonEmpty()},
      {"chunk", true, "20", "frames per chunk of the filter (device memory is bounded by chunk + look-ahead)", integer(1, 100000)},
      {"lookahead", true, "10", "frames past a chunk where its backward pass starts", integer(0, 100000)},
      {"causal", false, "", "live mode: emit each frame once --lookahead later frames are in"},
  };
  for (const auto& group : {networkOptions(), inputOptions(), outputOptions(), runtimeOptions()})
    o.insert(o.end(), group.begin(), group.end());
  return o;
}

int runClassic(const Args& args, const std::string& method, ocl::Runtime& rt, input::StereoSource& source,
               InputSize original, const output::OutputOptions& settings) {
  for (const auto& o : networkOptions())
    if (args.has(o.name)) throw std::invalid_argument(method + " is weight-free: --" + o.name + " is for the network methods");
  pipeline::ClassicOptions o;
  o.filter = method == "sgbm+filter";
  o.chunk = args.getInt("chunk");
  o.lookahead = args.getInt("lookahead");
  o.causal = args.flag("causal");
  // A device that runs out of memory gets the run again with half the chunk, down to one
  // frame; the outputs start over, so nothing of the failed attempt is kept.
  while (true) {
    output::OutputSet outputs(settings, source.frameCount(), original.height, original.width);
    o.confidence = confidenceSink(outputs, source, original);
    Progress progress(method, source.frameCount(), args.flag("quiet"));
    try {
      const auto report = pipeline::runClassic(rt, source, o, resizingSink(outputs, source, original, progress));
      progress.done();
      outputs.finish();
      reportRun(args, method, report);
      return 0;
    } catch (const std::exception& e) {
      if (!pipeline::isOutOfMemory(e) || o.chunk <= 1 || !o.filter) throw;
      o.chunk /= 2;
      o.lookahead = std::min(o.lookahead, o.chunk);
      std::fprintf(stderr, "bidacl run: the device ran out of memory; retrying with --chunk %d --lookahead %d\n",
                   o.chunk, o.lookahead);
      rt.pool().trim();
    }
  }
}

int runNetworkMethod(const Args& args, const pipeline::NetworkMethod& method, ocl::Runtime& rt,
                     input::StereoSource& source, InputSize original, const output::OutputOptions& settings) {
  for (const char* classic : {"chunk", "lookahead", "causal"})
    if (args.has(classic)) throw std::invalid_argument(std::string("--") + classic + " is for sgbm+filter; " + method.name + " takes --window");
  if (settings.confidence) throw std::invalid_argument("--confidence is available for sgbm and sgbm+filter only");
  auto network = networkSettings(args);
  if (network.iters == 0) network.iters = method.defaultIters;
  const int window = network.window >= 0 ? network.window : method.defaultWindow;
  const auto built = method.build(rt, network);
  const auto load = built->loader(source);
  const int T = source.frameCount(), H = source.height(), W = source.width();
  retryWithSmallerWindows("run", rt, window, T, method.minimumWindow, [&](int w) {
    output::OutputSet outputs(settings, T, original.height, original.width);
    Progress progress(method.name, T, args.flag("quiet"));
    pipeline::NetworkRunOptions o;
    o.frames = resizingSink(outputs, source, original, progress);
    const auto report = pipeline::runNetwork(rt, H, W, load, built->stages(T, H, W, w), o);
    progress.done();
    outputs.finish();
    reportRun(args, method.name, report);
  });
  return 0;
}

// The options that do nothing for, or do not fit, the chosen method; checked before any
// input is read.
void checkMethodOptions(const Args& args, const std::string& method, const pipeline::NetworkMethod* network) {
  for (const char* filterOnly : {"chunk", "lookahead", "causal"})
    if (args.has(filterOnly) && method != "sgbm+filter")
      throw std::invalid_argument(std::string("--") + filterOnly + " is for sgbm+filter" +
                                  (network ? std::string("; ") + method + " takes --window" : std::string()));
  if (!network) {
    for (const auto& o : networkOptions())
      if (args.has(o.name)) throw std::invalid_argument(method + " is weight-free: --" + o.name + " is for the network methods");
    return;
  }
  if (args.has("confidence")) throw std::invalid_argument("--confidence is available for sgbm and sgbm+filter only");
  if (args.has("iters") && network->defaultIters == 0)
    throw std::invalid_argument(std::string("--iters does nothing for ") + method + " (it has no refinement iterations)");
  if (args.has("iters") && args.getInt("iters") < network->minimumIters)
    throw std::invalid_argument("--iters " + args.get("iters") + ": " + method + " needs at least " +
                                std::to_string(network->minimumIters) + " iterations");
  if (args.has("stabilizer-weights") && std::string(method).find("+stabilizer") == std::string::npos)
    throw std::invalid_argument("--stabilizer-weights is for the +stabilizer methods, not " + method);
}

int run(const std::vector<std::string>& argv) {
  Args args("run", options(), argv);
  const std::string method = args.get("method");
  const auto* network = pipeline::findNetworkMethod(method);
  if (method != "sgbm" && method != "sgbm+filter" && !network)
    throw std::invalid_argument("--method '" + method + "' is not available (" + methodList() + ")");
  checkMethodOptions(args, method, network);
  checkOutputPaths(args, inputPaths(args));
  InputSize original;
  auto source = openInput(args, original);
  auto settings = outputSettings(args);
  ocl::Runtime rt(args.get("device"));
  if (args.has("max-memory")) rt.pool().setLimit(static_cast<size_t>(args.getDouble("max-memory") * 1e6));
  try {
    if (network) return runNetworkMethod(args, *network, rt, *source, original, settings);
    return runClassic(args, method, rt, *source, original, settings);
  } catch (const std::exception& e) {
    if (!args.has("max-memory") || !pipeline::isOutOfMemory(e)) throw;
    throw std::runtime_error("the run does not fit the --max-memory budget of " + args.get("max-memory") +
                             " MB; the device reported: " + e.what());
  }
}

// The methods with their summaries and defaults, for --help.
std::string methodHelp() {
  std::string text = "\nmethods:\n  sgbm                    OpenCV StereoSGBM per frame (weight-free)\n"
                     "  sgbm+filter             SGBM with the bidirectional alignment filter (weight-free, the default)\n";
  for (const auto& m : pipeline::networkMethods()) {
    std::string name = std::string("  ") + m.name;
    name.resize(26, ' ');
    text += name + m.summary + " (window " + std::to_string(m.defaultWindow) +
            (m.defaultIters ? ", " + std::to_string(m.defaultIters) + " iterations" : std::string()) + ")\n";
  }
  return text;
}

}  // namespace

Command runCommand() {
  return {"run", "disparity video from a stereo video", helpText("run",
          "Computes a temporally consistent disparity video from a rectified stereo video and\n"
          "writes one disparity map per input frame (named after the frame), plus depth,\n"
          "previews, slices and point clouds on request.\n" + methodHelp() +
          "Network methods take --weights / --stabilizer-weights or --deterministic-weights;\n"
          "long videos run in the release's windows, each frame emitted once (README).",
          options()), run};
}

}  // namespace bidacl::cli
