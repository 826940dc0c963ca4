#include "cl/error.h"

#include "cl/opencl.h"

namespace bidacl::ocl {

const char* errorName(int code) {
  switch (code) {
#define BIDACL_CASE(x) \
  case x:              \
    return #x;
    BIDACL_CASE(CL_SUCCESS)
    BIDACL_CASE(CL_DEVICE_NOT_FOUND)
    BIDACL_CASE(CL_DEVICE_NOT_AVAILABLE)
    BIDACL_CASE(CL_COMPILER_NOT_AVAILABLE)
    BIDACL_CASE(CL_MEM_OBJECT_ALLOCATION_FAILURE)
    BIDACL_CASE(CL_OUT_OF_RESOURCES)
    BIDACL_CASE(CL_OUT_OF_HOST_MEMORY)
    BIDACL_CASE(CL_PROFILING_INFO_NOT_AVAILABLE)
    BIDACL_CASE(CL_MEM_COPY_OVERLAP)
    BIDACL_CASE(CL_IMAGE_FORMAT_MISMATCH)
    BIDACL_CASE(CL_IMAGE_FORMAT_NOT_SUPPORTED)
    BIDACL_CASE(CL_BUILD_PROGRAM_FAILURE)
    BIDACL_CASE(CL_MAP_FAILURE)
    BIDACL_CASE(CL_MISALIGNED_SUB_BUFFER_OFFSET)
    BIDACL_CASE(CL_EXEC_STATUS_ERROR_FOR_EVENTS_IN_WAIT_LIST)
    BIDACL_CASE(CL_COMPILE_PROGRAM_FAILURE)
    BIDACL_CASE(CL_LINKER_NOT_AVAILABLE)
    BIDACL_CASE(CL_LINK_PROGRAM_FAILURE)
    BIDACL_CASE(CL_DEVICE_PARTITION_FAILED)
    BIDACL_CASE(CL_KERNEL_ARG_INFO_NOT_AVAILABLE)
    BIDACL_CASE(CL_INVALID_VALUE)
    BIDACL_CASE(CL_INVALID_DEVICE_TYPE)
    BIDACL_CASE(CL_INVALID_PLATFORM)
    BIDACL_CASE(CL_INVALID_DEVICE)
    BIDACL_CASE(CL_INVALID_CONTEXT)
    BIDACL_CASE(CL_INVALID_QUEUE_PROPERTIES)
    BIDACL_CASE(CL_INVALID_COMMAND_QUEUE)
    BIDACL_CASE(CL_INVALID_HOST_PTR)
    BIDACL_CASE(CL_INVALID_MEM_OBJECT)
    BIDACL_CASE(CL_INVALID_IMAGE_FORMAT_DESCRIPTOR)
    BIDACL_CASE(CL_INVALID_IMAGE_SIZE)
    BIDACL_CASE(CL_INVALID_SAMPLER)
    BIDACL_CASE(CL_INVALID_BINARY)
    BIDACL_CASE(CL_INVALID_BUILD_OPTIONS)
    BIDACL_CASE(CL_INVALID_PROGRAM)
    BIDACL_CASE(CL_INVALID_PROGRAM_EXECUTABLE)
    BIDACL_CASE(CL_INVALID_KERNEL_NAME)
    BIDACL_CASE(CL_INVALID_KERNEL_DEFINITION)
    BIDACL_CASE(CL_INVALID_KERNEL)
    BIDACL_CASE(CL_INVALID_ARG_INDEX)
    BIDACL_CASE(CL_INVALID_ARG_VALUE)
    BIDACL_CASE(CL_INVALID_ARG_SIZE)
    BIDACL_CASE(CL_INVALID_KERNEL_ARGS)
    BIDACL_CASE(CL_INVALID_WORK_DIMENSION)
    BIDACL_CASE(CL_INVALID_WORK_GROUP_SIZE)
    BIDACL_CASE(CL_INVALID_WORK_ITEM_SIZE)
    BIDACL_CASE(CL_INVALID_GLOBAL_OFFSET)
    BIDACL_CASE(CL_INVALID_EVENT_WAIT_LIST)
    BIDACL_CASE(CL_INVALID_EVENT)
    BIDACL_CASE(CL_INVALID_OPERATION)
    BIDACL_CASE(CL_INVALID_GL_OBJECT)
    BIDACL_CASE(CL_INVALID_BUFFER_SIZE)
    BIDACL_CASE(CL_INVALID_MIP_LEVEL)
    BIDACL_CASE(CL_INVALID_GLOBAL_WORK_SIZE)
    BIDACL_CASE(CL_INVALID_PROPERTY)
    BIDACL_CASE(CL_INVALID_IMAGE_DESCRIPTOR)
    BIDACL_CASE(CL_INVALID_COMPILER_OPTIONS)
    BIDACL_CASE(CL_INVALID_LINKER_OPTIONS)
    BIDACL_CASE(CL_INVALID_DEVICE_PARTITION_COUNT)
    BIDACL_CASE(CL_PLATFORM_NOT_FOUND_KHR)
#undef BIDACL_CASE
    default:
      return "unknown OpenCL error";
  }
}

namespace {
std::string message(int code, const std::string& call, const std::string& kernel,
                    const std::string& device, const std::string& detail) {
  std::string m = call + " failed: " + errorName(code) + " (" + std::to_string(code) + ")";
  if (!kernel.empty()) m += ", kernel '" + kernel + "'";
  if (!device.empty()) m += ", device '" + device + "'";
  if (!detail.empty()) m += "\n" + detail;
  return m;
}
}  // namespace

ClError::ClError(int code, const std::string& call, const std::string& kernel,
                 const std::string& device, const std::string& detail)
    : std::runtime_error(message(code, call, kernel, device, detail)), code_(code) {}

bool anyInChain(const std::exception& e, const std::function<bool(const std::exception&)>& test) {
  if (test(e)) return true;
  try {
    std::rethrow_if_nested(e);
  } catch (const std::exception& inner) {
    return anyInChain(inner, test);
  } catch (...) {
  }
  return false;
}

}  // namespace bidacl::ocl
