#include "cl/device.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <regex>
#include <stdexcept>

#include "cl/device_choice.h"
#include "cl/error.h"

namespace bidacl::ocl {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\0' || std::isspace(static_cast<unsigned char>(s.back()))))
    s.pop_back();
  return s;
}

std::string typeName(cl_device_type t) {
  if (t & CL_DEVICE_TYPE_GPU) return "GPU";
  if (t & CL_DEVICE_TYPE_CPU) return "CPU";
  if (t & CL_DEVICE_TYPE_ACCELERATOR) return "accelerator";
  return "other";
}

const char* kNoPlatform =
    "no OpenCL platform found. On Debian/Ubuntu install the CPU driver with "
    "'apt-get install pocl-opencl-icd' (or your GPU vendor's OpenCL ICD), then check with 'clinfo'";

std::string describe(const std::vector<DeviceInfo>& all) {
  std::string s;
  for (const auto& d : all)
    s += "\n  " + std::to_string(d.platformIndex) + ":" + std::to_string(d.deviceIndex) + "  " +
         d.name + " (" + d.platform + ")";
  return s;
}

}  // namespace

std::vector<DeviceInfo> listDevices() {
  std::vector<::cl::Platform> platforms;
  cl_int err = ::cl::Platform::get(&platforms);
  if (err == CL_PLATFORM_NOT_FOUND_KHR || platforms.empty()) throw std::runtime_error(kNoPlatform);
  check(err, "clGetPlatformIDs");
  std::vector<DeviceInfo> out;
  for (size_t p = 0; p < platforms.size(); ++p) {
    std::vector<::cl::Device> devices;
    err = platforms[p].getDevices(CL_DEVICE_TYPE_ALL, &devices);
    if (err == CL_DEVICE_NOT_FOUND) continue;
    check(err, "clGetDeviceIDs");
    for (size_t d = 0; d < devices.size(); ++d) {
      DeviceInfo info;
      info.platformIndex = static_cast<int>(p);
      info.deviceIndex = static_cast<int>(d);
      info.platform = trimmed(platforms[p].getInfo<CL_PLATFORM_NAME>());
      info.device = devices[d];
      info.name = trimmed(devices[d].getInfo<CL_DEVICE_NAME>());
      info.type = typeName(devices[d].getInfo<CL_DEVICE_TYPE>());
      info.driver = trimmed(devices[d].getInfo<CL_DRIVER_VERSION>());
      info.openclC = trimmed(devices[d].getInfo<CL_DEVICE_OPENCL_C_VERSION>());
      info.computeUnits = devices[d].getInfo<CL_DEVICE_MAX_COMPUTE_UNITS>();
      info.globalMemBytes = devices[d].getInfo<CL_DEVICE_GLOBAL_MEM_SIZE>();
      info.maxAllocBytes = devices[d].getInfo<CL_DEVICE_MAX_MEM_ALLOC_SIZE>();
      info.localMemBytes = devices[d].getInfo<CL_DEVICE_LOCAL_MEM_SIZE>();
      info.floatVectorWidth = devices[d].getInfo<CL_DEVICE_NATIVE_VECTOR_WIDTH_FLOAT>();
      info.fp16 = devices[d].getInfo<CL_DEVICE_EXTENSIONS>().find("cl_khr_fp16") != std::string::npos;
      out.push_back(std::move(info));
    }
  }
  if (out.empty()) throw std::runtime_error(kNoPlatform);
  return out;
}

DeviceInfo selectDevice(const std::string& selectorIn) {
  std::string selector = selectorIn;
  if (selector.empty()) {
    const char* env = std::getenv("BIDACL_DEVICE");
    if (env) selector = env;
  }
  auto all = listDevices();
  if (selector.empty()) {
    if (const DeviceInfo* d = defaultDevice(all)) return *d;
    throw std::runtime_error("only simulators among the OpenCL devices; name one with --device or BIDACL_DEVICE:" +
                             describe(all));
  }
  std::smatch m;
  static const std::regex indexForm(R"(^\s*(\d+)\s*:\s*(\d+)\s*$)");
  if (std::regex_match(selector, m, indexForm)) {
    int p = std::stoi(m[1]), d = std::stoi(m[2]);
    for (const auto& info : all)
      if (info.platformIndex == p && info.deviceIndex == d) return info;
    throw std::runtime_error("device selector '" + selector + "': no device " + selector +
                             "; available:" + describe(all));
  }
  const std::string needle = lower(selector);
  for (const auto& info : all)
    if (lower(info.name).find(needle) != std::string::npos ||
        lower(info.platform).find(needle) != std::string::npos)
      return info;
  throw std::runtime_error("device selector '" + selector + "' matches no device name; available:" +
                           describe(all));
}

}  // namespace bidacl::ocl
