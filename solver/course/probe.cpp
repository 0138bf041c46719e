#include "solver/course/probe.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>

#include "solver/base/input_error.h"
#include "solver/model/fall.h"
#include "solver/model/ik.h"
#include "solver/model/natural_gait.h"
#include "solver/model/natural_timing.h"
#include "solver/model/pseudo_inverse.h"
#include "solver/model/state2_lift.h"
#include "solver/model/state3_step.h"
#include "solver/model/state4_pullup.h"
#include "solver/model/two_link_ik.h"

namespace walk {

namespace {

// A probe is shown whole up to twice a usual one's length (the lessons' longest is 70).
constexpr size_t kMaxProbeShown = 160;

// ---- parsing --------------------------------------------------------------------------------

[[noreturn]] void fail(const std::string& probe, const std::string& message) {
  throw InputError("probe " + quoted_text(probe, kMaxProbeShown) + ": " + message);
}

// "'x' is not a coordinate (allowed: x, y, z); did you mean 'x'?"
[[noreturn]] void unknown(const std::string& probe, const std::string& what,
                          const std::string& name, const std::vector<std::string>& allowed) {
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  std::string message = quoted_text(name) + " is not " + what + " (allowed: " + list + ")";
  const std::string guess = nearest_name(name, allowed);
  if (!guess.empty()) message += "; did you mean '" + guess + "'?";
  fail(probe, message);
}

bool is_name_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}

double to_number(const std::string& probe, const std::string& text) {
  double value = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || ec != std::errc() || ptr != text.data() + text.size()) {
    fail(probe, quoted_text(text) + " is not a number");
  }
  return value;
}

// A whole number in [lo, hi], checked as the double it was read as: converting one out of
// int's range (frame(2147483648), [1e10]) is undefined behaviour.
int whole_number_in(const std::string& probe, double value, const std::string& what, int lo,
                    int hi) {
  if (!(value >= lo && value <= hi) || value != std::floor(value)) {
    fail(probe, what + " = " + format_number(value) +
                    " is out of range; allowed a whole number in [" + std::to_string(lo) + ", " +
                    std::to_string(hi) + "]");
  }
  return static_cast<int>(value);
}

std::vector<ProbeSegment> parse_path(const std::string& probe, const std::string& text) {
  std::vector<ProbeSegment> path;
  size_t i = 0;
  while (true) {
    ProbeSegment seg;
    const size_t begin = i;
    while (i < text.size() && is_name_char(text[i])) ++i;
    seg.name = text.substr(begin, i - begin);
    if (seg.name.empty()) fail(probe, "expected a name at " + quoted_text(text.substr(begin)));
    if (i < text.size() && text[i] == '(') {
      const size_t close = text.find(')', i);
      if (close == std::string::npos) fail(probe, "missing ')'");
      seg.called = true;
      std::string inside = text.substr(i + 1, close - i - 1);
      size_t start = 0;
      while (!inside.empty() && start <= inside.size()) {
        const size_t comma = std::min(inside.find(',', start), inside.size());
        const std::string item = inside.substr(start, comma - start);
        const size_t eq = item.find('=');
        if (eq == std::string::npos) {
          seg.args.push_back({"", item});
        } else {
          seg.args.push_back({item.substr(0, eq), item.substr(eq + 1)});
        }
        start = comma + 1;
      }
      i = close + 1;
    }
    while (i < text.size() && text[i] == '[') {
      const size_t close = text.find(']', i);
      if (close == std::string::npos) fail(probe, "missing ']'");
      // A step (below kMaxSteps) or a matrix row or column.
      const double index = to_number(probe, text.substr(i + 1, close - i - 1));
      seg.indices.push_back(whole_number_in(probe, index, "an index [i]", 0, kMaxSteps));
      i = close + 1;
    }
    path.push_back(seg);
    if (i == text.size()) return path;
    if (text[i] != '.') fail(probe, "unexpected " + quoted_text(text.substr(i, 1)));
    ++i;
  }
}

// A timeline probe starts at a state (every row of state_info.h, by its name) or the walk.
const std::vector<std::string>& timeline_heads() {
  static const std::vector<std::string> heads = [] {
    std::vector<std::string> names;
    for (const auto& state : kStateNames) names.emplace_back(state.name);
    names.emplace_back("walk");
    return names;
  }();
  return heads;
}
const std::vector<std::string>& equation_heads() {
  static const std::vector<std::string> heads = {
      "lift_start", "lift_end",   "lift_foot", "step_end", "step_hip", "step_foot", "pullup_start",
      "pullup_end", "pullup_hip", "jacobian",  "pinv",     "damped",   "svd",       "pinv_step",
      "ik_step",    "knee_back",  "fall",      "pendulum", "natural"};
  return heads;
}

