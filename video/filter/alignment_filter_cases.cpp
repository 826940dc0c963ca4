#include "video/filter/alignment_filter_cases.h"

#include "net/opcheck/harness.h"
#include "video/filter/alignment_filter.h"
#include "video/filter/alignment_filter_reference.h"

namespace bidacl::opcheck {

std::vector<OpCase> alignmentFilterCases() {
  std::vector<OpCase> cases;
  for (const auto& [h, w] : std::vector<std::pair<int, int>>{{7, 9}, {33, 65}}) {
    {
      const std::string name = std::to_string(h) + "x" + std::to_string(w);
      cases.push_back({"filterStep", name, [h = h, w = w](ocl::Runtime& rt, std::mt19937& rng) {
                         const ocl::Shape one{1, 1, h, w}, two{1, 2, h, w}, three{1, 3, h, w};
                         auto state = randomHost(rng, one, 5, 40), conf = randomHost(rng, one, 0, 8);
                         auto imgPrev = randomHost(rng, three, 0, 255), img = imgPrev;
                         // Mostly consistent images, with some pixels far off, so every weight matters.
                         std::uniform_real_distribution<float> noise(-6, 6);
                         for (size_t i = 0; i < img.data.size(); ++i) img.data[i] += i % 11 == 0 ? 80.f : noise(rng);
                         auto meas = randomHost(rng, one, 5, 40), valid = randomHost(rng, one, 0, 1);
                         for (size_t i = 0; i < valid.data.size(); i += 5) valid.data[i] = 0.f;
                         // Flows that reach outside the image, and back-flows near their inverse.
                         auto flow = randomHost(rng, two, -3, 3), back = randomHost(rng, two, -3.5, 3.5);
                         filter::FilterParams p;
                         ocl::Tensor ds = toDevice(rt, state), dc = toDevice(rt, conf), dp = toDevice(rt, imgPrev),
                                    di = toDevice(rt, img), dm = toDevice(rt, meas), dv = toDevice(rt, valid),
                                    df = toDevice(rt, flow), db = toDevice(rt, back), so(rt, one), co(rt, one);
                         filter::filterStep(rt.queue(0), ds, dc, dp, di, dm, dv, df, db, so, co, p);
                         const auto [rs, rc] =
                             filter::filterStepReference(state, conf, imgPrev, img, meas, valid, flow, back, p);
                         auto a = compare(toHost(rt.queue(0), so), rs), b = compare(toHost(rt.queue(0), co), rc);
                         return a.maxError > b.maxError ? a : b;
                       }});
    }
    cases.push_back({"filterFuse", std::to_string(h) + "x" + std::to_string(w), [h = h, w = w](ocl::Runtime& rt, std::mt19937& rng) {
                       const ocl::Shape one{1, 1, h, w};
                       auto sf = randomHost(rng, one, 5, 40), sb = randomHost(rng, one, 5, 40), m = randomHost(rng, one, 5, 40);
                       auto valid = randomHost(rng, one, 0, 1), cf = randomHost(rng, one, 0, 1), cb = randomHost(rng, one, 0, 1);
                       for (int64_t i = 0; i < cf.count(); ++i) {
                         cf.at(i) += valid.at(i);  // each pass holds the measurement once
                         cb.at(i) += valid.at(i);
                       }
                       ocl::Tensor o(rt, one), conf(rt, one);
                       filter::filterFuse(rt.queue(0), toDevice(rt, sf), toDevice(rt, cf), toDevice(rt, sb), toDevice(rt, cb),
                                          toDevice(rt, m), toDevice(rt, valid), o, conf);
                       const auto [rd, rc] = filter::filterFuseReference(sf, cf, sb, cb, m, valid);
                       auto a = compare(toHost(rt.queue(0), o), rd), b = compare(toHost(rt.queue(0), conf), rc);
                       return a.maxError > b.maxError ? a : b;
                     }});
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
