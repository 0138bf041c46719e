#include "solver/course/lesson.h"

#include <toml++/toml.h>

#include <cmath>
#include <set>

#include "solver/base/input_error.h"
#include "solver/course/lesson_text.h"
#include "solver/course/probe.h"
#include "solver/model/state_machine.h"

namespace walk {

namespace {

// "FILE:LINE" of a node, for messages (the path escaped: it is user text too).
std::string where(const std::string& path, const toml::node& node) {
  return escaped_text(path, kMaxPathShown) + ":" + std::to_string(node.source().begin.line);
}

// Every key of `table` must be one of `allowed`; a misspelt one is named with the
// nearest valid key.
void check_keys(const std::string& path, const toml::table& table, const std::string& context,
                const std::vector<std::string>& allowed) {
  for (const auto& [key, node] : table) {
    const std::string name(key.str());
    if (std::find(allowed.begin(), allowed.end(), name) != allowed.end()) continue;
    std::string message =
        where(path, node) + ": unknown key '" + context + escaped_text(name) + "'";
    const std::string guess = nearest_name(name, allowed);
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    message += guess.empty() ? " (allowed: " + list + ")" : "; did you mean '" + guess + "'?";
    throw InputError(message);
  }
}

// A required or optional value of one type, with file:line in every message.
template <class T>
std::optional<T> get(const std::string& path, const toml::table& table, const toml::node& owner,
                     const std::string& key, const std::string& context, bool required,
                     const char* type_name) {
  const toml::node* node = table.get(key);
  if (!node) {
    if (required) {
      throw InputError(where(path, owner) + ": missing '" + context + key + "' (" + type_name +
                       ")");
    }
    return std::nullopt;
  }
  if constexpr (std::is_same_v<T, double>) {
    // Integers are numbers too (tolerance = 1).
    if (const auto v = node->value<double>()) return *v;
  } else {
    if (const auto v = node->value_exact<T>()) return *v;
  }
  throw InputError(where(path, *node) + ": '" + context + escaped_text(key) + "' must be " +
                   type_name);
}

std::string get_string(const std::string& path, const toml::table& t, const toml::node& owner,
                       const std::string& key, const std::string& context, bool required) {
  return get<std::string>(path, t, owner, key, context, required, "a string").value_or("");
}

const toml::table& as_table(const std::string& path, const toml::node& node,
                            const std::string& name) {
  const toml::table* table = node.as_table();
  if (!table) throw InputError(where(path, node) + ": '" + name + "' must be a table");
  return *table;
}

// A [walk] or [examples.inputs] table: figure, gait, ik, fall, steps and parameters. Parameters
// may sit in a [params] sub-table ([walk.params]) or, for inputs, directly in the table.
WalkOverrides read_overrides(const std::string& path, const toml::table& table,
                             const std::string& context, bool params_inline) {
  WalkOverrides o;
  o.where = where(path, table);
  std::vector<std::string> allowed = {"figure", "gait", "ik", "fall", "steps"};
  if (params_inline) {
    const auto names = param_names();
    allowed.insert(allowed.end(), names.begin(), names.end());
  } else {
    allowed.push_back("params");
  }
  check_keys(path, table, context, allowed);
  o.figure = get_string(path, table, table, "figure", context, false);
  o.gait = get_string(path, table, table, "gait", context, false);
  o.ik = get_string(path, table, table, "ik", context, false);
  o.fall = get_string(path, table, table, "fall", context, false);
  // Checked as the 64-bit integer TOML gives, before it becomes an int (4294967297 would
  // wrap to 1).
  const int64_t steps =
      get<int64_t>(path, table, table, "steps", context, false, "a whole number").value_or(0);
  if (table.contains("steps") && (steps < 1 || steps > kMaxSteps)) {
    throw InputError(where(path, *table.get("steps")) + ": " + context +
                     "steps = " + std::to_string(steps) + " is out of range; allowed [1, " +
                     std::to_string(kMaxSteps) + "]");
  }
  o.steps = static_cast<int>(steps);
  auto read_param = [&](const std::string& key, const toml::node& node, const std::string& ctx) {
    const auto value = node.value<double>();
    if (!value)
      throw InputError(where(path, node) + ": " + ctx + escaped_text(key) + " is not a number");
    // Checks the name (nearest valid one) and the range now, with this line.
    Params scratch;
    set_param(scratch, key, *value, where(path, node) + ": " + ctx.substr(0, ctx.size() - 1));
    o.params.emplace_back(key, *value);
  };
  if (params_inline) {
    for (const auto& [key, node] : table) {
      const std::string name(key.str());
      if (name != "figure" && name != "gait" && name != "ik" && name != "fall" && name != "steps") {
        read_param(name, node, context);
      }
    }
  } else if (const toml::node* params = table.get("params")) {
    for (const auto& [key, node] : as_table(path, *params, context + "params")) {
      read_param(std::string(key.str()), node, context + "params.");
    }
  }
  // Names of figures and modes are checked now, with this file's line.
  try {
    apply_overrides(WalkSpec{}, WalkOverrides{}, o);
  } catch (const InputError& e) {
    throw InputError(o.where + ": " + context.substr(0, context.size()) + e.what());
  }
  return o;
}

void read_states(const std::string& path, const toml::table& root, Lesson& lesson) {
  const toml::node* node = root.get("states");
  if (!node) return;
  const toml::table& states = as_table(path, *node, "states");
  // The seed's four states and the natural gait's two phases (double, single).
  const std::vector<std::string> state_names = names(kStateNames);
  check_keys(path, states, "states.", state_names);
  for (const std::string& name : state_names) {
    const toml::node* state_node = states.get(name);
    if (!state_node) continue;
    const std::string context = "states." + name + ".";
    const toml::table& t = as_table(path, *state_node, context);
    check_keys(path, t, context, {"narrative", "equation"});
    LessonState state{parse_state(name), get_string(path, t, t, "narrative", context, true),
                      get_string(path, t, t, "equation", context, false)};
    lesson.states.push_back(state);
  }
}

void read_questions(const std::string& path, const toml::table& root, Lesson& lesson) {
  const toml::node* node = root.get("questions");
  if (!node) return;
  const toml::array* array = node->as_array();
  if (!array) throw InputError(where(path, *node) + ": 'questions' must be [[questions]] tables");
  for (const toml::node& item : *array) {
    const toml::table& t = as_table(path, item, "questions");
    check_keys(path, t, "questions.", {"question", "answer"});
    lesson.questions.push_back({get_string(path, t, t, "question", "questions.", true),
                                get_string(path, t, t, "answer", "questions.", true)});
  }
}

LessonExample read_example(const std::string& path, const toml::table& t) {
  const std::string c = "examples.";
  check_keys(path, t, c,
             {"id", "title", "probe", "inputs", "expected", "tolerance", "unit", "equations",
              "derivation", "solver_bug"});
  LessonExample e;
  e.line = static_cast<int>(t.source().begin.line);
  e.id = get_string(path, t, t, "id", c, true);
  const std::string ctx = c + "(id " + quoted_text(e.id) + ").";
  for (const char ch : e.id) {
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '-' && ch != '_') {
      throw InputError(where(path, t) + ": examples.id " + quoted_text(e.id) +
                       " may use only letters, digits, '-' and '_' (it names a test)");
    }
  }
  e.title = get_string(path, t, t, "title", ctx, true);
  e.probe = get_string(path, t, t, "probe", ctx, true);
  try {
    parse_probe(e.probe);
  } catch (const InputError& error) {
    throw InputError(where(path, *t.get("probe")) + ": " + ctx + "probe: " + error.what());
  }
  e.expected = *get<double>(path, t, t, "expected", ctx, true, "a number");
  e.tolerance = *get<double>(path, t, t, "tolerance", ctx, true, "a number");
  if (!std::isfinite(e.expected)) {
    throw InputError(where(path, *t.get("expected")) + ": " + ctx + "expected must be finite");
  }
  if (!(e.tolerance > 0 && std::isfinite(e.tolerance))) {
    throw InputError(where(path, *t.get("tolerance")) + ": " + ctx +
                     "tolerance = " + format_number(e.tolerance) +
                     " is out of range; allowed (0, inf) (an absolute tolerance)");
  }
  e.unit = get_string(path, t, t, "unit", ctx, false);
  e.derivation = get_string(path, t, t, "derivation", ctx, true);
  e.solver_bug = get_string(path, t, t, "solver_bug", ctx, false);
  if (const toml::node* inputs = t.get("inputs")) {
    e.inputs = read_overrides(path, as_table(path, *inputs, ctx + "inputs"), ctx + "inputs.", true);
  }
  if (const toml::node* eqs = t.get("equations")) {
    const toml::array* array = eqs->as_array();
    if (!array) throw InputError(where(path, *eqs) + ": " + ctx + "equations must be a list");
    for (const toml::node& n : *array) {
      const auto v = n.value_exact<int64_t>();
      if (!v || *v < 1 || *v > 14) {
        throw InputError(where(path, n) + ": " + ctx +
                         "equations: each is a seed equation number, 1 to 14");
      }
      e.equations.push_back(static_cast<int>(*v));
    }
  }
  return e;
}

void read_examples(const std::string& path, const toml::table& root, Lesson& lesson) {
  const toml::node* node = root.get("examples");
  if (!node) return;
  const toml::array* array = node->as_array();
  if (!array) throw InputError(where(path, *node) + ": 'examples' must be [[examples]] tables");
  std::set<std::string> ids;
  for (const toml::node& item : *array) {
    LessonExample e = read_example(path, as_table(path, item, "examples"));
    if (!ids.insert(e.id).second) {
      throw InputError(where(path, item) + ": examples.id " + quoted_text(e.id) + " is used twice");
    }
    lesson.examples.push_back(std::move(e));
  }
}

}  // namespace

