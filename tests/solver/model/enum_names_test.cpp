// The enum <-> name tables: every table names every value once and parses each name back;
// an unknown name is one InputError that suggests the nearest name and lists the allowed.
#include <catch2/catch.hpp>

#include <set>
#include <string>

#include "solver/base/enum_names.h"
#include "solver/model/shapes.h"
#include "solver/model/timeline.h"

using namespace walk;

namespace {

// Each value's name parses back to it, names are distinct and non-empty, and the table
// has one entry for each of the enum's `count` values (0 ... count-1).
template <typename Table>
void check_round_trip(const Table& table, size_t count) {
  REQUIRE(table.size() == count);
  std::set<std::string> seen;
  for (size_t i = 0; i < count; ++i) {
    const auto value = static_cast<TableEnum<Table>>(i);
    const std::string name = name_of(table, value);
    INFO(name);
    CHECK_FALSE(name.empty());
    CHECK(name != "?");
    CHECK(seen.insert(name).second);
    CHECK(parse_enum(table, name, "thing") == value);
    CHECK(names(table).at(i) == table[i].name);
  }
}

std::string error_of(const auto& table, std::string_view text, std::string_view what) {
  try {
    parse_enum(table, text, what);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("every model table names each value once and parses it back") {
  check_round_trip(kFigureNames, 4);
  check_round_trip(kStateNames, kStateCount);
  check_round_trip(kGaitNames, 2);
  check_round_trip(kContactNames, 4);
  check_round_trip(kIkModeNames, 2);
  check_round_trip(kFallModelNames, 2);
  check_round_trip(kMaterialNames, static_cast<size_t>(Material::Count));
  check_round_trip(kJointNames, static_cast<size_t>(kJointCount));
}

TEST_CASE("the named functions are the tables") {
  for (const auto& [value, name] : kFigureNames) {
    CHECK(figure_name(value) == name);
    CHECK(parse_figure(name) == value);
    CHECK(std::string(traits(value).name) == name);
  }
  for (const auto& [value, name] : kStateNames) CHECK(parse_state(state_name(value)) == value);
  for (const auto& [value, name] : kIkModeNames) CHECK(parse_ik_mode(ik_mode_name(value)) == value);
  for (const auto& [value, name] : kGaitNames) CHECK(parse_gait(gait_name(value)) == value);
  for (const auto& [value, name] : kContactNames) CHECK(contact_name(value) == std::string(name));
  for (const auto& [value, name] : kFallModelNames) {
    CHECK(parse_fall_model(fall_model_name(value)) == value);
  }
  CHECK(figure_names() == names(kFigureNames));
  CHECK(material_name(Material::LegLeft) == "leg_left");
  CHECK(joint_name(Joint::KneeR) == "knee_r");
}

TEST_CASE("a table out of the enum's order still finds each name") {
  constexpr EnumTable<IkMode, 2> reversed{{{IkMode::Seed, "seed"}, {IkMode::Exact, "exact"}}};
  STATIC_REQUIRE(std::string_view(name_of(reversed, IkMode::Exact)) == "exact");
  STATIC_REQUIRE(std::string_view(name_of(reversed, IkMode::Seed)) == "seed");
}

TEST_CASE("an unknown name suggests the nearest and lists the allowed") {
  CHECK(error_of(kFigureNames, "stik", "figure") ==
        "unknown figure 'stik'; did you mean 'stick'? (allowed: monster, monster2, snowman, "
        "stick)");
  CHECK_THROWS_WITH(parse_figure("snowmen"), Catch::Contains("did you mean 'snowman'?"));
  CHECK_THROWS_WITH(parse_state("lfit"),
                    Catch::Contains("unknown state 'lfit'; did you mean 'lift'?"));
  CHECK_THROWS_WITH(parse_ik_mode("sed"), Catch::Contains("unknown IK mode 'sed'"));
  // Far from every name: no suggestion, only the list.
  CHECK(error_of(kFallModelNames, "linear", "fall model") ==
        "unknown fall model 'linear' (allowed: quadratic, pendulum)");
}

TEST_CASE("names match exactly: case matters, the empty name is unknown") {
  // A name in the wrong case is refused, and the suggestion says the right spelling.
  CHECK(error_of(kFigureNames, "Stick", "figure").find("did you mean 'stick'?") !=
        std::string::npos);
  CHECK(error_of(kStateNames, "REST", "state").find("did you mean 'rest'?") != std::string::npos);
  CHECK(error_of(kFigureNames, "", "figure") ==
        "unknown figure '' (allowed: monster, monster2, snowman, stick)");
  // One line, always.
  CHECK(error_of(kJointNames, "kne_r", "joint").find('\n') == std::string::npos);
}
