#include "python/progress_relay.h"

#include <stdexcept>

namespace bidacl::python {

void ProgressRelay::start() {
  std::lock_guard<std::mutex> lock(mutex_);
  count_ = 0;
}

void ProgressRelay::advance() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (raised_) throw std::runtime_error("stopped by the progress callback");
  ++count_;
  py::gil_scoped_acquire gil;
  try {
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    if (!callback_.is_none()) callback_(count_, total_);
  } catch (py::error_already_set& e) {
    raised_ = std::move(e);
    throw std::runtime_error("stopped by the progress callback");
  }
}

void ProgressRelay::warn(const std::string& note) {
  std::lock_guard<std::mutex> lock(mutex_);
  py::gil_scoped_acquire gil;
  if (PyErr_WarnEx(PyExc_RuntimeWarning, note.c_str(), 1) == 0) return;
  raised_.emplace();  // the warning filter made it an error
  throw std::runtime_error("stopped by a warning filter");
}

}  // namespace bidacl::python
