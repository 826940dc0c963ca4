#pragma once
#include <exception>
#include <functional>
#include <stdexcept>
#include <string>

namespace bidacl::ocl {

// The symbolic name of an OpenCL status code ("CL_OUT_OF_RESOURCES").
const char* errorName(int code);

// An OpenCL call failed: names the call, the kernel (if any), the status and the device.
class ClError : public std::runtime_error {
 public:
  ClError(int code, const std::string& call, const std::string& kernel, const std::string& device,
          const std::string& detail = "");
  int code() const { return code_; }

 private:
  int code_;
};

// Whether e, or an exception nested inside it (std::throw_with_nested, at any depth),
// satisfies `test`: how callers find the ClError under a graph node's NodeError.
bool anyInChain(const std::exception& e, const std::function<bool(const std::exception&)>& test);

inline void check(int code, const char* call, const std::string& kernel = "",
                  const std::string& device = "") {
  if (code != 0) throw ClError(code, call, kernel, device);
}

}  // namespace bidacl::ocl
