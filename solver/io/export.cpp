#include "solver/io/export.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace walk {

namespace {

std::string number(double value) {
  if (value == 0.0) return "0";  // also folds −0
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.12g", value);
  return buffer;
}

// The extra joints a figure has beyond the legs, for CSV columns and JSON.
std::vector<Joint> extra_joints(FigureKind figure) {
  const FigureTraits& t = traits(figure);
  std::vector<Joint> joints;
  if (t.head) joints.insert(joints.end(), {Joint::Neck, Joint::Head});
  if (t.arms) {
    joints.insert(joints.end(), {Joint::ShoulderR, Joint::ElbowR, Joint::HandR, Joint::ShoulderL,
                                 Joint::ElbowL, Joint::HandL});
  }
  return joints;
}

}  // namespace

std::vector<std::string> csv_columns(FigureKind figure) {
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
  return columns;
}

std::string to_csv(const Timeline& timeline) {
  const FigureKind figure = timeline.spec.figure;
  std::ostringstream out;
  const auto columns = csv_columns(figure);
  for (size_t i = 0; i < columns.size(); ++i) out << (i ? "," : "") << columns[i];
  out << '\n';
  for (const Frame& f : timeline.frames) {
    const auto& j = f.joints;
    auto xy = [&](Joint k) { return number(at(j, k).x()) + "," + number(at(j, k).y()); };
    out << f.index << ',' << f.step << ',' << side_letter(f.swing) << ',' << state_name(f.state)
        << ',' << number(f.t) << ',' << number(degrees(f.alpha)) << ',' << xy(Joint::Hip) << ','
        << xy(Joint::KneeR) << ',' << xy(Joint::FootR) << ',' << xy(Joint::KneeL) << ','
        << xy(Joint::FootL) << ',' << number(degrees(f.pose.right.theta)) << ','
        << number(degrees(f.pose.right.zeta)) << ',' << number(degrees(f.pose.left.theta)) << ','
        << number(degrees(f.pose.left.zeta));
    out << ',' << number(f.time) << ',' << f.frame_in_state << ',' << number(degrees(f.pose.pitch))
        << ',' << number(degrees(f.beta)) << ',' << int(f.planted_right) << ','
        << int(f.planted_left) << ',' << number(f.ik.target.x()) << ',' << number(f.ik.target.y())
        << ',' << number(f.ik.residual) << ',' << number(f.ik.sigma[0]) << ','
        << number(f.ik.sigma[1]) << ',' << number(f.ik.condition) << ',' << f.ik.iterations;
    if (traits(figure).arms) {
      out << ',' << number(degrees(f.pose.arm_right.swing)) << ','
          << number(degrees(f.pose.arm_right.elbow)) << ','
          << number(degrees(f.pose.arm_left.swing)) << ','
          << number(degrees(f.pose.arm_left.elbow));
    }
    for (Joint k : extra_joints(figure)) {
      out << ',' << number(at(j, k).x()) << ',' << number(at(j, k).y()) << ','
          << number(at(j, k).z());
    }
    out << '\n';
  }
  return out.str();
}

namespace {
std::string json_vec(const Vec2& v) {
  return "[" + number(v.x()) + "," + number(v.y()) + "]";
}
std::string json_vec(const Vec3& v) {
  return "[" + number(v.x()) + "," + number(v.y()) + "," + number(v.z()) + "]";
}
}  // namespace

std::string to_json(const Timeline& timeline) {
  const WalkSpec& spec = timeline.spec;
  std::ostringstream out;
  out << "{\n  \"figure\": \"" << figure_name(spec.figure)
      << "\",\n  \"phase\": " << traits(spec.figure).phase << ",\n  \"ik\": \""
      << ik_mode_name(spec.ik) << "\",\n  \"fall\": \"" << fall_model_name(spec.fall)
      << "\",\n  \"steps\": " << spec.steps << ",\n  \"max_drift\": " << number(timeline.max_drift)
      << ",\n  \"params\": {";
  bool first = true;
  for (const ParamSpec& p : param_specs()) {
    out << (first ? "" : ",") << "\n    \"" << p.name
        << "\": " << number(written_value(p, spec.params));
    first = false;
  }
  out << "\n  },\n  \"spans\": [";
  for (size_t i = 0; i < timeline.spans.size(); ++i) {
    const StateSpan& s = timeline.spans[i];
    out << (i ? "," : "") << "\n    {\"step\": " << s.step << ", \"leg\": \""
        << side_letter(s.swing) << "\", \"state\": \"" << state_name(s.state)
        << "\", \"first\": " << s.first << ", \"last\": " << s.last
        << ", \"drift\": " << number(s.drift) << "}";
  }
  out << "\n  ],\n  \"frames\": [";
  for (size_t i = 0; i < timeline.frames.size(); ++i) {
    const Frame& f = timeline.frames[i];
    out << (i ? "," : "") << "\n    {\"frame\": " << f.index << ", \"step\": " << f.step
        << ", \"leg\": \"" << side_letter(f.swing) << "\", \"state\": \"" << state_name(f.state)
        << "\", \"frame_in_state\": " << f.frame_in_state
        << ", \"frames_in_state\": " << f.frames_in_state << ", \"t\": " << number(f.t)
        << ", \"time\": " << number(f.time) << ", \"alpha_deg\": " << number(degrees(f.alpha))
        << ", \"beta_deg\": " << number(degrees(f.beta))
        << ", \"pitch_deg\": " << number(degrees(f.pose.pitch))
        << ", \"theta_r_deg\": " << number(degrees(f.pose.right.theta))
        << ", \"zeta_r_deg\": " << number(degrees(f.pose.right.zeta))
        << ", \"theta_l_deg\": " << number(degrees(f.pose.left.theta))
        << ", \"zeta_l_deg\": " << number(degrees(f.pose.left.zeta))
        << ", \"arm_r_deg\": " << number(degrees(f.pose.arm_right.swing))
        << ", \"arm_l_deg\": " << number(degrees(f.pose.arm_left.swing))
        << ", \"planted_r\": " << (f.planted_right ? "true" : "false")
        << ", \"planted_l\": " << (f.planted_left ? "true" : "false") << ",\n     \"joints\": {";
    for (int k = 0; k < kJointCount; ++k) {
      out << (k ? ", " : "") << '"' << joint_name(static_cast<Joint>(k))
          << "\": " << json_vec(f.joints[static_cast<size_t>(k)]);
    }
    const IkReport& ik = f.ik;
    out << "},\n     \"ik\": {\"equation\": \"" << f.equation
        << "\", \"target\": " << json_vec(ik.target) << ", \"reached\": " << json_vec(ik.reached)
        << ", \"J\": [[" << number(ik.J(0, 0)) << "," << number(ik.J(0, 1)) << "],["
        << number(ik.J(1, 0)) << "," << number(ik.J(1, 1))
        << "]], \"sigma\": " << json_vec(ik.sigma) << ", \"condition\": " << number(ik.condition)
        << ", \"residual\": " << number(ik.residual) << ", \"iterations\": " << ik.iterations
        << ", \"branch\": " << (ik.branch ? "true" : "false")
        << ", \"limited\": " << (ik.limited ? "true" : "false") << "}}";
  }
  out << "\n  ]\n}\n";
  return out.str();
}

}  // namespace walk
