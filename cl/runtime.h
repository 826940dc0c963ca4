#pragma once
#include <memory>
#include <mutex>
#include <string>
#include <type_traits>
#include <vector>

#include "cl/buffer_pool.h"
#include "cl/device.h"
#include "cl/error.h"
#include "cl/program_cache.h"
#include "cl/tensor.h"

namespace bidacl::ocl {

class Runtime;

// One in-order command queue with profiling enabled. Work on different queues is
// ordered only through events.
struct Queue {
  ::cl::CommandQueue queue;
  int index = 0;
  Runtime* runtime = nullptr;
  void flush();
  void finish();
};

// A global (or local) NDRange of 1 to 3 dimensions.
struct Range {
  size_t dims[3] = {1, 1, 1};
  int rank = 1;
  Range(size_t x) : dims{x, 1, 1}, rank(1) {}
  Range(size_t x, size_t y) : dims{x, y, 1}, rank(2) {}
  Range(size_t x, size_t y, size_t z) : dims{x, y, z}, rank(3) {}
};

// One launch as the profiler saw it.
struct LaunchRecord {
  std::string kernel;
  int queue = 0;
  ::cl::Event event;
};

// While one of these lives, every launch this thread enqueues is appended to `sink`
// (how the graph executor and the benchmarks attribute kernels to their nodes).
class RecordLaunches {
 public:
  explicit RecordLaunches(std::vector<LaunchRecord>* sink);
  ~RecordLaunches();
  RecordLaunches(const RecordLaunches&) = delete;
  RecordLaunches& operator=(const RecordLaunches&) = delete;
  static void record(const std::string& kernel, int queue, const ::cl::Event& e);

 private:
  std::vector<LaunchRecord>* previous_;
};

// A struct a kernel takes by value. Specialise to true beside static_asserts that pin
// the struct's size and offsets to those of its OpenCL C declaration.
template <class T>
struct IsKernelStruct : std::false_type {};

// A kernel of one built program. Arguments are bound in order at launch; a Tensor
// binds two arguments, its buffer and its element offset (int). The number bound must
// be the kernel's (CL_KERNEL_NUM_ARGS), else the launch throws std::logic_error before
// anything is enqueued. Launches of one kernel object from several threads are
// serialised, since OpenCL kernel arguments are shared state.
class Kernel {
 public:
  Kernel() = default;
  const std::string& name() const { return entry_->name; }

  template <class... A>
  ::cl::Event launch(Queue& q, Range global, Range local, const Events& wait, const A&... args) const {
    std::lock_guard<std::mutex> lock(entry_->mutex);
    Events waits = wait;
    std::vector<DeviceBuffer*> used;
    cl_uint index = 0;
    (bind(index, waits, used, args), ...);
    checkArgCount(index);
    return enqueue(q, global, local, waits, used);
  }

 private:
  friend class Runtime;
  struct Entry {
    ::cl::Kernel kernel;
    std::string name;
    std::string device;
    cl_uint numArgs = 0;
    std::mutex mutex;
  };
  explicit Kernel(std::shared_ptr<Entry> e) : entry_(std::move(e)) {}

  // Throws std::logic_error unless `bound` is the kernel's argument count; setArg
  // throws it for an index past the count.
  void checkArgCount(cl_uint bound) const;
  void setArg(cl_uint index, size_t size, const void* value) const;
  void bind(cl_uint& index, Events& waits, std::vector<DeviceBuffer*>& used, const Tensor& t) const {
    cl_mem mem = t.buffer()();
    setArg(index++, sizeof(cl_mem), &mem);
    cl_int off = static_cast<cl_int>(t.offset());
    setArg(index++, sizeof(cl_int), &off);
    t.storage().takeHazards(waits);
    used.push_back(&t.storage());
  }
  template <class T>
  void bind(cl_uint& index, Events&, std::vector<DeviceBuffer*>&, const T& v) const {
    static_assert(std::is_same_v<T, cl_int> || std::is_same_v<T, cl_float> || std::is_same_v<T, cl_uint> ||
                      IsKernelStruct<T>::value,
                  "kernel scalars are cl_int, cl_uint or cl_float (cast explicitly), structs IsKernelStruct");
    setArg(index++, sizeof(T), &v);
  }
  ::cl::Event enqueue(Queue& q, Range global, Range local, const Events& waits,
                      const std::vector<DeviceBuffer*>& used) const;
  std::shared_ptr<Entry> entry_;
};

// The device, its context, a few in-order queues, the program cache and the buffer pool.
// BIDACL_PLAN_AS=GPU (or CPU) in the environment when a Runtime is made sets the device
// type its ops choose their plans for, held as device().type: the GPU plans then run on
// a CPU driver, to be checked there against the CPU plans.
class Runtime {
 public:
  explicit Runtime(const std::string& selector = "", int queues = 3);
  Runtime(const Runtime&) = delete;
  Runtime& operator=(const Runtime&) = delete;

  const DeviceInfo& device() const { return device_; }
  const ::cl::Context& context() const { return context_; }
  Queue& queue(int i = 0) { return *queues_.at(i); }
  int queueCount() const { return static_cast<int>(queues_.size()); }
  // A queue of its own for host↔device transfers made by host threads (the graph's host
  // nodes). It must not be shared with device work: on an in-order queue a transfer
  // would wait behind kernels that wait for the very host node making it.
  Queue& transfer() { return *transfer_; }
  BufferPool& pool() { return *pool_; }
  ProgramCache& programs() { return *programs_; }

  // The kernel `name` of kernels/<program>.cl built with `options` (cached).
  Kernel kernel(const std::string& program, const std::string& name, const std::string& options = "");

 private:
  DeviceInfo device_;
  ::cl::Context context_;
  std::vector<std::unique_ptr<Queue>> queues_;
  std::unique_ptr<Queue> transfer_;
  std::unique_ptr<BufferPool> pool_;
  std::unique_ptr<ProgramCache> programs_;
  std::mutex kernelMutex_;
  std::map<std::string, std::shared_ptr<Kernel::Entry>> kernels_;
};

// Global size rounded up to a multiple of the local size (PoCL has no non-uniform
// work-groups), so kernels check their bounds.
size_t roundUp(size_t n, size_t multiple);

}  // namespace bidacl::ocl
