#include "raytrace/app/frame_check.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <optional>

#include "raytrace/app/image_io.h"

namespace walk::rt {

namespace {

constexpr std::array<FrameStateInfo, 8> kFrameStates{{
    {FrameState::Complete, "complete", "complete"},
    {FrameState::Missing, "missing", "missing"},
    {FrameState::NotAFile, "not a file",
     "not a file (a symbolic link, FIFO, device or folder: walk-render never follows or reads "
     "one at a frame's name)"},
    {FrameState::NotOurs, "not ours",
     "not ours (another user's file, or one with a second hard link: its other name may "
     "change it)"},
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

namespace {

// A frame's file opened for reading without trusting its name: O_NOFOLLOW (a link is not
// followed), O_NONBLOCK (a FIFO cannot hold the open), then fstat says it is a regular
// file. The codecs read it by name, as /proc/self/fd/N: the file checked, whatever is
// renamed onto `path` meanwhile.
class OpenedFrame {
 public:
  explicit OpenedFrame(const std::string& path) {
    fd_ = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
    struct stat info {};
    if (fd_ >= 0 && (::fstat(fd_, &info) != 0 || !S_ISREG(info.st_mode))) close();
    if (fd_ < 0) return;
    uid_ = info.st_uid;
    links_ = info.st_nlink;
    const std::string by_fd = "/proc/self/fd/" + std::to_string(fd_);
    struct stat named {};
    // Without /proc the name is read: checked a moment ago, which is the best there is.
    const bool proc = ::stat(by_fd.c_str(), &named) == 0 && named.st_ino == info.st_ino &&
                      named.st_dev == info.st_dev;
    name_ = proc ? by_fd : path;
  }
  ~OpenedFrame() { close(); }
  OpenedFrame(const OpenedFrame&) = delete;
  OpenedFrame& operator=(const OpenedFrame&) = delete;

  bool is_file() const { return fd_ >= 0; }
  // Ours to trust: this user's, and no other name (a hard link) through which it may change.
  bool is_own() const { return uid_ == ::geteuid() && links_ == 1; }
  const std::string& name() const { return name_; }

 private:
  void close() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }
  int fd_ = -1;
  uid_t uid_ = 0;
  nlink_t links_ = 0;
  std::string name_;
};

}  // namespace

FrameState frame_state(const std::string& path, const std::function<std::string()>& expected) {
  struct stat info {};
  if (::lstat(path.c_str(), &info) != 0) return FrameState::Missing;
  if (!S_ISREG(info.st_mode)) return FrameState::NotAFile;
  const OpenedFrame file(path);
  if (!file.is_file()) return FrameState::NotAFile;  // swapped since the lstat
  if (!file.is_own()) return FrameState::NotOurs;
  const ImageCodec* codec = find_codec_of(path);  // by the frame's name, not the fd's
  if (!codec) return FrameState::Unreadable;
  const std::optional<Metadata> m = codec->read_metadata(file.name());
  const auto partial = m ? m->find("walk:partial") : Metadata::const_iterator{};
  if (!m || partial == m->end()) return FrameState::Unreadable;
  if (partial->second != "0") return FrameState::Partial;
  const auto made = m->find("walk:fingerprint");
  if (made == m->end() || made->second != expected()) return FrameState::Foreign;
  // The header and metadata come first in the file: a truncated frame still has them.
  if (!codec->reads_whole(file.name())) return FrameState::CutShort;
  return FrameState::Complete;
}

}  // namespace walk::rt
