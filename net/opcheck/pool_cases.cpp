#include "net/ops/pool.h"
#include "net/opcheck/harness.h"
#include "net/reference/pool.h"

namespace bidacl::opcheck {
namespace {
std::string paramName(const ops::PoolParams& p) {
  return std::to_string(p.kh) + "x" + std::to_string(p.kw) + "/" + std::to_string(p.sh) + "x" + std::to_string(p.sw) +
         " pad " + std::to_string(p.ph) + "x" + std::to_string(p.pw) + (p.countIncludePad ? "" : " excl");
}

OpCase avgPool(std::string name, Arg x, Arg out, const ops::PoolParams& p) {
  return {"avgPool", std::move(name), {std::move(x)}, {std::move(out)},
          [p](DeviceIo& io) { ops::avgPool(io.q, io.in[0], io.out[0], p); },
          [p](const Hosts& h) { return Hosts{ref::avgPool(h[0], p)}; }};
}
}  // namespace

std::vector<OpCase> poolCases() {
  std::vector<OpCase> cases;
  const ops::PoolParams k2 = ops::PoolParams::square(2, 2), k4 = ops::PoolParams::square(4, 4),
                        gru = ops::PoolParams::square(3, 2, 1), row = {1, 2, 1, 2, 0, 0, true};
  ops::PoolParams excl = gru;
  excl.countIncludePad = false;
  const ops::PoolParams odd = {5, 3, 3, 2, 2, 1, false}, same = {3, 3, 1, 1, 1, 1, true};
  const std::vector<std::pair<ocl::Shape, ops::PoolParams>> list = {
      {{1, 1, 2, 2}, k2},   {{2, 3, 7, 9}, k2},   {{1, 2, 16, 12}, k4}, {{2, 3, 13, 11}, k4},
      {{1, 1, 1, 1}, gru},  {{2, 3, 7, 9}, gru},  {{1, 2, 34, 60}, gru}, {{2, 3, 7, 9}, excl},
      {{2, 2, 5, 17}, row}, {{1, 3, 11, 10}, odd}, {{1, 2, 3, 5, 7}, k2},
      // Rows of more than 16 outputs: vector runs and a tail.
      {{2, 3, 9, 70}, k2},  {{1, 2, 17, 141}, k4}, {{1, 3, 4, 67}, row}, {{2, 3, 20, 75}, excl},
      {{1, 3, 11, 80}, odd}, {{1, 2, 9, 40}, same}};
  for (const auto& [s, p] : list)
    cases.push_back(avgPool(ocl::shapeString(s) + " " + paramName(p), input(s, -4, 4), output(ops::avgPoolShape(s, p)), p));
  cases.push_back(avgPool("view in, view out 3x3/2 pad 1", input({2, 3, 9, 14}).view(1, 3),
                          output(ops::avgPoolShape({2, 3, 9, 14}, gru)).view(2, 1), gru));
  cases = allSmall(std::move(cases));
  // The networks' sizes (perf mode): the encoders' 1/4 features to 1/8 and 1/16, the GRU's pooling.
  for (const auto& [s, p] : std::vector<std::pair<ocl::Shape, ops::PoolParams>>{
           {{1, 256, 136, 240}, k2}, {{1, 256, 136, 240}, k4}, {{1, 128, 68, 120}, gru}})
    cases.push_back(atNetworkSize(avgPool(ocl::shapeString(s) + " " + paramName(p), input(s), output(ops::avgPoolShape(s, p)), p)));
  return cases;
}

}  // namespace bidacl::opcheck