std::string WalkOverrides::describe() const {
  std::string text;
  auto add = [&text](const std::string& item) { text += (text.empty() ? "" : ", ") + item; };
  if (!figure.empty()) add("figure = " + figure);
  if (!gait.empty()) add("gait = " + gait);
  if (!ik.empty()) add("ik = " + ik);
  if (!fall.empty()) add("fall = " + fall);
  if (steps) add("steps = " + std::to_string(steps));
  for (const auto& [name, value] : params) {
    const ParamSpec* spec = find_param(name);
    add(name + " = " + format_number(value) +
        (spec && *spec->unit ? std::string(" ") + spec->unit : ""));
  }
  return text;
}

WalkSpec apply_overrides(const WalkSpec& base, const WalkOverrides& base_params,
                         const WalkOverrides& o) {
  WalkSpec spec = base;
  const std::string at = o.where.empty() ? "" : o.where;
  if (!o.figure.empty()) {
    spec.figure = parse_figure(o.figure);
    spec.params = default_params(spec.figure);
    for (const auto& [name, value] : base_params.params) {
      set_param(spec.params, name, value, base_params.where);
    }
  }
  if (!o.gait.empty()) spec.gait = parse_gait(o.gait);
  if (!o.ik.empty()) spec.ik = parse_ik_mode(o.ik);
  if (!o.fall.empty()) spec.fall = parse_fall_model(o.fall);
  if (o.steps) spec.steps = o.steps;
  for (const auto& [name, value] : o.params) set_param(spec.params, name, value, at);
  return spec;
}

