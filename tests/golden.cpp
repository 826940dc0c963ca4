#include "tests/golden.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "tests/support.h"
#include "video/io/npy.h"

namespace bidacl::test {

ref::HostTensor golden(const std::string& folder, const std::string& file) {
  const std::string rel = "golden/" + folder + "/" + file;
  const std::string shared = std::string(BIDACL_SHARED) + "/" + rel;
  if (std::filesystem::exists(shared)) return io::readNpy(shared).toHostTensor();
  const std::string fixture = fixturePath(rel);
  if (std::filesystem::exists(fixture)) return io::readNpy(fixture).toHostTensor();
  std::printf("skipping what needs %s: neither ../shared nor a fixture has it\n", rel.c_str());
  return {};
}

double checkParity(const std::string& what, const ref::HostTensor& ours, const ref::HostTensor& golden, double rel) {
  CAPTURE(what);
  REQUIRE_MESSAGE(ours.count() == golden.count(), what << ": " << ocl::shapeString(ours.shape) << " vs golden "
                                                       << ocl::shapeString(golden.shape));
  double worst = 0, peak = 0;
  int64_t worstAt = 0;
  bool finite = true;
  for (int64_t i = 0; i < golden.count(); ++i) {
    const double d = std::fabs(static_cast<double>(ours.at(i)) - golden.at(i));
    finite = finite && std::isfinite(ours.at(i));
    if (d > worst) worst = d, worstAt = i;
    peak = std::max(peak, std::fabs(static_cast<double>(golden.at(i))));
  }
  MESSAGE(what << ": max |ours - golden| = " << worst << " at " << worstAt << " (max |golden| " << peak
               << ", ratio " << (peak > 0 ? worst / peak : worst) << ")");
  CHECK_MESSAGE(finite, what << " has non-finite values");
  CHECK_MESSAGE(worst <= rel * peak, what << ": " << worst << " > " << rel << " * " << peak);
  return peak > 0 ? worst / peak : worst;
}

}  // namespace bidacl::test
