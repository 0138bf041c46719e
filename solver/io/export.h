// The timeline as text for other tools: CSV (the contract of docs/contracts.md) and JSON
// (the same plus the IK diagnostics). BVH lives in export_bvh.h.
#pragma once

#include <string>
#include <vector>

#include "solver/model/timeline.h"

namespace walk {

// The CSV header's columns: DESIGN's fixed ones first, then the extras (always the same
// set for a figure; arm and head columns only for figures that have them).
std::vector<std::string> csv_columns(FigureKind figure);
std::string to_csv(const Timeline& timeline);
std::string to_json(const Timeline& timeline);

}  // namespace walk
