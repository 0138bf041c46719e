// The names of enum values, as files, messages and command lines spell them: one constexpr
// table of {value, name} pairs per enum, and three functions over any such table, so every
// "unknown figure 'stik'; did you mean 'stick'? (allowed: ...)" reads the same.
//
// The functions take any array whose entries have `value` and `name` members, so a layer
// that cannot include this header (the path-tracing engine's SkyKind, raytrace/sky.h) keeps
// a table of the same shape and its users still parse it here.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "solver/base/input_error.h"

namespace walk {

template <typename Enum>
struct EnumName {
  Enum value;
  const char* name;  // a string literal, so callers may keep the pointer
};

template <typename Enum, size_t N>
using EnumTable = std::array<EnumName<Enum>, N>;

// The enum a table names.
template <typename Table>
using TableEnum = decltype(std::declval<typename Table::value_type>().value);

// The name of `value`; "?" for a value the table lacks (the tests check each table is
// complete).
template <typename Table>
constexpr const char* name_of(const Table& table, TableEnum<Table> value) {
  // Tables are written in the enum's order, so the entry is usually at the value's index.
  if (const auto i = static_cast<size_t>(value); i < table.size() && table[i].value == value) {
    return table[i].name;
  }
  for (const auto& entry : table) {
    if (entry.value == value) return entry.name;
  }
  return "?";
}

// Every name, in the table's order (for "allowed: ..." and CLI11's --help).
template <typename Table>
std::vector<std::string> names(const Table& table) {
  std::vector<std::string> all;
  for (const auto& entry : table) all.emplace_back(entry.name);
  return all;
}

// "unknown WHAT 'TEXT'; did you mean 'NEAR'? (allowed: A, B, C)", the suggestion only when
// one is close (nearest_name); names are matched exactly, case included.
std::string unknown_name_message(std::string_view what, std::string_view text,
                                 const std::vector<std::string>& allowed);

// The value named `text`; throws InputError with unknown_name_message otherwise. `what`
// names the kind of thing ("figure", "IK mode").
template <typename Table>
TableEnum<Table> parse_enum(const Table& table, std::string_view text, std::string_view what) {
  for (const auto& entry : table) {
    if (text == entry.name) return entry.value;
  }
  throw InputError(unknown_name_message(what, text, names(table)));
}

}  // namespace walk
