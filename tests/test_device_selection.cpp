// The default device: the first GPU, else the first CPU device; a simulator only by name.
#include <doctest/doctest.h>

#include <algorithm>

#include "cl/device_choice.h"

using namespace bidacl;

namespace {
ocl::DeviceInfo device(const std::string& platform, const std::string& name, const std::string& type) {
  ocl::DeviceInfo d;
  d.platform = platform;
  d.name = name;
  d.type = type;
  return d;
}
const ocl::DeviceInfo kOclgrind = device("Oclgrind", "Oclgrind Simulator", "GPU");
const ocl::DeviceInfo kPocl = device("Portable Computing Language", "cpu-haswell-AMD EPYC", "CPU");
const ocl::DeviceInfo kGpu = device("AMD Accelerated Parallel Processing", "gfx1030", "GPU");
const ocl::DeviceInfo kFpga = device("Intel(R) FPGA Emulation Platform", "Intel(R) FPGA Emulation Device", "accelerator");
}  // namespace

TEST_CASE("the default device is the first GPU, else the first CPU device, never a simulator") {
  CHECK(ocl::defaultDevice({kPocl, kGpu})->name == kGpu.name);
  CHECK(ocl::defaultDevice({kOclgrind, kPocl, kGpu})->name == kGpu.name);
  CHECK(ocl::defaultDevice({kOclgrind, kPocl})->name == kPocl.name);
  CHECK(ocl::defaultDevice({kFpga, kPocl})->name == kPocl.name);
  CHECK(ocl::defaultDevice({kOclgrind, kFpga})->name == kFpga.name);
  CHECK(ocl::isSimulator(kOclgrind));
  CHECK_FALSE(ocl::isSimulator(kGpu));
}

TEST_CASE("with only a simulator there is no default") { CHECK(ocl::defaultDevice({kOclgrind}) == nullptr); }

TEST_CASE("a simulator is chosen when named") {
  // Under `oclgrind` the simulator is the only device (its library stands in for the ICD
  // loader): the default is refused with the devices to name, the name selects it.
  const auto all = ocl::listDevices();
  const bool onlySimulators = std::all_of(all.begin(), all.end(), ocl::isSimulator);
  if (!onlySimulators) return;
  CHECK_THROWS_WITH_AS(ocl::selectDevice(""), doctest::Contains("--device"), std::runtime_error);
  CHECK(ocl::isSimulator(ocl::selectDevice("oclgrind")));
}
