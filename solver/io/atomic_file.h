// Every output file of the three programs is written here, as a user expects of `-o`:
// a regular file (or a new name) is replaced atomically, a symlink's file is replaced and
// the link kept, and a device or FIFO (/dev/null, /dev/stdout, a named pipe) is written
// straight into, never renamed over. A failed write leaves no new file and the old one
// untouched.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

namespace walk {

// Who made up an output's name. The user's (-o FILE, --video FILE) is written as the
// shell's `>` would: a symlink followed, a device or FIFO written into. The program's (a
// frame in an -o folder, a contact sheet beside a strip, NAME.partial.EXT) may be planted
// by anyone who can write into the folder, so it is replaced only when it is a regular
// file or nothing: a symlink, FIFO, device, socket or folder there is refused, never
// followed or opened.
enum class Naming { User, Program };

// What is at `path` when it is neither a regular file nor nothing, as a message names it
// ("a symbolic link", "a FIFO", "a device", "a socket", "a folder"); "" for a regular
// file or a free name. lstat(2): a link is never followed.
std::string_view planted_kind(const std::string& path);

// Throws InputError "cannot write 'PATH': it is a symbolic link, …" unless `path` is a
// regular file or a free name (planted_kind).
void require_own_name(const std::string& path);

// An output file in the making. Writers that need a file name (ffmpeg) write
// to path(); others call write(). commit() puts the result in place; destroying an
// uncommitted AtomicFile removes what was written, so an exception or an error return
// leaves nothing behind.
//
// path() is always a regular file: for a regular target, a temporary created exclusively
// (O_CREAT|O_EXCL|O_NOFOLLOW, a random name) in the target's folder, with the replaced
// file's permission bits, renamed over the target by commit(); for a device or FIFO, a
// temporary in TMPDIR whose bytes commit() copies into the device. So a writer that cannot
// seek or does not check its writes still writes to a plain file the
// caller can check before commit().
//
// The temporary is held under an exclusive flock(2) while it exists, so a run that finds
// one in a folder tells a write in progress (locked: another process, maybe on another
// machine of a shared folder, is writing it) from one a killed run left (unlocked):
// remove_abandoned_temporary below removes only the latter.
class AtomicFile {
 public:
  // Candidate suffixes for the temporary's name; the default is random. Tests give their
  // own to plant files where the temporary would go.
  using NameSource = std::function<std::string()>;

  // Throws InputError (one line naming `target` and why) when it cannot be written: a
  // missing folder, a folder as target, no permission.
  explicit AtomicFile(std::string target, NameSource names = {});
  // A target of `naming`'s: Naming::Program refuses anything but a regular file or a free
  // name (require_own_name) and renames over the name itself, never a link's target.
  AtomicFile(std::string target, Naming naming, NameSource names = {});
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  // The file name to write to (it has the target's extension, so writers that pick a
  // format by it pick the right one).
  const std::string& path() const { return temporary_; }
  // The name the user gave.
  const std::string& target() const { return target_; }

  // Appends `bytes` to path(), every write checked (short writes, ENOSPC, EIO).
  void write(std::string_view bytes);
  // Puts `bytes` at `offset` in path(), checked the same way: for writers that go back to
  // fill in what they wrote (OpenEXR's table of block offsets).
  void write_at(std::string_view bytes, std::uint64_t offset);
  // Puts path()'s contents at the target: rename(2) for a regular file, a checked copy for
  // a device or FIFO. Throws InputError naming the target on any failure (then nothing
  // new is left: the temporary is removed, the old file untouched).
  void commit();

 private:
  void fail(const std::string& reason) const;  // throws InputError naming the target
  void discard() noexcept;                     // removes an uncommitted temporary and closes it
  bool lock_temporary();  // false: the temporary was removed before it was locked

  std::string target_;     // as given, for messages
  std::string final_;      // where commit() puts it: the target, symlinks resolved
  std::string temporary_;  // path()
  int fd_ = -1;            // the temporary, held open to write() and to check it is ours
  bool direct_ = false;    // a device or FIFO: copied into, not renamed over
  bool committed_ = false;
};

// Removes `path`, a temporary an AtomicFile made, if no process holds it (its writer was
// killed); leaves it when one does, or when it is gone already. Returns whether it removed
// it. A run over a folder that others write into at the same time calls this on their
// temporaries, never plain remove: that removed a second run's frame in the middle of
// its write, and that run failed (issue 28).
bool remove_abandoned_temporary(const std::string& path);

// Writes `contents` to `path` through an AtomicFile. Throws InputError naming the path
// when it cannot be written.
void write_file_atomically(const std::string& path, std::string_view contents);

}  // namespace walk
