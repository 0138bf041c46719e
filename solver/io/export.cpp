#include "solver/io/export.h"

#include <array>
#include <sstream>

#include "solver/base/number_text.h"
#include "solver/io/gait_lab_angles.h"
#include "solver/io/gait_lab_markers.h"
#include "solver/io/json_layout.h"

namespace walk {

namespace {

// The extra joints a figure has beyond the legs, for CSV columns and JSON.
std::vector<Joint> extra_joints(FigureKind figure) {
  const FigureTraits& t = traits(figure);
  static constexpr std::array kHead{Joint::Neck, Joint::Head};
  static constexpr std::array kArms{Joint::ShoulderR, Joint::ElbowR, Joint::HandR,
                                    Joint::ShoulderL, Joint::ElbowL, Joint::HandL};
  // Appended one by one: GCC 12 warns falsely (-Wstringop-overflow) on vector::insert of a
  // list into an empty vector.
  std::vector<Joint> joints;
  if (t.head) {
    for (const Joint j : kHead) joints.push_back(j);
  }
  if (t.arms) {
    for (const Joint j : kArms) joints.push_back(j);
  }
  return joints;
}

}  // namespace

namespace {

// A natural walk's feet, ankles, trunk and contacts, after every column a seed walk has
// (foot_* stays the leg's tip, the ankle). Figures without arms write their (zero) arm
// angles here, so every natural CSV has these columns; figures with arms have them already.
std::vector<std::string> natural_columns(FigureKind figure) {
  std::vector<std::string> columns = {"heel_r_x",    "heel_r_y",    "toe_r_x",  "toe_r_y",
                                      "heel_l_x",    "heel_l_y",    "toe_l_x",  "toe_l_y",
                                      "ankle_r_deg", "ankle_l_deg", "trunk_deg"};
  if (!traits(figure).arms) columns.insert(columns.end(), {"arm_r_deg", "arm_l_deg"});
  columns.insert(columns.end(), {"contact_r", "contact_l"});
  for (const std::string& name : gait_angle_columns()) columns.push_back(name);
  for (const std::string& name : marker_names()) {
    columns.insert(columns.end(), {name + "_x", name + "_y", name + "_z"});
  }
  return columns;
}

}  // namespace

// The shin points along θ − pitch − ζ from down, so it tilts forward by ζ + pitch − θ.
double ankle_angle(const LegAngles& leg, double pitch) {
  return leg.foot + (leg.zeta + pitch - leg.theta);
}

std::vector<std::string> csv_columns(FigureKind figure, Gait gait) {
  std::vector<std::string> columns = {
      "frame", "step", "leg", "state", "t", "alpha_deg", "hip_x", "hip_y", "knee_r_x", "knee_r_y",
      "foot_r_x", "foot_r_y", "knee_l_x", "knee_l_y", "foot_l_x", "foot_l_y", "theta_r_deg",
      "zeta_r_deg", "theta_l_deg", "zeta_l_deg",
      // extras, after the contract's columns
      "time", "frame_in_state", "pitch_deg", "beta_deg", "planted_r", "planted_l", "target_x",
      "target_y", "residual", "sigma_0", "sigma_1", "condition", "ik_iterations"};
  if (traits(figure).arms) {
    columns.insert(columns.end(), {"arm_r_deg", "elbow_r_deg", "arm_l_deg", "elbow_l_deg"});
  }
  for (Joint j : extra_joints(figure)) {
    const std::string name(joint_name(j));
    columns.insert(columns.end(), {name + "_x", name + "_y", name + "_z"});
  }
  if (gait == Gait::Natural) {
    const auto natural = natural_columns(figure);
    columns.insert(columns.end(), natural.begin(), natural.end());
  }
  return columns;
}

std::string to_csv(const Timeline& timeline, const WriteProgress& progress) {
  const FigureKind figure = timeline.spec.figure;
  const MarkerPlacement placement = marker_placement(timeline.spec.params);
  std::ostringstream out;
  const Gait gait = timeline.spec.gait;
  const auto columns = csv_columns(figure, gait);
  for (size_t i = 0; i < columns.size(); ++i) out << (i ? "," : "") << columns[i];
  out << '\n';
  for (const Frame& f : timeline.frames) {
    if (progress) progress(f.index);
    const auto& j = f.joints;
    auto xy = [&](Joint k) { return full_number(at(j, k).x()) + "," + full_number(at(j, k).y()); };
    out << f.index << ',' << f.step << ',' << side_letter(f.swing) << ',' << state_name(f.state)
        << ',' << full_number(f.t) << ',' << full_number(degrees(f.alpha)) << ',' << xy(Joint::Hip)
        << ',' << xy(Joint::KneeR) << ',' << xy(Joint::FootR) << ',' << xy(Joint::KneeL) << ','
        << xy(Joint::FootL) << ',' << full_number(degrees(f.pose.right.theta)) << ','
        << full_number(degrees(f.pose.right.zeta)) << ',' << full_number(degrees(f.pose.left.theta))
        << ',' << full_number(degrees(f.pose.left.zeta));
    out << ',' << full_number(f.time) << ',' << f.frame_in_state << ','
        << full_number(degrees(f.pose.pitch)) << ',' << full_number(degrees(f.beta)) << ','
        << int(f.planted_right) << ',' << int(f.planted_left) << ',' << full_number(f.ik.target.x())
        << ',' << full_number(f.ik.target.y()) << ',' << full_number(f.ik.residual) << ','
        << full_number(f.ik.sigma[0]) << ',' << full_number(f.ik.sigma[1]) << ','
        << full_number(f.ik.condition) << ',' << f.ik.iterations;
    if (traits(figure).arms) {
      out << ',' << full_number(degrees(f.pose.arm_right.swing)) << ','
          << full_number(degrees(f.pose.arm_right.elbow)) << ','
          << full_number(degrees(f.pose.arm_left.swing)) << ','
          << full_number(degrees(f.pose.arm_left.elbow));
    }
    for (Joint k : extra_joints(figure)) {
      out << ',' << full_number(at(j, k).x()) << ',' << full_number(at(j, k).y()) << ','
          << full_number(at(j, k).z());
    }
    if (gait == Gait::Natural) {
      for (Joint k : {Joint::HeelR, Joint::ToeR, Joint::HeelL, Joint::ToeL}) out << ',' << xy(k);
      out << ',' << full_number(degrees(ankle_angle(f.pose.right, f.pose.pitch))) << ','
          << full_number(degrees(ankle_angle(f.pose.left, f.pose.pitch))) << ','
          << full_number(degrees(f.pose.pitch));
      if (!traits(figure).arms) {
        out << ',' << full_number(degrees(f.pose.arm_right.swing)) << ','
            << full_number(degrees(f.pose.arm_left.swing));
      }
      out << ',' << contact_name(f.contact_right) << ',' << contact_name(f.contact_left);
      for (double angle : gait_angle_values(f.joints, has_trunk(figure))) {
        out << ',' << full_number(angle);
      }
      for (const Vec3& m : place_markers(f.joints, has_trunk(figure), placement)) {
        out << ',' << full_number(m.x()) << ',' << full_number(m.y()) << ',' << full_number(m.z());
      }
    }
    out << '\n';
  }
  return out.str();
}

namespace {

using nlohmann::ordered_json;

// Every number at the precision the CSV writes it, so that both files hold the same values.
ordered_json number_json(double value) {
  return rounded_to_full_number(value);
}
template <typename Vector>
ordered_json vector_json(const Vector& v) {
  ordered_json out = ordered_json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(number_json(v[i]));
  return out;
}

ordered_json frame_json(const Frame& f, const WalkSpec& spec) {
  ordered_json joints = ordered_json::object();
  for (int k = 0; k < kJointCount; ++k) {
    joints[std::string(joint_name(static_cast<Joint>(k)))] =
        vector_json(f.joints[static_cast<size_t>(k)]);
  }
  const IkReport& ik = f.ik;
  ordered_json frame = {{"frame", f.index},
                        {"step", f.step},
                        {"leg", side_letter(f.swing)},
                        {"state", state_name(f.state)},
                        {"frame_in_state", f.frame_in_state},
                        {"frames_in_state", f.frames_in_state},
                        {"t", number_json(f.t)},
                        {"time", number_json(f.time)},
                        {"alpha_deg", number_json(degrees(f.alpha))},
                        {"beta_deg", number_json(degrees(f.beta))},
                        {"pitch_deg", number_json(degrees(f.pose.pitch))},
                        {"theta_r_deg", number_json(degrees(f.pose.right.theta))},
                        {"zeta_r_deg", number_json(degrees(f.pose.right.zeta))},
                        {"theta_l_deg", number_json(degrees(f.pose.left.theta))},
                        {"zeta_l_deg", number_json(degrees(f.pose.left.zeta))},
                        {"arm_r_deg", number_json(degrees(f.pose.arm_right.swing))},
                        {"arm_l_deg", number_json(degrees(f.pose.arm_left.swing))},
                        {"planted_r", f.planted_right},
                        {"planted_l", f.planted_left},
                        {"contact_r", contact_name(f.contact_right)},
                        {"contact_l", contact_name(f.contact_left)},
                        {"foot_r_pitch_deg", number_json(degrees(f.pose.right.foot))},
                        {"foot_l_pitch_deg", number_json(degrees(f.pose.left.foot))},
                        {"joints", std::move(joints)},
                        {"ik",
                         {{"equation", f.equation},
                          {"target", vector_json(ik.target)},
                          {"reached", vector_json(ik.reached)},
                          {"J", {vector_json(ik.J.row(0)), vector_json(ik.J.row(1))}},
                          {"sigma", vector_json(ik.sigma)},
                          {"condition", number_json(ik.condition)},
                          {"residual", number_json(ik.residual)},
                          {"iterations", ik.iterations},
                          {"branch", ik.branch},
                          {"limited", ik.limited}}}};
  // A natural walk's gait-lab angles, as the CSV names them, on a line of their own.
  if (spec.gait == Gait::Natural) {
    ordered_json angles = ordered_json::object();
    const bool trunk = has_trunk(spec.figure);
    const auto names = gait_angle_columns();
    const auto values = gait_angle_values(f.joints, trunk);
    for (size_t k = 0; k < names.size(); ++k) angles[names[k]] = number_json(values[k]);
    frame["gait_lab"] = std::move(angles);
    ordered_json markers = ordered_json::object();
    const Markers placed = place_markers(f.joints, trunk, marker_placement(spec.params));
    for (size_t k = 0; k < kMarkerCount; ++k) markers[marker_names()[k]] = vector_json(placed[k]);
    frame["markers"] = std::move(markers);
  }
  return frame;
}

// A line per parameter, span and frame (the joints and the IK each on a line of their own).
const JsonLayout& timeline_layout() {
  static const JsonLayout layout{
      {"", "/params", "/spans", "/frames"},
      {"/frames/*/joints", "/frames/*/ik", "/frames/*/gait_lab", "/frames/*/markers"},
      true};
  return layout;
}

// Everything but the frames, whose array comes last and is left empty.
ordered_json timeline_head_json(const Timeline& timeline) {
  const WalkSpec& spec = timeline.spec;
  ordered_json params = ordered_json::object();
  for (const ParamSpec& p : param_specs()) {
    params[std::string(p.name)] = number_json(written_value(p, spec.params));
  }
  ordered_json spans = ordered_json::array();
  for (const StateSpan& s : timeline.spans) {
    spans.push_back({{"step", s.step},
                     {"leg", side_letter(s.swing)},
                     {"state", state_name(s.state)},
                     {"first", s.first},
                     {"last", s.last},
                     {"drift", number_json(s.drift)},
                     {"seam", number_json(s.seam)}});
  }
  return {{"figure", figure_name(spec.figure)},
          {"phase", traits(spec.figure).phase},
          {"ik", ik_mode_name(spec.ik)},
          {"fall", fall_model_name(spec.fall)},
          {"gait", gait_name(spec.gait)},
          {"steps", spec.steps},
          {"max_drift", number_json(timeline.max_drift)},
          {"params", std::move(params)},
          {"spans", std::move(spans)},
          {"frames", ordered_json::array()}};
}

}  // namespace

nlohmann::ordered_json timeline_json(const Timeline& timeline) {
  ordered_json doc = timeline_head_json(timeline);
  ordered_json& frames = doc["frames"];
  for (const Frame& f : timeline.frames) {
    frames.push_back(frame_json(f, timeline.spec));
  }
  return doc;
}

std::string to_json(const Timeline& timeline, const WriteProgress& progress) {
  // The head, then a frame at a time: the whole document as one nlohmann value took 1.8 GB
  // for a walk of 250 000 frames (the cap), six times the text.
  std::string text = dump_json(timeline_head_json(timeline), timeline_layout());
  const std::string empty = "\"frames\": []\n}";
  if (timeline.frames.empty() || !text.ends_with(empty)) return text + "\n";
  text.resize(text.size() - empty.size());
  text += "\"frames\": [";
  const size_t head = text.size();
  for (size_t i = 0; i < timeline.frames.size(); ++i) {
    if (progress) progress(static_cast<int>(i));
    text += i == 0 ? "\n    " : ",\n    ";
    append_json_at(text, frame_json(timeline.frames[i], timeline.spec), timeline_layout(),
                   "/frames/*", 4);
    // Room for the rest at the first frame's length and a tenth: one allocation, not ~30.
    if (i == 0) text.reserve(head + (text.size() - head) * timeline.frames.size() * 11 / 10);
  }
  text += "\n  ]\n}\n";
  return text;
}

}  // namespace walk
