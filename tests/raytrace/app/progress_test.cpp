// Progress: a bar redrawn in place on a terminal; into a log, one plain line at each 10 %
// mark (or every 5 s), which is what the class view's `r` .log shows; nothing when quiet.
#include <unistd.h>
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "solver/io/progress.h"
#include "tests/support/shell_run.h"

using walk::ProgressBar;
using walk::ProgressStyle;

namespace {

// What a progress of `style` writes over `images` images, each reported at 0, ¼, ½, ¾, 1.
std::string written(ProgressStyle style, int images) {
  std::FILE* out = std::tmpfile();
  REQUIRE(out != nullptr);
  {
    ProgressBar bar("walk-render", images, style, out);
    for (int i = 0; i < images; ++i) {
      for (const double f : {0.0, 0.25, 0.5, 0.75, 1.0}) {
        bar.update(i, f, "frame " + std::to_string(100 + i));
      }
    }
  }
  std::rewind(out);
  std::string text;
  for (int c = std::fgetc(out); c != EOF; c = std::fgetc(out)) text += static_cast<char>(c);
  std::fclose(out);
  return text;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

}  // namespace

TEST_CASE("progress into a log: a plain line at every 10 % mark, the last at 100 %") {
  // 10 images: a mark at the end of each (fast: no line is 5 s late).
  const std::vector<std::string> lines = lines_of(written(ProgressStyle::Lines, 10));
  REQUIRE(lines.size() == 10);
  const std::regex pattern(
      R"(walk-render: frame (\d+) \((\d+)/10\), (\d+) %, \d+:\d\d elapsed, ETA (\d+:\d\d|--:--))");
  for (size_t k = 0; k < lines.size(); ++k) {
    INFO(lines[k]);
    std::smatch m;
    REQUIRE(std::regex_match(lines[k], m, pattern));
    CHECK(std::stoi(m[1].str()) == 100 + int(k));  // the label of the image it is in
    CHECK(std::stoi(m[2].str()) == int(k) + 1);
    CHECK(std::stoi(m[3].str()) == 10 * (int(k) + 1));
    CHECK(lines[k].find('\r') == std::string::npos);
  }
  // 3 images: marks at 10, 20 … 100 % fall inside images, each line once.
  const std::vector<std::string> three = lines_of(written(ProgressStyle::Lines, 3));
  CHECK(three.size() == 10);
  CHECK(three.back().find("(3/3), 100 %") != std::string::npos);
}

TEST_CASE("progress on a terminal is one bar redrawn in place, quiet writes nothing") {
  const std::string bar = written(ProgressStyle::Bar, 2);
  CHECK(bar.rfind("\r[", 0) == 0);
  CHECK(lines_of(bar).size() == 1);  // redrawn with \r, one newline at the end
  CHECK(bar.back() == '\n');
  CHECK(bar.find("100%") != std::string::npos);
  CHECK(written(ProgressStyle::Silent, 2).empty());
  CHECK(walk::minutes_seconds(0.4) == "0:00");
  CHECK(walk::minutes_seconds(75.6) == "1:16");
}

TEST_CASE("walk-render's stderr into a file has progress lines, and none with -q") {
  const std::string render = std::string(WALK_BINARY_DIR) + "/walk-render";
  const std::filesystem::path folder = walk::testing::scratch_folder("walk-render-progress", "log");
  const std::string image = (folder / "a.png").string();
  const std::string base = render + " still --figure stick --size 32x18 --spp 1 -o " + image;
  const walk::testing::ShellRun shown = walk::testing::run_command(base);
  REQUIRE(shown.status == 0);
  const std::vector<std::string> lines = lines_of(shown.err);
  REQUIRE(!lines.empty());
  CHECK(lines.back().rfind("walk-render: frame ", 0) == 0);
  CHECK(lines.back().find("(1/1), 100 %") != std::string::npos);
  const walk::testing::ShellRun quiet = walk::testing::run_command(base + " -q");
  REQUIRE(quiet.status == 0);
  CHECK(quiet.err.empty());
  std::filesystem::remove_all(folder.parent_path());
}
