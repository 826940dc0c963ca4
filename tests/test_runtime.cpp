// The OpenCL runtime: device selection, program build errors, launches, the buffer pool.
#include <doctest/doctest.h>

#include <cstdlib>

#include "cl/device_choice.h"
#include "cl/runtime.h"
#include "net/ops/elementwise.h"
#include "tests/support.h"

using namespace bidacl;

TEST_CASE("device selection by index, by name and by default") {
  const auto all = ocl::listDevices();
  REQUIRE(!all.empty());
  const auto& first = all.front();
  const std::string index = std::to_string(first.platformIndex) + ":" + std::to_string(first.deviceIndex);
  CHECK(ocl::selectDevice(index).name == first.name);
  std::string part = first.name.substr(0, std::min<size_t>(first.name.size(), 6));
  for (auto& ch : part) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  CHECK(ocl::selectDevice(part).name == first.name);
  REQUIRE(ocl::defaultDevice(all));
  CHECK(ocl::selectDevice("").name == ocl::defaultDevice(all)->name);
}

TEST_CASE("a bad device selector names what is available") {
  try {
    ocl::selectDevice("no-such-device-anywhere");
    FAIL("expected an error");
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    CHECK(m.find("no-such-device-anywhere") != std::string::npos);
    CHECK(m.find(ocl::listDevices().front().name) != std::string::npos);
  }
  CHECK_THROWS_WITH_AS(ocl::selectDevice("9:9"), doctest::Contains("no device 9:9"), std::runtime_error);
}

TEST_CASE("BIDACL_DEVICE selects when no selector is given") {
  const auto first = ocl::listDevices().front();
  setenv("BIDACL_DEVICE", "0:0", 1);
  CHECK(ocl::selectDevice().name == first.name);
  setenv("BIDACL_DEVICE", "no-such-device-anywhere", 1);
  CHECK_THROWS(ocl::selectDevice());
  unsetenv("BIDACL_DEVICE");
}

TEST_CASE("a kernel that fails to compile reports its build log") {
  auto& rt = test::runtime();
  try {
    rt.programs().build("broken", "__kernel void k(__global float* x) { x[0] = undefined_name; }", "");
    FAIL("expected a build failure");
  } catch (const ocl::ClError& e) {
    const std::string m = e.what();
    CHECK(e.code() == CL_BUILD_PROGRAM_FAILURE);
    CHECK(m.find("clBuildProgram") != std::string::npos);
    CHECK(m.find("broken") != std::string::npos);
    CHECK(m.find("undefined_name") != std::string::npos);
    CHECK(m.find(rt.device().name) != std::string::npos);
  }
}

TEST_CASE("programs build once per options") {
  auto& rt = test::runtime();
  rt.kernel("elementwise", "fill");
  const size_t before = rt.programs().builds();
  rt.kernel("elementwise", "axpby");
  rt.kernel("elementwise", "fill");
  CHECK(rt.programs().builds() == before);
  rt.kernel("elementwise", "fill", "-DBIDACL_TEST_VARIANT=1");
  CHECK(rt.programs().builds() == before + 1);
}

TEST_CASE("an OpenCL launch error names the call, the kernel and the device") {
  auto& rt = test::runtime();
  auto k = rt.kernel("elementwise", "fill");
  ocl::Tensor t(rt, {1, 4});
  try {
    // A work-group larger than any device allows.
    k.launch(rt.queue(0), ocl::Range(1 << 20), ocl::Range(1 << 20), {}, t, cl_int(4), cl_int(4), cl_float(1));
    FAIL("expected a launch error");
  } catch (const ocl::ClError& e) {
    const std::string m = e.what();
    CHECK(m.find("clEnqueueNDRangeKernel") != std::string::npos);
    CHECK(m.find("'fill'") != std::string::npos);
    CHECK(m.find(rt.device().name) != std::string::npos);
    CHECK(m.find("CL_INVALID_WORK_GROUP_SIZE") != std::string::npos);
  }
}

TEST_CASE("a launch that binds too few or too many arguments is refused before it runs") {
  auto& rt = test::runtime();
  auto k = rt.kernel("elementwise", "fill");  // (out, out_off, out_ns, item, value): 5 arguments
  ocl::Tensor t(rt, {1, 4});
  t.upload(rt.queue(0), std::vector<float>(4, 2.f));
  CHECK_THROWS_WITH_AS(k.launch(rt.queue(0), ocl::Range(4), ocl::Range(1), {}, t, cl_int(4), cl_int(4)),
                       doctest::Contains("kernel 'fill' takes 5 arguments, 4 were bound"), std::logic_error);
  CHECK_THROWS_WITH_AS(
      k.launch(rt.queue(0), ocl::Range(4), ocl::Range(1), {}, t, cl_int(4), cl_int(4), cl_float(1), cl_int(0)),
      doctest::Contains("kernel 'fill' takes 5 arguments, more were bound"), std::logic_error);
  // Nothing ran, and the kernel still launches with the right arguments.
  CHECK(t.download(rt.queue(0)) == std::vector<float>(4, 2.f));
  k.launch(rt.queue(0), ocl::Range(4), ocl::Range(1), {}, t, cl_int(4), cl_int(4), cl_float(1));
  CHECK(t.download(rt.queue(0)) == std::vector<float>(4, 1.f));
}

