// The four figures of the seed, from the one-kneed monster to the stick person, and what
// each has: the state machine and the shapes ask these traits, never the figure's name.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "solver/base/enum_names.h"

namespace walk {

enum class FigureKind {
  Monster,   // phase 1: body sphere, right leg with a knee, left leg a straight dragged stick
  Monster2,  // phase 2: a knee in each leg, the legs alternate
  Snowman,   // phase 3: monster2 with a head and two swinging arms
  Stick,     // phase 3: the stick person: torso, neck, head, two-segment arms and legs
};
inline constexpr EnumTable<FigureKind, 4> kFigureNames{{
    {FigureKind::Monster, "monster"},
    {FigureKind::Monster2, "monster2"},
    {FigureKind::Snowman, "snowman"},
    {FigureKind::Stick, "stick"},
}};

struct FigureTraits {
  const char* name;
  int phase;        // the seed's phase (1, 2 or 3)
  bool left_knee;   // false only for the phase-1 monster
  bool alternates;  // legs take turns (phase 2+); phase 1 always steps with the right
  bool arms;        // shoulders, elbows, hands that swing opposite to the legs
  bool head;        // a head above the body
  bool torso;       // a torso segment from hips to neck (the stick person)
};

const FigureTraits& traits(FigureKind figure);
std::string_view figure_name(FigureKind figure);
std::vector<std::string> figure_names();
// Parses a figure name; throws InputError (parse_enum) naming the allowed names otherwise.
FigureKind parse_figure(std::string_view name);

}  // namespace walk
