#include "preview/side_marks.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "preview/palette.h"
#include "solver/io/ruler.h"
#include "solver/model/pose.h"

namespace preview {

namespace {

walk::Contact contact_of(const walk::Frame& f, walk::Side side) {
  return side == walk::Side::Right ? f.contact_right : f.contact_left;
}

// The foot's heel and toe x (a natural walk's feet), or its sphere's width (the seed's).
std::pair<double, double> foot_extent(const walk::Timeline& tl, const walk::Frame& f,
                                      walk::Side side, double foot_radius) {
  const bool right = side == walk::Side::Right;
  if (tl.spec.gait == walk::Gait::Natural) {
    const double heel = walk::at(f.joints, right ? walk::Joint::HeelR : walk::Joint::HeelL).x();
    const double toe = walk::at(f.joints, right ? walk::Joint::ToeR : walk::Joint::ToeL).x();
    return {std::min(heel, toe), std::max(heel, toe)};
  }
  const double x = walk::at(f.joints, right ? walk::Joint::FootR : walk::Joint::FootL).x();
  return {x - foot_radius, x + foot_radius};
}

constexpr walk::Colour kRulerInk{0.92f, 0.92f, 0.88f};
constexpr walk::Colour kContact{1.00f, 0.90f, 0.10f};

}  // namespace

std::vector<Footprint> footprints(const walk::Timeline& tl, double foot_radius) {
  std::vector<Footprint> prints;
  for (const walk::Side side : {walk::Side::Right, walk::Side::Left}) {
    size_t i = 0;
    while (i < tl.frames.size()) {
      if (contact_of(tl.frames[i], side) == walk::Contact::Swing) {
        ++i;
        continue;
      }
      size_t last = i;
      while (last + 1 < tl.frames.size() &&
             contact_of(tl.frames[last + 1], side) != walk::Contact::Swing) {
        ++last;
      }
      // Where the foot lies flat (the heel and toe rockers only roll over its ends); a
      // plant that never lies flat covers every point it touched.
      double from = 1e300, to = -1e300;
      bool flat = false;
      for (size_t k = i; k <= last && !flat; ++k) {
        flat = contact_of(tl.frames[k], side) == walk::Contact::Flat;
        const auto [a, b] = foot_extent(tl, tl.frames[k], side, foot_radius);
        if (flat) {
          from = a;
          to = b;
        } else {
          from = std::min(from, a);
          to = std::max(to, b);
        }
      }
      prints.push_back({side, static_cast<int>(i), static_cast<int>(last), from, to});
      i = last + 1;
    }
  }
  std::stable_sort(prints.begin(), prints.end(),
                   [](const Footprint& a, const Footprint& b) { return a.first < b.first; });
  return prints;
}

std::vector<ContactMark> contact_marks(const walk::Timeline& tl, const walk::Frame& f,
                                       double foot_radius) {
  std::vector<ContactMark> marks;
  for (const walk::Side side : {walk::Side::Right, walk::Side::Left}) {
    const walk::Contact contact = contact_of(f, side);
    if (contact == walk::Contact::Swing) continue;
    auto [from, to] = foot_extent(tl, f, side, foot_radius);
    if (tl.spec.gait == walk::Gait::Natural && contact != walk::Contact::Flat) {
      // A rocker touches at one end of the foot: the heel, or the toe.
      const bool right = side == walk::Side::Right;
      const walk::Joint end = contact == walk::Contact::Heel
                                  ? (right ? walk::Joint::HeelR : walk::Joint::HeelL)
                                  : (right ? walk::Joint::ToeR : walk::Joint::ToeL);
      const double x = walk::at(f.joints, end).x();
      from = x - foot_radius;
      to = x + foot_radius;
    }
    marks.push_back({side, contact, from, to});
  }
  return marks;
}

std::string ruler_label(double x) {
  // A minus sign, not a hyphen, as the HUD writes negative numbers.
  const std::string number = fmt::format("{:g} m", std::abs(x) < 1e-9 ? 0.0 : std::abs(x));
  return x < -1e-9 ? "\u2212" + number : number;
}

RulerTicks ruler_ticks(double x_from, double x_to, double px_per_metre, double label_width,
                       double gap) {
  const walk::MetricRuler ruler =
      walk::metric_ruler(x_from, x_to, 10.0, [&](const walk::MetricRuler& r) {
        return walk::MetricRuler::metres(r.numbered_every) * px_per_metre >= label_width + gap;
      });
  RulerTicks ticks;
  ticks.label_step = walk::MetricRuler::metres(ruler.numbered_every);
  const bool minor = 0.1 * px_per_metre >= 3;  // else the tenths are a grey smear
  for (long k = ruler.first; k <= ruler.last; ++k) {
    if (ruler.numbered(k)) {
      ticks.numbered.push_back(walk::MetricRuler::metres(k));
    } else if (minor) {
      ticks.minor.push_back(walk::MetricRuler::metres(k));
    }
  }
  return ticks;
}

SideMarks side_marks(const walk::Timeline& tl, size_t frame, const ViewMatrices& m,
                     const Viewport& vp, int window_height, double ground_height, double px,
                     const std::function<double(std::string_view, double)>& measure) {
  SideMarks marks;
  if (tl.frames.empty()) return marks;
  frame = std::min(frame, tl.frames.size() - 1);
  const auto pixel = [&](double x) {
    return project_to_pixel(m, vp, window_height, walk::Vec3(x, ground_height, 0));
  };
  const glm::dvec2 origin = pixel(0), metre = pixel(1);
  marks.ground_y = origin.y;
  marks.px_per_metre = std::abs(metre.x - origin.x);
  if (marks.px_per_metre <= 0) return marks;
  const double view_left = vp.x, view_right = vp.x + vp.width;
  const double x_from = (view_left - origin.x) / marks.px_per_metre;
  const double x_to = (view_right - origin.x) / marks.px_per_metre;
  const auto X = [&](double x) { return origin.x + (x - 0.0) * marks.px_per_metre; };
  walk::PaintLayers d;
  const double g = marks.ground_y;
  const double foot_radius = -ground_height;

  // Two lanes under the ground line: the right foot's prints, then the left's. A print
  // already made is solid; one still to come is faint.
  const double lane = 0.4 * px, lane_gap = 0.12 * px;
  const auto lane_top = [&](walk::Side side) {
    return g + lane_gap + (side == walk::Side::Right ? 0 : lane + lane_gap);
  };
  const walk::Frame& now = tl.frames[frame];
  const auto leg_colour = [&](walk::Side side) {
    const Rgb c =
        material_colour(tl.spec.figure, side == walk::Side::Right ? walk::Material::LegRight
                                                                  : walk::Material::LegLeft);
    return walk::Colour{c[0], c[1], c[2]};
  };
  // Marks are cut at the view's sides: a long walk's camera shows only part of the ground.
  const auto clipped = [&](double x0, double x1, double least) {
    x1 = std::max(x1, x0 + least);
    return std::pair{std::max(x0, view_left), std::min(x1, view_right)};
  };
  for (const Footprint& print : footprints(tl, foot_radius)) {
    const auto [x0, x1] = clipped(X(print.x_from), X(print.x_to), 2.0);
    if (x1 <= x0) continue;
    const bool made = print.first <= now.index;
    d.rects.push_back(
        {x0, lane_top(print.side), x1 - x0, lane, leg_colour(print.side), made ? 1.0f : 0.3f});
  }
  // This frame's contacts: a bright patch on the ground line where each foot touches.
  marks.contacts = contact_marks(tl, now, foot_radius);
  for (const ContactMark& mark : marks.contacts) {
    const auto [x0, x1] = clipped(X(mark.x_from), X(mark.x_to), 3.0);
    if (x1 > x0) d.rects.push_back({x0, g - 0.14 * px, x1 - x0, 0.28 * px, kContact});
  }
  // The ruler under the lanes: its line, tenths, numbered ticks and their numbers.
  const double ruler_y = g + 2 * (lane + lane_gap) + 0.2 * px;
  double widest = 0;
  for (double x = std::floor(x_from); x <= std::ceil(x_to); x += 0.5) {
    widest = std::max(widest, measure(ruler_label(x), px));
  }
  marks.ticks = ruler_ticks(x_from, x_to, marks.px_per_metre, widest, px);
  d.lines.push_back({{{view_left, ruler_y}, {view_right, ruler_y}}, kRulerInk, 1.0});
  for (double x : marks.ticks.minor) {
    const bool half = std::abs(x * 2 - std::round(x * 2)) < 1e-9;
    d.lines.push_back(
        {{{X(x), ruler_y}, {X(x), ruler_y + (half ? 0.4 : 0.25) * px}}, kRulerInk, 1.0, {}, 0.8f});
  }
  const double number_baseline = ruler_y + 0.5 * px + 0.95 * px;
  for (double x : marks.ticks.numbered) {
    d.lines.push_back({{{X(x), ruler_y}, {X(x), ruler_y + 0.5 * px}}, kRulerInk, 2.0});
    const std::string text = ruler_label(x);
    const double w = measure(text, px);
    if (X(x) - w / 2 < view_left || X(x) + w / 2 > view_right) continue;  // half out of view
    d.texts.push_back({{X(x), number_baseline}, text, px, kRulerInk, walk::TextAnchor::Middle});
    marks.number_boxes.push_back({X(x) - w / 2, number_baseline - 0.8 * px, w, px, kRulerInk});
  }
  // Under the numbers, what each foot on the ground does now ("R heel"), under its contact;
  // the two feet's words joined when they would touch (at rest both are at one x).
  const double contact_baseline = number_baseline + 1.2 * px;
  std::vector<std::pair<double, std::string>> words;
  for (const ContactMark& mark : marks.contacts) {
    const char* name = walk::name_of(walk::kContactNames, mark.contact);
    words.emplace_back(X(0.5 * (mark.x_from + mark.x_to)),
                       fmt::format("{} {}", mark.side == walk::Side::Right ? "R" : "L", name));
  }
  if (words.size() == 2) {
    const double room = 0.5 * (measure(words[0].second, px) + measure(words[1].second, px)) + px;
    if (std::abs(words[0].first - words[1].first) < room) {
      words = {{0.5 * (words[0].first + words[1].first),
                words[0].second + " \u00b7 " + words[1].second}};
    }
  }
  for (const auto& [x, text] : words) {
    const double half = 0.5 * measure(text, px);
    const double inside =
        std::clamp(x, view_left + half, std::max(view_left + half, view_right - half));
    d.texts.push_back({{inside, contact_baseline}, text, px, kContact, walk::TextAnchor::Middle});
  }
  std::move(d).paint_onto(marks.drawing);
  return marks;
}

}  // namespace preview
