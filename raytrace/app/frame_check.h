// Whether a numbered frame's file is the frame this run would render: --resume keeps the
// frames that are, and `assemble` names every one that is not before it makes a video
// (a farm's folder after a task died, or another walk's frames left in it). Each way a
// frame can fall short is one FrameStateInfo row: its word in assemble's report and why.
#pragma once

#include <functional>
#include <span>
#include <string>
#include <string_view>

namespace walk::rt {

enum class FrameState {
  Complete,
  Missing,
  NotAFile,
  NotOurs,
  Unreadable,
  Partial,
  Foreign,
  CutShort
};

struct FrameStateInfo {
  FrameState state;
  std::string_view name;  // assemble's summary counts them by it: "2 missing"
  std::string_view why;   // after the file's name in its line
};

std::span<const FrameStateInfo> frame_state_infos();
const FrameStateInfo& frame_state_info(FrameState state);

// What the file at `path` is: missing, not a file (a symbolic link, FIFO, device, socket or
// folder someone put at the frame's name: never followed nor opened, so a FIFO cannot hold
// the run), not ours (another user's file, or a file with a second name, a hard link, whose
// other name anyone may write through: --resume keeps only what it can prove it wrote), no
// image of ours (its metadata does not read),
// partial (walk:partial is not 0: Ctrl-C stopped it), foreign (its walk:fingerprint is not
// `expected()`: another walk or other settings made it), cut short (its header and
// metadata are whole but its pixels do not all read back: a full disk, a killed copy), or
// complete. `expected` is called only once a file with our metadata is there (it builds
// the frame's scene).
FrameState frame_state(const std::string& path, const std::function<std::string()>& expected);

}  // namespace walk::rt
