// Hostile lesson files (issue 16): integers out of range are refused before they become
// ints, loops and allocations a file controls are capped, text toml++ 3.3 cannot handle
// never reaches it, and user text in messages is escaped. One line each, naming the file.
#include <sys/stat.h>
#include <unistd.h>

#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include "solver/base/input_error.h"
#include "solver/course/lesson.h"
#include "solver/course/lesson_check.h"
#include "solver/course/lesson_text.h"
#include "solver/course/probe.h"
#include "solver/model/state_machine.h"

namespace {

namespace fs = std::filesystem;

fs::path temp_folder() {
  const fs::path dir =
      fs::temp_directory_path() / ("walk-hostile-lessons-test-" + std::to_string(getpid()));
  fs::create_directories(dir);
  return dir;
}

std::string write_temp(const std::string& name, const std::string& text) {
  const fs::path path = temp_folder() / name;
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

bool has_control_byte(const std::string& text) {
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte == 0x7F) return true;
  }
  return false;
}

// The message load_lesson throws for `path`: one line with no control characters.
std::string load_error_at(const std::string& path) {
  try {
    walk::load_lesson(path);
  } catch (const walk::InputError& e) {
    const std::string message = e.what();
    CHECK_FALSE(has_control_byte(message));
    CHECK(message.size() < 600);
    return message;
  }
  FAIL("no error for " << path);
  return "";
}

std::string load_error(const std::string& name, const std::string& text) {
  return load_error_at(write_temp(name, text));
}

const std::string kHead = "title = \"t\"\n[walk]\nfigure = \"monster\"\n";

// A lesson with one example whose probe is `probe`.
std::string with_probe(const std::string& probe) {
  return kHead + "[[examples]]\nid = \"p\"\ntitle = \"p\"\nprobe = \"" + probe +
         "\"\nexpected = 0\ntolerance = 1\nderivation = \"d\"\n";
}

// The error check_lesson reports for the single example of `text`, and how long it took.
std::string example_error(const std::string& name, const std::string& text, double& seconds) {
  const walk::Lesson lesson = walk::load_lesson(write_temp(name, text));
  const auto start = std::chrono::steady_clock::now();
  const walk::LessonReport report = walk::check_lesson(lesson);
  seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  REQUIRE(report.results.size() == 1);
  CHECK_FALSE(report.results[0].passed);
  CHECK_FALSE(has_control_byte(report.results[0].error));
  return report.results[0].error;
}

}  // namespace

TEST_CASE("a lesson's steps beyond int are refused, not wrapped to 1", "[hostile]") {
  const std::string m = load_error("steps-wrap.toml", kHead + "steps = 4294967297\n");
  CHECK(m.find(":4: walk.steps = 4294967297 is out of range; allowed [1, 1000]") !=
        std::string::npos);
  CHECK(load_error("steps-neg.toml", kHead + "steps = -9223372036854775807\n")
            .find("is out of range") != std::string::npos);
}

TEST_CASE("probe numbers beyond int are refused before they are converted", "[hostile]") {
  // An index is checked when the lesson loads.
  CHECK(load_error("index.toml", with_probe("pullup[1e10].end.hip.y"))
            .find("an index [i] = 1e+10 is out of range") != std::string::npos);
  CHECK(load_error("index-frac.toml", with_probe("jacobian.lift(theta=30,zeta=10)[0.5][0]"))
            .find("an index [i] = 0.5 is out of range") != std::string::npos);
  CHECK(
      load_error("with-steps.toml", with_probe("with(steps=4294967297).walk.frames"))
          .find("with(steps) = 4294967297 is out of range; allowed a whole number in [1, 1000]") !=
      std::string::npos);
  // A frame or a fall's frame count once the walk is known.
  double seconds = 0;
  CHECK(example_error("frame.toml", with_probe("lift.frame(2147483648).zeta_r_deg"), seconds)
            .find("frame(i) = 2147483648 is out of range") != std::string::npos);
  CHECK(example_error("pendulum.toml", with_probe("fall.pendulum(i=1e12).alpha_deg"), seconds)
            .find("is out of range; allowed a whole number in [0, 250000]") != std::string::npos);
  CHECK(seconds < 1.0);
}

TEST_CASE("a lesson or probe whose walk has too many frames is refused quickly", "[hostile]") {
  auto start = std::chrono::steady_clock::now();
  const std::string m = load_error("dtheta4.toml", kHead + "[walk.params]\ndtheta4 = 1e-7\n");
  CHECK(m.find("more than the 250000 a walk may have") != std::string::npos);
  CHECK(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() < 2.0);

  double seconds = 0;
  CHECK(example_error("with-dtheta4.toml", with_probe("with(dtheta4=1e-7).walk.frames"), seconds)
            .find("more than the 250000 a walk may have") != std::string::npos);
  CHECK(seconds < 2.0);
  CHECK(load_error("with-n.toml", with_probe("with(N=1e9).walk.frames"))
            .find("N = 1000000000 is out of range; allowed [1, 10000] frames") !=
        std::string::npos);
}