ProbeTerm parse_term(const std::string& probe, std::string text) {
  ProbeTerm term;
  if (text.rfind("with(", 0) == 0) {
    const size_t close = text.find(").");
    if (close == std::string::npos) fail(probe, "with(...) must be followed by '.' and a path");
    const ProbeSegment with = parse_path(probe, text.substr(0, close + 1)).front();
    for (const ProbeArg& arg : with.args) {
      if (arg.name == "figure") {
        term.with.figure = arg.value;
      } else if (arg.name == "gait") {
        term.with.gait = arg.value;
      } else if (arg.name == "ik") {
        term.with.ik = arg.value;
      } else if (arg.name == "fall") {
        term.with.fall = arg.value;
      } else if (arg.name == "steps") {
        term.with.steps =
            whole_number_in(probe, to_number(probe, arg.value), "with(steps)", 1, kMaxSteps);
      } else {
        // Checked now (name and range), so a lesson with with(N=1e9) does not load.
        const double value = to_number(probe, arg.value);
        Params scratch;
        try {
          set_param(scratch, arg.name, value, "with(...)");
        } catch (const InputError& e) {
          fail(probe, e.what());
        }
        term.with.params.emplace_back(arg.name, value);
      }
    }
    term.with.where = "probe " + quoted_text(probe, kMaxProbeShown);
    text = text.substr(close + 2);
  }
  term.path = parse_path(probe, text);
  std::vector<std::string> heads = timeline_heads();
  heads.insert(heads.end(), equation_heads().begin(), equation_heads().end());
  const std::string& head = term.path.front().name;
  if (std::find(heads.begin(), heads.end(), head) == heads.end()) {
    unknown(probe, "a probe head", head, heads);
  }
  return term;
}

bool reads_timeline(const ProbeTerm& term) {
  const auto& heads = timeline_heads();
  return std::find(heads.begin(), heads.end(), term.path.front().name) != heads.end();
}

// ---- evaluation: walking a path -------------------------------------------------------------

// Reads a path's segments one by one and reports what it does not understand.
class Reader {
 public:
  Reader(const std::string& probe, const std::vector<ProbeSegment>& path)
      : probe_(probe), path_(path) {}
  const ProbeSegment& next(const std::string& what, const std::vector<std::string>& allowed) {
    if (pos_ >= path_.size()) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      fail(probe_, "ends too soon: expected " + what + " (one of: " + list + ")");
    }
    const ProbeSegment& seg = path_[pos_++];
    if (std::find(allowed.begin(), allowed.end(), seg.name) == allowed.end()) {
      unknown(probe_, what, seg.name, allowed);
    }
    return seg;
  }
  void end() const {
    if (pos_ < path_.size())
      fail(probe_, "unexpected " + quoted_text("." + path_[pos_].name) + " at the end");
  }
  const std::string& probe() const { return probe_; }

 private:
  const std::string& probe_;
  const std::vector<ProbeSegment>& path_;
  size_t pos_ = 0;
};

// A segment's arguments by name, in written units; every one must be used.
class Args {
 public:
  Args(const std::string& probe, const ProbeSegment& seg) : probe_(probe), seg_(seg) {
    used_.assign(seg.args.size(), false);
  }
  bool has(const std::string& name) const {
    return std::any_of(seg_.args.begin(), seg_.args.end(),
                       [&](const ProbeArg& a) { return a.name == name; });
  }
  double number(const std::string& name) {
    for (size_t i = 0; i < seg_.args.size(); ++i) {
      if (seg_.args[i].name == name) {
        used_[i] = true;
        return to_number(probe_, seg_.args[i].value);
      }
    }
    fail(probe_, seg_.name + "(...) needs the argument " + name + "=");
  }
  double number_or(const std::string& name, double fallback) {
    return has(name) ? number(name) : fallback;
  }
  double angle(const std::string& name) { return radians(number(name)); }  // given in degrees
  double angle_or(const std::string& name, double fallback) {
    return has(name) ? angle(name) : fallback;
  }
  double positional() {
    if (seg_.args.size() == 1 && seg_.args[0].name.empty()) {
      used_[0] = true;
      return to_number(probe_, seg_.args[0].value);
    }
    fail(probe_, seg_.name + "(...) needs one number, e.g. " + seg_.name + "(12)");
  }
  void done(const std::vector<std::string>& allowed) const {
    for (size_t i = 0; i < seg_.args.size(); ++i) {
      if (!used_[i]) unknown(probe_, "an argument of " + seg_.name, seg_.args[i].name, allowed);
    }
  }

