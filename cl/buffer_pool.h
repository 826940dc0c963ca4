#pragma once
#include <cstddef>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "cl/opencl.h"

namespace bidacl::ocl {

class BufferPool;

// A device allocation owned by a tensor. When the last owner lets go, the buffer goes
// back to its pool together with the events of the launches that last used it, so
// that whoever reuses it first waits for them (reuse across queues is then safe).
class DeviceBuffer {
 public:
  DeviceBuffer(BufferPool* pool, ::cl::Buffer buffer, size_t bytes);
  ~DeviceBuffer();
  DeviceBuffer(const DeviceBuffer&) = delete;
  DeviceBuffer& operator=(const DeviceBuffer&) = delete;

  const ::cl::Buffer& buffer() const { return buffer_; }
  size_t bytes() const { return bytes_; }

  // Records that a launch used this buffer, and hands out (once) the events a first
  // use after reuse must wait for.
  void recordUse(const ::cl::Event& e);
  void takeHazards(Events& waitList);

 private:
  friend class BufferPool;
  BufferPool* pool_;
  ::cl::Buffer buffer_;
  size_t bytes_;
  std::mutex mutex_;
  Events lastUses_;
  Events hazards_;
};

struct MemoryStats {
  size_t inUse = 0;         // bytes held by live tensors
  size_t peakInUse = 0;
  size_t reserved = 0;      // bytes allocated from the driver (in use + free list)
  size_t peakReserved = 0;
  size_t allocations = 0;   // driver allocations made
  size_t reuses = 0;        // acquisitions served from the free list
};

class BufferPool {
 public:
  BufferPool(::cl::Context context, std::string device);
  ~BufferPool();
  // Sizes are rounded up to 256 bytes; a free buffer of the same rounded size is reused.
  // A miss first returns free buffers, largest first, while they exceed a quarter of the
  // bytes in use, so what the driver holds stays within 1.25 times the live bytes (plus
  // the new buffer).
  std::shared_ptr<DeviceBuffer> acquire(size_t bytes);
  // Frees every buffer on the free list (the driver's memory goes back).
  void trim();
  MemoryStats stats() const;
  void resetPeak();
  // Caps the bytes live tensors may hold (0: no cap): an acquisition beyond it fails as
  // an allocation failure would, so a run can be kept within a budget, or a smaller
  // device imitated.
  void setLimit(size_t bytes);

 private:
  friend class DeviceBuffer;
  void giveBack(DeviceBuffer* b);
  ::cl::Context context_;
  std::string device_;
  mutable std::mutex mutex_;
  std::multimap<size_t, std::pair<::cl::Buffer, Events>> free_;
  MemoryStats stats_;
  size_t limit_ = 0;
};

}  // namespace bidacl::ocl
