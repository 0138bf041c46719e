// The parameter panel: every parameter of walk::param_specs() (c1, c2 and the fall's
// masses included), one row each, so any value a refusal names can be changed in class.
// The keys and the mouse act on the same state: a selected row, moved by +/- one step or
// typed as a value the solver's own parser checks.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "solver/model/params.h"
#include "solver/model/timeline.h"

namespace preview {

struct ParamEditor {
  bool open = false;
  int selected = 0;                   // index into walk::param_specs()
  std::optional<std::string> typing;  // the value being typed, until Enter or Esc

  int count() const { return static_cast<int>(walk::param_specs().size()); }
  const walk::ParamSpec& spec() const { return walk::param_specs()[static_cast<size_t>(selected)]; }
  void select(int index) { selected = ((index % count()) + count()) % count(); }
};

// What +/- moves a parameter by, in its written unit: 5° for an angle, 5 frames for N,
// about a twentieth of the default for lengths, masses and rates.
double nudge_step(const walk::ParamSpec& spec);

// The row's text, "  c1             -30°/s": the value starts in param_value_column() on
// every row, its unit right after it; while typing, the typed text and a cursor.
std::string param_row(const ParamEditor& editor, int index, const walk::Params& params);

// The column (in characters) every row's value starts in: the selection mark's two, the
// longest name of param_specs() and one space. A fixed 17 for the name and the value
// together ran shoulder_width's and sv_threshold's values one column right of the rest.
int param_value_column();

// A unit as the panel writes it after a value, in the HUD's signs: "°", "°/s", "°/s²",
// "m/s²" (the file's "deg/s^2" after the value did not leave the panel's width room for a
// column of values); the others as written.
std::string shown_unit(std::string_view unit);

// Whether the walk's gait reads this parameter (or "fall", the fall model): the seed's state
// machine ignores the natural gait's pace, duty and swing knee, and a natural walk the seed's
// θ₁, s, N, fall and pull-up (solved with another value, the frames are the same; the test
// checks each). F2 in a natural walk said "θ₁ = 45°" and nothing moved.
bool gait_uses(std::string_view name, walk::Gait gait);
// What a change of such a parameter adds to its notice ("" when the gait uses it).
std::string unused_note(std::string_view name, walk::Gait gait);

// A key typed into a value: digits, '.', '-', '+', 'e'. Other keys end or edit the typing.
bool is_value_character(std::string_view key);

}  // namespace preview