TEST_CASE("a number followed by a non-ASCII character never reaches toml++", "[hostile]") {
  // toml++ 3.3.0 reaches TOML_UNREACHABLE (is_value_terminator) on this input.
  const std::string m = load_error("degree.toml", kHead + "[walk.params]\ntheta1 = 40°\n");
  CHECK(m.find("degree.toml:5:12: '°' outside a string or a comment") != std::string::npos);
  CHECK(load_error("bare.toml", kHead + "θ1 = 40\n").find(":4:1: 'θ'") != std::string::npos);
  CHECK(load_error("latin1.toml", kHead + "# 40\xb0\n")
            .find(":4:5: the file is not UTF-8 text (byte \\xb0)") != std::string::npos);
  // Non-ASCII text in strings and comments, and strings that hide quote marks, still load.
  const std::string fine = "\xEF\xBB\xBF" + kHead +
                           "# θ₁ in degrees: 40°\n[walk.params]\ntheta1 = 40 # 40°\n"
                           "[states.lift]\nnarrative = \"\"\"He said \"θ₁\"\"\"\"\n"
                           "equation = 'ζ = θ₁'\n"
                           "[states.rest]\nnarrative = \"a \\\" quote, then °\"\n"
                           "equation = '''x''y'''' # °'\n";
  const walk::Lesson lesson = walk::load_lesson(write_temp("fine.toml", fine));
  REQUIRE(lesson.states.size() == 2);
  CHECK(lesson.states[1].narrative == "He said \"θ₁\"");
  CHECK(lesson.states[0].narrative == "a \" quote, then °");
}

TEST_CASE("the scanner finds a non-ASCII character after a string on the same line", "[hostile]") {
  CHECK_THROWS_WITH(walk::check_lesson_text("f.toml", "a = \"x\" # ok\nb = \"\\\\\"°\n"),
                    Catch::Contains("f.toml:2:9: '°'"));
  CHECK_THROWS_WITH(walk::check_lesson_text("f.toml", "a = '''x'''°"),
                    Catch::Contains("f.toml:1:12: '°'"));
  CHECK_NOTHROW(walk::check_lesson_text("f.toml", "a = \"°\\\"°\" # °\nb = 1\n"));
  // toml++ issue #190: a non-ASCII character first after a line-ending backslash.
  CHECK_THROWS_WITH(walk::check_lesson_text("f.toml", "s = \"\"\"\\\n\xc2\xa7\"\"\"\n"),
                    Catch::Contains("f.toml:2:1: '§' right after a line-ending backslash"));
  CHECK_NOTHROW(walk::check_lesson_text("f.toml", "s = \"\"\"\\\n  x §\"\"\"\n"));
}

TEST_CASE("a lesson key with an escape sequence is shown escaped", "[hostile]") {
  const std::string m = load_error("esc-key.toml", "\"\\u001b[2Jtitle\" = 1\n" + kHead);
  CHECK(m.find("unknown key '\\x1b[2Jtitle'") != std::string::npos);
  const std::string id =
      load_error("esc-id.toml", kHead + "[[examples]]\nid = \"a\\nb\"\ntitle = \"t\"\n");
  CHECK(id.find("'a\\nb'") != std::string::npos);
  const std::string huge =
      load_error("huge-key.toml", "\"" + std::string(1 << 19, 'k') + "\" = 1\n" + kHead);
  CHECK(huge.find("…") != std::string::npos);
}

TEST_CASE("a folder, a FIFO, an empty name or a huge file as a lesson is refused in one line",
          "[hostile]") {
  const fs::path folder = temp_folder() / "a-folder.toml";
  fs::create_directories(folder);
  CHECK(load_error_at(folder.string()).find("is a folder, not a lesson file") != std::string::npos);

  const fs::path fifo = temp_folder() / "a-fifo.toml";
  fs::remove(fifo);
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  const auto start = std::chrono::steady_clock::now();  // no writer: a plain open would block
  CHECK(load_error_at(fifo.string()).find("is a named pipe, not a lesson file") !=
        std::string::npos);
  CHECK(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() < 2.0);
  fs::remove(fifo);

  CHECK(load_error_at("").find("--lesson needs a file name") != std::string::npos);
  CHECK(load_error_at("/dev/null").find("is a device, not a lesson file") != std::string::npos);
  CHECK(load_error("huge.toml", kHead + "# " + std::string(walk::kMaxLessonBytes, 'x') + "\n")
            .find("more than the 1048576 a lesson may have") != std::string::npos);
}