 private:
  const std::string& probe_;
  const ProbeSegment& seg_;
  std::vector<bool> used_;
};

double component(Reader& r, const Vec2& v) {
  const bool x = r.next("a component", {"x", "y"}).name == "x";
  r.end();
  return x ? v.x() : v.y();
}

double matrix_entry(const std::string& probe, const ProbeSegment& seg, const Mat2& M) {
  if (seg.indices.size() != 2 || seg.indices[0] < 0 || seg.indices[0] > 1 || seg.indices[1] < 0 ||
      seg.indices[1] > 1) {
    fail(probe, seg.name + "(...) is a 2x2 matrix: write [row][column], each 0 or 1");
  }
  return M(seg.indices[0], seg.indices[1]);
}

// ---- timeline quantities --------------------------------------------------------------------

std::vector<std::string> joint_names() {
  std::vector<std::string> names;
  for (int k = 0; k < kJointCount; ++k) names.emplace_back(joint_name(static_cast<Joint>(k)));
  return names;
}

static_assert(static_cast<int>(Contact::Swing) == 0 && static_cast<int>(Contact::Toe) == 3,
              "lessons/README.md numbers the contacts 0 swing, 1 heel, 2 flat, 3 toe");

using FrameScalar = double (*)(const Frame&);
const std::map<std::string, FrameScalar>& frame_scalars() {
  static const std::map<std::string, FrameScalar> scalars = {
      {"alpha_deg", [](const Frame& f) { return degrees(f.alpha); }},
      {"beta_deg", [](const Frame& f) { return degrees(f.beta); }},
      {"pitch_deg", [](const Frame& f) { return degrees(f.pose.pitch); }},
      {"theta_r_deg", [](const Frame& f) { return degrees(f.pose.right.theta); }},
      {"zeta_r_deg", [](const Frame& f) { return degrees(f.pose.right.zeta); }},
      {"theta_l_deg", [](const Frame& f) { return degrees(f.pose.left.theta); }},
      {"zeta_l_deg", [](const Frame& f) { return degrees(f.pose.left.zeta); }},
      {"arm_r_deg", [](const Frame& f) { return degrees(f.pose.arm_right.swing); }},
      {"arm_l_deg", [](const Frame& f) { return degrees(f.pose.arm_left.swing); }},
      {"elbow_r_deg", [](const Frame& f) { return degrees(f.pose.arm_right.elbow); }},
      {"elbow_l_deg", [](const Frame& f) { return degrees(f.pose.arm_left.elbow); }},
      {"t", [](const Frame& f) { return f.t; }},
      {"time", [](const Frame& f) { return f.time; }},
      {"index", [](const Frame& f) { return static_cast<double>(f.index); }},
      {"frame_in_state", [](const Frame& f) { return static_cast<double>(f.frame_in_state); }},
      {"planted_r", [](const Frame& f) { return f.planted_right ? 1.0 : 0.0; }},
      {"planted_l", [](const Frame& f) { return f.planted_left ? 1.0 : 0.0; }},
      // The natural gait's feet: the pitch (toe up > 0) and the contact, numbered as
      // Contact is: 0 swing, 1 heel, 2 flat, 3 toe.
      {"foot_pitch_r_deg", [](const Frame& f) { return degrees(f.pose.right.foot); }},
      {"foot_pitch_l_deg", [](const Frame& f) { return degrees(f.pose.left.foot); }},
      {"contact_r", [](const Frame& f) { return static_cast<double>(f.contact_right); }},
      {"contact_l", [](const Frame& f) { return static_cast<double>(f.contact_left); }},
  };
  return scalars;
}

