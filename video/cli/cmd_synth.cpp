#include <cstdio>
#include <stdexcept>

#include "video/cli/args.h"
#include "video/cli/commands.h"
#include "video/io/output_guard.h"
#include "video/synth/dataset_writer.h"

namespace bidacl::cli {
namespace {

const std::vector<Option> kOptions = {
    {"out", true, "", "output directory (required); sequences go to OUT/seq0000, OUT/seq0001, ...", nonEmpty()},
    {"overwrite", false, "", "replace an existing non-empty --out as a whole"},
    {"sequences", true, "1", "number of sequences", integer(1, 10000)},
    {"frames", true, "10", "frames per sequence (at least 2)", integer(2, 100000)},
    {"size", true, "256x512", "image size HxW in pixels", nonEmpty()},
    {"seed", true, "1", "random seed (integer): same seed, same bytes", integer(-2147483648.0, 2147483647.0)},
    {"baseline", true, "0.12", "stereo baseline, metres", positive(1e6)},
    {"focal", true, "0", "focal length fx = fy, pixels (0: 0.8 x width)", number(0, 1e6)},
    {"speed", true, "0.03", "rig speed, metres per frame", number(0, 5)},
    {"rotation", true, "0.2", "rig yaw rate, degrees per frame", number(-20, 20)},
    {"shake", true, "1", "scale of the hand-held camera wobble (0: steady)", number(0, 20)},
    {"objects", true, "8", "moving spheres, boxes and textured panels per scene", integer(0, 1000)},
    {"object-speed", true, "0.02", "fastest object speed, metres per frame", number(0, 5)},
    {"object-spin", true, "1.5", "fastest object rotation, degrees per frame", number(-45, 45)},
    {"low-texture", true, "0.2", "probability that an object is nearly uniform (0..1)", number(0, 1)},
    {"noise", true, "2", "sensor noise sigma, 0..255 units, per frame and camera (0: off)", number(0, 100)},
    {"exposure", true, "0.03", "relative exposure drift of each camera over time (0: off)", number(0, 0.5)},
    {"specular", true, "0.4", "strength of view-dependent highlights (0: off)", number(0, 10)},
    {"flat-shading", false, "", "no Lambertian shading: surfaces show their texture only"},
    {"clean", false, "", "no photometric effects at all (noise, exposure, highlights, shading)"},
    {"threads", true, "0", "render threads (0: one per core)", integer(0, 1024)},
};

int run(const std::vector<std::string>& argv) {
  Args args("synth", kOptions, argv);
  synth::DatasetOptions o;
  o.out = args.get("out");
  if (o.out.empty()) throw std::invalid_argument("synth: --out DIR is required (see 'bidacl synth --help')");
  o.overwrite = args.flag("overwrite");
  io::checkOutputDir("--out", o.out, {}, o.overwrite);
  o.sequences = args.getInt("sequences");
  o.seed = static_cast<uint64_t>(static_cast<int64_t>(args.getInt("seed")));
  o.threads = args.getInt("threads");
  synth::SceneOptions& s = o.scene;
  s.frames = args.getInt("frames");
  std::tie(s.height, s.width) = synth::parseSize(args.get("size"));
  s.baseline = args.getDouble("baseline");
  s.focal = args.getDouble("focal");
  s.speed = args.getDouble("speed");
  s.rotation = args.getDouble("rotation");
  s.shake = args.getDouble("shake");
  s.objects = args.getInt("objects");
  s.objectSpeed = args.getDouble("object-speed");
  s.objectSpin = args.getDouble("object-spin");
  s.lowTexture = args.getDouble("low-texture");
  synth::Effects& e = o.effects;
  e.noiseSigma = args.getDouble("noise");
  e.exposure = args.getDouble("exposure");
  e.specular = args.getDouble("specular");
  e.shading = !args.flag("flat-shading");
  if (args.flag("clean")) e = synth::Effects::off();
  synth::validate(o);
  std::printf("rendering %d sequence(s) of %d frames, %dx%d, into %s\n", o.sequences, s.frames, s.height, s.width, o.out.c_str());
  std::fflush(stdout);
  synth::writeDataset(o, [](const synth::SequenceReport& r) {
    std::printf("%s: %d frames, render %.0f ms/frame, write %.0f ms/frame\n", r.name.c_str(), r.frames,
                1000 * r.renderSeconds / r.frames, 1000 * r.writeSeconds / r.frames);
    std::fflush(stdout);
  });
  std::printf("wrote %s\n", o.out.c_str());
  return 0;
}

}  // namespace

Command synthCommand() {
  return {"synth", "render procedural stereo videos with exact ground truth",
          helpText("synth",
                   "Renders random scenes (textured ground and backdrop, moving spheres, boxes and panels)\n"
                   "seen by a moving rectified stereo rig, by ray casting, and writes per frame: left and\n"
                   "right images, the left view's disparity, forward and backward optical flow, and\n"
                   "stereo and flow occlusion maps, plus camera.json (intrinsics, baseline) and poses.txt.\n"
                   "The ground truth is exact; photometric effects (noise, exposure drift, highlights)\n"
                   "change only the images. The layout is described in video/synth/README.md. The output\n"
                   "directory appears only when complete.",
                   kOptions),
          run};
}

}  // namespace bidacl::cli
