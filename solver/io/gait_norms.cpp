#include "solver/io/gait_norms.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

#include "solver/base/input_error.h"

namespace walk {

namespace {

// A plain CSV file (no quotes: the norm files have none), read a line at a time so that
// every refusal names its line.
class CsvLines {
 public:
  CsvLines(std::string_view text, const std::string& name) : text_(text), name_(name) {}

  // The next line's fields; false at the end (a last empty line is no row).
  bool next(std::vector<std::string>& fields) {
    if (position_ >= text_.size()) return false;
    const size_t end = std::min(text_.find('\n', position_), text_.size());
    std::string_view line = text_.substr(position_, end - position_);
    if (line.ends_with('\r')) line.remove_suffix(1);
    position_ = end + 1;
    ++line_;
    fields.clear();
    for (size_t start = 0;;) {
      const size_t comma = std::min(line.find(',', start), line.size());
      fields.emplace_back(line.substr(start, comma - start));
      if (comma == line.size()) break;
      start = comma + 1;
    }
    return true;
  }

  // "data/norms/schwartz2008.csv:12: PROBLEM", to throw.
  InputError error(const std::string& problem) const {
    return InputError(escaped_text(name_, kMaxPathShown) + ":" + std::to_string(line_) + ": " +
                      problem);
  }

  // Checks the header line against the columns expected.
  void expect_header(const std::vector<std::string>& columns) {
    std::vector<std::string> header;
    if (!next(header)) throw error("empty file; its first line names the columns");
    for (size_t k = 0; k < columns.size(); ++k) {
      if (k >= header.size()) throw error("column " + columns[k] + " is missing");
      if (header[k] != columns[k]) {
        throw error("column " + std::to_string(k + 1) + " is " + quoted_text(header[k]) +
                    ", expected " + columns[k]);
      }
    }
    if (header.size() > columns.size()) {
      throw error("more columns than the " + std::to_string(columns.size()) + " expected");
    }
  }

  // Field `k` of a row as a finite number.
  double number(const std::vector<std::string>& fields, size_t k,
                const std::vector<std::string>& columns) const {
    const std::optional<double> value = parse_whole_number(fields[k]);
    if (!value || !std::isfinite(*value)) {
      throw error(columns[k] + ": " + quoted_text(fields[k]) + " is not a number");
    }
    return *value;
  }

  // A row with as many fields as the header.
  void expect_width(const std::vector<std::string>& fields, size_t width) const {
    if (fields.size() != width) {
      throw error(std::to_string(fields.size()) + " fields, expected " + std::to_string(width));
    }
  }

 private:
  std::string_view text_;
  std::string name_;
  size_t position_ = 0;
  int line_ = 0;
};

std::vector<std::string> curve_columns() {
  std::vector<std::string> columns = {"speed", "percent"};
  for (const GaitVariableInfo& v : kGaitVariables) {
    columns.push_back(std::string(v.name) + "_mean");
    columns.push_back(std::string(v.name) + "_sd");
  }
  return columns;
}

void read_events(std::string_view text, const std::string& name, GaitNorms& norms) {
  const std::vector<std::string> columns = {"speed", "dimensionless_speed", "opposite_foot_off",
                                            "opposite_foot_contact", "foot_off"};
  CsvLines lines(text, name);
  lines.expect_header(columns);
  std::vector<std::string> f;
  while (lines.next(f)) {
    lines.expect_width(f, columns.size());
    NormGroup group;
    group.name = f[0];
    for (const NormGroup& g : norms.groups) {
      if (g.name == group.name) throw lines.error("group " + quoted_text(f[0]) + " twice");
    }
    group.speed = lines.number(f, 1, columns);
    if (group.speed <= 0) throw lines.error("dimensionless_speed must be > 0");
    double* events[] = {&group.opposite_foot_off, &group.opposite_foot_contact, &group.foot_off};
    for (size_t k = 0; k < 3; ++k) {
      const double percent = lines.number(f, k + 2, columns);
      if (percent < 0 || percent > 100) {
        throw lines.error(columns[k + 2] + ": " + format_number(percent) +
                          " is outside [0, 100] %");
      }
      *events[k] = percent / 100;
    }
    norms.groups.push_back(std::move(group));
  }
  if (norms.groups.empty()) throw lines.error("no speed group");
}

void read_curves(std::string_view text, const std::string& name, GaitNorms& norms) {
  const std::vector<std::string> columns = curve_columns();
  CsvLines lines(text, name);
  lines.expect_header(columns);
  std::map<std::string, size_t> rows;  // a group's rows so far
  std::vector<std::string> f;
  while (lines.next(f)) {
    lines.expect_width(f, columns.size());
    NormGroup* group = nullptr;
    for (NormGroup& g : norms.groups) {
      if (g.name == f[0]) group = &g;
    }
    if (!group) throw lines.error("speed group " + quoted_text(f[0]) + " is not in the events");
    const size_t k = rows[f[0]]++;
    if (k >= kCyclePoints) throw lines.error(f[0] + " has more than 51 rows (0, 2, …, 100 %)");
    const double percent = lines.number(f, 1, columns);
    if (percent != 2.0 * static_cast<double>(k)) {
      throw lines.error("percent " + format_number(percent) + " where " + f[0] + "'s row " +
                        std::to_string(k + 1) + " is " + std::to_string(2 * k) + " %");
    }
    for (size_t v = 0; v < kGaitVariableCount; ++v) {
      const double mean = lines.number(f, 2 + 2 * v, columns);
      const double sd = lines.number(f, 3 + 2 * v, columns);
      if (sd < 0) throw lines.error(columns[3 + 2 * v] + ": " + format_number(sd) + " < 0");
      group->curves[v].mean[k] = radians(mean);
      group->curves[v].sd[k] = radians(sd);
    }
  }
  for (const NormGroup& g : norms.groups) {
    if (rows[g.name] != kCyclePoints) {
      throw lines.error(g.name + " has " + std::to_string(rows[g.name]) +
                        " rows, expected 51 (0, 2, …, 100 %)");
    }
  }
}

}  // namespace

GaitNorms parse_gait_norms(std::string_view curves, const std::string& curves_name,
                           std::string_view events, const std::string& events_name,
                           std::string source) {
  GaitNorms norms;
  norms.source = std::move(source);
  read_events(events, events_name, norms);
  read_curves(curves, curves_name, norms);
  return norms;
}

const GaitNorms& schwartz2008_norms() {
  static const GaitNorms norms =
      parse_gait_norms(kSchwartz2008Curves, "data/norms/schwartz2008.csv", kSchwartz2008Events,
                       "data/norms/schwartz2008-events.csv", "Schwartz et al. 2008");
  return norms;
}

const NormGroup& nearest_group(const GaitNorms& norms, double dimensionless_speed) {
  const NormGroup* best = &norms.groups.front();
  for (const NormGroup& g : norms.groups) {
    if (std::abs(g.speed - dimensionless_speed) < std::abs(best->speed - dimensionless_speed)) {
      best = &g;
    }
  }
  return *best;
}

}  // namespace walk