double ik_quantity(Reader& r, const IkReport& ik) {
  const std::string name =
      r.next("an IK diagnostic", {"residual", "iterations", "branch", "limited", "sigma0", "sigma1",
                                  "condition", "target", "reached"})
          .name;
  if (name == "target") return component(r, ik.target);
  if (name == "reached") return component(r, ik.reached);
  r.end();
  if (name == "residual") return ik.residual;
  if (name == "iterations") return ik.iterations;
  if (name == "branch") return ik.branch ? 1.0 : 0.0;
  if (name == "limited") return ik.limited ? 1.0 : 0.0;
  if (name == "sigma0") return ik.sigma[0];
  if (name == "sigma1") return ik.sigma[1];
  return ik.condition;
}

// Everything after the frame selector: a joint's coordinate, an angle, an IK diagnostic.
double frame_quantity(Reader r, const Frame& f) {
  std::vector<std::string> allowed = joint_names();
  for (const auto& [name, get] : frame_scalars()) allowed.push_back(name);
  allowed.push_back("ik");
  const std::string name = r.next("a frame quantity", allowed).name;
  if (name == "ik") return ik_quantity(r, f.ik);
  if (const auto it = frame_scalars().find(name); it != frame_scalars().end()) {
    r.end();
    return it->second(f);
  }
  const auto names = joint_names();
  const auto k = std::find(names.begin(), names.end(), name) - names.begin();
  const Vec3& p = f.joints[static_cast<size_t>(k)];
  const std::string axis = r.next("a coordinate", {"x", "y", "z"}).name;
  r.end();
  return axis == "x" ? p.x() : axis == "y" ? p.y() : p.z();
}

// The frame of one of the walk's events, from `where` (heel_strike(k), toe_off(k) or
// hip_past(x)): the first frame at or after it, so the event itself happened between the
// frame before and this one. A heel strike is a foot that swung landing on its heel (the
// natural gait's; the closing step's flat landing is none); a toe-off is a planted foot
// leaving the ground (the seed's lift-offs count too); k counts from 0 in the walk's order.
int event_frame(const std::string& probe, const Timeline& tl, const ProbeSegment& where) {
  Args args(probe, where);
  const double value = args.positional();
  const auto& frames = tl.frames;
  if (where.name == "hip_past") {
    for (const Frame& f : frames) {
      if (at(f.joints, Joint::Hip).x() >= value) return f.index;
    }
    fail(probe, "the hip never reaches x = " + format_number(value) + " m (it ends at x = " +
                    format_number(at(frames.back().joints, Joint::Hip).x()) + " m)");
  }
  const bool strike = where.name == "heel_strike";
  const int k = whole_number_in(probe, value, where.name + "(k)", 0, kMaxFrames);
  int seen = 0;
  for (size_t i = 1; i < frames.size(); ++i) {
    for (const auto contact : {&Frame::contact_right, &Frame::contact_left}) {
      const Contact before = frames[i - 1].*contact, now = frames[i].*contact;
      const bool event = strike ? before == Contact::Swing && now == Contact::Heel
                                : before != Contact::Swing && now == Contact::Swing;
      if (event && seen++ == k) return static_cast<int>(i);
    }
  }
  fail(probe, where.name + "(" + std::to_string(k) + ") is out of range; the walk has " +
                  std::to_string(seen) + (strike ? " heel strikes" : " toe-offs") +
                  (seen ? ", 0 to " + std::to_string(seen - 1) : std::string()));
}

