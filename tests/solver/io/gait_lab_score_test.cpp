// The gait lab's scores (gait_lab_score.h, gait_cycle.h) on curves and timelines built by
// hand, whose scores are known in closed form, and on the stick person's natural walk.
#include <catch2/catch.hpp>

#include <cmath>
#include <numeric>
#include <vector>

#include "solver/io/export.h"
#include "solver/io/gait_compare.h"
#include "solver/io/gait_lab_markers.h"
#include "solver/io/gait_lab_score.h"
#include "solver/model/state_machine.h"
#include "tests/support/hand_made_gait.h"

namespace walk {

namespace {

NormCurve norm_of(double mean, double sd) {
  NormCurve n;
  n.mean.fill(mean);
  n.sd.fill(sd);
  return n;
}

Timeline natural_walk(FigureKind figure, int steps) {
  return solve_walk(
      {.figure = figure, .params = default_params(figure), .steps = steps, .gait = Gait::Natural});
}

}  // namespace

TEST_CASE("the GVS of a curve a constant c from the mean is |c|") {
  NormCurve norm;
  for (size_t k = 0; k < kCyclePoints; ++k) {
    norm.mean[k] = std::sin(0.3 * static_cast<double>(k));
    norm.sd[k] = 0.1;
  }
  for (double c : {0.0, 0.2, -0.35}) {
    CycleCurve model;
    for (size_t k = 0; k < kCyclePoints; ++k) model[k] = norm.mean[k] + c;
    CHECK(gait_variable_score(model, norm) == Approx(std::abs(c)).margin(1e-15));
  }
  // A curve +c on 26 points and −c on 25: still |c| (RMS, not the mean difference).
  CycleCurve alternating;
  for (size_t k = 0; k < kCyclePoints; ++k) alternating[k] = norm.mean[k] + (k % 2 ? -0.2 : 0.2);
  CHECK(gait_variable_score(alternating, norm) == Approx(0.2));
}

TEST_CASE("the GPS is the RMS of the GVS") {
  const std::vector<double> two = {3.0, 4.0};
  CHECK(gait_profile_score(two) == Approx(std::sqrt((9.0 + 16.0) / 2)));
  const std::vector<double> nine(9, 5.5);
  CHECK(gait_profile_score(nine) == Approx(5.5));
  // Baker's example of one bad variable among nine good ones: 9° among eight 0° is 3°.
  std::vector<double> one_bad(9, 0.0);
  one_bad[4] = 9.0;
  CHECK(gait_profile_score(one_bad) == Approx(3.0));
}

TEST_CASE("the share inside ±1 SD counts the points within the band, its edge included") {
  const NormCurve norm = norm_of(1.0, 0.5);
  CycleCurve model;
  // 20 points 0.25 off, 10 exactly on the band's edge, 21 at 0.75 off: 30 of 51 inside.
  for (size_t k = 0; k < kCyclePoints; ++k) model[k] = k < 20 ? 1.25 : k < 30 ? 0.5 : 1.75;
  CHECK(share_within_sd(model, norm) == Approx(30.0 / 51.0));
  model.fill(1.0);
  CHECK(share_within_sd(model, norm) == 1.0);
}

TEST_CASE("the steady cycle is the second right heel strike to the third, with its events") {
  // Right heel strikes at frames 100, 200, 300 (hand_made_gait.h): the steady cycle is
  // 200 … 300, its left foot off at 10 %, on at 50 %, the right foot off at 60 %.
  const Timeline tl = testing::hand_made_gait();
  const auto cycle = steady_cycle(tl);
  REQUIRE(cycle);
  CHECK(cycle->first == 200);
  CHECK(cycle->last == 300);
  CHECK(cycle->opposite_foot_off == Approx(0.10));
  CHECK(cycle->opposite_foot_contact == Approx(0.50));
  CHECK(cycle->foot_off == Approx(0.60));
  // Resampled at 2 % steps: the cycle's time runs from 2 s to 3 s in 51 even points.
  const CycleCurve t = resample_cycle(tl, *cycle, [](const Frame& f) { return f.time; });
  for (size_t k = 0; k < kCyclePoints; ++k)
    CHECK(t[k] == Approx(2.0 + static_cast<double>(k) / 50.0));
  Timeline seed = tl;
  seed.spec.gait = Gait::Seed;
  CHECK_FALSE(steady_cycle(seed));
  Timeline short_walk = tl;
  short_walk.frames.resize(250);  // two heel strikes only
  CHECK_FALSE(steady_cycle(short_walk));
}

TEST_CASE(
    "the stick person's natural walk: the angles are the model's, its pelvis scored as upright") {
  const Timeline tl = natural_walk(FigureKind::Stick, 6);
  const auto score = score_gait(tl, schwartz2008_norms());
  REQUIRE(score);
  // Fr = 0.18 is v/√(g·l) = √0.18 = 0.424: the Free group's 0.429 is the nearest.
  CHECK(score->dimensionless_speed == Approx(std::sqrt(0.18)).margin(0.02));
  CHECK(score->group->name == "Free");
  // The knee's CGM flexion is the model's ζ, sampled the same way.
  const CycleCurve zeta =
      resample_cycle(tl, score->cycle, [](const Frame& f) { return f.pose.right.zeta; });
  for (size_t k = 0; k < kCyclePoints; ++k) {
    CHECK(score->curves[static_cast<size_t>(GaitVariable::KneeFlexion)][k] ==
          Approx(zeta[k]).margin(1e-9));
  }
  // The trunk stands upright: the pelvic tilt curve is 0, so its GVS is the RMS of the
  // group's mean tilt, and no point is inside the band unless the band reaches 0.
  const NormCurve& tilt = score->group->curves[static_cast<size_t>(GaitVariable::PelvisTilt)];
  double sum = 0.0;
  for (double m : tilt.mean) sum += m * m;
  CHECK(score->gvs[0] == Approx(std::sqrt(sum / kCyclePoints)));
  CHECK(score->gps >= *std::min_element(score->gvs.begin(), score->gvs.end()));
  CHECK(score->gps <= *std::max_element(score->gvs.begin(), score->gvs.end()));
  // The events come from the contacts: the stance is the duty factor β = 0.6 of the cycle
  // (eq. N3), to a frame.
  const double frame = 1.0 / static_cast<double>(score->cycle.last - score->cycle.first);
  CHECK(score->cycle.foot_off == Approx(0.6).margin(frame + 1e-9));
  CHECK(score->cycle.opposite_foot_off == Approx(0.1).margin(frame + 1e-9));
  CHECK(score->cycle.opposite_foot_contact == Approx(0.5).margin(frame + 1e-9));
}

TEST_CASE(
    "walk-solve --report: the natural walk gains the gait lab's section, the seed's report does "
    "not") {
  WalkSpec spec{
      .figure = FigureKind::Stick, .params = default_params(FigureKind::Stick), .steps = 2};
  const std::string seed = compare_gaits(spec);
  CHECK(seed.find("Gait lab") == std::string::npos);
  spec.gait = Gait::Natural;
  const std::string natural = compare_gaits(spec);
  CHECK(natural.find("Gait lab: the natural walk's steady cycle") != std::string::npos);
  CHECK(natural.find("Gait Profile Score: ") != std::string::npos);
  CHECK(natural.find("opposite foot contact") != std::string::npos);
  // Everything else is the seed's report as it was.
  const size_t lab = natural.find("Gait lab");
  const size_t own = natural.find("Gait report: stick, 2 steps");
  REQUIRE(lab != std::string::npos);
  REQUIRE(own != std::string::npos);
  CHECK(natural.substr(0, lab) + natural.substr(own) == seed);
}

TEST_CASE(
    "a natural CSV ends in the gait lab's angles (the knee's ζ) and markers, a seed CSV has none") {
  const Timeline tl = natural_walk(FigureKind::Snowman, 3);
  const auto columns = csv_columns(tl.spec.figure, Gait::Natural);
  const auto angles = gait_angle_columns();
  REQUIRE(columns.size() > angles.size());
  CHECK(std::equal(angles.begin(), angles.end(),
                   columns.end() - static_cast<long>(angles.size() + 3 * kMarkerCount)));
  CHECK(columns.back() == "ltoe_z");
  const auto seed = csv_columns(tl.spec.figure, Gait::Seed);
  CHECK(std::find(seed.begin(), seed.end(), "knee_flexion_r_deg") == seed.end());
  // Read the CSV's rows back: knee_flexion_*_deg is zeta_*_deg, ankle_dorsiflexion_*_deg
  // is ankle_*_deg (eq. of docs/conventions.md), hip_flexion_*_deg is theta_*_deg.
  const std::string csv = to_csv(tl);
  auto index = [&](const std::string& name) {
    return static_cast<size_t>(std::find(columns.begin(), columns.end(), name) - columns.begin());
  };
  size_t start = csv.find('\n') + 1, rows = 0;
  while (start < csv.size()) {
    const size_t end = csv.find('\n', start);
    std::vector<std::string> f;
    for (size_t a = start;;) {
      const size_t comma = std::min(csv.find(',', a), end);
      f.push_back(csv.substr(a, comma - a));
      if (comma == end) break;
      a = comma + 1;
    }
    REQUIRE(f.size() == columns.size());
    for (const char* side : {"r", "l"}) {
      const std::string s(side);
      CHECK(std::stod(f[index("knee_flexion_" + s + "_deg")]) ==
            Approx(std::stod(f[index("zeta_" + s + "_deg")])).margin(1e-6));
      CHECK(std::stod(f[index("ankle_dorsiflexion_" + s + "_deg")]) ==
            Approx(std::stod(f[index("ankle_" + s + "_deg")])).margin(1e-6));
      CHECK(std::stod(f[index("hip_flexion_" + s + "_deg")]) ==
            Approx(std::stod(f[index("theta_" + s + "_deg")])).margin(1e-6));
    }
    // Then the markers, where place_markers puts them.
    const Markers markers =
        place_markers(tl.frames[rows].joints, true, marker_placement(tl.spec.params));
    for (size_t k = 0; k < kMarkerCount; ++k) {
      const size_t x = index(marker_names()[k] + "_x");
      for (size_t c = 0; c < 3; ++c) {
        CHECK(std::stod(f[x + c]) == Approx(markers[k][static_cast<Eigen::Index>(c)]).margin(1e-9));
      }
    }
    ++rows;
    start = end + 1;
  }
  CHECK(rows == tl.frames.size());
}

}  // namespace walk
