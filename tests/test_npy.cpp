// The .npy reader/writer: numpy's exact byte format, every supported dtype, and clear
// errors naming the file for every kind of broken file.
#include <doctest/doctest.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include "tests/support.h"
#include "video/io/npy.h"

using namespace bidacl;

namespace {

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("bidacl_test_npy_" + name)).string();
}

std::string readBytes(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

void writeBytes(const std::string& path, const std::string& bytes) {
  std::ofstream f(path, std::ios::binary);
  f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// What numpy 1.24's np.save writes for `dict` (version 1.0, header padded to 128 bytes).
std::string numpyFile(const std::string& dict, const std::string& data) {
  std::string header = dict;
  header.append(127 - 10 - header.size(), ' ');
  header += '\n';
  std::string out("\x93NUMPY\x01\x00", 8);
  out += static_cast<char>(header.size() & 0xff);
  out += static_cast<char>(header.size() >> 8);
  return out + header + data;
}

// The error message of reading `bytes` as a .npy file.
std::string readError(const std::string& name, const std::string& bytes) {
  const std::string path = tempPath(name);
  writeBytes(path, bytes);
  try {
    io::readNpy(path);
  } catch (const std::runtime_error& e) {
    std::filesystem::remove(path);
    return e.what();
  }
  std::filesystem::remove(path);
  return "";
}

}  // namespace

TEST_CASE("the writer produces numpy's exact bytes and the reader reads them") {
  const int16_t v[6] = {0, 1, 2, 3, 4, -5};
  const std::string data(reinterpret_cast<const char*>(v), sizeof v);
  const std::string expected = numpyFile("{'descr': '<i2', 'fortran_order': False, 'shape': (2, 3), }", data);
  const std::string path = tempPath("i2.npy");
  io::writeNpy(path, io::makeNpy<int16_t>({2, 3}, v, 6));
  CHECK(readBytes(path) == expected);
  const io::NpyArray a = io::readNpy(path);
  CHECK(a.dtype == io::DType::Int16);
  CHECK(a.shape == std::vector<int64_t>{2, 3});
  CHECK(a.toFloat32() == std::vector<float>{0, 1, 2, 3, 4, -5});
  std::filesystem::remove(path);

  const bool b[3] = {true, false, true};
  io::writeNpy(path, io::makeNpy<bool>({3}, b, 3));
  CHECK(readBytes(path) == numpyFile("{'descr': '|b1', 'fortran_order': False, 'shape': (3,), }",
                                     std::string("\x01\x00\x01", 3)));
  CHECK(io::readNpy(path).toFloat64() == std::vector<double>{1, 0, 1});

  const double s = 2.5;
  io::writeNpy(path, io::makeNpy<double>({}, &s, 1));
  CHECK(readBytes(path) == numpyFile("{'descr': '<f8', 'fortran_order': False, 'shape': (), }",
                                     std::string(reinterpret_cast<const char*>(&s), 8)));
  const auto scalar = io::readNpy(path);
  CHECK(scalar.shape.empty());
  CHECK(scalar.count() == 1);
  CHECK(scalar.toHostTensor().shape == ocl::Shape{1});
  CHECK(scalar.toFloat64()[0] == 2.5);

  io::writeNpy(path, io::makeNpy<float>({0, 3}, nullptr, 0));
  CHECK(readBytes(path) == numpyFile("{'descr': '<f4', 'fortran_order': False, 'shape': (0, 3), }", ""));
  CHECK(io::readNpy(path).count() == 0);
  std::filesystem::remove(path);
}

TEST_CASE("every dtype round-trips with its values") {
  const std::string path = tempPath("roundtrip.npy");
  const auto roundTrip = [&](auto sample, io::DType dtype, const char* descr) {
    using T = decltype(sample);
    const T values[4] = {T(0), T(1), sample, std::numeric_limits<T>::max()};
    io::writeNpy(path, io::makeNpy<T>({2, 1, 2}, values, 4));
    const io::NpyArray a = io::readNpy(path);
    CAPTURE(descr);
    CHECK(io::dtypeDescr(dtype) == descr);
    CHECK(a.dtype == dtype);
    CHECK(a.shape == std::vector<int64_t>{2, 1, 2});
    REQUIRE(a.bytes.size() == sizeof values);
    CHECK(std::memcmp(a.bytes.data(), values, sizeof values) == 0);
    CHECK(a.toFloat64()[2] == static_cast<double>(sample));
  };
  roundTrip(uint8_t(200), io::DType::UInt8, "|u1");
  roundTrip(int8_t(-7), io::DType::Int8, "|i1");
  roundTrip(uint16_t(60000), io::DType::UInt16, "<u2");
  roundTrip(int16_t(-300), io::DType::Int16, "<i2");
  roundTrip(uint32_t(4000000000u), io::DType::UInt32, "<u4");
  roundTrip(int32_t(-100000), io::DType::Int32, "<i4");
  roundTrip(uint64_t(1) << 40, io::DType::UInt64, "<u8");
  roundTrip(-(int64_t(1) << 40), io::DType::Int64, "<i8");
  roundTrip(-1.25f, io::DType::Float32, "<f4");
  roundTrip(3.0e-300, io::DType::Float64, "<f8");

  ref::HostTensor t({2, 3, 4, 5});
  for (int64_t i = 0; i < t.count(); ++i) t.at(i) = 0.5f * static_cast<float>(i) - 7.f;
  io::writeNpy(path, t);
  const ref::HostTensor back = io::readNpy(path).toHostTensor();
  CHECK(back.shape == t.shape);
  CHECK(back.data == t.data);
  std::filesystem::remove(path);
}

TEST_CASE("broken files fail with the file name and the reason") {
  const std::string dict = "{'descr': '<f4', 'fortran_order': False, 'shape': (2,), }";
  const std::string good = numpyFile(dict, std::string(8, '\0'));
  const std::string path = tempPath("broken.npy");
  const auto expectError = [&](const std::string& bytes, const std::string& reason) {
    const std::string msg = readError("broken.npy", bytes);
    CAPTURE(msg);
    CHECK(msg.find(path) != std::string::npos);
    CHECK(msg.find(reason) != std::string::npos);
  };
  CHECK(readError("broken.npy", good).empty());
  expectError("", "too short");
  expectError("PK\x03\x04" + good.substr(4), "bad magic");
  expectError(good.substr(0, good.size() - 1), "truncated data");
  expectError(good + "x", "trailing bytes");
  expectError(good.substr(0, 40), "truncated header");
  expectError(numpyFile("{'descr': '>f4', 'fortran_order': False, 'shape': (2,), }", std::string(8, '\0')),
              "big-endian");
  expectError(numpyFile("{'descr': '<f4', 'fortran_order': True, 'shape': (2,), }", std::string(8, '\0')),
              "Fortran");
  expectError(numpyFile("{'descr': '<c8', 'fortran_order': False, 'shape': (1,), }", std::string(8, '\0')),
              "unsupported dtype");
  expectError(numpyFile("{'descr': '<f4', 'shape': (2,), }", std::string(8, '\0')), "lacks");
  expectError(numpyFile("{'descr': '<f4', 'fortran_order': False, 'shape': (2, x), }", std::string(8, '\0')),
              "bad shape");
  std::string v9 = good;
  v9[6] = 9;
  expectError(v9, "version 9");

  try {
    io::readNpy(tempPath("does_not_exist.npy"));
    FAIL("no error for a missing file");
  } catch (const std::runtime_error& e) {
    CHECK(std::string(e.what()).find("does_not_exist.npy") != std::string::npos);
  }
  CHECK_THROWS_AS(io::makeNpy<float>({2, 2}, nullptr, 3), std::invalid_argument);
}

TEST_CASE("format 2.0 headers are read") {
  const std::string dict = "{'descr': '<f4', 'fortran_order': False, 'shape': (1,), }";
  std::string header = dict + std::string(128 - 12 - dict.size() - 1, ' ') + "\n";
  std::string bytes("\x93NUMPY\x02\x00", 8);
  const uint32_t len = static_cast<uint32_t>(header.size());
  bytes.append(reinterpret_cast<const char*>(&len), 4);
  const float one = 1.f;
  bytes += header + std::string(reinterpret_cast<const char*>(&one), 4);
  const std::string path = tempPath("v2.npy");
  writeBytes(path, bytes);
  const auto a = io::readNpy(path);
  CHECK(a.toFloat32() == std::vector<float>{1.f});
  std::filesystem::remove(path);
}

TEST_CASE("golden tensors written by numpy read with their shapes") {
  const std::string dir = test::sharedPath("golden/metrics");
  if (dir.empty()) return;
  const auto video = io::readNpy(dir + "/stereo_video.npy");
  CHECK(video.dtype == io::DType::Float32);
  CHECK(video.shape == std::vector<int64_t>{5, 2, 3, 128, 256});
  const auto mask = io::readNpy(dir + "/valid_mask.npy").toFloat32();
  for (float m : mask) REQUIRE((m == 0.f || m == 1.f));
}
