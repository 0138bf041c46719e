// The checks the three programs' options share, as CLI11 validators: --help prints what
// each allows (after the option's type, e.g. "INT:[1, 1048576]"), and a bad value stops
// the parse with one line naming the option, the value and what is allowed.
//
// Two kinds of message, one rule: a check whose message names the option itself (ranges,
// --size, --at) throws walk::InputError from inside CLI11 — CLI11 would prefix the option
// name a second time ("--spp: --spp = 0 ...") — and the programs print it as every other
// InputError; a check whose message does not (an unknown name) returns it, and CLI11
// prefixes the option ("--figure: unknown figure 'stik'; did you mean 'stick'? ...").
#pragma once

#include <string>
#include <vector>

namespace CLI {
class Option;
}

namespace walk {

// OPTION = VALUE must be a number in [lo, hi] (`unit` follows the range in messages;
// --help shows the range after the type, the option's description says the unit). A value that is
// no number at all is left to CLI11's own conversion error.
CLI::Option* check_range(CLI::Option* option, double lo, double hi, const std::string& unit = "");
// The same, but 0 is allowed too, meaning "off".
CLI::Option* check_range_or_zero(CLI::Option* option, double lo, double hi,
                                 const std::string& unit = "");

// The value must not be empty: `--lesson ''` or `-o ''` would otherwise quietly mean "not
// given" (the options keep "" for that).
CLI::Option* check_not_empty(CLI::Option* option);

// The value must be one of `allowed`; the message (unknown_name_message) suggests the
// nearest. `what` names the kind of thing ("figure").
CLI::Option* check_name(CLI::Option* option, const std::vector<std::string>& allowed,
                        const std::string& what);

// An image size: WIDTHxHEIGHT with each side in [min_side, max_side].
struct ImageSize {
  int width = 0, height = 0;
};
struct SideLimits {
  int min_side, max_side;
};
// Throws InputError naming `option`, the text and the allowed sides.
ImageSize parse_image_size(const std::string& option, const std::string& text, SideLimits limits);

}  // namespace walk
