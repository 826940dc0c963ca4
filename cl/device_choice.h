#pragma once
#include <vector>

#include "cl/device.h"

namespace bidacl::ocl {

// A simulator (Oclgrind): it interprets every work-item, a thousand times slower than a
// CPU driver, so it is a checking tool, chosen only when named.
bool isSimulator(const DeviceInfo& d);

// The default device among `all`: the first GPU, else the first CPU device, else the
// first other device, never a simulator; null when only simulators remain.
const DeviceInfo* defaultDevice(const std::vector<DeviceInfo>& all);

}  // namespace bidacl::ocl
