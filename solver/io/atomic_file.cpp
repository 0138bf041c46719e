#include "solver/io/atomic_file.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <random>
#include <utility>

#include "solver/base/input_error.h"

namespace walk {

namespace fs = std::filesystem;

namespace {

// Twelve letters and digits: 62^12 names, so a guessed name is as good as none.
std::string random_suffix() {
  static constexpr char kAlphabet[] =
      "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
  std::random_device device;
  std::uniform_int_distribution<int> pick(0, sizeof(kAlphabet) - 2);
  std::string suffix(12, ' ');
  for (char& c : suffix) c = kAlphabet[pick(device)];
  return suffix;
}

bool under_proc(const std::string& path) {
  return path.rfind("/proc/", 0) == 0;
}

// Where a write to `path` lands: symlinks followed one by one (a dangling link names the
// file to create, as the shell's `>` does). `magic` is set when the chain goes through
// /proc (/dev/stdout, /dev/fd/N): those links name open files, not places to rename to.
struct Resolved {
  std::string path;
  bool magic = false;
};

Resolved resolve(const std::string& target, const std::string& shown) {
  Resolved r{target, under_proc(target)};
  for (int hops = 0; !r.magic; ++hops) {
    std::error_code ec;
    if (!fs::is_symlink(fs::symlink_status(r.path, ec))) return r;
    if (hops == 40) {
      throw InputError("cannot write '" + shown + "': too many levels of symbolic links");
    }
    const fs::path link = fs::read_symlink(r.path, ec);
    if (ec) throw InputError("cannot write '" + shown + "': " + ec.message());
    r.path = link.is_absolute()
                 ? link.string()
                 : (fs::path(r.path).parent_path() / link).lexically_normal().string();
    r.magic = under_proc(r.path);
  }
  return r;
}

bool same_file(const struct stat& a, const struct stat& b) {
  return a.st_dev == b.st_dev && a.st_ino == b.st_ino;
}

// Retries a call that a signal interrupted.
template <typename Call>
auto retry(Call call) {
  for (;;) {
    auto result = call();
    if (result >= 0 || errno != EINTR) return result;
  }
}

}  // namespace

std::string_view planted_kind(const std::string& path) {
  struct stat info {};
  if (::lstat(path.c_str(), &info) != 0) return "";  // a free name (or one we cannot see)
  switch (info.st_mode & S_IFMT) {
    case S_IFREG:
      return "";
    case S_IFLNK:
      return "a symbolic link";
    case S_IFIFO:
      return "a FIFO";
    case S_IFCHR:
    case S_IFBLK:
      return "a device";
    case S_IFSOCK:
      return "a socket";
    case S_IFDIR:
      return "a folder";
    default:
      return "not a regular file";
  }
}

void require_own_name(const std::string& path) {
  const std::string_view kind = planted_kind(path);
  if (kind.empty()) return;
  throw InputError("cannot write " + quoted_text(path, kMaxPathShown) + ": it is " +
                   std::string(kind) +
                   ", not a file; a name the program chose is never followed or written "
                   "into (remove it, or choose another folder)");
}

void AtomicFile::fail(const std::string& reason) const {
  throw InputError("cannot write '" + target_ + "': " + reason);
}

AtomicFile::AtomicFile(std::string target, NameSource names)
    : AtomicFile(std::move(target), Naming::User, std::move(names)) {}

AtomicFile::AtomicFile(std::string target, Naming naming, NameSource names)
    : target_(std::move(target)) {
  if (target_.empty()) throw InputError("cannot write a file with an empty name");
  if (!names) names = random_suffix;
  // The program's name: the entry itself, a regular file or none, renamed over (rename(2)
  // replaces a link planted later as the link, never what it points to).
  if (naming == Naming::Program) require_own_name(target_);
  const Resolved resolved =
      naming == Naming::Program ? Resolved{target_, false} : resolve(target_, target_);
  final_ = resolved.path;

  struct stat existing {};
  const bool exists = naming == Naming::Program ? ::lstat(target_.c_str(), &existing) == 0
                                                : ::stat(target_.c_str(), &existing) == 0;
  if (exists && S_ISDIR(existing.st_mode)) fail("it is a folder");
  direct_ = exists && (resolved.magic || !S_ISREG(existing.st_mode));
  if (direct_ && ::access(target_.c_str(), W_OK) != 0) fail(std::strerror(errno));

  // A device's bytes are staged in TMPDIR (never a file in /dev); a file's beside it, so
  // rename(2) stays on one file system.
  // The temporary has the extension the user gave (writers such as ffmpeg pick the format
  // by it), else the resolved file's.
  const fs::path name = fs::path(final_).filename();
  const std::string given = fs::path(target_).extension().string();
  fs::path folder;
  if (direct_) {
    std::error_code ec;
    folder = fs::temp_directory_path(ec);
    if (ec) folder = "/tmp";
  } else {
    folder = fs::path(final_).parent_path();
    if (folder.empty()) folder = ".";
    struct stat info {};
    if (::stat(folder.c_str(), &info) != 0) {
      fail("the folder '" + folder.string() + "' does not exist");
    }
    if (!S_ISDIR(info.st_mode)) fail("'" + folder.string() + "' is not a folder");
  }
  const std::string stem = name.stem().string();
  const std::string extension = given.empty() ? name.extension().string() : given;
  for (int attempt = 0; attempt < 100 && fd_ < 0; ++attempt) {
    temporary_ = (folder / ("." + stem + ".tmp-" + names() + extension)).string();
    // O_EXCL creates a new file or fails: it never opens what someone planted at the name
    // (not even a symlink, which O_NOFOLLOW refuses too).
    fd_ = retry([&] {
      return ::open(temporary_.c_str(), O_RDWR | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    });
    if (fd_ < 0 && errno != EEXIST) {
      const std::string reason = std::strerror(errno);
      temporary_.clear();
      fail(reason);
    }
    if (fd_ >= 0 && !lock_temporary()) {
      // remove_abandoned_temporary took it in the instant before the lock: another name.
      ::close(fd_);
      fd_ = -1;
    }
  }
  if (fd_ < 0) {
    temporary_.clear();
    fail("no free temporary name beside it");
  }
  if (exists && !direct_) {
    // The replaced file keeps its owner (when we may set it) and its permission bits.
    if (::fchown(fd_, existing.st_uid, existing.st_gid) != 0) {
      // not root: the file becomes ours, as any rewrite would make it
    }
    if (::fchmod(fd_, existing.st_mode & 07777) != 0) {
      const std::string reason = std::strerror(errno);
      discard();
      fail(reason);
    }
  }
}

// The lock says the temporary's writer is alive: the kernel drops it when the process
// ends, however it ends (a SIGKILL, a node's crash on NFS, where Linux takes flock as a
// POSIX lock the server holds). Taken after the exclusive create, so a cleaner may have
// found the file unlocked in between and removed it: then it has no link, and is not ours.
bool AtomicFile::lock_temporary() {
  if (retry([&] { return ::flock(fd_, LOCK_EX); }) != 0) return true;  // no locks: as before
  struct stat ours {
  }, named{};
  return ::fstat(fd_, &ours) == 0 && ours.st_nlink > 0 &&
         ::lstat(temporary_.c_str(), &named) == 0 && same_file(ours, named);
}

AtomicFile::~AtomicFile() {
  discard();
}

void AtomicFile::discard() noexcept {
  if (fd_ < 0) return;
  if (!committed_) {
    // Only our own file: never one that replaced it under the same name.
    struct stat ours {
    }, named{};
    if (::fstat(fd_, &ours) == 0 && ::lstat(temporary_.c_str(), &named) == 0 &&
        same_file(ours, named)) {
      ::unlink(temporary_.c_str());
    }
  }
  ::close(fd_);
  fd_ = -1;
}

void AtomicFile::write(std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = retry([&] { return ::write(fd_, bytes.data(), bytes.size()); });
    if (n < 0) fail(std::strerror(errno));
    if (n == 0) fail("the write made no progress");
    bytes.remove_prefix(static_cast<size_t>(n));
  }
}

void AtomicFile::write_at(std::string_view bytes, std::uint64_t offset) {
  while (!bytes.empty()) {
    const ssize_t n = retry(
        [&] { return ::pwrite(fd_, bytes.data(), bytes.size(), static_cast<off_t>(offset)); });
    if (n < 0) fail(std::strerror(errno));
    if (n == 0) fail("the write made no progress");
    bytes.remove_prefix(static_cast<size_t>(n));
    offset += static_cast<std::uint64_t>(n);
  }
}

void AtomicFile::commit() {
  if (committed_) return;
  // A writer that opened path() by name wrote into our file only if the name still is it.
  struct stat ours {
  }, named{};
  if (::fstat(fd_, &ours) != 0 || ::lstat(temporary_.c_str(), &named) != 0 ||
      !same_file(ours, named)) {
    fail("its temporary file '" + temporary_ + "' was removed or replaced while being written");
  }
  if (!direct_) {
    // fsync reports the write-back errors (EIO, ENOSPC) a writer's own close may not have.
    if (retry([&] { return ::fsync(fd_); }) != 0) fail(std::strerror(errno));
    if (::rename(temporary_.c_str(), final_.c_str()) != 0) fail(std::strerror(errno));
    committed_ = true;
    ::close(fd_);
    fd_ = -1;
    return;
  }
  // A device or FIFO: copied into. A regular file reached through /proc (/dev/stdout
  // redirected to a file) is appended to, so `>>` keeps its meaning.
  struct stat device {};
  const bool regular = ::stat(target_.c_str(), &device) == 0 && S_ISREG(device.st_mode);
  const int flags = O_WRONLY | O_NOCTTY | O_CLOEXEC | (regular ? O_APPEND : 0);
  const int out = retry([&] { return ::open(target_.c_str(), flags); });
  if (out < 0) fail(std::strerror(errno));
  char buffer[1 << 16];
  off_t offset = 0;
  for (;;) {
    const ssize_t got = retry([&] { return ::pread(fd_, buffer, sizeof buffer, offset); });
    if (got < 0) {
      const std::string reason = std::strerror(errno);
      ::close(out);
      fail("cannot read back its temporary file: " + reason);
    }
    if (got == 0) break;
    offset += got;
    for (ssize_t done = 0; done < got;) {
      const ssize_t n = retry([&] { return ::write(out, buffer + done, size_t(got - done)); });
      if (n <= 0) {
        const std::string reason = n < 0 ? std::strerror(errno) : "the write made no progress";
        ::close(out);
        fail(reason);
      }
      done += n;
    }
  }
  if (::close(out) != 0) fail(std::strerror(errno));
  ::unlink(temporary_.c_str());
  committed_ = true;
  ::close(fd_);
  fd_ = -1;
}

bool remove_abandoned_temporary(const std::string& path) {
  // O_NONBLOCK: a FIFO swapped in under the name must not hold the run (it is no temporary).
  const int fd =
      retry([&] { return ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC); });
  if (fd < 0) return false;
  bool removed = false;
  struct stat type {};
  if (::fstat(fd, &type) == 0 && S_ISREG(type.st_mode) && ::flock(fd, LOCK_EX | LOCK_NB) == 0) {
    // Unlocked: its writer is gone (or has just created it and not yet locked it, and will
    // find it unlinked and take another name). The name must still be this file: a writer
    // that committed renamed it onto its target, which is no temporary.
    struct stat held {
    }, named{};
    if (::fstat(fd, &held) == 0 && ::lstat(path.c_str(), &named) == 0 && same_file(held, named)) {
      removed = ::unlink(path.c_str()) == 0;
    }
  }
  ::close(fd);
  return removed;
}

void write_file_atomically(const std::string& path, std::string_view contents) {
  AtomicFile file(path);
  file.write(contents);
  file.commit();
}

}  // namespace walk
