// The one metric ruler: its tenths over a range in either order, and the numbering step,
// the first of 0.5, 1, 2, 5, 10, 20 … m that fits, or the most when none does.
#include <catch2/catch.hpp>

#include <vector>

#include "solver/io/ruler.h"

namespace walk {

TEST_CASE("a metric ruler has every tenth in its range, in either order", "[ruler]") {
  const MetricRuler r = metric_ruler(-0.25, 1.3, 10, [](const MetricRuler&) { return true; });
  CHECK(r.first == -2);
  CHECK(r.last == 13);
  CHECK(r.numbered_every == 5);
  CHECK(r.numbered(-5));
  CHECK(r.numbered(0));
  CHECK_FALSE(r.numbered(3));
  CHECK(MetricRuler::metres(-5) == -0.5);
  const MetricRuler back = metric_ruler(1.3, -0.25, 10, [](const MetricRuler&) { return true; });
  CHECK(back.first == r.first);
  CHECK(back.last == r.last);
}

TEST_CASE("a metric ruler numbers at the first nice step that fits, up to the most", "[ruler]") {
  std::vector<long> tried;
  const auto fits_from = [&](long least) {
    return [&tried, least](const MetricRuler& r) {
      tried.push_back(r.numbered_every);
      return r.numbered_every >= least;
    };
  };
  CHECK(metric_ruler(0, 3, 1000, fits_from(30)).numbered_every == 50);  // 5 m
  CHECK(tried == std::vector<long>{5, 10, 20, 50});
  tried.clear();
  CHECK(metric_ruler(0, 3, 1000, fits_from(150)).numbered_every == 200);  // 20 m
  CHECK(tried == std::vector<long>{5, 10, 20, 50, 100, 200});
  // None fits: every `most` metres, and no step past it is tried.
  tried.clear();
  CHECK(metric_ruler(0, 3, 10, fits_from(1000000)).numbered_every == 100);
  CHECK(tried == std::vector<long>{5, 10, 20, 50});
  CHECK(metric_ruler(0, 3, 1, [](const MetricRuler&) { return false; }).numbered_every == 10);
}

}  // namespace walk
