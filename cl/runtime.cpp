#include "cl/runtime.h"

#include <cstdlib>
#include <stdexcept>

namespace bidacl::ocl {

size_t roundUp(size_t n, size_t multiple) { return (n + multiple - 1) / multiple * multiple; }

void Queue::flush() { check(queue.flush(), "clFlush", "", runtime->device().name); }
void Queue::finish() { check(queue.finish(), "clFinish", "", runtime->device().name); }

namespace {
std::logic_error argCountError(const std::string& kernel, cl_uint expected, const std::string& bound) {
  return std::logic_error("kernel '" + kernel + "' takes " + std::to_string(expected) + " arguments, " + bound +
                          " were bound");
}
}  // namespace

void Kernel::checkArgCount(cl_uint bound) const {
  if (bound != entry_->numArgs) throw argCountError(entry_->name, entry_->numArgs, std::to_string(bound));
}

void Kernel::setArg(cl_uint index, size_t size, const void* value) const {
  if (index >= entry_->numArgs) throw argCountError(entry_->name, entry_->numArgs, "more");
  check(clSetKernelArg(entry_->kernel(), index, size, value), "clSetKernelArg", entry_->name,
        entry_->device);
}

::cl::Event Kernel::enqueue(Queue& q, Range global, Range local, const Events& waits,
                            const std::vector<DeviceBuffer*>& used) const {
  size_t g[3], l[3];
  for (int i = 0; i < 3; ++i) {
    l[i] = local.dims[i];
    g[i] = roundUp(global.dims[i], l[i]);
    if (global.dims[i] == 0)
      throw std::invalid_argument("kernel '" + entry_->name + "' launched with an empty range");
  }
  const int rank = std::max(global.rank, local.rank);
  std::vector<cl_event> w;
  w.reserve(waits.size());
  for (const auto& e : waits) w.push_back(e());
  cl_event ev = nullptr;
  check(clEnqueueNDRangeKernel(q.queue(), entry_->kernel(), rank, nullptr, g, l,
                               static_cast<cl_uint>(w.size()), w.empty() ? nullptr : w.data(), &ev),
        "clEnqueueNDRangeKernel", entry_->name, entry_->device);
  ::cl::Event event(ev);
  for (auto* b : used) b->recordUse(event);
  RecordLaunches::record(entry_->name, q.index, event);
  return event;
}

Runtime::Runtime(const std::string& selector, int queues) : device_(selectDevice(selector)) {
  if (const char* plans = std::getenv("BIDACL_PLAN_AS"); plans && *plans) {
    if (std::string(plans) != "GPU" && std::string(plans) != "CPU")
      throw std::invalid_argument(std::string("BIDACL_PLAN_AS='") + plans + "': expected GPU or CPU");
    device_.type = plans;
  }
  cl_int err = CL_SUCCESS;
  context_ = ::cl::Context(device_.device, nullptr, nullptr, nullptr, &err);
  check(err, "clCreateContext", "", device_.name);
  auto makeQueue = [&](int index) {
    auto q = std::make_unique<Queue>();
    q->queue = ::cl::CommandQueue(context_, device_.device, CL_QUEUE_PROFILING_ENABLE, &err);
    check(err, "clCreateCommandQueue", "", device_.name);
    q->index = index;
    q->runtime = this;
    return q;
  };
  for (int i = 0; i < std::max(1, queues); ++i) queues_.push_back(makeQueue(i));
  transfer_ = makeQueue(-1);
  pool_ = std::make_unique<BufferPool>(context_, device_.name);
  programs_ = std::make_unique<ProgramCache>(context_, device_.device, device_.name);
}

Kernel Runtime::kernel(const std::string& program, const std::string& name, const std::string& options) {
  const std::string key = program + "\n" + name + "\n" + options;
  std::lock_guard<std::mutex> lock(kernelMutex_);
  auto it = kernels_.find(key);
  if (it != kernels_.end()) return Kernel(it->second);
  const ::cl::Program& p = programs_->get(program, options);
  auto entry = std::make_shared<Kernel::Entry>();
  cl_int err = CL_SUCCESS;
  entry->kernel = ::cl::Kernel(p, name.c_str(), &err);
  check(err, "clCreateKernel", name + " (program " + program + ")", device_.name);
  entry->name = name;
  entry->device = device_.name;
  // Queried once per kernel: every launch then checks what it bound against it.
  check(clGetKernelInfo(entry->kernel(), CL_KERNEL_NUM_ARGS, sizeof(cl_uint), &entry->numArgs, nullptr),
        "clGetKernelInfo", name, device_.name);
  kernels_.emplace(key, entry);
  return Kernel(entry);
}

namespace {
thread_local std::vector<LaunchRecord>* launchSink = nullptr;
}

RecordLaunches::RecordLaunches(std::vector<LaunchRecord>* sink) : previous_(launchSink) { launchSink = sink; }
RecordLaunches::~RecordLaunches() { launchSink = previous_; }

void RecordLaunches::record(const std::string& kernel, int queue, const ::cl::Event& e) {
  if (launchSink) launchSink->push_back({kernel, queue, e});
}

}  // namespace bidacl::ocl
