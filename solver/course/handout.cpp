#include "solver/course/handout.h"

#include <algorithm>
#include <array>
#include <filesystem>
#include <memory>

#include "solver/base/input_error.h"
#include "solver/base/xml.h"
#include "solver/course/handout_figures.h"
#include "solver/course/handout_template.h"
#include "solver/course/mathml.h"
#include "solver/course/page_template.h"
#include "solver/course/probe.h"
#include "solver/io/atomic_file.h"
#include "solver/io/plot.h"
#include "solver/io/process.h"

namespace walk {

namespace fs = std::filesystem;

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

// The key frame of `state` in the first step (span_key_frame), or -1 when there is none.
int key_frame(const Timeline& timeline, StateKind state) {
  for (const StateSpan& span : timeline.spans) {
    if (span.state == state && span.step == 0) return span_key_frame(span);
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
  // The same walk as the timeline's, setting by setting (no shell: no quoting needed).
  std::vector<std::string> argv = {render,
                                   "still",
                                   "--quiet",
                                   "--figure",
                                   std::string(figure_name(spec.figure)),
                                   "--steps",
                                   std::to_string(spec.steps),
                                   "--ik",
                                   ik_mode_name(spec.ik),
                                   "--fall",
                                   fall_model_name(spec.fall),
                                   "--gait",
                                   gait_name(spec.gait)};
  for (const ParamSpec& p : param_specs()) {
    argv.push_back("--set");
    argv.push_back(std::string(p.name) + "=" + full_number(written_value(p, spec.params)));
  }
  std::string file = std::string(state_name(state)) + ".png";
  argv.insert(argv.end(), {"--frame", std::to_string(frame), "--size", "480x270", "--spp", "16",
                           "-o", (dir / file).string()});
  int status = -1;
  try {
    status = run_process(argv, {"/dev/null"});
  } catch (const InputError&) {
    // not startable: the same note as a failed render
  }
  if (status != 0 || !fs::exists(dir / file)) {
    note =
        "walk-render failed for the key frames (run it by hand to see why); this handout has "
        "no rendered figures.";
    return "";
  }
  return file;
}

std::string walk_line(const Lesson& lesson, const Timeline& timeline) {
  const WalkSpec& spec = timeline.spec;
  std::string text =
      "Figure <b>" + std::string(figure_name(spec.figure)) + "</b> (phase " +
      std::to_string(traits(spec.figure).phase) + "), " + std::to_string(spec.steps) +
      (spec.steps == 1 ? " step" : " steps") + ", IK <b>" + ik_mode_name(spec.ik) + "</b>, " +
      (spec.gait == Gait::Natural ? std::string("the <b>natural</b> gait (docs/natural.md)")
                                  : "fall <b>" + std::string(fall_model_name(spec.fall)) + "</b>");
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
    // "State 2: lift", or the natural gait's "double support".
    const std::string heading = seed_state_number(s.state) > 0
                                    ? state_label(s.state) + ": " + state_name(s.state)
                                    : state_label(s.state);
    out += "<div class=\"state\"><div class=\"text\"><h3>" + heading + " <small>(" +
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

// A number's text with its decimals grouped in threes ("0.341 811 793 895"), the way
// ISO 80000 sets long numbers: a gap drawn by CSS, not a character, so a copied number
// is whole, and a line-break opportunity (<wbr>) at each gap, so a narrow cell wraps a
// long number between groups rather than anywhere.
std::string grouped_number(const std::string& number) {
  const size_t point = number.find('.');
  if (point == std::string::npos) return number;
  const size_t end = std::min(number.find_first_not_of("0123456789", point + 1), number.size());
  // Each group but the last carries the gap on its right, so a wrapped line starts flush.
  std::string out;
  size_t from = 0;
  for (size_t at = point + 4; at < end; from = at, at += 3) {
    out += "<span class=\"g\">" + number.substr(from, at - from) + "</span><wbr>";
  }
  return out + number.substr(from);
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
           "</code></td><td class=\"num\">" + grouped_number(full_number(e.expected)) + unit +
           "<br>± " + grouped_number(full_number(e.tolerance)) + "</td><td class=\"num\">" +
           (r.error.empty() ? grouped_number(full_number(r.actual)) + unit : xml_escape(r.error)) +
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
    // Folded on screen; a browser prints a closed <details> closed, so the answer is also
    // written once more for print only (handout.css shows one or the other).
    const std::string answer = xml_escape(q.answer);
    out += "<li><p>" + xml_escape(q.question) + "</p><details><summary>Answer</summary><p>" +
           answer + "</p></details><p class=\"print-answer\"><b>Answer.</b> " + answer +
           "</p></li>\n";
  }
  return out + "</ol>\n";
}

// The pictures drawn from the walk (handout_figures.h), each an SVG beside the page.
struct Picture {
  std::string file, svg;
};

std::vector<Picture> pictures(const Lesson& lesson, const Timeline& timeline) {
  std::vector<Picture> out = {{"figure.svg", figure_diagram_svg(timeline, diagram_frame(timeline))},
                              {"plate.svg", key_frame_plate_svg(timeline)}};
  if (promises_fall_comparison(lesson)) {
    const std::string svg = fall_comparison_svg(lesson.walk);
    if (!svg.empty()) out.push_back({"fall.svg", svg});
  }
  if (promises_drift_plot(lesson)) {
    const std::string svg =
        drift_plot_svg(drift_against_n(lesson.walk, {5, 10, 25, 50, 100, 200, 400}));
    if (!svg.empty()) out.push_back({"drift.svg", svg});
  }
  return out;
}

bool has_picture(const std::vector<Picture>& pictures, const std::string& file) {
  return std::any_of(pictures.begin(), pictures.end(),
                     [&](const Picture& p) { return p.file == file; });
}

std::string figure_section(const Timeline& timeline) {
  const Frame& frame = timeline.frames[static_cast<size_t>(diagram_frame(timeline))];
  return "<h2>The figure</h2>\n<figure><img class=\"diagram\" src=\"figure.svg\" alt=\"the " +
         std::string(figure_name(timeline.spec.figure)) +
         " labelled: hinges, L, theta, zeta and alpha\"><figcaption>After the seed's Fig. 1: the " +
         std::string(figure_name(timeline.spec.figure)) + " of this lesson in the " +
         state_name(frame.state) + " state, drawn from the solver's pose (frame " +
         std::to_string(frame.index) +
         "). θ is the thigh's angle from the body's down axis, ζ the knee's bend from the "
         "thigh's line, α the stance leg's angle with the ground; thigh and shin are each L "
         "long.</figcaption></figure>\n";
}

std::string plate_section(const Timeline& timeline) {
  return "<h2>Key frames</h2>\n<figure><img class=\"plate\" src=\"plate.svg\" alt=\"one "
         "numbered side view per state of the walk\"><figcaption>One side view per state the "
         "walk goes through, in order (" +
         std::to_string(timeline.spans.size()) +
         " panels), at one scale: the lift at its top, the step mid-stride, the pull-up under "
         "way. The ground is marked every 0.1 m from the walk's start; t is the time since the "
         "walk began.</figcaption></figure>\n";
}

std::string comparisons_section(const std::vector<Picture>& pictures) {
  std::string out;
  if (has_picture(pictures, "fall.svg")) {
    out +=
        "<figure><img class=\"plot\" src=\"fall.svg\" alt=\"alpha against t, quadratic and "
        "pendulum\"><figcaption>The two falls with this lesson's parameters: eq. (8)'s "
        "quadratic and the inverted pendulum (docs/fall.md) that starts from the same α and "
        "α′.</figcaption></figure>\n";
  }
  if (has_picture(pictures, "drift.svg")) {
    out +=
        "<figure><img class=\"plot\" src=\"drift.svg\" alt=\"seed-mode drift against "
        "N\"><figcaption>Seed mode's drift in each state for N = 5 … 400 frames a state, "
        "solved with this lesson's walk (dt = N₀·dt₀/N); on log–log axes a 1/N law is a line "
        "of slope −1.</figcaption></figure>\n";
  }
  return out.empty() ? "" : "<h2>Comparisons</h2>\n" + out;
}

std::string write_handout_files(const Lesson& lesson, const LessonReport& report,
                                const Timeline& timeline, const fs::path& dir,
                                const std::string& walk_render) {
  // The plot and the page are both written before either replaces an older one: a full
  // disk fails a write, and then neither file is touched (the renames need no space).
  AtomicFile plot((dir / "angles.svg").string());
  plot.write(to_svg(plot_scene(timeline, 1100, 520)));
  const std::vector<Picture> drawn = pictures(lesson, timeline);
  std::vector<std::unique_ptr<AtomicFile>> picture_files;
  for (const Picture& picture : drawn) {
    picture_files.push_back(std::make_unique<AtomicFile>((dir / picture.file).string()));
    picture_files.back()->write(picture.svg);
  }

  std::string note;
  const std::string states = states_section(lesson, timeline, dir, walk_render, note);
  // handout.html filled in; every section brings its own line ends.
  const std::string page = fill_page_template(
      kHandoutHtml,
      {{"title", xml_escape(lesson.title)},
       {"style", std::string(kHandoutCss)},
       {"walk", walk_line(lesson, timeline)},
       {"summary", paragraphs(lesson.summary)},
       {"figure", figure_section(timeline)},
       {"plate", plate_section(timeline)},
       {"comparisons", comparisons_section(drawn)},
       {"note", note.empty() ? "" : "<p class=\"note\">" + xml_escape(note) + "</p>\n"},
       {"states", states},
       {"equations", equations_section(lesson)},
       {"examples", examples_section(report)},
       {"questions", questions_section(lesson)},
       {"lesson_path", xml_escape(lesson.path)}});
  std::string path = (dir / "index.html").string();
  AtomicFile index(path);
  index.write(page);
  plot.commit();
  for (const auto& file : picture_files) file->commit();
  index.commit();
  return path;
}

}  // namespace

std::string write_handout(const Lesson& lesson, const LessonReport& report,
                          const Timeline& timeline, const std::string& dir_name,
                          const std::string& walk_render) {
  const fs::path dir(dir_name);
  std::error_code error;
  const bool existed = fs::exists(dir, error);
  fs::create_directories(dir, error);
  if (error) {
    throw InputError("--handout " + quoted_text(dir_name, kMaxPathShown) + ": " + error.message());
  }
  try {
    return write_handout_files(lesson, report, timeline, dir, walk_render);
  } catch (...) {
    // A handout that could not be written whole (a full disk) leaves no new folder either.
    if (!existed) fs::remove_all(dir, error);
    throw;
  }
}

}  // namespace walk
