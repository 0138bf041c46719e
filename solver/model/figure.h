// The four figures of the seed, from the one-kneed monster to the stick person, and what
// each has: the state machine, the shapes, the palette, the plot and the class view ask
// these traits, never the figure's name. A figure is one FigureKind value and one row of
// kFigureTraits (and its proportions in default_params, params.cpp, when they differ).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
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

struct FigureTraits {
  // `value` and `name` as an enum table's entries have them (enum_names.h).
  FigureKind value;
  const char* name;      // as command lines and files spell it: "monster"
  const char* title;     // what the plot's title calls it: "one-kneed monster (phase 1)"
  const char* key;       // the class view's key that switches to it: "1"
  const char* key_help;  // the class view's help card beside that key: "monster (phase 1)"
  // The body's sRGB colour (#rrggbb): only the body differs between figures, so a class
  // sees which phase is on screen (palette.h).
  std::uint32_t body_colour;
  int phase;        // the seed's phase (1, 2 or 3)
  bool left_knee;   // false only for the phase-1 monster
  bool alternates;  // legs take turns (phase 2+); phase 1 always steps with the right
  bool arms;        // shoulders, elbows, hands that swing opposite to the legs
  bool head;        // a head above the body
  bool torso;       // a torso segment from hips to neck (the stick person); else a body sphere
};

// One row a figure, in FigureKind's order.
inline constexpr std::array kFigureTraits{
    FigureTraits{FigureKind::Monster, "monster", "one-kneed monster (phase 1)", "1",
                 "monster (phase 1)", 0x59b852 /* green */, 1, false, false, false, false, false},
    FigureTraits{FigureKind::Monster2, "monster2", "two-kneed monster (phase 2)", "2",
                 "monster2 (phase 2)", 0x9e6bd1 /* violet */, 2, true, true, false, false, false},
    FigureTraits{FigureKind::Snowman, "snowman", "snowman (phase 3)", "3", "snowman (phase 3)",
                 0xebedf5 /* snow */, 3, true, true, true, true, false},
    FigureTraits{FigureKind::Stick, "stick", "stick person (phase 3)", "4",
                 "stick person (phase 3)", 0xccb385 /* sand */, 3, true, true, true, true, true},
};

namespace detail {
constexpr bool rows_in_enum_order() {
  for (size_t i = 0; i < kFigureTraits.size(); ++i) {
    if (static_cast<size_t>(kFigureTraits[i].value) != i) return false;
  }
  return true;
}
constexpr EnumTable<FigureKind, kFigureTraits.size()> figure_name_table() {
  EnumTable<FigureKind, kFigureTraits.size()> table{};
  for (size_t i = 0; i < kFigureTraits.size(); ++i) {
    table[i] = {kFigureTraits[i].value, kFigureTraits[i].name};
  }
  return table;
}
// Every enumerator, so that -Wswitch (an error in this build) stops at a figure added to
// the enum and not here, and the assertion below then at its missing row.
constexpr bool is_figure(FigureKind figure) {
  switch (figure) {
    case FigureKind::Monster:
    case FigureKind::Monster2:
    case FigureKind::Snowman:
    case FigureKind::Stick:
      return true;
  }
  return false;
}
}  // namespace detail
static_assert(detail::rows_in_enum_order(), "kFigureTraits: one row a figure, in enum order");
static_assert(!detail::is_figure(static_cast<FigureKind>(kFigureTraits.size())),
              "a FigureKind without its row in kFigureTraits");

// The figures' names as an enum table (parse_enum, name_of), from the rows above.
inline constexpr EnumTable<FigureKind, kFigureTraits.size()> kFigureNames =
    detail::figure_name_table();

constexpr const FigureTraits& traits(FigureKind figure) {
  return kFigureTraits[static_cast<size_t>(figure)];
}
std::string_view figure_name(FigureKind figure);
std::vector<std::string> figure_names();
// Parses a figure name; throws InputError (parse_enum) naming the allowed names otherwise.
FigureKind parse_figure(std::string_view name);

}  // namespace walk