double timeline_probe(Reader r, const std::vector<ProbeSegment>& path, const Timeline& tl) {
  const ProbeSegment& head = r.next("a state", timeline_heads());
  int first = 0, last = static_cast<int>(tl.frames.size()) - 1;
  const StateSpan* span = nullptr;
  if (head.name != "walk") {
    const StateKind kind = parse_state(head.name);
    const int step = head.indices.empty() ? 0 : head.indices[0];
    // The final rest belongs to the last step too; a state's first span in the step is it.
    for (const StateSpan& s : tl.spans) {
      if (s.state == kind && s.step == step) {
        span = &s;
        break;
      }
    }
    if (!span) {
      fail(r.probe(), "the walk has no state '" + head.name + "' in step " + std::to_string(step) +
                          " (it has " + std::to_string(tl.spec.steps) + " steps)");
    }
    first = span->first;
    last = span->last;
  }
  // A state's frames are i = 1 … n; its i = 0 (start, frame(0)) is the pose it starts from,
  // the previous state's last frame. `frames` counts the state's own n.
  const int own = last - first + 1;
  if (span && span->state != StateKind::Rest && first > 0) --first;
  const ProbeSegment& where = r.next(
      "a frame or span quantity", {"start", "end", "frame", "at", "min", "max", "frames", "drift",
                                   "max_drift", "first", "heel_strike", "toe_off", "hip_past"});
  const int count = last - first + 1;
  if (where.name == "heel_strike" || where.name == "toe_off" || where.name == "hip_past") {
    if (span)
      fail(r.probe(), where.name + "(...) is the walk's: write walk." + where.name + "(...)");
    return frame_quantity(r, tl.frames[static_cast<size_t>(event_frame(r.probe(), tl, where))]);
  }
  if (where.name == "frames" || where.name == "drift" || where.name == "max_drift" ||
      where.name == "first") {
    r.end();
    if (where.name == "frames") return own;
    if (where.name == "first") return span ? span->first : first;
    if (where.name == "max_drift") return tl.max_drift;
    if (!span) fail(r.probe(), "drift is a state's: write e.g. step.drift");
    return span->drift;
  }
  if (where.name == "min" || where.name == "max") {
    double best = where.name == "min" ? INFINITY : -INFINITY;
    for (int k = first; k <= last; ++k) {
      const double v = frame_quantity(r, tl.frames[static_cast<size_t>(k)]);
      best = where.name == "min" ? std::min(best, v) : std::max(best, v);
    }
    return best;
  }
  int offset = 0;
  if (where.name == "end") offset = count - 1;
  if (where.name == "frame") {
    Args args(r.probe(), where);
    offset = whole_number_in(r.probe(), args.positional(), "frame(i)", 0, kMaxFrames);
    if (offset >= count) {
      fail(r.probe(), "frame(" + std::to_string(offset) + ") is out of range; this span has " +
                          std::to_string(count) + " frames, 0 to " + std::to_string(count - 1));
    }
  }
  if (where.name == "at") {
    Args args(r.probe(), where);
    const double fraction = args.positional();
    if (!(fraction >= 0 && fraction <= 1)) fail(r.probe(), "at(f) needs 0 <= f <= 1");
    offset = static_cast<int>(std::lround(fraction * (count - 1)));
  }
  (void)path;
  return frame_quantity(r, tl.frames[static_cast<size_t>(first + offset)]);
}

// ---- equation quantities --------------------------------------------------------------------

double fall_alpha1(const WalkSpec& spec) {
  return fall_angles(spec.params, spec.fall).back();
}

// jacobian / pinv / damped / svd / pinv_step / ik_step / knee_back on one of the chains.
template <class Chain>
double chain_operation(Reader& r, const std::string& op, const ProbeSegment& seg, Args& args,
                       const Chain& chain, const Params& p, const char* first_name) {
  const std::string probe = r.probe();
  const std::string first_deg = std::string(first_name) + "_deg";
  const std::string dfirst_deg = "d" + first_deg;
  if (op == "knee_back") {
    const Vec2 target{args.number("x"), args.number("y")};
    args.done({"x", "y"});
    const Vec2 q = knee_back_ik(chain, p.L, p.L, target);
    const bool first = r.next("an angle", {first_deg, "zeta_deg"}).name == first_deg;
    r.end();
    return degrees(first ? q[0] : q[1]);
  }
  const Vec2 q{args.angle(first_name), args.angle("zeta")};
  const Mat2 J = chain.jacobian(q);
  const Svd2 svd = svd2(J);
  if (op == "jacobian" || op == "pinv" || op == "damped") {
    Mat2 M = J;
    if (op == "pinv") M = pseudo_inverse(svd, p.sv_threshold);
    if (op == "damped") M = damped_inverse(svd, args.number("lambda"));
    args.done({first_name, "zeta", "lambda"});
    r.end();
    return matrix_entry(probe, seg, M);
  }
  if (op == "svd") {
    args.done({first_name, "zeta"});
    const std::string name = r.next("a singular value", {"sigma0", "sigma1", "condition"}).name;
    r.end();
    if (name == "sigma0") return svd.sigma[0];
    if (name == "sigma1") return svd.sigma[1];
    return condition_number(svd);
  }
  // One IK update: the plain pseudo-inverse step (eq. 5), or the solver's (with its
  // straight-knee branch and the knee's clamp).
  const Vec2 dp{args.number("dx"), args.number("dy")};
  args.done({first_name, "zeta", "dx", "dy"});
  const Vec2 next = op == "pinv_step" ? Vec2(q + pseudo_inverse(svd, p.sv_threshold) * dp)
                                      : ik_step(chain, q, dp, IkSettings::from(p));
  const std::string name =
      r.next("an angle", {first_deg, "zeta_deg", dfirst_deg, "dzeta_deg", "x", "y"}).name;
  if (name == "x" || name == "y") {
    r.end();
    const Vec2 reached = chain.position(next);
    return name == "x" ? reached.x() : reached.y();
  }
  r.end();
  if (name == first_deg) return degrees(next[0]);
  if (name == "zeta_deg") return degrees(next[1]);
  if (name == dfirst_deg) return degrees(next[0] - q[0]);
  return degrees(next[1] - q[1]);
}

