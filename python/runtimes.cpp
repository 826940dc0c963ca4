#include "python/runtimes.h"

#include <map>
#include <memory>
#include <stdexcept>

namespace bidacl::python {
namespace {

struct Held {
  std::unique_ptr<ocl::Runtime> rt;
  std::mutex inUse;
};

// Never destroyed: an OpenCL runtime released during interpreter shutdown may outlive
// the driver it came from.
std::map<std::string, Held>& held() {
  static auto* all = new std::map<std::string, Held>;
  return *all;
}

Held& heldFor(const std::string& device) {
  static std::mutex mutex;
  std::lock_guard<std::mutex> lock(mutex);
  Held& h = held()[device];
  if (!h.rt) h.rt = std::make_unique<ocl::Runtime>(device);
  return h;
}

}  // namespace

RuntimeLease::RuntimeLease(const std::string& device, std::optional<double> maxMemoryMB) {
  if (maxMemoryMB && !(*maxMemoryMB > 0))
    throw std::invalid_argument("--max-memory must be a positive number of MB, got " + std::to_string(*maxMemoryMB));
  Held& h = heldFor(device);
  lock_ = std::unique_lock<std::mutex>(h.inUse);
  rt_ = h.rt.get();
  rt_->pool().setLimit(maxMemoryMB ? static_cast<size_t>(*maxMemoryMB * 1e6) : 0);
}

RuntimeLease::~RuntimeLease() { rt_->pool().trim(); }

}  // namespace bidacl::python
