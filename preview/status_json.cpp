#include "preview/status_json.h"

#include "solver/base/number_text.h"
#include "solver/io/json_layout.h"
#include "solver/model/figure.h"

namespace preview {

namespace {

using nlohmann::ordered_json;

// Nine significant digits: more than any script compares, and an angle's text stays short.
ordered_json number(double value) {
  return walk::rounded_to_digits(value, 9);
}

// One line, ", " and ": " between items, as a line-based script reads it.
std::string one_line(const ordered_json& json) {
  return walk::dump_json(json, walk::JsonLayout{});
}

}  // namespace

std::string status_json(const ViewState& state) {
  const walk::Timeline& timeline = state.timeline();
  const walk::Frame& frame = state.frame();
  const walk::WalkSpec& spec = timeline.spec;
  return one_line({{"figure", walk::figure_name(spec.figure)},
                   {"phase", walk::traits(spec.figure).phase},
                   {"frame", frame.index},
                   {"frames", timeline.frames.size()},
                   {"step", frame.step},
                   {"steps", spec.steps},
                   {"swing", walk::side_letter(frame.swing)},
                   {"state", walk::state_name(frame.state)},
                   {"frame_in_state", frame.frame_in_state},
                   {"frames_in_state", frame.frames_in_state},
                   {"t", number(frame.t)},
                   {"alpha_deg", number(walk::degrees(frame.alpha))},
                   {"ik", walk::ik_mode_name(spec.ik)},
                   {"residual", number(frame.ik.residual)},
                   {"fall", walk::fall_model_name(spec.fall)},
                   {"theta1_deg", number(walk::degrees(spec.params.theta1))},
                   {"s", number(spec.params.s)},
                   {"N", spec.params.N},
                   {"playing", state.player.playing()},
                   {"loop", state.player.looping()},
                   {"speed", number(state.player.speed())},
                   {"view", view_name(state.camera.mode)},
                   {"compare", state.compare},
                   {"help", state.help},
                   {"plot", state.plot},
                   {"onion", state.onion.on ? onion_name(state.onion) : "off"},
                   {"panel", state.params.open},
                   {"quit", state.requests.quit},
                   {"notice", state.notice}});
}

std::string joints_json(const std::string& path,
                        const std::vector<std::pair<std::string, glm::dvec2>>& joints) {
  ordered_json positions = ordered_json::object();
  for (const auto& [name, pixel] : joints) {
    // Hundredths of a pixel: finer than any picture can check.
    positions[name] = {walk::rounded_to_decimals(pixel.x, 2),
                       walk::rounded_to_decimals(pixel.y, 2)};
  }
  return one_line({{"file", path}, {"joints", std::move(positions)}});
}

}  // namespace preview
