#include "video/filter/alignment_filter_cases.h"

#include "video/filter/alignment_filter.h"
#include "video/filter/alignment_filter_reference.h"

namespace bidacl::opcheck {
namespace {
// Mostly consistent images (input `previous` plus noise), with some pixels far off, so
// every weight matters.
Arg nextImage(int previous) {
  return derived([previous](std::mt19937& rng, const Hosts& earlier) {
    HostTensor img = earlier.at(previous);
    std::uniform_real_distribution<float> noise(-6, 6);
    for (size_t i = 0; i < img.data.size(); ++i) img.data[i] += i % 11 == 0 ? 80.f : noise(rng);
    return img;
  });
}

// A validity mask in [0, 1] with every fifth pixel invalid.
Arg validity(ocl::Shape s) {
  return derived([s](std::mt19937& rng, const Hosts&) {
    HostTensor valid = randomHost(rng, s, 0, 1);
    for (size_t i = 0; i < valid.data.size(); i += 5) valid.data[i] = 0.f;
    return valid;
  });
}

// Uniform values plus input `valid`: each pass's confidence holds the measurement once.
Arg confidence(ocl::Shape s, int valid) {
  return derived([s, valid](std::mt19937& rng, const Hosts& earlier) {
    HostTensor c = randomHost(rng, s, 0, 1);
    for (int64_t i = 0; i < c.count(); ++i) c.at(i) += earlier.at(valid).at(i);
    return c;
  });
}

OpCase filterStep(int h, int w) {
  const ocl::Shape one{1, 1, h, w}, two{1, 2, h, w}, three{1, 3, h, w};
  // state, conf, imgPrev, img, meas, valid, then flows that reach outside the image and
  // back-flows near their inverse.
  return {"filterStep", std::to_string(h) + "x" + std::to_string(w),
          {input(one, 5, 40), input(one, 0, 8), input(three, 0, 255), nextImage(2), input(one, 5, 40), validity(one),
           input(two, -3, 3), input(two, -3.5, 3.5)},
          {output(one), output(one)},
          [](DeviceIo& io) {
            const auto& d = io.in;
            filter::filterStep(io.q, d[0], d[1], d[2], d[3], d[4], d[5], d[6], d[7], io.out[0], io.out[1], filter::FilterParams{});
          },
          [](const Hosts& x) {
            const auto [state, conf] =
                filter::filterStepReference(x[0], x[1], x[2], x[3], x[4], x[5], x[6], x[7], filter::FilterParams{});
            return Hosts{state, conf};
          }};
}

OpCase filterFuse(int h, int w) {
  const ocl::Shape one{1, 1, h, w};
  // forward state, backward state, measurement, valid, then the two passes' confidences.
  return {"filterFuse", std::to_string(h) + "x" + std::to_string(w),
          {input(one, 5, 40), input(one, 5, 40), input(one, 5, 40), input(one, 0, 1), confidence(one, 3), confidence(one, 3)},
          {output(one), output(one)},
          [](DeviceIo& io) {
            const auto& d = io.in;
            filter::filterFuse(io.q, d[0], d[4], d[1], d[5], d[2], d[3], io.out[0], io.out[1]);
          },
          [](const Hosts& x) {
            const auto [disparity, conf] = filter::filterFuseReference(x[0], x[4], x[1], x[5], x[2], x[3]);
            return Hosts{disparity, conf};
          }};
}
}  // namespace

std::vector<OpCase> alignmentFilterCases() {
  std::vector<OpCase> cases;
  for (const auto& [h, w] : std::vector<std::pair<int, int>>{{7, 9}, {33, 65}}) {
    cases.push_back(filterStep(h, w));
    cases.push_back(filterFuse(h, w));
  }
  return allSmall(std::move(cases));
}

std::vector<OpCase> allCasesWithVideo() {
  auto cases = allCases();
  const auto filter = alignmentFilterCases();
  cases.insert(cases.end(), filter.begin(), filter.end());
  return cases;
}

}  // namespace bidacl::opcheck
