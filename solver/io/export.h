// The timeline as text for other tools: CSV (the contract of docs/contracts.md) and JSON
// (the same plus the IK diagnostics). BVH lives in export_bvh.h.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "solver/model/timeline.h"

namespace walk {

// The CSV header's columns: DESIGN's fixed ones first, then the extras (always the same
// set for a figure; arm and head columns only for figures that have them).
std::vector<std::string> csv_columns(FigureKind figure, Gait gait = Gait::Seed);
// The ankle's bend (rad), dorsiflexion positive: the foot's pitch plus the shank's forward
// tilt; the natural CSV's ankle_*_deg and the plot's ankle curves.
double ankle_angle(const LegAngles& leg, double pitch);
// Called with each frame's index before it is written (walk-solve's progress bar).
using WriteProgress = std::function<void(int frame)>;
std::string to_csv(const Timeline& timeline, const WriteProgress& progress = nullptr);
// The timeline as a JSON document: the walk, its parameters, the state spans and every
// frame with its joints and IK diagnostics, every number at full_number's precision.
nlohmann::ordered_json timeline_json(const Timeline& timeline);
// timeline_json as text, one parameter, span and frame a line.
std::string to_json(const Timeline& timeline, const WriteProgress& progress = nullptr);

}  // namespace walk
