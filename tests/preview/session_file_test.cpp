// --session FILE and w (issue 27): the class's state survives a file round trip, and a bad
// file is refused in one line with nothing changed.
#include <catch2/catch.hpp>

#include "preview/controller.h"
#include "preview/session_file.h"
#include "solver/base/input_error.h"
#include "solver/model/params.h"
#include "stick_view.h"

using namespace preview;

namespace {

ViewState stick() {
  return stick_view();
}

}  // namespace

TEST_CASE("a session's walk, frame, view and overlays survive the file", "[session]") {
  ViewState before = stick();
  for (const char* key : {"2", "f2", "g", "o", "+", "a", "k", "n", "right", "right", "b"}) {
    press(before, key);
  }
  before.camera.orbit(0.3, 0.1);
  REQUIRE(before.session.spec().figure == walk::FigureKind::Monster2);
  REQUIRE(before.session.spec().gait == walk::Gait::Natural);
  const std::string text = session_text(before);

  ViewState after = stick();
  restore_session(after, text, "class.json");
  CHECK(session_text(after) == text);
  CHECK(after.session.spec().figure == walk::FigureKind::Monster2);
  CHECK(after.session.spec().gait == walk::Gait::Natural);
  CHECK(walk::written_value(*walk::find_param("theta1"), after.session.spec().params) ==
        Approx(walk::written_value(*walk::find_param("theta1"), before.session.spec().params)));
  CHECK(after.player.frame() == before.player.frame());
  CHECK(after.camera.mode == ViewMode::Orbit);
  CHECK(after.camera.yaw == before.camera.yaw);
  CHECK(after.camera.zoom == before.camera.zoom);
  CHECK(after.plot);
  CHECK(after.onion.on);
  CHECK(after.compare == before.compare);
}

TEST_CASE("a bad session file is refused naming it, and nothing changes", "[session]") {
  ViewState state = stick();
  const std::string good = session_text(state);
  const auto refusal = [&](const std::string& text) {
    try {
      restore_session(state, text, "class.json");
    } catch (const walk::InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  std::string bad_figure = good;
  bad_figure.replace(bad_figure.find("\"stick\""), 7, "\"dog\"");
  std::string bad_theta = good;
  const size_t theta = bad_theta.find("\"theta1\": ") + 10;
  bad_theta.replace(theta, bad_theta.find(',', theta) - theta, "95");
  for (const std::string& text : {std::string("{"), std::string("[]"), bad_figure, bad_theta}) {
    INFO(text);
    const std::string m = refusal(text);
    CHECK(m.find("class.json") != std::string::npos);
    CHECK(m.find('\n') == std::string::npos);
    CHECK(session_text(state) == good);
  }
}

TEST_CASE("w without --session says how to get one", "[session]") {
  ViewState state = stick();
  press(state, "w");
  CHECK(state.notice.rfind("w: no session file", 0) == 0);
}
