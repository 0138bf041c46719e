#include "solver/course/handout.h"

#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string_view>

#include "solver/course/probe.h"
#include "solver/io/atomic_file.h"
#include "solver/io/xml.h"
#include "solver/model/input_error.h"

// The joint-angle plot is plot.h's where the build has it; otherwise the handout draws a
// plain one of its own (plot_fallback below), so a handout never lacks its plot.
#if __has_include("plot.h")
#include "solver/io/plot.h"
#define WALK_HANDOUT_HAS_PLOT 1
#endif

namespace walk {

namespace fs = std::filesystem;

namespace {

// ---- the equation notation → MathML ---------------------------------------------------------

// One UTF-8 code point from text[i], advancing i.
char32_t next_code_point(const std::string& text, size_t& i) {
  const auto byte = [&](size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char c = byte(i);
  int extra = c < 0x80 ? 0 : c < 0xE0 ? 1 : c < 0xF0 ? 2 : 3;
  char32_t cp = extra == 0 ? c : extra == 1 ? (c & 0x1F) : extra == 2 ? (c & 0x0F) : (c & 0x07);
  ++i;
  while (extra-- > 0 && i < text.size()) cp = (cp << 6) | (byte(i++) & 0x3F);
  return cp;
}

std::string utf8(char32_t cp) {
  std::string out;
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
  return out;
}

// Unicode sub- and superscript characters as MathML content ("" when cp is neither).
std::string subscript_of(char32_t cp) {
  if (cp >= 0x2080 && cp <= 0x2089) return "<mn>" + std::to_string(cp - 0x2080) + "</mn>";
  return "";
}
std::string superscript_of(char32_t cp) {
  switch (cp) {
    case 0x00B2:
      return "<mn>2</mn>";
    case 0x00B3:
      return "<mn>3</mn>";
    case 0x00B9:
      return "<mn>1</mn>";
    case 0x2070:
      return "<mn>0</mn>";
    case 0x207A:
      return "<mo>+</mo>";
    case 0x207B:
      return "<mo>&#x2212;</mo>";
    case 0x1D40:
      return "<mi>T</mi>";
    default:
      if (cp >= 0x2074 && cp <= 0x2079) return "<mn>" + std::to_string(cp - 0x2070) + "</mn>";
      return "";
  }
}

bool is_letter(char32_t cp) {
  return (cp >= 'a' && cp <= 'z') || (cp >= 'A' && cp <= 'Z') || (cp >= 0x0391 && cp <= 0x03C9);
}
bool is_digit(char32_t cp) {
  return (cp >= '0' && cp <= '9') || cp == '.';
}

bool is_function(const std::string& word) {
  for (const char* f : {"sin", "cos", "tan", "acos", "asin", "atan", "atan2", "max", "min", "ln",
                        "exp", "det", "diag"}) {
    if (word == f) return true;
  }
  return false;
}

}  // namespace

std::string equation_mathml(const std::string& text) {
  std::vector<std::string> items;  // one MathML element each
  // Wraps the last element as the base of a sub- or superscript.
  auto attach = [&items](const char* tag, const std::string& script) {
    const std::string base = items.empty() ? "<mrow></mrow>" : items.back();
    if (!items.empty()) items.pop_back();
    items.push_back(std::string("<") + tag + ">" + base + "<mrow>" + script + "</mrow></" + tag +
                    ">");
  };
  size_t i = 0;
  while (i < text.size()) {
    const size_t start = i;
    const char32_t cp = next_code_point(text, i);
    if (cp == ' ' || cp == '\n' || cp == '\t') continue;
    // A run of Unicode sub- or superscript characters scripts the element before it.
    for (const auto& [tag, script_of] :
         {std::pair{"msub", &subscript_of}, std::pair{"msup", &superscript_of}}) {
      std::string script = script_of(cp);
      if (script.empty()) continue;
      for (size_t j = i; j < text.size();) {
        const std::string more = script_of(next_code_point(text, j));
        if (more.empty()) break;
        script += more;
        i = j;
      }
      attach(tag, script);
      break;
    }
    if (!subscript_of(cp).empty() || !superscript_of(cp).empty()) continue;
    if ((cp == '_' || cp == '^') && i < text.size()) {
      // a_b, a_hip, a^2: the next word or number is the script.
      size_t j = i;
      std::string word;
      while (j < text.size()) {
        size_t k = j;
        const char32_t c = next_code_point(text, k);
        if (!is_letter(c) && !is_digit(c)) break;
        word += utf8(c);
        j = k;
      }
      i = j;
      const bool number = !word.empty() && std::isdigit(static_cast<unsigned char>(word[0]));
      attach(cp == '_' ? "msub" : "msup",
             (number ? "<mn>" : "<mi>") + xml_escape(word) + (number ? "</mn>" : "</mi>"));
      continue;
    }
    if (is_digit(cp)) {
      while (i < text.size() && is_digit(static_cast<unsigned char>(text[i]))) ++i;
      items.push_back("<mn>" + text.substr(start, i - start) + "</mn>");
      continue;
    }
    if (cp < 0x80 && is_letter(cp)) {
      while (i < text.size() && std::isalpha(static_cast<unsigned char>(text[i]))) ++i;
      const std::string word = text.substr(start, i - start);
      // Functions and words read upright; short runs like "dx" are products of variables.
      if (is_function(word) || word.size() >= 3) {
        items.push_back("<mi>" + word + "</mi>");
      } else {
        for (const char c : word) items.push_back(std::string("<mi>") + c + "</mi>");
      }
      continue;
    }
    if (is_letter(cp)) {
      items.push_back("<mi>" + utf8(cp) + "</mi>");
      continue;
    }
    const std::string op = cp == '-' ? "&#x2212;" : xml_escape(utf8(cp));
    items.push_back("<mo>" + op + "</mo>");
  }
  std::string out = "<math display=\"block\"><mrow>";
  for (const std::string& item : items) out += item;
  return out + "</mrow></math>";
}

namespace {

// ---- pieces of the page ---------------------------------------------------------------------

std::string paragraphs(const std::string& text) {
  std::string out, para;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t end = std::min(text.find("\n\n", start), text.size());
    para = text.substr(start, end - start);
    if (para.find_first_not_of(" \n") != std::string::npos)
      out += "<p>" + xml_escape(para) + "</p>\n";
    start = end + 2;
  }
  return out;
}

// The frame that shows a state best: the lift's top, the step mid-stride, the pull-up
// under way.
int key_frame(const Timeline& timeline, StateKind state) {
  for (const StateSpan& span : timeline.spans) {
    if (span.state != state || span.step != 0) continue;
    const int count = span.last - span.first;
    switch (state) {
      case StateKind::Rest:
        return span.first;
      case StateKind::Lift:
        return span.last;
      case StateKind::Step:
        return span.first + count / 2;
      case StateKind::Pullup:
        return span.first + static_cast<int>(0.4 * count);
    }
  }
  return -1;
}

}  // namespace

std::string walk_render_beside() {
  std::error_code error;
  const fs::path self = fs::read_symlink("/proc/self/exe", error);
  if (error) return "";
  const fs::path render = self.parent_path() / "walk-render";
  return fs::exists(render) ? render.string() : "";
}

namespace {

std::string shell_quote(const std::string& text) {
  std::string out = "'";
  for (const char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// Ray-traces the key frame of `state` to DIR/<state>.png; returns the file name, or "" with
// `note` saying why not.
std::string render_key_frame(const Timeline& timeline, StateKind state, const fs::path& dir,
                             const std::string& render, std::string& note) {
  if (render.empty()) {
    note =
        "walk-render is not installed beside walk-solve, so this handout has no rendered figures.";
    return "";
  }
  const int frame = key_frame(timeline, state);
  if (frame < 0) return "";
  const WalkSpec& spec = timeline.spec;
  // The same walk as the timeline's, setting by setting.
  std::string command = shell_quote(render) + " still --quiet --figure " +
                        std::string(figure_name(spec.figure)) + " --steps " +
                        std::to_string(spec.steps) + " --ik " + ik_mode_name(spec.ik) + " --fall " +
                        fall_model_name(spec.fall);
  for (const ParamSpec& p : param_specs()) {
    command += std::string(" --set ") + p.name + "=" + full_number(written_value(p, spec.params));
  }
  const std::string file = std::string(state_name(state)) + ".png";
  command += " --frame " + std::to_string(frame) + " --size 480x270 --spp 16 -o " +
             shell_quote((dir / file).string()) + " > /dev/null 2>&1";
  if (std::system(command.c_str()) != 0 || !fs::exists(dir / file)) {
    note =
        "walk-render failed for the key frames (run it by hand to see why); this handout has "
        "no rendered figures.";
    return "";
  }
  return file;
}

#ifndef WALK_HANDOUT_HAS_PLOT
// A plain θ/ζ plot of the right leg against frames, when plot.h is not in the build.
std::string plot_fallback(const Timeline& timeline) {
  const int w = 1000, h = 360, pad = 40;
  const double n = static_cast<double>(std::max<size_t>(1, timeline.frames.size() - 1));
  auto polyline = [&](auto get, const char* colour) {
    std::string points;
    for (size_t k = 0; k < timeline.frames.size(); ++k) {
      const double x = pad + (w - 2 * pad) * static_cast<double>(k) / n;
      const double y = h - pad - (h - 2 * pad) * (get(timeline.frames[k]) + 30) / 90.0;
      points += full_number(x) + "," + full_number(y) + " ";
    }
    return "<polyline fill=\"none\" stroke=\"" + std::string(colour) +
           "\" stroke-width=\"2\" points=\"" + points + "\"/>\n";
  };
  std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(w) +
                    "\" height=\"" + std::to_string(h) + "\">\n";
  svg += polyline([](const Frame& f) { return degrees(f.pose.right.theta); }, "#c0392b");
  svg += polyline([](const Frame& f) { return degrees(f.pose.right.zeta); }, "#2471a3");
  svg +=
      "<text x=\"50\" y=\"20\">θ right (red), ζ right (blue), −30° to 60°, against frames</text>";
  return svg + "</svg>\n";
}
#endif

std::string plot_svg(const Timeline& timeline) {
#ifdef WALK_HANDOUT_HAS_PLOT
  return to_svg(plot_scene(timeline, 1100, 520));
#else
  return plot_fallback(timeline);
#endif
}

const char* kStyle = R"(
body { font-family: "DejaVu Serif", Georgia, serif; max-width: 60em; margin: 2em auto;
       padding: 0 1em; color: #222; line-height: 1.45; }
h1 { font-size: 1.7em; margin-bottom: 0.2em; }
h2 { border-bottom: 1px solid #bbb; margin-top: 1.6em; }
.walk { color: #555; }
.state { display: flex; gap: 1.2em; align-items: flex-start; margin: 1em 0; }
.state .text { flex: 1; }
.state img { width: 360px; border: 1px solid #ccc; }
math[display=block] { margin: 0.5em 0; font-size: 1.15em; }
table { border-collapse: collapse; width: 100%; font-size: 0.9em; table-layout: fixed; }
col.example { width: 24%; } col.inputs { width: 15%; } col.quantity { width: 25%; }
col.expected, col.solver { width: 14%; } col.verdict { width: 8%; }
td code { word-break: break-all; }
th, td { border: 1px solid #ccc; padding: 0.3em 0.5em; vertical-align: top; text-align: left; }
th { background: #f0f0f0; }
td.num { font-family: "DejaVu Sans Mono", monospace; overflow-wrap: anywhere; }
code { font-family: "DejaVu Sans Mono", monospace; font-size: 0.9em; }
.pass { color: #1e7b34; font-weight: bold; }
.fail { color: #b00020; font-weight: bold; }
tr.derivation td { background: #fafafa; border-top: none; }
pre { white-space: pre-wrap; margin: 0; font-family: "DejaVu Sans Mono", monospace; font-size: 0.85em; }
.note { color: #8a5a00; font-style: italic; }
img.plot { width: 100%; }
table.equations { table-layout: auto; }
table.equations td { border: none; }
td.eqno { width: 3em; color: #555; }
@media print { details { display: block; } summary { display: none; } }
)";

std::string walk_line(const Lesson& lesson, const Timeline& timeline) {
  const WalkSpec& spec = timeline.spec;
  std::string text = "Figure <b>" + std::string(figure_name(spec.figure)) + "</b> (phase " +
                     std::to_string(traits(spec.figure).phase) + "), " +
                     std::to_string(spec.steps) + (spec.steps == 1 ? " step" : " steps") +
                     ", IK <b>" + ik_mode_name(spec.ik) + "</b>, fall <b>" +
                     fall_model_name(spec.fall) + "</b>";
  WalkOverrides params_only = lesson.walk_overrides;
  params_only.figure = params_only.ik = params_only.fall = "";
  params_only.steps = 0;
  const std::string params = params_only.describe();
  if (!params.empty()) text += "; the lesson sets " + xml_escape(params);
  return text + ".";
}

// "eqs. (1)-(6)" of state_equations' "State 2: eqs. (1)-(6)" (the heading names the state).
std::string equations_of(StateKind state) {
  const std::string text = state_equations(state);
  const size_t colon = text.find(": ");
  return colon == std::string::npos ? text : text.substr(colon + 2);
}

std::string states_section(const Lesson& lesson, const Timeline& timeline, const fs::path& dir,
                           const std::string& render, std::string& note) {
  std::string out = "<h2>The states</h2>\n";
  for (const LessonState& s : lesson.states) {
    out += "<div class=\"state\"><div class=\"text\"><h3>State " +
           std::to_string(seed_state_number(s.state)) + ": " + state_name(s.state) + " <small>(" +
           xml_escape(equations_of(s.state)) + ")</small></h3>\n" + paragraphs(s.narrative);
    if (!s.equation.empty()) out += equation_mathml(s.equation) + "\n";
    out += "</div>";
    if (note.empty()) {
      const std::string image = render_key_frame(timeline, s.state, dir, render, note);
      if (!image.empty()) {
        out += "<img src=\"" + image + "\" alt=\"key frame of the " + state_name(s.state) +
               " state, ray-traced\">";
      }
    }
    out += "</div>\n";
  }
  return out;
}

std::string examples_section(const LessonReport& report) {
  std::string out =
      "<h2>Worked examples</h2>\n<p>Each number below was derived by hand (the derivation is "
      "under its row) and then checked against the solver: " +
      std::to_string(report.passed) + " of " + std::to_string(report.results.size()) +
      " agree.</p>\n<table>\n<colgroup><col class=\"example\"><col class=\"inputs\"><col "
      "class=\"quantity\"><col class=\"expected\"><col class=\"solver\"><col "
      "class=\"verdict\"></colgroup>\n<tr><th>Example</th><th>Inputs</th><th>Quantity</th>"
      "<th>Expected</th><th>Solver</th><th></th></tr>\n";
  for (const ExampleResult& r : report.results) {
    const LessonExample& e = *r.example;
    const std::string unit = e.unit.empty() ? "" : " " + xml_escape(e.unit);
    std::string inputs = e.inputs.describe();
    if (inputs.empty()) inputs = "the lesson's walk";
    out += "<tr><td><b>" + xml_escape(e.title) + "</b><br><small>" + xml_escape(e.id) +
           "</small></td><td>" + xml_escape(inputs) + "</td><td><code>" + xml_escape(e.probe) +
           "</code></td><td class=\"num\">" + full_number(e.expected) + unit + "<br>± " +
           full_number(e.tolerance) + "</td><td class=\"num\">" +
           (r.error.empty() ? full_number(r.actual) + unit : xml_escape(r.error)) +
           "</td><td class=\"" + (r.passed ? "pass\">passed" : "fail\">FAILED") +
           (!r.passed && !e.solver_bug.empty() ? "<br><small>known bug</small>" : "") +
           "</td></tr>\n";
    const std::string bug =
        e.solver_bug.empty()
            ? ""
            : "<p class=\"fail\">Known solver bug: " + xml_escape(e.solver_bug) + "</p>";
    out += "<tr class=\"derivation\"><td colspan=\"6\">" + bug + "<pre>" +
           xml_escape(e.derivation) + "</pre></td></tr>\n";
  }
  return out + "</table>\n";
}

// The seed's equations (1)–(14) in the lessons' notation, with errata applied: eq. (9)
// has its y, and the State 4 Jacobian comes from eq. (13).
const std::array<const char*, 14> kSeedEquations = {
    "x₀ = 0, y₀ = 0",
    "x₁ = L sin θ₁, y₁ = 2L − L cos θ₁ − L",
    "x = L sin θ + L sin(θ − ζ), y = 2L − L cos θ − L cos(θ − ζ)",
    "(δx, δy)ᵀ = J (δθ, δζ)ᵀ, J = ∂(x, y) / ∂(θ, ζ)",
    "(δθ, δζ)ᵀ = J⁻¹ (δx, δy)ᵀ",
    "θ ← θ + δθ, ζ ← ζ + δζ",
    "x₂ = s, y₂ = 0",
    "α = c₂t² + c₁t + c₀",
    "x = 2L cos α + L sin(θ − (90° − α)) + L sin(θ − (90° − α) − ζ), "
    "y = 2L sin α − L cos(θ − (90° − α)) − L cos(θ − (90° − α) − ζ)",
    "(δθ, δζ)ᵀ = J⁻¹ (δx, δy)ᵀ, J = ∂(x, y) / ∂(θ, ζ) from (9)",
    "x₃ = 2L cos α₁, y₃ = 2L sin α₁",
    "x₄ = s, y₄ = 2L",
    "x = s − L cos β − L cos(β − ζ), y = L sin β + L sin(β − ζ)",
    "(δβ, δζ)ᵀ = J⁻¹ (δx, δy)ᵀ, J = ∂(x, y) / ∂(β, ζ) from (13)",
};

// The seed's equations this lesson's worked examples exercise.
std::string equations_section(const Lesson& lesson) {
  std::array<bool, 15> used{};
  for (const LessonExample& e : lesson.examples) {
    for (const int k : e.equations) used[static_cast<size_t>(k)] = true;
  }
  std::string rows;
  for (size_t k = 1; k < used.size(); ++k) {
    if (!used[k]) continue;
    rows += "<tr><td class=\"eqno\">(" + std::to_string(k) + ")</td><td>" +
            equation_mathml(kSeedEquations[k - 1]) + "</td></tr>\n";
  }
  if (rows.empty()) return "";
  return "<h2>The seed's equations in this lesson</h2>\n<table class=\"equations\">\n" + rows +
         "</table>\n";
}

std::string questions_section(const Lesson& lesson) {
  if (lesson.questions.empty()) return "";
  std::string out = "<h2>Questions</h2>\n<ol>\n";
  for (const LessonQuestion& q : lesson.questions) {
    out += "<li><p>" + xml_escape(q.question) + "</p><details><summary>Answer</summary><p>" +
           xml_escape(q.answer) + "</p></details></li>\n";
  }
  return out + "</ol>\n";
}

}  // namespace

std::string write_handout(const Lesson& lesson, const LessonReport& report,
                          const Timeline& timeline, const std::string& dir_name,
                          const std::string& walk_render) {
  const fs::path dir(dir_name);
  std::error_code error;
  fs::create_directories(dir, error);
  if (error) throw InputError("--handout " + dir_name + ": " + error.message());
  write_file_atomically((dir / "angles.svg").string(), plot_svg(timeline));

  std::string note;
  const std::string states = states_section(lesson, timeline, dir, walk_render, note);
  std::string page =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
      xml_escape(lesson.title) + "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n";
  page += "<h1>" + xml_escape(lesson.title) + "</h1>\n<p class=\"walk\">" +
          walk_line(lesson, timeline) + "</p>\n" + paragraphs(lesson.summary);
  if (!note.empty()) page += "<p class=\"note\">" + xml_escape(note) + "</p>\n";
  page += states;
  page +=
      "<h2>Joint angles</h2>\n<img class=\"plot\" src=\"angles.svg\" alt=\"joint angles "
      "against time\">\n";
  page += equations_section(lesson);
  page += examples_section(report);
  page += questions_section(lesson);
  page += "<hr><p><small>Written by <code>walk-solve --lesson " + xml_escape(lesson.path) +
          " --handout</code>. The seed: S.-L. Chen, <i>Animating Human Locomotion</i>, "
          "2003.</small></p>\n</body>\n</html>\n";
  const std::string path = (dir / "index.html").string();
  write_file_atomically(path, page);
  return path;
}

}  // namespace walk
