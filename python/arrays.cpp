#include "python/arrays.h"

#include <algorithm>
#include <stdexcept>

namespace bidacl::python {
namespace {

std::string shapeText(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t d = 0; d < a.ndim(); ++d) s += (d ? ", " : "") + std::to_string(a.shape(d));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

}  // namespace

input::FrameArray frameArray(const py::object& images, const std::string& name, py::array& keep) {
  const auto any = py::array::ensure(images);
  if (!any) throw py::type_error(name + " must be a NumPy array of (T, H, W, 3) RGB frames");
  if (any.ndim() != 4 || any.shape(3) != 3)
    throw std::invalid_argument(name + " must be (T, H, W, 3) RGB frames, got shape " + shapeText(any));
  input::FrameArray a;
  if (any.dtype().is(py::dtype::of<std::uint8_t>())) {
    auto bytes = py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>::ensure(any);
    a.bytes = bytes.data();
    keep = bytes;
  } else {
    auto floats = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(any);
    if (!floats) throw py::type_error(name + ": frames of dtype " + py::str(any.dtype()).cast<std::string>() +
                                      " cannot be read as float32");
    a.floats = floats.data();
    keep = floats;
  }
  a.frames = static_cast<int>(any.shape(0));
  a.height = static_cast<int>(any.shape(1));
  a.width = static_cast<int>(any.shape(2));
  a.name = name;
  return a;
}

py::array_t<float> floatArray(const py::object& values, const std::string& name, int ndim, const char* layout) {
  auto a = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(values);
  if (!a) throw py::type_error(name + " must be a NumPy array " + layout);
  if (a.ndim() != ndim) throw std::invalid_argument(name + " must be " + layout + ", got shape " + shapeText(a));
  return a;
}

ref::HostTensor frameOf(const py::array_t<float>& values, int t, ocl::Shape shape) {
  ref::HostTensor h(std::move(shape));
  const float* first = values.data() + static_cast<size_t>(t) * h.data.size();
  std::copy(first, first + h.data.size(), h.data.begin());
  return h;
}

py::array_t<float> resultArray(int frames, int height, int width, int channels) {
  if (channels == 1) return py::array_t<float>({frames, height, width});
  return py::array_t<float>({frames, height, width, channels});
}

}  // namespace bidacl::python
