#pragma once
#include <functional>
#include <string>
#include <vector>

#include "cl/runtime.h"
#include "net/reference/host_tensor.h"
#include "video/input/stereo_source.h"
#include "video/pipeline/network_settings.h"

namespace bidacl::eval {

// What a method gets besides its input: the device (created on first use, so scoring
// saved predictions needs none), the network options the user gave (weights,
// iterations, window; as bidacl run takes them), and a callback per finished frame
// (progress; called from worker threads).
struct MethodContext {
  std::function<ocl::Runtime&()> runtime;
  pipeline::NetworkSettings network;
  std::function<void()> frameDone;
};

// Runs a method over a whole stereo video: T,1,H,W positive disparities in pixels at the
// source's resolution, frame t at t.
using MethodRun = std::function<ref::HostTensor(const MethodContext& context, input::StereoSource& source)>;

struct Method {
  const char* name;
  const char* summary;
  MethodRun run;
};

// Every method `bidacl eval --method` can run, in the order `--help` lists them: the
// classic ones, then every network method of bidacl run (pipeline::networkMethods).
const std::vector<Method>& methods();
// Throws std::invalid_argument listing the available methods when `name` is not one.
const Method& findMethod(const std::string& name);

}  // namespace bidacl::eval
