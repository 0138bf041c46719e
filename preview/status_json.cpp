#include "preview/status_json.h"

#include "preview/hud_text.h"
#include "solver/model/figure.h"

namespace preview {

namespace {

std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      out += printf_string("\\u%04x", c);
    } else {
      out += c;
    }
  }
  return out + "\"";
}

// Builds {"key": value, ...} in the order the fields are added.
class JsonObject {
 public:
  JsonObject& raw(const char* key, const std::string& value) {
    text_ += (text_.empty() ? "{" : ", ") + quoted(key) + ": " + value;
    return *this;
  }
  JsonObject& text(const char* key, const std::string& value) { return raw(key, quoted(value)); }
  JsonObject& number(const char* key, double value) {
    return raw(key, printf_string("%.9g", value));
  }
  JsonObject& flag(const char* key, bool value) { return raw(key, value ? "true" : "false"); }
  std::string str() const { return text_.empty() ? "{}" : text_ + "}"; }

 private:
  std::string text_;
};

}  // namespace

std::string status_json(const ViewState& state) {
  const walk::Timeline& timeline = state.timeline();
  const walk::Frame& frame = state.frame();
  const walk::WalkSpec& spec = timeline.spec;
  JsonObject json;
  json.text("figure", std::string(walk::figure_name(spec.figure)))
      .number("phase", walk::traits(spec.figure).phase)
      .number("frame", frame.index)
      .number("frames", static_cast<double>(timeline.frames.size()))
      .number("step", frame.step)
      .number("steps", spec.steps)
      .text("swing", walk::side_letter(frame.swing))
      .text("state", walk::state_name(frame.state))
      .number("frame_in_state", frame.frame_in_state)
      .number("frames_in_state", frame.frames_in_state)
      .number("t", frame.t)
      .number("alpha_deg", walk::degrees(frame.alpha))
      .text("ik", walk::ik_mode_name(spec.ik))
      .number("residual", frame.ik.residual)
      .text("fall", walk::fall_model_name(spec.fall))
      .number("theta1_deg", walk::degrees(spec.params.theta1))
      .number("s", spec.params.s)
      .number("N", spec.params.N)
      .flag("playing", state.player.playing())
      .flag("loop", state.player.looping())
      .number("speed", state.player.speed())
      .text("view", view_name(state.camera.mode))
      .flag("compare", state.compare)
      .flag("help", state.help)
      .text("notice", state.notice);
  return json.str();
}

std::string joints_json(const std::string& path,
                        const std::vector<std::pair<std::string, glm::dvec2>>& joints) {
  JsonObject positions;
  for (const auto& [name, pixel] : joints) {
    positions.raw(name.c_str(), printf_string("[%.2f, %.2f]", pixel.x, pixel.y));
  }
  return JsonObject().text("file", path).raw("joints", positions.str()).str();
}

}  // namespace preview
