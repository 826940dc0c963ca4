#include "cl/buffer_pool.h"

#include <algorithm>
#include <vector>

#include "cl/error.h"

namespace bidacl::ocl {

DeviceBuffer::DeviceBuffer(BufferPool* pool, ::cl::Buffer buffer, size_t bytes)
    : pool_(pool), buffer_(std::move(buffer)), bytes_(bytes) {}

DeviceBuffer::~DeviceBuffer() {
  if (pool_) pool_->giveBack(this);
}

void DeviceBuffer::recordUse(const ::cl::Event& e) {
  std::lock_guard<std::mutex> lock(mutex_);
  // Keep only the events whose command has not completed: in a long in-order chain
  // the list stays short.
  lastUses_.erase(std::remove_if(lastUses_.begin(), lastUses_.end(),
                                 [](const ::cl::Event& ev) {
                                   cl_int status = CL_QUEUED;
                                   ev.getInfo(CL_EVENT_COMMAND_EXECUTION_STATUS, &status);
                                   return status == CL_COMPLETE;
                                 }),
                  lastUses_.end());
  lastUses_.push_back(e);
}

void DeviceBuffer::takeHazards(Events& waitList) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (hazards_.empty()) return;
  waitList.insert(waitList.end(), hazards_.begin(), hazards_.end());
  hazards_.clear();
}

BufferPool::BufferPool(::cl::Context context, std::string device)
    : context_(std::move(context)), device_(std::move(device)) {}

BufferPool::~BufferPool() = default;

std::shared_ptr<DeviceBuffer> BufferPool::acquire(size_t bytes) {
  const size_t rounded = std::max<size_t>(256, (bytes + 255) / 256 * 256);
  std::unique_lock<std::mutex> lock(mutex_);
  if (limit_ && stats_.inUse + rounded > limit_)
    throw ClError(CL_MEM_OBJECT_ALLOCATION_FAILURE, "clCreateBuffer", "", device_,
                  "allocating " + std::to_string(rounded) + " bytes with " + std::to_string(stats_.inUse) +
                      " in use would pass the memory limit of " + std::to_string(limit_) + " bytes");
  auto it = free_.find(rounded);
  if (it != free_.end()) {
    auto entry = std::move(it->second);
    free_.erase(it);
    stats_.reuses++;
    stats_.inUse += rounded;
    stats_.peakInUse = std::max(stats_.peakInUse, stats_.inUse);
    lock.unlock();
    auto b = std::make_shared<DeviceBuffer>(this, std::move(entry.first), rounded);
    b->hazards_ = std::move(entry.second);
    return b;
  }
  // A miss means the sizes in demand have changed (a new scale, window or image size).
  // Free buffers beyond a quarter of the bytes in use are then unlikely to be asked for soon,
  // and on host-memory devices (PoCL) they are process memory: the largest go back.
  std::vector<::cl::Buffer> evicted;
  while (!free_.empty() && stats_.reserved - stats_.inUse > stats_.inUse / 4) {
    const auto largest = std::prev(free_.end());
    stats_.reserved -= largest->first;
    evicted.push_back(std::move(largest->second.first));
    free_.erase(largest);
  }
  lock.unlock();
  evicted.clear();
  cl_int err = CL_SUCCESS;
  ::cl::Buffer buffer(context_, CL_MEM_READ_WRITE, rounded, nullptr, &err);
  if (err == CL_MEM_OBJECT_ALLOCATION_FAILURE || err == CL_OUT_OF_RESOURCES ||
      err == CL_OUT_OF_HOST_MEMORY || err == CL_INVALID_BUFFER_SIZE) {
    trim();
    buffer = ::cl::Buffer(context_, CL_MEM_READ_WRITE, rounded, nullptr, &err);
  }
  if (err != CL_SUCCESS)
    throw ClError(err, "clCreateBuffer", "", device_,
                  "allocating " + std::to_string(rounded) + " bytes with " +
                      std::to_string(stats().inUse) + " bytes in use");
  lock.lock();
  stats_.allocations++;
  stats_.inUse += rounded;
  stats_.reserved += rounded;
  stats_.peakInUse = std::max(stats_.peakInUse, stats_.inUse);
  stats_.peakReserved = std::max(stats_.peakReserved, stats_.reserved);
  lock.unlock();
  return std::make_shared<DeviceBuffer>(this, std::move(buffer), rounded);
}

void BufferPool::giveBack(DeviceBuffer* b) {
  Events uses;
  {
    std::lock_guard<std::mutex> bl(b->mutex_);
    uses = std::move(b->lastUses_);
    uses.insert(uses.end(), b->hazards_.begin(), b->hazards_.end());
  }
  std::lock_guard<std::mutex> lock(mutex_);
  stats_.inUse -= b->bytes_;
  free_.emplace(b->bytes_, std::make_pair(std::move(b->buffer_), std::move(uses)));
}

void BufferPool::trim() {
  std::multimap<size_t, std::pair<::cl::Buffer, Events>> dropped;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    dropped.swap(free_);
    for (const auto& kv : dropped) stats_.reserved -= kv.first;
  }
  // A dropped buffer may still be read by a pending command; OpenCL keeps the memory
  // alive until those commands finish, so releasing here is safe.
}

MemoryStats BufferPool::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

void BufferPool::setLimit(size_t bytes) {
  std::lock_guard<std::mutex> lock(mutex_);
  limit_ = bytes;
}

void BufferPool::resetPeak() {
  std::lock_guard<std::mutex> lock(mutex_);
  stats_.peakInUse = stats_.inUse;
  stats_.peakReserved = stats_.reserved;
}

}  // namespace bidacl::ocl
