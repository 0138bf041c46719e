// The allocator of a frame's large buffers: they behave as vectors (zeroed, copied,
// grown), and where the kernel has transparent huge pages a large one is a mapping the
// kernel may back with them, which plain vector memory under "madvise" is not.
#include "raytrace/huge_page_allocator.h"

#include <catch2/catch.hpp>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>

namespace walk::rt {
namespace {

// The kernel's transparent-huge-page mode: "always", "madvise" or "never" (the bracketed
// word of /sys/kernel/mm/transparent_hugepage/enabled), or "" where there is no such file.
std::string thp_mode() {
  std::ifstream in("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string line;
  std::getline(in, line);
  const size_t open = line.find('['), close = line.find(']');
  if (open == std::string::npos || close == std::string::npos) return "";
  return line.substr(open + 1, close - open - 1);
}

// The value of `field` (e.g. "THPeligible") in /proc/self/smaps for the mapping that holds
// `address`, or -1 if there is none.
long smaps_field(const void* address, const std::string& field) {
  std::ifstream in("/proc/self/smaps");
  const auto a = reinterpret_cast<std::uintptr_t>(address);
  std::string line;
  bool inside = false;
  while (std::getline(in, line)) {
    std::uintptr_t lo = 0, hi = 0;
    char dash = 0;
    std::istringstream head(line);
    // A mapping's header line starts "lo-hi " in hex; field lines start with a name.
    if (head >> std::hex >> lo >> dash >> hi && dash == '-') {
      inside = lo <= a && a < hi;
      continue;
    }
    if (inside && line.rfind(field + ":", 0) == 0) return std::stol(line.substr(field.size() + 1));
  }
  return -1;
}

TEST_CASE("huge-page buffers: a frame's sums are zeroed, writable and freed", "[huge_pages]") {
  // 3 MB: past one huge page, and not a whole number of them.
  const size_t count = (size_t(3) << 20) / sizeof(double) + 7;
  PixelBuffer<double> big(count);
  size_t nonzero = 0;
  for (const double v : big) nonzero += v != 0.0;
  CHECK(nonzero == 0);
  for (size_t i = 0; i < count; ++i) big[i] = static_cast<double>(i);
  CHECK(big.back() == static_cast<double>(count - 1));
  // Copies and growth go through the allocator too.
  PixelBuffer<double> copy = big;
  copy.resize(2 * count, -1.0);
  CHECK(copy[count - 1] == static_cast<double>(count - 1));
  CHECK(copy[count] == -1.0);
  // Small buffers come from operator new, and work the same.
  PixelBuffer<int> small(16, 3);
  CHECK(small[15] == 3);
}

TEST_CASE("huge-page buffers: the kernel may back a large one with 2 MB pages", "[huge_pages]") {
  const std::string mode = thp_mode();
  if (mode != "always" && mode != "madvise") {
    WARN("transparent huge pages are '" << mode << "' here: the advice is a no-op");
    return;
  }
  PixelBuffer<float> big((size_t(8) << 20) / sizeof(float));
  const long eligible = smaps_field(big.data(), "THPeligible");
  if (eligible < 0) {
    WARN("this kernel's smaps has no THPeligible field");
    return;
  }
  // Plain vector memory of this size is eligible only under "always": under "madvise",
  // the mapping is eligible because of the advice, which is what this checks.
  CHECK(eligible == 1);
  if (mode == "madvise") {
    std::vector<float> plain(big.size(), 1.0f);
    CHECK(smaps_field(plain.data(), "THPeligible") == 0);
  }
}

}  // namespace
}  // namespace walk::rt
