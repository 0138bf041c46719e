// The shipped normal data read back (gait_norms.h), a bad norm file refused in one line,
// and the speed group a walk is scored against.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "solver/base/input_error.h"
#include "solver/io/gait_norms.h"
#include "tests/support/text_file.h"

namespace walk {

namespace {

const NormGroup& group_named(const GaitNorms& norms, const std::string& name) {
  for (const NormGroup& g : norms.groups) {
    if (g.name == name) return g;
  }
  FAIL("no group " << name);
  return norms.groups.front();
}

const NormCurve& curve(const NormGroup& g, GaitVariable v) {
  return g.curves[static_cast<size_t>(v)];
}

// The shipped events file with one row of curves per point for one group, Free, all 0.
std::string one_group_curves(int rows) {
  const std::string header =
      std::string(kSchwartz2008Curves.substr(0, kSchwartz2008Curves.find('\n')));
  std::string text = header + "\n";
  for (int k = 0; k < rows; ++k) {
    text += "Free," + std::to_string(2 * k);
    for (size_t v = 0; v < kGaitVariableCount; ++v) text += ",0,1";
    text += "\n";
  }
  return text;
}
// The 51 rows with the first `from` replaced by `to`.
std::string edited(const std::string& from, const std::string& to) {
  std::string text = one_group_curves(51);
  text.replace(text.find(from), from.size(), to);
  return text;
}

const std::string kFreeEvents =
    "speed,dimensionless_speed,opposite_foot_off,opposite_foot_contact,foot_off\n"
    "Free,0.429,10,50,59\n";

std::string refusal(const std::string& curves, const std::string& events = kFreeEvents) {
  try {
    parse_gait_norms(curves, "norms.csv", events, "events.csv", "test");
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

}  // namespace

TEST_CASE("the shipped norms: five groups, 51 points each, SD ≥ 0, means as in the JSON") {
  const GaitNorms& norms = schwartz2008_norms();
  REQUIRE(norms.groups.size() == 5);
  const char* names[] = {"VerySlow", "Slow", "Free", "Fast", "VeryFast"};
  for (size_t g = 0; g < 5; ++g) {
    CHECK(norms.groups[g].name == names[g]);
    if (g > 0) CHECK(norms.groups[g].speed > norms.groups[g - 1].speed);
    for (const NormCurve& c : norms.groups[g].curves) {
      for (size_t k = 0; k < kCyclePoints; ++k) CHECK(c.sd[k] >= 0);
    }
  }
  const NormGroup& free = group_named(norms, "Free");
  // By hand from Schwartz2008.json ["Free"]["PelvisAngles"]["X"][0] = [0, 7.2062, 17.1656]:
  // mean (7.2062 + 17.1656)/2 = 12.1859, SD (17.1656 − 7.2062)/2 = 4.9797.
  CHECK(degrees(curve(free, GaitVariable::PelvisTilt).mean[0]) == Approx(12.1859).epsilon(1e-9));
  CHECK(degrees(curve(free, GaitVariable::PelvisTilt).sd[0]) == Approx(4.9797).epsilon(1e-9));
  // ["Free"]["AnkleAngles"]["X"][0] = [0, -7.6606, 3.462]: mean −2.0993, SD 5.5613.
  CHECK(degrees(curve(free, GaitVariable::AnkleDorsiflexion).mean[0]) ==
        Approx(-2.0993).epsilon(1e-9));
  CHECK(degrees(curve(free, GaitVariable::AnkleDorsiflexion).sd[0]) ==
        Approx(5.5613).epsilon(1e-9));
  // ["Free"]["FootProgressAngles"]["Z"][2] (4 %) = [4, -12.5798, 0.0718]: mean −6.2540.
  CHECK(degrees(curve(free, GaitVariable::FootProgression).mean[2]) ==
        Approx(-6.254).epsilon(1e-9));
  // The README's events table: Free's foot off at 59 %, VeryFast's opposite contact at 49 %.
  CHECK(free.foot_off == Approx(0.59));
  CHECK(free.speed == Approx(0.429));
  CHECK(group_named(norms, "VeryFast").opposite_foot_contact == Approx(0.49));
}

TEST_CASE("the program's norms are the repository's files, byte for byte") {
  const auto folder = std::filesystem::path(WALK_SOURCE_DIR) / "data" / "norms";
  CHECK(testing::read_text(folder / "schwartz2008.csv") == kSchwartz2008Curves);
  CHECK(testing::read_text(folder / "schwartz2008-events.csv") == kSchwartz2008Events);
}

TEST_CASE("a bad norm file is refused in one line naming the file, the line and the problem") {
  CHECK(refusal(one_group_curves(51)) == "accepted");
  CHECK(refusal(one_group_curves(50)) ==
        "norms.csv:51: Free has 50 rows, expected 51 (0, 2, …, 100 %)");
  // Line 4 is percent 4's row, "Free,4,0,1,…".
  CHECK(refusal(edited("Free,4,0,1", "Free,4,0,-1")) == "norms.csv:4: pelvis_tilt_sd: -1 < 0");
  CHECK(refusal(edited("Free,4,0,1", "Free,6,0,1")) ==
        "norms.csv:4: percent 6 where Free's row 3 is 4 %");
  CHECK(refusal(edited("Free,4,0,1", "Free,4,zero,1")) ==
        "norms.csv:4: pelvis_tilt_mean: 'zero' is not a number");
  CHECK(refusal(edited("Free,4,", "Slow,4,")) ==
        "norms.csv:4: speed group 'Slow' is not in the events");
  CHECK(refusal(edited("Free,4,0,1,", "Free,4,0,")) == "norms.csv:4: 19 fields, expected 20");
  CHECK(refusal(edited("pelvis_tilt_sd", "pelvis_tilt_SD")) ==
        "norms.csv:1: column 4 is 'pelvis_tilt_SD', expected pelvis_tilt_sd");
  CHECK(refusal(one_group_curves(51), kFreeEvents + "Fast,0.56,8,50,158\n") ==
        "events.csv:3: foot_off: 158 is outside [0, 100] %");
  CHECK(refusal(one_group_curves(51), kFreeEvents + "Fast,0.56,8,50\n") ==
        "events.csv:3: 4 fields, expected 5");
}

TEST_CASE("a walk is scored against the group nearest its dimensionless speed") {
  const GaitNorms& norms = schwartz2008_norms();
  // The groups' speeds are 0.172, 0.290, 0.429, 0.560, 0.694; half-way between Free and
  // Fast is 0.4945.
  CHECK(nearest_group(norms, 0.0).name == "VerySlow");
  CHECK(nearest_group(norms, 0.30).name == "Slow");
  CHECK(nearest_group(norms, 0.424).name == "Free");  // the stick person's Fr 0.18: √0.18
  CHECK(nearest_group(norms, 0.49).name == "Free");
  CHECK(nearest_group(norms, 0.50).name == "Fast");
  CHECK(nearest_group(norms, 2.0).name == "VeryFast");
}

}  // namespace walk