double chain_probe(Reader& r, const std::string& op, const WalkSpec& spec) {
  const Params& p = spec.params;
  const ProbeSegment& seg = r.next("a chain", {"lift", "step", "pullup"});
  Args args(r.probe(), seg);
  if (seg.name == "lift") {
    return chain_operation(r, op, seg, args, LiftChain{p.L}, p, "theta");
  }
  if (seg.name == "step") {
    const StepChain chain{p.L, args.angle("alpha")};
    return chain_operation(r, op, seg, args, chain, p, "theta");
  }
  return chain_operation(r, op, seg, args, PullupChain{p.L, args.number_or("s", p.s)}, p, "beta");
}

double fall_probe(Reader& r, const WalkSpec& spec) {
  const Params& p = spec.params;
  const ProbeSegment& seg = r.next("a fall model", {"quadratic", "pendulum"});
  Args args(r.probe(), seg);
  const double t = args.has("t") ? args.number("t") : args.number("i") * p.dt;
  args.done({"t", "i"});
  FallState state{p.c0, p.c1};
  if (seg.name == "quadratic") {
    state.alpha = quadratic_alpha(p, t);
    state.omega = 2 * p.c2 * t + p.c1;
  } else {
    // Whole frames of dt, as the solver steps it (t must be a multiple of dt); no more
    // than a walk may have, so that fall.pendulum(i=1e12) is refused, not run for hours.
    const int frames =
        whole_number_in(r.probe(), std::round(t / p.dt), "the fall's frame t/dt", 0, kMaxFrames);
    const PendulumBody body = pendulum_body(p);
    for (int i = 0; i < frames; ++i) state = pendulum_advance(body, state, p.dt);
  }
  const bool alpha = r.next("a fall quantity", {"alpha_deg", "omega_deg"}).name == "alpha_deg";
  r.end();
  return degrees(alpha ? state.alpha : state.omega);
}

double pendulum_probe(Reader& r, const WalkSpec& spec) {
  const Params& p = spec.params;
  const PendulumBody body = pendulum_body(p);
  const ProbeSegment& seg =
      r.next("a pendulum quantity", {"inertia", "moment", "energy_drift", "alpha_ddot_deg"});
  Args args(r.probe(), seg);
  r.end();
  if (seg.name == "inertia") return body.inertia;
  if (seg.name == "moment") return body.moment;
  if (seg.name == "alpha_ddot_deg") {
    const double alpha = args.angle_or("alpha", p.c0);
    args.done({"alpha"});
    return degrees(-body.gravity * body.moment * std::cos(alpha) / body.inertia);
  }
  // The largest relative change of the energy over the fall's N frames.
  FallState state{p.c0, p.c1};
  const double e0 = pendulum_energy(body, state);
  double worst = 0;
  for (int i = 0; i < p.N; ++i) {
    state = pendulum_advance(body, state, p.dt);
    worst = std::max(worst, std::abs(pendulum_energy(body, state) - e0) / std::abs(e0));
  }
  return worst;
}

// The natural gait's clock (eqs. N1–N3) for the walk's leg: l = standing_hip_height.
double natural_probe(Reader& r, const WalkSpec& spec) {
  const Params& p = spec.params;
  const std::string name =
      r.next("a natural-gait quantity",
             {"leg", "froude", "speed", "stride", "step", "step_time", "cadence", "duty"})
          .name;
  r.end();
  const NaturalTiming t = natural_timing(p, standing_hip_height(p));
  if (name == "leg") return t.leg;
  if (name == "froude") return t.froude;
  if (name == "speed") return t.speed;
  if (name == "stride") return t.stride;
  if (name == "step") return t.step;
  if (name == "step_time") return t.step_time;
  if (name == "cadence") return 60 / t.step_time;  // steps a minute
  return t.duty;
}

