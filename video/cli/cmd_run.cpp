#include <cstdio>
#include <memory>

#include "cl/runtime.h"
#include "video/cli/args.h"
#include "video/cli/commands.h"
#include "video/cli/network_options.h"
#include "video/cli/progress.h"
#include "video/cli/run_options.h"
#include "video/pipeline/network_methods.h"
#include "video/pipeline/run_method.h"

namespace bidacl::cli {
namespace {

std::vector<Option> options() {
  std::vector<Option> o = {
      {"method", true, "sgbm+filter", "one of: " + pipeline::methodNames() + " (listed below)", nonEmpty()},
      {"chunk", true, "20", "frames per chunk of the filter (device memory is bounded by chunk + look-ahead)", integer(1, 100000)},
      {"lookahead", true, "10", "frames past a chunk where its backward pass starts", integer(0, 100000)},
      {"causal", false, "", "live mode: emit each frame once --lookahead later frames are in"},
  };
  for (const auto& group : {networkOptions(), inputOptions(), outputOptions(), runtimeOptions()})
    o.insert(o.end(), group.begin(), group.end());
  return o;
}

int run(const std::vector<std::string>& argv) {
  Args args("run", options(), argv);
  pipeline::RunSettings s;
  s.method = args.get("method");
  s.network = networkSettings(args);
  if (args.has("chunk")) s.chunk = args.getInt("chunk");
  if (args.has("lookahead")) s.lookahead = args.getInt("lookahead");
  s.causal = args.flag("causal");
  pipeline::checkSettings(s);
  checkOutputPaths(args, inputPaths(args));
  InputSize original;
  auto source = openInput(args, original);
  const auto settings = outputSettings(args);
  s.confidence = settings.confidence;
  ocl::Runtime rt(args.get("device"));
  if (args.has("max-memory")) rt.pool().setLimit(static_cast<size_t>(args.getDouble("max-memory") * 1e6));
  std::unique_ptr<output::OutputSet> outputs;
  std::unique_ptr<Progress> progress;
  pipeline::RunCallbacks callbacks;
  callbacks.start = [&] {
    outputs.reset();  // its partial directory goes before the next attempt's is made
    outputs = std::make_unique<output::OutputSet>(settings, source->frameCount(), original.height, original.width);
    progress = std::make_unique<Progress>(s.method, source->frameCount(), args.flag("quiet"));
    return pipeline::RunAttempt{resizingSink(*outputs, *source, original, *progress),
                                confidenceSink(*outputs, *source, original)};
  };
  callbacks.retrying = [](const std::string& note) { std::fprintf(stderr, "bidacl run: %s\n", note.c_str()); };
  pipeline::RunReport report;
  try {
    report = pipeline::runMethod(rt, *source, s, callbacks);
  } catch (const std::exception& e) {
    if (!args.has("max-memory") || !pipeline::isOutOfMemory(e)) throw;
    std::throw_with_nested(std::runtime_error("the run does not fit the --max-memory budget of " +
                                              args.get("max-memory") + " MB; the device reported: " + e.what()));
  }
  progress->done();
  outputs->finish();
  reportRun(args, s.method, report);
  return 0;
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
