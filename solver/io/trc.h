// The natural walk's gait-lab markers (gait_lab_markers.h) as an OpenSim marker file (TRC,
// "PathFileType 4"), the format OpenSim and pyCGM2-style tools read: a tab-separated head
// (rate, frames, markers, units), the markers' names, then a row a frame: its number from
// 1, its time, and each marker's X, Y, Z in millimetres. OpenSim's axes are ours (X
// forward, Y up, Z to the walker's right), so the coordinates are the world's, ×1000.
#pragma once

#include <string>

#include "solver/io/export.h"
#include "solver/model/timeline.h"

namespace walk {

// Throws InputError for a seed walk: its point feet have no heel and toe to mark.
std::string to_trc(const Timeline& timeline, const WriteProgress& progress = nullptr);

}  // namespace walk
