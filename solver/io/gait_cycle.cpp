#include "solver/io/gait_cycle.h"

#include <algorithm>
#include <vector>

namespace walk {

namespace {

bool down(Contact c) {
  return c != Contact::Swing;
}

// The first frame in (from, to] where `is` holds, or nothing.
std::optional<size_t> first_frame(const Timeline& tl, size_t from, size_t to,
                                  const std::function<bool(const Frame&)>& is) {
  for (size_t i = from + 1; i <= to; ++i) {
    if (is(tl.frames[i])) return i;
  }
  return std::nullopt;
}

}  // namespace

std::optional<GaitCycle> steady_cycle(const Timeline& tl) {
  if (tl.spec.gait != Gait::Natural) return std::nullopt;
  std::vector<size_t> strikes;
  for (size_t i = 1; i < tl.frames.size() && strikes.size() < 3; ++i) {
    if (!down(tl.frames[i - 1].contact_right) && down(tl.frames[i].contact_right)) {
      strikes.push_back(i);
    }
  }
  if (strikes.size() < 3) return std::nullopt;
  GaitCycle c{strikes[1], strikes[2]};
  const auto left_off =
      first_frame(tl, c.first, c.last, [](const Frame& f) { return !down(f.contact_left); });
  if (!left_off) return std::nullopt;
  const auto left_on =
      first_frame(tl, *left_off, c.last, [](const Frame& f) { return down(f.contact_left); });
  const auto right_off =
      first_frame(tl, c.first, c.last, [](const Frame& f) { return !down(f.contact_right); });
  if (!left_on || !right_off) return std::nullopt;
  const double t0 = tl.frames[c.first].time, span = tl.frames[c.last].time - t0;
  auto share = [&](size_t i) { return (tl.frames[i].time - t0) / span; };
  c.opposite_foot_off = share(*left_off);
  c.opposite_foot_contact = share(*left_on);
  c.foot_off = share(*right_off);
  return c;
}

CycleCurve resample_cycle(const Timeline& tl, const GaitCycle& cycle,
                          const std::function<double(const Frame&)>& value) {
  CycleCurve curve{};
  const double t0 = tl.frames[cycle.first].time, t1 = tl.frames[cycle.last].time;
  size_t i = cycle.first;  // the frame at or before the sample's time
  for (size_t k = 0; k < kCyclePoints; ++k) {
    const double t = t0 + (t1 - t0) * static_cast<double>(k) / (kCyclePoints - 1);
    while (i + 1 < cycle.last && tl.frames[i + 1].time <= t) ++i;
    const Frame& a = tl.frames[i];
    const Frame& b = tl.frames[std::min(i + 1, cycle.last)];
    const double u = b.time > a.time ? std::clamp((t - a.time) / (b.time - a.time), 0.0, 1.0) : 0.0;
    curve[k] = (1 - u) * value(a) + u * value(b);
  }
  return curve;
}

}  // namespace walk
