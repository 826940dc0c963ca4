#pragma once
#include <string>
#include <vector>

#include "cl/opencl.h"

namespace bidacl::ocl {

struct DeviceInfo {
  int platformIndex = 0;
  int deviceIndex = 0;
  std::string platform;
  std::string name;
  std::string type;  // "GPU", "CPU", "accelerator", "other"; a Runtime's: what its ops plan for
  std::string driver;
  std::string openclC;
  unsigned computeUnits = 0;
  unsigned long long globalMemBytes = 0;
  unsigned long long maxAllocBytes = 0;
  unsigned long long localMemBytes = 0;
  unsigned floatVectorWidth = 0;  // CL_DEVICE_NATIVE_VECTOR_WIDTH_FLOAT: 8 on AVX2, 16 on AVX-512
  bool fp16 = false;
  ::cl::Device device;
};

// Every device of every platform. Throws with installation advice when there is none.
std::vector<DeviceInfo> listDevices();

// Picks a device. selector: "" = BIDACL_DEVICE from the environment, else the default
// (first GPU, else the first CPU device, never a simulator: cl/device_choice.h); "P:D" =
// platform P, device D; anything else = a case-insensitive substring of the device or
// platform name.
DeviceInfo selectDevice(const std::string& selector = "");

}  // namespace bidacl::ocl
