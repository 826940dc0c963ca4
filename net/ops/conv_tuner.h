#pragma once
#include <functional>
#include <string>
#include <vector>

#include "cl/device.h"
#include "net/ops/conv_plan.h"

namespace bidacl::ops {

// How a GPU-typed device's convolution plans are chosen, from BIDACL_CONV_TUNE:
//   unset               measure where the device is a GPU in hardware (not a simulator
//                       such as Oclgrind, not a CPU driver planning as a GPU), else off;
//   measure             time the candidates of a shape class on its first use on a
//                       device and keep the winner in the cache file;
//   off                 gpuDefault's deterministic choice, the cache neither read nor
//                       written (reproducible runs and tests);
//   a path name         (direct, depthwise, generic, tiled) its first candidate, else
//                       the deterministic choice.
// CPU devices keep their fixed, measured plans (choosePlan) whatever this says.
struct TuneMode {
  enum class Kind { Auto, Measure, Off, Path };
  Kind kind = Kind::Auto;
  ConvPlan::Path path = ConvPlan::Path::Direct;
};
// Throws std::invalid_argument naming BIDACL_CONV_TUNE for any other value.
TuneMode tuneMode();

// The cache: BIDACL_CONV_CACHE, else $XDG_CACHE_HOME/bidacl/conv-plans.tsv, else
// ~/.cache/bidacl/conv-plans.tsv. One line per (device, driver, shape class): the
// winner as encodePlan writes it, then the times that chose it.
std::string tuneCachePath();

// The plan for shapeClass on `device` (keyed by its name and driver version), one of
// `candidates`: the cached winner, else (measuring) the fastest by `seconds` (one
// launch; interleaved rounds, the median of each), stored in the cache; else fallback.
// A cached plan that is no longer a candidate is measured again. Candidates whose
// launch throws are left out; if all do, the first error propagates.
ConvPlan tunedPlan(const ocl::DeviceInfo& device, const std::string& shapeClass,
                   const std::vector<ConvPlan>& candidates, const ConvPlan& fallback,
                   const std::function<double(const ConvPlan&)>& seconds);

}  // namespace bidacl::ops
