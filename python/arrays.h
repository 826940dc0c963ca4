#pragma once
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>

#include "net/reference/host_tensor.h"
#include "video/input/array_source.h"

namespace bidacl::python {

namespace py = pybind11;

// A (T, H, W, 3) image array as the library reads it: uint8 stays uint8, anything else
// becomes float32 (on the uint8 scale); both C-contiguous. `keep` holds the converted
// array, which must outlive the view. Throws ValueError naming `name` for other shapes.
input::FrameArray frameArray(const py::object& images, const std::string& name, py::array& keep);

// A float32 C-contiguous array of `ndim` dimensions (checked, naming `name` and `layout`).
py::array_t<float> floatArray(const py::object& values, const std::string& name, int ndim, const char* layout);

// Frame t of a (T, ...) float32 array as a host tensor of `shape`.
ref::HostTensor frameOf(const py::array_t<float>& values, int t, ocl::Shape shape);

// A (T, H, W) or (T, H, W, C) result array, written by the library's sinks without the GIL.
py::array_t<float> resultArray(int frames, int height, int width, int channels = 1);

}  // namespace bidacl::python
