#include "solver/cli/option_checks.h"

#include <CLI/CLI.hpp>
#include <charconv>
#include <optional>

#include "solver/base/enum_names.h"
#include "solver/base/input_error.h"

namespace walk {

namespace {

std::optional<int> whole_int(std::string_view text) {
  int value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

std::string range_text(double lo, double hi) {
  return "[" + format_number(lo) + ", " + format_number(hi) + "]";
}

CLI::Option* add_range(CLI::Option* option, double lo, double hi, const std::string& unit,
                       bool zero_allowed) {
  const std::string name = option->get_name();
  const std::string allowed = (zero_allowed ? "0 or " : "") + range_text(lo, hi);
  option->check(CLI::Validator(
      [=](std::string& text) {
        const std::optional<double> value = parse_whole_number(text);
        if (!value) return std::string();  // CLI11's conversion says it is no number
        if ((zero_allowed && *value == 0.0) || (*value >= lo && *value <= hi)) {
          return std::string();
        }
        throw InputError(name + " = " + escaped_text(text) + " is out of range; allowed " +
                         allowed + (unit.empty() ? "" : " " + unit));
      },
      allowed));  // --help: the range; the option's description says the unit
  return option;
}

}  // namespace

CLI::Option* check_range(CLI::Option* option, double lo, double hi, const std::string& unit) {
  return add_range(option, lo, hi, unit, false);
}

CLI::Option* check_range_or_zero(CLI::Option* option, double lo, double hi,
                                 const std::string& unit) {
  return add_range(option, lo, hi, unit, true);
}

CLI::Option* check_not_empty(CLI::Option* option) {
  const std::string name = option->get_name();
  option->check(CLI::Validator(
      [name](std::string& text) {
        if (text.empty()) throw InputError(name + " needs a value (it was given as '')");
        return std::string();
      },
      ""));
  return option;
}

CLI::Option* check_name(CLI::Option* option, const std::vector<std::string>& allowed,
                        const std::string& what) {
  std::string set;
  for (const std::string& name : allowed) set += (set.empty() ? "" : ",") + name;
  option->check(CLI::Validator(
      [=](std::string& text) {
        for (const std::string& name : allowed) {
          if (text == name) return std::string();
        }
        return unknown_name_message(what, text, allowed);
      },
      "{" + set + "}"));
  return option;
}

ImageSize parse_image_size(const std::string& option, const std::string& text, SideLimits limits) {
  const std::string allowed = "; allowed WxH with each side in [" +
                              std::to_string(limits.min_side) + ", " +
                              std::to_string(limits.max_side) + "], e.g. 1280x720";
  const size_t x = text.find('x');
  const std::optional<int> width =
      x == std::string::npos ? std::nullopt : whole_int(std::string_view(text).substr(0, x));
  const std::optional<int> height =
      x == std::string::npos ? std::nullopt : whole_int(std::string_view(text).substr(x + 1));
  if (!width || !height)
    throw InputError(option + " " + quoted_text(text) + " is not WxH" + allowed);
  auto fits = [&](int side) { return side >= limits.min_side && side <= limits.max_side; };
  if (!fits(*width) || !fits(*height)) {
    throw InputError(option + " " + quoted_text(text) + " is out of range" + allowed);
  }
  return {*width, *height};
}

}  // namespace walk
