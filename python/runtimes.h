#pragma once
#include <mutex>
#include <optional>
#include <string>

#include "cl/runtime.h"

namespace bidacl::python {

// The OpenCL runtime of a device for one call. Runtimes are made once per process and
// device selector and kept (kernels build once); one call at a time uses each, with the
// memory budget it asks for (max_memory in MB, as --max-memory), and its pool is trimmed
// when the call ends. Take it without the GIL: a call may wait for another thread's.
class RuntimeLease {
 public:
  RuntimeLease(const std::string& device, std::optional<double> maxMemoryMB);
  ~RuntimeLease();
  RuntimeLease(const RuntimeLease&) = delete;
  RuntimeLease& operator=(const RuntimeLease&) = delete;
  ocl::Runtime& runtime() { return *rt_; }

 private:
  ocl::Runtime* rt_;
  std::unique_lock<std::mutex> lock_;
};

}  // namespace bidacl::python