double equation_probe(Reader r, const WalkSpec& spec) {
  const Params& p = spec.params;
  const ProbeSegment& head = r.next("an equation", equation_heads());
  Args args(r.probe(), head);
  const std::string& name = head.name;
  Vec2 v;
  if (name == "jacobian" || name == "pinv" || name == "damped" || name == "svd" ||
      name == "pinv_step" || name == "ik_step" || name == "knee_back") {
    return chain_probe(r, name, spec);
  }
  if (name == "fall") return fall_probe(r, spec);
  if (name == "pendulum") return pendulum_probe(r, spec);
  if (name == "natural") {
    args.done({});  // natural.speed takes no arguments: the walk's parameters set it
    return natural_probe(r, spec);
  }
  const double L = args.number_or("L", p.L);
  const double s = args.number_or("s", p.s);
  if (name == "lift_start") v = lift_start();                                            // eq. (1)
  if (name == "lift_end") v = lift_end(L, args.angle_or("theta1", p.theta1));            // eq. (2)
  if (name == "lift_foot") v = lift_foot(L, {args.angle("theta"), args.angle("zeta")});  // (3)
  if (name == "step_end") v = step_end(s);                                               // (7)
  if (name == "step_hip") v = step_hip(L, args.angle_or("alpha", fall_alpha1(spec)));
  if (name == "step_foot") {  // eq. (9)
    const double alpha = args.angle("alpha");
    v = step_foot(L, alpha, {args.angle("theta"), args.angle("zeta")});
  }
  if (name == "pullup_start") v = pullup_start(L, args.angle_or("alpha", fall_alpha1(spec)));
  if (name == "pullup_end") v = pullup_end(L, s);  // (12)
  if (name == "pullup_hip") v = pullup_hip(L, s, {args.angle("beta"), args.angle("zeta")});
  args.done({"L", "s", "theta1", "theta", "zeta", "alpha", "beta"});
  return component(r, v);
}

double evaluate_term(const std::string& text, const ProbeTerm& term, const WalkSpec& spec,
                     const SolveWalk& solve) {
  const WalkSpec walk = apply_overrides(spec, WalkOverrides{}, term.with);
  Reader reader(text, term.path);
  if (reads_timeline(term)) return timeline_probe(reader, term.path, solve(walk));
  return equation_probe(reader, walk);
}

}  // namespace

Probe parse_probe(const std::string& text) {
  Probe probe;
  probe.text = text;
  // Split at operators written with a space either side; anything else is part of a term.
  size_t begin = 0;
  char op = '+';
  for (size_t i = 0; i <= text.size(); ++i) {
    const bool at_operator = i + 2 < text.size() && text[i] == ' ' && text[i + 2] == ' ' &&
                             std::string("+-*/").find(text[i + 1]) != std::string::npos;
    if (i < text.size() && !at_operator) continue;
    const std::string piece = text.substr(begin, i - begin);
    if (piece.empty() || piece.find(' ') != std::string::npos) {
      fail(text, "write one space either side of each operator ' + ', ' - ', ' * ', ' / '");
    }
    ProbeTerm term;
    double number = 0;
    const auto [ptr, ec] = std::from_chars(piece.data(), piece.data() + piece.size(), number);
    if (ec == std::errc() && ptr == piece.data() + piece.size()) {
      term.constant = true;
      term.value = number;
    } else {
      term = parse_term(text, piece);
    }
    term.op = op;
    probe.terms.push_back(term);
    if (i < text.size()) op = text[i + 1];
    begin = i + 3;
    i += 2;
  }
  return probe;
}

bool probe_reads_timeline(const Probe& probe) {
  return std::any_of(probe.terms.begin(), probe.terms.end(),
                     [](const ProbeTerm& t) { return !t.constant && reads_timeline(t); });
}

double evaluate_probe(const Probe& probe, const WalkSpec& spec, const SolveWalk& solve) {
  // Sum of products: * and / fold into the running product, + and − start a new one.
  double sum = 0.0, product = 0.0;
  for (const ProbeTerm& term : probe.terms) {
    const double v = term.constant ? term.value : evaluate_term(probe.text, term, spec, solve);
    switch (term.op) {
      case '*':
        product *= v;
        break;
      case '/':
        product /= v;
        break;
      default:
        sum += product;
        product = term.op == '-' ? -v : v;
    }
  }
  return sum + product;
}

}  // namespace walk