TEST_CASE("empty and mismatched shapes are refused") {
  auto& rt = test::runtime();
  CHECK_THROWS_AS(ocl::Tensor(rt, {1, 0, 4}), std::invalid_argument);
  ocl::Tensor a(rt, {1, 2, 3, 4}), b(rt, {1, 2, 4, 3});
  CHECK_THROWS_WITH_AS(ops::axpby(rt.queue(0), a, b, a), doctest::Contains("shape mismatch"), std::invalid_argument);
  CHECK_THROWS_AS(a.channels(1, 2), std::invalid_argument);
  CHECK_THROWS_AS(a.reshaped({5}), std::invalid_argument);
  std::vector<float> wrong(5);
  CHECK_THROWS_AS(a.upload(rt.queue(0), wrong), std::invalid_argument);
}

TEST_CASE("the buffer pool reuses freed allocations and tracks the peak") {
  ocl::Runtime rt("", 2);
  auto& pool = rt.pool();
  {
    ocl::Tensor a(rt, {1000}), b(rt, {2000});
    CHECK(pool.stats().inUse == 4096 + 8192);
  }
  CHECK(pool.stats().inUse == 0);
  CHECK(pool.stats().peakInUse == 4096 + 8192);
  const size_t allocations = pool.stats().allocations;
  {
    ocl::Tensor c(rt, {1000});
    CHECK(pool.stats().allocations == allocations);
    CHECK(pool.stats().reuses == 1);
    ocl::Tensor d(rt, {3000});
    CHECK(pool.stats().allocations == allocations + 1);
  }
  CHECK(pool.stats().peakInUse == 4096 + 12032);
  pool.resetPeak();
  CHECK(pool.stats().peakInUse == 0);
  pool.trim();
  CHECK(pool.stats().reserved == 0);
}

TEST_CASE("a pool miss returns free buffers beyond a quarter of the bytes in use, largest first") {
  ocl::Runtime rt("", 1);
  auto& pool = rt.pool();
  const ocl::Tensor live(rt, {4096});
  { const ocl::Tensor a(rt, {1024}), b(rt, {1536}); }
  CHECK(pool.stats().reserved == 16384 + 4096 + 6144);
  { const ocl::Tensor again(rt, {1536}); }  // a hit evicts nothing
  CHECK(pool.stats().reserved == 16384 + 4096 + 6144);
  { const ocl::Tensor c(rt, {512}); }  // a miss: 10240 free > 4096, so the 6144 go
  CHECK(pool.stats().reserved == 16384 + 4096 + 2048);
  CHECK(pool.stats().inUse == 16384);
}

TEST_CASE("a memory limit fails an allocation the way a full device does") {
  ocl::Runtime rt("", 1);
  rt.pool().setLimit(10000);
  ocl::Tensor a(rt, {2000});
  try {
    ocl::Tensor b(rt, {1000});
    FAIL("expected an allocation failure");
  } catch (const ocl::ClError& e) {
    CHECK(e.code() == CL_MEM_OBJECT_ALLOCATION_FAILURE);
    CHECK(std::string(e.what()).find("memory limit of 10000 bytes") != std::string::npos);
  }
  ocl::Tensor c(rt, {100});  // what fits still does
  CHECK(rt.pool().stats().inUse == 8192 + 512);
}

TEST_CASE("a buffer reused on another queue waits for the work of its previous owner") {
  ocl::Runtime rt("", 2);
  const int n = 1 << 20;
  std::vector<float> got;
  {
    ocl::Tensor a(rt, {n});
    ops::fill(rt.queue(0), a, 1.f);
    for (int i = 0; i < 20; ++i) ops::affine(rt.queue(0), a, a, 1.f, 1.f);
    rt.queue(0).flush();
  }
  ocl::Tensor b(rt, {n});  // the same buffer, still being written on queue 0
  CHECK(rt.pool().stats().reuses == 1);
  ops::affine(rt.queue(1), b, b, 2.f, 0.f);
  got = b.download(rt.queue(1));
  CHECK(got[0] == doctest::Approx(42.f));
  CHECK(got[n - 1] == doctest::Approx(42.f));
}
