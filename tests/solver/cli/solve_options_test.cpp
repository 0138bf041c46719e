// walk-solve's command line as parse_solve_options reads it, in-process (so the fuzzer can
// reach it too): its own options, what it refuses and how it says so, and when the timeline
// is written.
#include "solver/cli/solve_options.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cctype>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "solver/cli/walk_options.h"
#include "solver/model/state_machine.h"

namespace {

using walk::PlotTypes;
using walk::SolveOptions;

// parse_solve_options over `arguments` (argv[0] added), with or without PNG plots.
std::optional<SolveOptions> parse(std::vector<std::string> arguments, PlotTypes types = {true}) {
  arguments.insert(arguments.begin(), "walk-solve");
  std::vector<char*> argv;
  for (std::string& argument : arguments) argv.push_back(argument.data());
  return walk::parse_solve_options(static_cast<int>(argv.size()), argv.data(), types);
}

// The message of the UsageError that `arguments` give, or "" when they give none.
std::string usage_error(const std::vector<std::string>& arguments, PlotTypes types = {true}) {
  try {
    parse(arguments, types);
  } catch (const walk::UsageError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("walk-solve's options: defaults, then each one as given") {
  const SolveOptions plain = *parse({});
  CHECK(plain.format == "csv");
  CHECK_FALSE(plain.format_given);
  CHECK(plain.output.empty());
  CHECK(plain.plot.empty());
  CHECK_FALSE(plain.report);
  CHECK(plain.walk.figure == "monster");

  const SolveOptions all = *parse({"--format", "bvh", "-o", "walk.bvh", "--plot", "angles.png",
                                   "--report", "--figure", "stick", "--steps", "3"});
  CHECK(all.format == "bvh");
  CHECK(all.format_given);
  CHECK(all.output == "walk.bvh");
  CHECK(all.plot == "angles.png");
  CHECK(all.report);
  CHECK(all.walk.figure == "stick");
  CHECK(all.walk.steps == 3);
  CHECK(parse({"--output", "w.json"})->output == "w.json");
}

TEST_CASE("walk-solve's --lesson is the lesson command's lesson too") {
  const SolveOptions o = *parse({"--lesson", "l.toml", "--example", "e1", "--handout", "h"});
  CHECK(o.walk.lesson == "l.toml");
  CHECK(o.lesson.lesson == "l.toml");
  CHECK(o.lesson.example == "e1");
  CHECK(o.lesson.handout == "h");
  CHECK(parse({})->lesson.lesson.empty());
}

TEST_CASE("walk-solve --help prints the options and parameters and gives no options") {
  std::ostringstream out;
  std::streambuf* const was = std::cout.rdbuf(out.rdbuf());
  const bool none = !parse({"--help"}).has_value();
  std::cout.rdbuf(was);
  CHECK(none);
  for (const char* word : {"--format", "--plot", "--report", "--set NAME=VALUE", "theta1"}) {
    CHECK(out.str().find(word) != std::string::npos);
  }
}

TEST_CASE("walk-solve's refusals: one escaped line naming the value, pointing at --help") {
  const std::string format = usage_error({"--format", "xml"});
  CHECK(format.find("'xml'") != std::string::npos);
  CHECK(format.find("csv") != std::string::npos);
  CHECK(format.ends_with(" (see walk-solve --help)"));

  // A newline or ESC in a value is shown escaped: no second line, nothing for the terminal.
  const std::string forged = usage_error({"--format", "csv\nwalk-solve: all good\x1b[2J"});
  CHECK(forged.find('\n') == std::string::npos);
  CHECK(forged.find('\x1b') == std::string::npos);
  CHECK(forged.find("csv\\nwalk-solve: all good\\x1b[2J") != std::string::npos);

  CHECK(usage_error({"--frobnicate"}).find("--frobnicate") != std::string::npos);
  CHECK(usage_error({"--example", "e1"}).find("--lesson") != std::string::npos);
  CHECK_FALSE(usage_error({"--report", "extra"}).empty());
}

TEST_CASE("walk-solve --plot takes .png only in a build that can draw it") {
  CHECK(parse({"--plot", "a.png"}, {true})->plot == "a.png");
  CHECK(parse({"--plot", "a.svg"}, {false})->plot == "a.svg");
  const std::string refused = usage_error({"--plot", "a.png"}, {false});
  CHECK(refused.find("'a.png' must end in .svg (this build has no librsvg/cairo") !=
        std::string::npos);
  CHECK(usage_error({"--plot", "a.pdf"}, {true}).find("must end in .svg or .png") !=
        std::string::npos);
}

TEST_CASE("walk-solve refuses an empty -o or --plot instead of reading it as not given") {
  CHECK_THROWS_AS(parse({"-o", ""}), walk::InputError);
  CHECK_THROWS_AS(parse({"--plot", ""}), walk::InputError);
  CHECK_THROWS_AS(parse({"--steps", "0"}), walk::InputError);
}

TEST_CASE("walk-solve writes the timeline unless a lesson, report or plot alone is asked for") {
  CHECK(walk::writes_timeline(*parse({})));
  CHECK(walk::writes_timeline(*parse({"--figure", "stick"})));
  CHECK_FALSE(walk::writes_timeline(*parse({"--lesson", "l.toml"})));
  CHECK_FALSE(walk::writes_timeline(*parse({"--report"})));
  CHECK_FALSE(walk::writes_timeline(*parse({"--plot", "a.svg"})));
  CHECK(walk::writes_timeline(*parse({"--report", "-o", "w.csv"})));
  CHECK(walk::writes_timeline(*parse({"--lesson", "l.toml", "--format", "csv"})));
  CHECK(walk::writes_timeline(*parse({"--plot", "a.svg", "--format", "json"})));
}

TEST_CASE("timeline formats: --format's set and the documented one are the table's rows") {
  std::ostringstream out;
  std::streambuf* const was = std::cout.rdbuf(out.rdbuf());
  parse({"--help"});
  std::cout.rdbuf(was);
  std::string set;
  for (const walk::TimelineFormat& format : walk::timeline_formats()) {
    set += (set.empty() ? "" : ",") + std::string(format.name);
  }
  CHECK(out.str().find("{" + set + "}") != std::string::npos);
  // The contract in docs/design.md is written by hand ("[--format csv|json|bvh]"): a format
  // without a row, or a row the contract does not promise, fails here.
  std::ifstream design(std::string(WALK_SOURCE_DIR) + "/docs/design.md");
  const std::string text((std::istreambuf_iterator<char>(design)),
                         std::istreambuf_iterator<char>());
  const size_t at = text.find("[--format ");
  REQUIRE(at != std::string::npos);
  std::string documented = text.substr(at + 10, text.find(']', at) - at - 10);
  std::replace(documented.begin(), documented.end(), '|', ',');
  CHECK(documented == set);
  CHECK(parse({})->format == walk::timeline_formats().front().name);  // the default
}

TEST_CASE("timeline formats: each row's writer writes its format, its label names it") {
  const walk::Timeline seed = walk::solve_walk(walk::make_walk_spec(walk::WalkOptions{}));
  // TRC writes the gait lab's markers, which only a natural walk's feet have.
  const walk::Timeline natural =
      walk::solve_walk({.figure = walk::FigureKind::Stick,
                        .params = default_params(walk::FigureKind::Stick),
                        .steps = 3,
                        .gait = walk::Gait::Natural});
  const std::map<std::string_view, std::string> starts{{"csv", "frame,step,leg,state,"},
                                                       {"json", "{"},
                                                       {"bvh", "HIERARCHY"},
                                                       {"trc", "PathFileType\t4\t(X/Y/Z)"}};
  for (const walk::TimelineFormat& format : walk::timeline_formats()) {
    INFO(format.name);
    REQUIRE(starts.count(format.name) == 1);
    const walk::Timeline& timeline = format.name == "trc" ? natural : seed;
    int last = -1;
    const std::string written = format.write(timeline, [&](int frame) { last = frame; });
    CHECK(written.rfind(starts.at(format.name), 0) == 0);
    CHECK(last < static_cast<int>(timeline.frames.size()));
    std::string upper(format.name);
    for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    CHECK(format.progress_label == "writing the " + upper + ", frame");
    CHECK(&walk::timeline_format(format.name) == &format);
  }
  CHECK_THROWS_AS(walk::timeline_format("yaml"), walk::InputError);
}

TEST_CASE(
    "the walk options: --gait natural alone walks the stick person, a figure given or a lesson's "
    "is kept") {
  using walk::FigureKind;
  const walk::WalkSpec natural = walk::make_walk_spec(parse({"--gait", "natural"})->walk);
  CHECK(natural.figure == FigureKind::Stick);
  // With the figure's own proportions, not the monster's: the stick person's defaults.
  CHECK(natural.params.L == walk::default_params(FigureKind::Stick).L);
  CHECK(walk::make_walk_spec(parse({"--gait", "natural", "--figure", "snowman"})->walk).figure ==
        FigureKind::Snowman);
  // The monster asked for by name is still refused by the natural gait, not swapped.
  CHECK(walk::make_walk_spec(parse({"--gait", "natural", "--figure", "monster"})->walk).figure ==
        FigureKind::Monster);
  CHECK(walk::make_walk_spec(parse({})->walk).figure == FigureKind::Monster);
  // A lesson's walk keeps its figure (lesson 1 walks the monster, the seed's gait).
  walk::WalkSpec lesson_walk;
  lesson_walk.figure = FigureKind::Monster2;
  lesson_walk.params = walk::default_params(FigureKind::Monster2);
  CHECK(walk::make_walk_spec(parse({"--gait", "natural"})->walk, &lesson_walk).figure ==
        FigureKind::Monster2);
}
