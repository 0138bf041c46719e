#include "preview/gl/ik_overlay.h"

#include <GL/gl.h>

#include <cmath>

#include "preview/hud_text.h"
#include "preview/palette.h"
#include "preview/player.h"
#include "solver/model/pose.h"

namespace preview {

namespace {

using walk::Joint;

void colour(const Rgb& c, float opacity = 1.0f) {
  glColor4f(c[0], c[1], c[2], opacity);
}

walk::Joint foot_of(walk::Side side) {
  return side == walk::Side::Right ? Joint::FootR : Joint::FootL;
}

// The swing leg's plane: the sagittal point at the swing hip's z.
walk::Vec3 in_swing_plane(const walk::Frame& frame, const walk::Vec2& p) {
  const Joint hip = frame.swing == walk::Side::Right ? Joint::HipR : Joint::HipL;
  return walk::lift_to_3d(p, walk::at(frame.joints, hip).z());
}

void vertex(const walk::Vec3& p) {
  glVertex3d(p.x(), p.y(), p.z());
}

void draw_targets(const walk::Timeline& timeline, const walk::Frame& frame) {
  const walk::StateSpan& span = timeline.spans[span_of(timeline, frame.index)];
  colour(colours::kTarget, 0.55f);
  glLineWidth(3.0f);
  glBegin(GL_LINE_STRIP);
  for (int i = span.first; i <= span.last; ++i) {
    vertex(in_swing_plane(frame, timeline.frames[i].ik.target));
  }
  glEnd();
  glPointSize(static_cast<float>(kTargetPointPx));
  colour(colours::kTarget);
  glBegin(GL_POINTS);
  vertex(in_swing_plane(frame, frame.ik.target));
  glEnd();
}

void draw_trail(const walk::Timeline& timeline, const walk::Frame& frame) {
  int first = frame.index;
  while (first > 0 && timeline.frames[first - 1].step == frame.step) --first;
  const Joint foot = foot_of(frame.swing);
  colour(colours::kTrail, 0.9f);
  glLineWidth(4.0f);
  glBegin(GL_LINE_STRIP);
  for (int i = first; i <= frame.index; ++i) vertex(walk::at(timeline.frames[i].joints, foot));
  glEnd();
}

// A fan of directions about `center` in the plane z = const, angles from world down.
void fan(const walk::Vec3& center, double radius, double from, double to, const Rgb& c) {
  const int segments = 32;
  colour(c, 0.28f);
  glBegin(GL_TRIANGLE_FAN);
  vertex(center);
  for (int k = 0; k <= segments; ++k) {
    const walk::Vec2 d = walk::down_rotated(from + (to - from) * k / segments) * radius;
    vertex(center + walk::Vec3(d.x(), d.y(), 0));
  }
  glEnd();
  colour(c, 0.9f);
  glLineWidth(2.5f);
  glBegin(GL_LINE_STRIP);
  for (int k = 0; k <= segments; ++k) {
    const walk::Vec2 d = walk::down_rotated(from + (to - from) * k / segments) * radius;
    vertex(center + walk::Vec3(d.x(), d.y(), 0));
  }
  glEnd();
}

}  // namespace

void draw_ik_overlay(const walk::Timeline& timeline, const walk::Frame& frame) {
  const walk::Params& p = timeline.spec.params;
  glDisable(GL_DEPTH_TEST);  // the overlay shows through the figure
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glEnable(GL_LINE_SMOOTH);
  glEnable(GL_POINT_SMOOTH);

  draw_trail(timeline, frame);
  if (frame.state != walk::StateKind::Rest) {
    draw_targets(timeline, frame);
  }

  // The knee's range [0, ζmax]: the shin may point anywhere from the thigh's line back
  // by ζmax (the knee bends backward only).
  const bool right = frame.swing == walk::Side::Right;
  if (right || walk::traits(timeline.spec.figure).left_knee) {
    const walk::LegAngles& leg = right ? frame.pose.right : frame.pose.left;
    const walk::Vec3 knee = walk::at(frame.joints, right ? Joint::KneeR : Joint::KneeL);
    const double thigh = leg.theta - frame.pose.pitch;
    fan(knee, kKneeFanRadius * p.L, thigh, thigh - p.zeta_max, colours::kKneeRange);
  }

  // α at the support foot, from the ground ahead up to the support leg.
  const walk::Vec3 foot = walk::at(frame.joints, foot_of(alpha_side(frame)));
  fan(foot, kAlphaFanRadius * p.L, walk::kPi / 2, walk::kPi / 2 + frame.alpha, colours::kAlpha);

  glDisable(GL_BLEND);
  glEnable(GL_DEPTH_TEST);
}

}  // namespace preview