WalkSpec Lesson::example_walk(const LessonExample& example) const {
  return apply_overrides(walk, walk_overrides, example.inputs);
}

Lesson load_lesson(const std::string& path) {
  const std::string text = read_lesson_text(path);
  check_lesson_text(path, text);  // before toml++ 3.3 sees what it cannot handle
  toml::table root;
  try {
    root = toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    throw InputError(escaped_text(path, kMaxPathShown) + ":" +
                     std::to_string(e.source().begin.line) + ": " +
                     escaped_text(e.description(), kMaxMessageLength));
  }
  check_keys(path, root, "", {"title", "summary", "walk", "states", "questions", "examples"});
  Lesson lesson;
  lesson.path = path;
  lesson.title = get_string(path, root, root, "title", "", true);
  lesson.summary = get_string(path, root, root, "summary", "", false);
  const toml::node* walk_node = root.get("walk");
  if (!walk_node) {
    throw InputError(escaped_text(path, kMaxPathShown) +
                     ":1: missing '[walk]' (the figure and parameters)");
  }
  const toml::table& walk_table = as_table(path, *walk_node, "walk");
  lesson.walk_overrides = read_overrides(path, walk_table, "walk.", false);
  if (lesson.walk_overrides.figure.empty()) {
    throw InputError(where(path, walk_table) + ": missing 'walk.figure' (" +
                     spoken_list(figure_names(), "or") + ")");
  }
  WalkSpec base;
  base.steps = 1;  // a lesson walks one step unless it says otherwise
  lesson.walk = apply_overrides(base, WalkOverrides{}, lesson.walk_overrides);
  try {
    validate_walk(lesson.walk);  // relations between parameters, reach, the fall
  } catch (const InputError& e) {
    throw InputError(where(path, walk_table) + ": [walk]: " + e.what());
  }
  read_states(path, root, lesson);
  read_questions(path, root, lesson);
  read_examples(path, root, lesson);
  return lesson;
}

}  // namespace walk
