#include "video/pipeline/stabilizer_run.h"

#include <stdexcept>

#include "net/bidastabilizer/bida_stabilizer.h"
#include "video/pipeline/stabilizer_stages.h"

namespace bidacl::pipeline {

RunReport runStabilizer(ocl::Runtime& rt, int frames, int height, int width, const FrameLoader& load,
                        const StabilizeSettings& settings, const RunCallbacks& callbacks) {
  if (settings.window < 3)
    throw std::invalid_argument("--window must hold at least 3 frames, got " + std::to_string(settings.window));
  const auto stabilizer = loadNetwork<net::BiDAStabilizer>(rt, settings.weights, "bidastabilizer");
  RunReport report;
  retryWithSmallerWindows(
      rt, settings.window, frames, 3,
      [&](int w) {
        NetworkStages stages;
        stages.usesRight = false;
        stages.loadsDisparity = true;
        stages.plan = net::stabilizerWindows(frames, w);
        addStabilizer(stages, rt, *stabilizer, height, width);
        NetworkRunOptions o;
        o.frames = callbacks.start().frames;
        report = runNetwork(rt, height, width, load, stages, o);
      },
      callbacks.retrying);
  return report;
}

}  // namespace bidacl::pipeline
