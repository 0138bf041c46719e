// Keys that forgive (issue 27): Esc closes the topmost thing and never quits, q asks once
// when the walk was changed, 0 goes back to the walk the program started with. A class lost
// every change when Esc, pressed to close the panel, quit the program.
#include <catch2/catch.hpp>

#include "preview/controller.h"
#include "solver/model/params.h"
#include "solver/model/state_info.h"
#include "stick_view.h"

using namespace preview;

namespace {

// The stick person as the command line `--figure stick --set theta1=30` gives it.
ViewState stick_at_30() {
  return stick_view([](walk::Params& p) { walk::set_param(p, "theta1", 30.0, "test"); });
}

void press_all(ViewState& state, std::initializer_list<const char*> keys) {
  for (const char* key : keys) press(state, key);
}

double theta1_deg(const ViewState& state) {
  return walk::written_value(*walk::find_param("theta1"), state.session.spec().params);
}

// Whether q after these keys quits at once (else it asks first, and the change is named).
bool quits_at_once(std::initializer_list<const char*> keys) {
  ViewState state = stick_at_30();
  press_all(state, keys);
  const bool changed = !changes_since_start(state).empty();
  press(state, "q");
  CHECK(state.requests.quit != changed);
  return state.requests.quit;
}

}  // namespace

TEST_CASE("Esc closes the value being typed, then the panel, then the help, and never quits",
          "[controller]") {
  ViewState state = stick_at_30();
  press_all(state, {"h", "e", "enter", "4"});
  REQUIRE(state.params.typing);
  press(state, "esc");
  CHECK_FALSE(state.params.typing);
  CHECK(state.params.open);
  CHECK(state.help);
  press(state, "esc");
  CHECK_FALSE(state.params.open);
  CHECK(state.help);
  CHECK(state.notice == "parameter panel closed (e opens it)");
  press(state, "esc");
  CHECK_FALSE(state.help);
  press(state, "esc");
  CHECK(state.notice == "Esc closes the panel and the help; q quits");
  CHECK_FALSE(state.requests.quit);
  CHECK(theta1_deg(state) == Approx(30));
}

TEST_CASE("q quits at once when nothing was changed, the start's --set included", "[controller]") {
  CHECK(quits_at_once({}));
  // A change and its undoing (+5° then −5°) leaves nothing to lose.
  CHECK(quits_at_once({"f2", "f1"}));
  // The figure and the gait are changes too.
  CHECK_FALSE(quits_at_once({"2"}));
  CHECK_FALSE(quits_at_once({"g"}));
}

TEST_CASE("q after a change asks once: a second q quits, any other key keeps the program",
          "[controller]") {
  ViewState state = stick_at_30();
  press(state, "f2");  // θ₁ 35°
  press(state, "q");
  CHECK_FALSE(state.requests.quit);
  CHECK(state.notice.rfind("press q again to quit: your changes will be lost (theta1)", 0) == 0);
  // The other key only cancels: it does not also move the player.
  const int frame = state.player.frame();
  press(state, "right");
  CHECK_FALSE(state.requests.quit);
  CHECK(state.player.frame() == frame);
  CHECK(state.notice == "still here: quit cancelled");
  press(state, "q");
  CHECK_FALSE(state.requests.quit);  // asked again, not quit
  press(state, "q");
  CHECK(state.requests.quit);
}

TEST_CASE("0 restores the start's walk and keeps the view, the overlays and the place",
          "[controller]") {
  ViewState state = stick_at_30();
  press_all(state, {"v", "a", "k", "n", "f2", "f2", "g"});
  REQUIRE(state.session.spec().gait == walk::Gait::Natural);
  press(state, "2");
  REQUIRE(state.session.spec().figure == walk::FigureKind::Monster2);
  press(state, "0");
  const walk::WalkSpec& spec = state.session.spec();
  CHECK(spec.figure == walk::FigureKind::Stick);
  CHECK(spec.gait == walk::Gait::Seed);
  CHECK(theta1_deg(state) == Approx(30));  // the command line's --set, not the figure's 40°
  CHECK(changes_since_start(state).empty());
  CHECK(state.notice.rfind("reset to the walk it started with (", 0) == 0);
  CHECK(state.camera.mode == ViewMode::Side);
  CHECK(state.plot);
  CHECK(state.onion.on);
  CHECK(state.frame().state == walk::StateKind::Lift);
  // Now q has nothing to ask.
  press(state, "q");
  CHECK(state.requests.quit);
}

TEST_CASE("0 typed into a value is a digit, not the reset", "[controller]") {
  ViewState state = stick_at_30();
  press(state, "f2");
  press_all(state, {"e", "enter", "2", "0"});
  REQUIRE(state.params.typing);
  CHECK(*state.params.typing == "20");
  CHECK(theta1_deg(state) == Approx(35));
}
