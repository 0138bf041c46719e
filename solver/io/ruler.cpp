#include "solver/io/ruler.h"

#include <algorithm>
#include <cmath>

namespace walk {

MetricRuler metric_ruler(double from, double to, double most,
                         const std::function<bool(const MetricRuler&)>& numbers_fit) {
  MetricRuler ruler;
  ruler.first = static_cast<long>(std::ceil(std::min(from, to) * 10.0 - 1e-9));
  ruler.last = static_cast<long>(std::floor(std::max(from, to) * 10.0 + 1e-9));
  const long most_tenths = std::max(5L, std::lround(most * 10.0));
  // 5, 10, 20 tenths, then 50, 100, 200, …: 0.5, 1, 2, 5, 10, 20 … m.
  for (long decade = 1;; decade *= 10) {
    for (const long m : {5L, 10L, 20L}) {
      ruler.numbered_every = m * decade;
      if (ruler.numbered_every >= most_tenths || numbers_fit(ruler)) return ruler;
    }
  }
}

}  // namespace walk
