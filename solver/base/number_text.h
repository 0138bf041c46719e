// Numbers as the text files write them, in one place, so that the CSV, the JSON, the BVH
// and the lesson reports agree on a value's text.
#pragma once

#include <string>

namespace walk {

// 12 significant digits, printf's %g form ("0.321393804843", "72", "1e-08"), −0 as "0":
// the precision of every number the timeline's files and the lesson reports show.
std::string full_number(double value);

// `value` rounded to `digits` significant digits exactly as printf's %.<digits>g rounds
// it (−0 stays −0). A shortest-round-trip writer such as nlohmann-json then prints the
// same digits %g does, as long as |value| < 10^digits (beyond that %g switches to an
// exponent, nlohmann only beyond 1e15).
double rounded_to_digits(double value, int digits);

// `value` rounded to `decimals` decimal places exactly as printf's %.<decimals>f rounds it.
double rounded_to_decimals(double value, int decimals);

// The value full_number(value) writes: 12 significant digits, −0 as +0.
double rounded_to_full_number(double value);

}  // namespace walk
