#pragma once
#include <functional>
#include <optional>
#include <string>

#include "cl/runtime.h"
#include "video/input/stereo_source.h"
#include "video/pipeline/network_settings.h"
#include "video/pipeline/run_report.h"

namespace bidacl::pipeline {

// What `bidacl run` (and bidacl.run from Python) asks of a method. Unset values are the
// method's defaults; a value that does not apply to the method is refused, naming the
// option as the command line spells it.
struct RunSettings {
  std::string method = "sgbm+filter";
  NetworkSettings network;              // the network methods
  std::optional<int> chunk, lookahead;  // sgbm+filter (ClassicOptions' defaults)
  bool causal = false;                  // sgbm+filter
  bool confidence = false;              // sgbm and sgbm+filter: the per-pixel confidence
};

// The methods of `bidacl run`, comma-separated, and a check that names them all when
// `method` is not one of them.
std::string methodNames();
void checkMethod(const std::string& method);
// Refuses the settings that do not fit the method or do nothing for it, naming the option
// (runMethod checks them too; the CLI calls this before it reads any input).
void checkSettings(const RunSettings& settings);

// Where one attempt of a run delivers its frames (positive disparities at the
// processing resolution, called from worker threads). `confidence` is set when
// RunSettings::confidence is.
struct RunAttempt {
  FrameSink frames;
  std::function<void(int index, const ref::HostTensor& confidence)> confidence;
};
// A run that runs out of device memory (or of the pool's budget) starts over with half
// the chunk or window: `start` is called before each attempt and gives it fresh outputs,
// so nothing of a failed attempt is kept; `retrying` hears why ("the device ran out of
// memory; retrying with --window 4").
struct RunCallbacks {
  std::function<RunAttempt()> start;
  std::function<void(const std::string& note)> retrying;
};

// Runs settings.method over every frame of `source`, retrying as above, and returns the
// report of the attempt that completed. Throws naming the option or checkpoint at fault.
RunReport runMethod(ocl::Runtime& rt, input::StereoSource& source, const RunSettings& settings,
                    const RunCallbacks& callbacks);

// Calls attempt(window); when the device runs out of memory, tells `retrying` and calls
// it again with half the window (smallerWindow), down to `minimum`; then fails naming
// the window.
void retryWithSmallerWindows(ocl::Runtime& rt, int window, int frames, int minimum,
                             const std::function<void(int window)>& attempt,
                             const std::function<void(const std::string& note)>& retrying);

}  // namespace bidacl::pipeline
