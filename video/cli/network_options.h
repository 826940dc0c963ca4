#pragma once
#include <functional>
#include <string>
#include <vector>

#include "cl/runtime.h"

#include "video/cli/args.h"
#include "video/pipeline/network_settings.h"

namespace bidacl::cli {

// The options of the network methods, shared by run, stabilize and flow.
std::vector<Option> networkOptions();
// Reads them. Throws naming the option for values out of range or options that exclude each other.
pipeline::NetworkSettings networkSettings(const Args& args);

// Calls attempt(window); when the device runs out of memory (or of the --max-memory
// budget), says so on stderr and calls it again with half the window
// (pipeline::smallerWindow), down to `minimum`; then fails naming the window. Each
// attempt starts its outputs over.
void retryWithSmallerWindows(const std::string& command, ocl::Runtime& rt, int window, int frames, int minimum,
                             const std::function<void(int window)>& attempt);

}  // namespace bidacl::cli
