#pragma once
#include <string>
#include <vector>

#include "video/cli/args.h"
#include "video/pipeline/network_settings.h"

namespace bidacl::cli {

// The options of the network methods, shared by run, stabilize and flow.
std::vector<Option> networkOptions();
// Reads them (the parser has refused values out of range and options that exclude each other).
pipeline::NetworkSettings networkSettings(const Args& args);

}  // namespace bidacl::cli
