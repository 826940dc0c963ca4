#include "cl/device_choice.h"

#include <algorithm>
#include <cctype>
#include <string>

namespace bidacl::ocl {

bool isSimulator(const DeviceInfo& d) {
  std::string s = d.platform + " " + d.name;
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s.find("oclgrind") != std::string::npos;
}

const DeviceInfo* defaultDevice(const std::vector<DeviceInfo>& all) {
  for (const char* type : {"GPU", "CPU"})
    for (const auto& d : all)
      if (d.type == type && !isSimulator(d)) return &d;
  for (const auto& d : all)
    if (!isSimulator(d)) return &d;
  return nullptr;
}

}  // namespace bidacl::ocl
