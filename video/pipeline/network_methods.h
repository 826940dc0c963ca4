#pragma once
#include <memory>
#include <string>
#include <vector>

#include "video/input/stereo_source.h"
#include "video/pipeline/network_pipeline.h"
#include "video/pipeline/network_settings.h"

namespace bidacl::pipeline {

// A network method with its networks built, ready to run over any number of frames.
class NetworkMethodRun {
 public:
  virtual ~NetworkMethodRun() = default;
  // How frame f of the source becomes the stages' input.
  virtual FrameLoader loader(input::StereoSource& source) const = 0;
  // The stages over `frames` frames of height × width, with windows of `window` frames
  // (BiDAStereo: 0 = one window of the whole sequence; per-frame methods: the frames a
  // graph holds).
  virtual NetworkStages stages(int frames, int height, int width, int window) const = 0;
};

// A method of `bidacl run` built on networks.
struct NetworkMethod {
  const char* name;
  const char* summary;
  int defaultIters;   // of the per-frame or video network
  int defaultWindow;
  int minimumWindow;  // the smallest window an out-of-memory retry may use
  // Builds the networks (settings.iters already resolved); throws naming a checkpoint
  // that does not fit.
  std::unique_ptr<NetworkMethodRun> (*build)(ocl::Runtime& rt, const NetworkSettings& settings);
  int minimumIters = 1;  // BiDAStereo's cascade refines at two scales: 2
};

// The network methods, in the order `bidacl run --help` lists them; each is added here
// as its networks land in net/ (network_methods.cpp).
const std::vector<NetworkMethod>& networkMethods();
const NetworkMethod* findNetworkMethod(const std::string& name);

// The window a run that ran out of device memory retries with: half of it (of the
// frames when it covers them all: window 0 or longer than the video), or 0 when that
// is below `minimum`.
int smallerWindow(int window, int frames, int minimum);

}  // namespace bidacl::pipeline
