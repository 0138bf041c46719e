#include "raytrace/app/frame_check.h"

#include <array>
#include <filesystem>

#include "raytrace/app/image_io.h"

namespace walk::rt {

namespace {

constexpr std::array<FrameStateInfo, 6> kFrameStates{{
    {FrameState::Complete, "complete", "complete"},
    {FrameState::Missing, "missing", "missing"},
    {FrameState::Unreadable, "unreadable",
     "not a frame of walk-render's (no walk:partial in metadata that reads)"},
    {FrameState::Partial, "partial", "partial (walk:partial is not 0: an interrupted render)"},
    {FrameState::Foreign, "foreign",
     "foreign (its walk:fingerprint is not this walk's and settings': another walk or other "
     "options made it)"},
    {FrameState::CutShort, "cut short",
     "cut short (its pixels do not all read back: a full disk or a killed copy)"},
}};

}  // namespace

std::span<const FrameStateInfo> frame_state_infos() {
  return kFrameStates;
}

const FrameStateInfo& frame_state_info(FrameState state) {
  return kFrameStates[static_cast<size_t>(state)];
}

FrameState frame_state(const std::string& path, const std::function<std::string()>& expected) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return FrameState::Missing;
  const std::optional<Metadata> m = read_metadata(path);
  const auto partial = m ? m->find("walk:partial") : Metadata::const_iterator{};
  if (!m || partial == m->end()) return FrameState::Unreadable;
  if (partial->second != "0") return FrameState::Partial;
  const auto made = m->find("walk:fingerprint");
  if (made == m->end() || made->second != expected()) return FrameState::Foreign;
  // The header and metadata come first in the file: a truncated frame still has them.
  if (!reads_whole(path)) return FrameState::CutShort;
  return FrameState::Complete;
}

}  // namespace walk::rt
