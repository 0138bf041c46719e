#include "preview/session_file.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "preview/controller.h"
#include "solver/base/input_error.h"
#include "solver/io/atomic_file.h"
#include "solver/io/json_layout.h"
#include "solver/model/figure.h"
#include "solver/model/state_machine.h"

namespace preview {

namespace {

using nlohmann::ordered_json;

// A member the file must have, of the type asked; else the file's name and the member's.
template <typename T>
T member(const ordered_json& json, const char* name, const std::string& path) {
  if (!json.contains(name)) {
    throw walk::InputError("--session " + walk::quoted_text(path) + ": no \"" + name + "\"");
  }
  try {
    return json.at(name).get<T>();
  } catch (const nlohmann::json::exception&) {
    throw walk::InputError("--session " + walk::quoted_text(path) + ": \"" + name +
                           "\" is not the type expected");
  }
}

}  // namespace

std::string session_text(const ViewState& state) {
  const walk::WalkSpec& spec = state.session.spec();
  ordered_json params = ordered_json::object();
  for (const walk::ParamSpec& p : walk::param_specs()) {
    params[p.name] = walk::written_value(p, spec.params);
  }
  const Camera& camera = state.camera;
  return walk::dump_json({{"figure", walk::figure_name(spec.figure)},
                          {"gait", walk::gait_name(spec.gait)},
                          {"ik", walk::ik_mode_name(spec.ik)},
                          {"fall", walk::fall_model_name(spec.fall)},
                          {"steps", spec.steps},
                          {"params", std::move(params)},
                          {"frame", state.player.frame()},
                          {"view",
                           {{"mode", view_name(camera.mode)},
                            {"yaw", camera.yaw},
                            {"pitch", camera.pitch},
                            {"zoom", camera.zoom}}},
                          {"overlays",
                           {{"plot", state.plot},
                            {"compare", state.compare},
                            {"onion", state.onion.on},
                            {"onion_every", state.onion.every},
                            {"help", state.help}}},
                          {"lesson_scroll", state.lesson_scroll.offset}},
                         walk::JsonLayout{});
}

namespace {

void restore_json(ViewState& state, std::string_view text, const std::string& path) {
  const std::string where = "--session " + walk::quoted_text(path);
  ordered_json json;
  try {
    json = ordered_json::parse(text);
  } catch (const nlohmann::json::exception&) {
    throw walk::InputError(where + " is not JSON");
  }
  if (!json.is_object()) throw walk::InputError(where + " is not a JSON object");
  walk::WalkSpec spec = state.session.spec();
  spec.figure =
      walk::parse_enum(walk::kFigureNames, member<std::string>(json, "figure", path), "figure");
  spec.gait = walk::parse_enum(walk::kGaitNames, member<std::string>(json, "gait", path), "gait");
  spec.ik = walk::parse_enum(walk::kIkModeNames, member<std::string>(json, "ik", path), "IK mode");
  spec.fall =
      walk::parse_enum(walk::kFallModelNames, member<std::string>(json, "fall", path), "fall");
  spec.steps = member<int>(json, "steps", path);
  spec.params = walk::default_params(spec.figure);
  const auto params = member<ordered_json>(json, "params", path);
  for (const auto& [name, value] : params.items()) {
    if (!value.is_number()) throw walk::InputError(where + ": parameter " + name + " not a number");
    walk::set_param(spec.params, name, value.get<double>(), "--session");
  }
  const auto view = member<ordered_json>(json, "view", path);
  const auto overlays = member<ordered_json>(json, "overlays", path);
  Camera camera;
  camera.mode = walk::parse_enum(kViewNames, member<std::string>(view, "mode", path), "view");
  camera.yaw = member<double>(view, "yaw", path);
  camera.pitch = member<double>(view, "pitch", path);
  camera.zoom = member<double>(view, "zoom", path);
  if (!(camera.zoom > 1e-3 && camera.zoom < 1e3)) {
    throw walk::InputError(where + ": zoom out of range (0.001, 1000)");
  }
  const bool plot = member<bool>(overlays, "plot", path);
  const bool compare = member<bool>(overlays, "compare", path);
  const OnionSkin onion{member<bool>(overlays, "onion", path),
                        std::clamp(member<int>(overlays, "onion_every", path), 0, 1000)};
  const bool help = member<bool>(overlays, "help", path);
  const int frame = member<int>(json, "frame", path);
  const int scroll = member<int>(json, "lesson_scroll", path);
  // Every member read, the walk last: a refusal leaves everything as it was.
  if (auto refused = state.session.change([&](walk::WalkSpec& s) { s = spec; })) {
    throw walk::InputError(where + ": " + *refused);
  }
  state.camera = camera;
  state.plot = plot;
  state.compare = compare && state.session.companion_refused().empty();
  state.onion = onion;
  state.help = help;
  const int last = static_cast<int>(state.timeline().frames.size()) - 1;
  state.player.seek(std::clamp(frame, 0, last));
  state.lesson_scroll = {span_of(state.timeline(), state.player.frame()), std::max(0, scroll)};
}

}  // namespace

void restore_session(ViewState& state, std::string_view text, const std::string& path) {
  // The solver's and the name tables' refusals, said of the file they came from.
  const std::string where = "--session " + walk::quoted_text(path);
  try {
    restore_json(state, text, path);
  } catch (const walk::InputError& error) {
    const std::string what = error.what();
    if (what.rfind(where, 0) == 0) throw;
    throw walk::InputError(where + ": " + what);
  }
}

void open_session(ViewState& state, const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in.is_open() || in.bad()) {
    throw walk::InputError("--session " + walk::quoted_text(path) + " cannot be read");
  }
  restore_session(state, text.str(), path);
}

void save_session(ViewState& state) {
  if (state.session_path.empty()) {
    state.notice = "w: no session file; start with --session FILE to save the class there";
    return;
  }
  try {
    walk::write_file_atomically(state.session_path, session_text(state) + "\n");
    state.notice = "session saved to " + state.session_path + " (--session opens it again)";
  } catch (const walk::InputError& error) {
    state.notice = std::string("w: ") + error.what();
  }
}

}  // namespace preview
