// The options a program's --help documents with a range or a set of words, and the walk's
// parameters walk-solve's --help tables, read from the help text, and random values across
// the whole of what it allows: for the random tests that drive the programs away from their
// defaults (a newly documented option is drawn as soon as it is in the help).
#pragma once

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/shell_run.h"

namespace walk::testing {

// One option as the help documents it: a range [lo, hi] (each end open or closed, an
// integer or not, "0 or [lo, hi]" for an off value), or a set of words.
struct Documented {
  std::string name;
  bool integer = false, open_low = false, open_high = false, zero_or = false;
  double low = 0, high = 0;
  std::vector<std::string> words;
};

inline std::string help_of(const std::string& program) {
  const std::filesystem::path dir = scratch_folder("walk-help", "help");
  return run_in(dir, program + " --help").out;
}

inline std::vector<std::string> split(const std::string& text, char by) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, by);) parts.push_back(part);
  return parts;
}

// "  --spp INT:[1, 1048576]=64", "  --time FLOAT:0 or [0.01, 604800]=0",
// "  --sky TEXT:{uniform,gradient,daylight}=daylight".
inline std::vector<Documented> options_of(const std::string& help) {
  const std::regex range(
      R"(^\s+(?:-\w,)?(--[\w-]+) (INT|UINT|FLOAT):(0 or )?([\[(])([-\d.e+]+), ([-\d.e+]+)([\])]))");
  const std::regex words(R"(^\s+(?:-\w,)?(--[\w-]+) (?:TEXT|INT):\{([\w,]+)\})");
  std::vector<Documented> out;
  for (const std::string& line : split(help, '\n')) {
    std::smatch m;
    Documented d;
    if (std::regex_search(line, m, range)) {
      d.name = m[1];
      d.integer = m[2] != "FLOAT";
      d.zero_or = m[3].matched;
      d.open_low = m[4] == "(";
      d.low = std::stod(m[5]);
      d.high = std::stod(m[6]);
      d.open_high = m[7] == ")";
    } else if (std::regex_search(line, m, words)) {
      d.name = m[1];
      d.words = split(m[2], ',');
    } else {
      continue;
    }
    out.push_back(d);
  }
  return out;
}

// walk-solve's table of parameters: "  L              [0.05, 5] m: ...".
inline std::vector<Documented> params_of(const std::string& help) {
  const std::regex row(R"(^  (\w+)\s+([\[(])([-\d.e+]+), ([-\d.e+]+)([\])]))");
  std::vector<Documented> out;
  const size_t table = help.find("Parameters for --set");
  REQUIRE(table != std::string::npos);
  for (const std::string& line : split(help.substr(table), '\n')) {
    std::smatch m;
    if (!std::regex_search(line, m, row)) continue;
    Documented d;
    d.name = m[1];
    d.open_low = m[2] == "(";
    d.low = std::stod(m[3]);
    d.high = std::stod(m[4]);
    d.open_high = m[5] == ")";
    d.integer = line.find("whole number") != std::string::npos;
    out.push_back(d);
  }
  return out;
}

// A value anywhere in the documented range, its ends (just inside an open one) a third of
// the time each: the ends are where models break.
inline std::string draw(const Documented& d, std::mt19937& rng) {
  if (!d.words.empty()) {
    return d.words[std::uniform_int_distribution<size_t>(0, d.words.size() - 1)(rng)];
  }
  if (d.zero_or && rng() % 4 == 0) return "0";
  const double span = d.high - d.low;
  double v = std::uniform_real_distribution<double>(d.low, d.high)(rng);
  switch (rng() % 3) {
    case 0:
      v = d.open_low ? d.low + 1e-6 * span : d.low;
      break;
    case 1:
      v = d.open_high ? d.high - 1e-6 * span : d.high;
      break;
    default:
      break;
  }
  if (d.integer) {
    const double whole = std::round(v);
    v = whole < d.low || (d.open_low && whole == d.low) ? std::ceil(v + 0.5) : whole;
    return std::to_string(static_cast<long long>(v));
  }
  std::ostringstream text;
  text.precision(17);
  text << v;
  return text.str();
}

// The options the help must document for the draws to mean anything (a help text whose
// layout the reading no longer understands would draw nothing and pass).
inline void check_documented(const std::vector<Documented>& options,
                             std::initializer_list<const char*> names) {
  for (const char* name : names) {
    INFO(name);
    CHECK(std::count_if(options.begin(), options.end(),
                        [&](const Documented& d) { return d.name == name; }) == 1);
  }
}

}  // namespace walk::testing
