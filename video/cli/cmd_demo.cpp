#include "video/cli/args.h"
#include "video/cli/commands.h"
#include "video/demo/demo.h"
#include "video/synth/dataset_writer.h"

namespace bidacl::cli {
namespace {

const std::vector<Option> kOptions = {
    {"out", true, "bidacl-demo", "where the demo writes its data, outputs and metrics", nonEmpty()},
    {"frames", true, "12", "length of the built-in sequence", integer(2, 10000)},
    {"size", true, "160x320", "its size HxW", nonEmpty()},
    {"seed", true, "1", "its random scene", integer(0, 2147483647.0)},
    {"device", true, "", "OpenCL device: 'P:D' or part of its name", nonEmpty()},
    {"quiet", false, "", "no progress on stderr"},
};

int run(const std::vector<std::string>& argv) {
  Args args("demo", kOptions, argv);
  demo::DemoOptions o;
  o.out = args.get("out");
  o.frames = args.getInt("frames");
  std::tie(o.height, o.width) = synth::parseSize(args.get("size"));
  o.seed = static_cast<uint64_t>(args.getInt("seed"));
  o.device = args.get("device");
  o.quiet = args.flag("quiet");
  demo::runDemo(o, stdout);
  return 0;
}

}  // namespace

Command demoCommand() {
  return {"demo", "render a stereo sequence with ground truth, run the default pipeline, score it",
          helpText("demo",
                   "The built-in default: renders a short procedural stereo video with exact ground\n"
                   "truth, runs raw SGBM and SGBM with the bidirectional alignment filter on it, writes\n"
                   "their disparities, previews, x–t slices and a comparison picture, and prints how\n"
                   "the filter changes the paper's metrics against its own input (SGBM, holes filled).",
                   kOptions),
          run};
}

}  // namespace bidacl::cli
