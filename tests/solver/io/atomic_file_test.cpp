// The one writer of output files, on every kind of target a user may give to -o: a
// regular file (replaced by rename, its mode kept), a symlink (its file replaced, the link
// kept), a FIFO and a character device (written into, never renamed over), /dev/full and a
// missing folder (one-line errors, nothing left behind), and a file planted where the
// temporary would go (never opened).
#include "solver/io/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <utility>

#include "solver/base/input_error.h"

namespace walk {
namespace {

namespace fs = std::filesystem;

// A fresh folder per test; TMPDIR points into it, so a device's staged bytes are
// visible (and must be gone afterwards).
struct Scratch {
  fs::path dir, staging;
  explicit Scratch(const std::string& name) {
    dir = fs::temp_directory_path() / ("walk-atomic-test-" + std::to_string(getpid())) / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    staging = dir.parent_path() / (name + "-tmpdir");
    fs::remove_all(staging);
    fs::create_directories(staging);
    setenv("TMPDIR", staging.c_str(), 1);
  }
  ~Scratch() {
    unsetenv("TMPDIR");
    std::error_code ignored;
    fs::remove_all(dir, ignored);
    fs::remove_all(staging, ignored);
  }
};

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void write_plain(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::set<std::string> names_in(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.insert(entry.path().filename());
  return names;
}

mode_t permission_bits(const fs::path& path) {
  struct stat info {};
  REQUIRE(::stat(path.c_str(), &info) == 0);
  return info.st_mode & 07777;
}

// The error write_file_atomically throws, or "" when it does not.
std::string error_of(const std::string& path, const std::string& contents) {
  try {
    write_file_atomically(path, contents);
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

TEST_CASE("a regular file is replaced by a new one, atomically") {
  const Scratch s("regular");
  const fs::path target = s.dir / "walk.csv";
  write_plain(target, "old contents\n");
  // A reader that opened the old file keeps reading it whole: the new file is a new inode
  // put in place by rename, not the old one truncated and rewritten.
  std::ifstream reader(target);
  write_file_atomically(target, "new\n");
  CHECK(read_file(target) == "new\n");
  std::string old;
  std::getline(reader, old);
  CHECK(old == "old contents");
  CHECK(names_in(s.dir) == std::set<std::string>{"walk.csv"});
}

TEST_CASE("a new file is created with the umask's mode") {
  const Scratch s("new");
  const mode_t previous = ::umask(022);
  write_file_atomically(s.dir / "fresh.json", "{}");
  ::umask(previous);
  CHECK(read_file(s.dir / "fresh.json") == "{}");
  CHECK(permission_bits(s.dir / "fresh.json") == 0644);
}

TEST_CASE("a replaced file keeps its permission bits") {
  const Scratch s("mode");
  for (const mode_t mode : {mode_t(0600), mode_t(0640), mode_t(0755)}) {
    const fs::path target = s.dir / ("f" + std::to_string(mode));
    write_plain(target, "old");
    REQUIRE(::chmod(target.c_str(), mode) == 0);
    write_file_atomically(target, "new");
    CHECK(read_file(target) == "new");
    CHECK(permission_bits(target) == mode);
  }
}

TEST_CASE("a symlink's file is replaced and the link stays a link") {
  const Scratch s("symlink");
  fs::create_directories(s.dir / "real");
  write_plain(s.dir / "real" / "walk.csv", "old");
  fs::create_symlink("real/walk.csv", s.dir / "link.csv");      // relative
  fs::create_symlink(s.dir / "link.csv", s.dir / "chain.csv");  // a link to a link
  write_file_atomically(s.dir / "chain.csv", "through two links");
  CHECK(fs::is_symlink(s.dir / "chain.csv"));
  CHECK(fs::is_symlink(s.dir / "link.csv"));
  CHECK(read_file(s.dir / "real" / "walk.csv") == "through two links");
  // The temporary went beside the real file (one file system for rename) and is gone.
  CHECK(names_in(s.dir / "real") == std::set<std::string>{"walk.csv"});
  CHECK(names_in(s.dir) == std::set<std::string>{"real", "link.csv", "chain.csv"});

  SECTION("a dangling link names the file to create, as the shell's > does") {
    fs::create_symlink("real/new.csv", s.dir / "dangling.csv");
    write_file_atomically(s.dir / "dangling.csv", "created");
    CHECK(fs::is_symlink(s.dir / "dangling.csv"));
    CHECK(read_file(s.dir / "real" / "new.csv") == "created");
  }
}

// Naming::Program: a name the program made up (a frame in an -o folder) is the entry
// itself, never a link's target, never a FIFO or device opened (issue 30).
std::string program_error(const fs::path& path) {
  try {
    AtomicFile file(path.string(), Naming::Program);
    file.write("new");
    file.commit();
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

TEST_CASE("a name the program made up is refused when it is a link, FIFO or folder") {
  const Scratch s("program-named");
  write_plain(s.dir / "outside.png", "keep");
  fs::create_symlink("outside.png", s.dir / "link.png");
  fs::create_symlink("nowhere.png", s.dir / "dangling.png");
  REQUIRE(::mkfifo((s.dir / "fifo.png").c_str(), 0644) == 0);
  fs::create_directories(s.dir / "folder.png");
  const std::pair<const char*, const char*> planted[] = {{"link.png", "a symbolic link"},
                                                         {"dangling.png", "a symbolic link"},
                                                         {"fifo.png", "a FIFO"},
                                                         {"folder.png", "a folder"}};
  for (const auto& [name, kind] : planted) {
    INFO(name);
    const std::string error = program_error(s.dir / name);
    CHECK(error.find((s.dir / name).string()) != std::string::npos);
    CHECK(error.find(std::string("it is ") + kind) != std::string::npos);
    CHECK(error.find('\n') == std::string::npos);
  }
  CHECK(read_file(s.dir / "outside.png") == "keep");
  CHECK_FALSE(fs::exists(s.dir / "nowhere.png"));
  CHECK(names_in(s.dir) ==
        std::set<std::string>{"outside.png", "link.png", "dangling.png", "fifo.png", "folder.png"});
  // A regular file or a free name is written as ever.
  write_plain(s.dir / "old.png", "old");
  CHECK(program_error(s.dir / "old.png").empty());
  CHECK(read_file(s.dir / "old.png") == "new");
  CHECK(program_error(s.dir / "free.png").empty());
  CHECK(read_file(s.dir / "free.png") == "new");
}

TEST_CASE("a link planted at a program's name after the check is replaced, not followed") {
  const Scratch s("program-named-late");
  write_plain(s.dir / "outside.png", "keep");
  AtomicFile file((s.dir / "frame.png").string(), Naming::Program);
  file.write("frame");
  fs::create_symlink("outside.png", s.dir / "frame.png");  // while the frame is written
  file.commit();
  CHECK_FALSE(fs::is_symlink(s.dir / "frame.png"));
  CHECK(read_file(s.dir / "frame.png") == "frame");
  CHECK(read_file(s.dir / "outside.png") == "keep");
}

TEST_CASE("a FIFO is written straight into, not renamed over") {
  const Scratch s("fifo");
  const fs::path fifo = s.dir / "pipe";
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  const std::string contents(200000, 'x');  // more than a pipe holds at once
  std::string received;
  std::thread reader([&] { received = read_file(fifo); });
  write_file_atomically(fifo, contents);
  reader.join();
  CHECK(received == contents);
  CHECK(fs::is_fifo(fifo));
  CHECK(names_in(s.dir) == std::set<std::string>{"pipe"});
  CHECK(fs::is_empty(s.staging));
}

TEST_CASE("a character device stays a device") {
  const Scratch s("device");
  const fs::path null = s.dir / "null";  // /dev/null's numbers, in our own folder
  REQUIRE(::mknod(null.c_str(), S_IFCHR | 0666, makedev(1, 3)) == 0);
  write_file_atomically(null, "into the void");
  CHECK(fs::is_character_file(null));
  CHECK(fs::is_empty(s.staging));
  CHECK(names_in(s.dir) == std::set<std::string>{"null"});

  SECTION("also through a symlink to it") {
    fs::create_symlink(null, s.dir / "out.csv");
    write_file_atomically(s.dir / "out.csv", "still nothing");
    CHECK(fs::is_symlink(s.dir / "out.csv"));
    CHECK(fs::is_character_file(null));
  }
}

TEST_CASE("a regular file reached through /proc/self/fd is appended to, not replaced") {
  const Scratch s("proc");
  const fs::path file = s.dir / "redirected.txt";
  write_plain(file, "before;");
  const int fd = ::open(file.c_str(), O_WRONLY | O_APPEND);
  REQUIRE(fd >= 0);
  struct stat before {
  }, after{};
  REQUIRE(::stat(file.c_str(), &before) == 0);
  write_file_atomically("/proc/self/fd/" + std::to_string(fd), "after");
  ::close(fd);
  REQUIRE(::stat(file.c_str(), &after) == 0);
  CHECK(after.st_ino == before.st_ino);  // the shell's open file, as `-o /dev/stdout >> f`
  CHECK(read_file(file) == "before;after");
}

TEST_CASE("/dev/full fails in one line naming it, leaving nothing") {
  const Scratch s("full");
  const std::string error = error_of("/dev/full", "a timeline");
  CHECK(error.find("'/dev/full'") != std::string::npos);
  CHECK(error.find("No space left") != std::string::npos);
  CHECK(error.find('\n') == std::string::npos);
  CHECK(fs::is_empty(s.staging));
}

TEST_CASE("a folder that does not exist fails in one line") {
  const Scratch s("missing");
  const std::string target = (s.dir / "no" / "such" / "walk.csv").string();
  const std::string error = error_of(target, "x");
  CHECK(error.find(target) != std::string::npos);
  CHECK(error.find("does not exist") != std::string::npos);
  CHECK(error.find('\n') == std::string::npos);
  CHECK_FALSE(fs::exists(s.dir / "no"));
}

TEST_CASE("a folder as the target fails, and so does an empty name") {
  const Scratch s("folder");
  CHECK(error_of(s.dir.string(), "x").find("is a folder") != std::string::npos);
  CHECK_FALSE(error_of("", "x").empty());
  CHECK(names_in(s.dir).empty());
}

TEST_CASE("a symlink planted at the temporary's name is never followed") {
  const Scratch s("planted");
  write_plain(s.dir / "victim", "victim's");
  // The first name tried is taken by a link to the victim, the second by a dangling link
  // (which O_CREAT alone would follow and create); the third is free.
  fs::create_symlink(s.dir / "victim", s.dir / ".walk.tmp-first.csv");
  fs::create_symlink(s.dir / "created-by-following", s.dir / ".walk.tmp-second.csv");
  const char* suffixes[] = {"first", "second", "third"};
  int asked = 0;
  {
    AtomicFile file((s.dir / "walk.csv").string(), [&] { return std::string(suffixes[asked++]); });
    CHECK(file.path() == (s.dir / ".walk.tmp-third.csv").string());
    file.write("timeline");
    file.commit();
  }
  CHECK(asked == 3);
  CHECK(read_file(s.dir / "walk.csv") == "timeline");
  CHECK(read_file(s.dir / "victim") == "victim's");
  CHECK_FALSE(fs::exists(s.dir / "created-by-following"));
  CHECK(fs::is_symlink(s.dir / ".walk.tmp-first.csv"));
  CHECK(fs::is_symlink(s.dir / ".walk.tmp-second.csv"));
  CHECK_FALSE(fs::exists(s.dir / ".walk.tmp-third.csv"));
}

TEST_CASE("the default temporary names are unpredictable, not PATH.tmp.<pid>") {
  const Scratch s("names");
  const std::string target = (s.dir / "walk.csv").string();
  AtomicFile a(target), b(target);
  CHECK(a.path() != b.path());
  CHECK(fs::path(a.path()).filename().string().find(std::to_string(getpid())) == std::string::npos);
  CHECK(fs::path(a.path()).parent_path() == s.dir);
}

TEST_CASE("a writer that needs a name writes to path(), with the target's extension") {
  const Scratch s("named");
  const fs::path target = s.dir / "still.png";
  AtomicFile file(target.string());
  CHECK(fs::path(file.path()).extension() == ".png");
  CHECK(fs::path(file.path()).parent_path() == s.dir);
  std::ofstream(file.path(), std::ios::binary) << "by name";
  CHECK_FALSE(fs::exists(target));  // nothing there before commit
  file.commit();
  CHECK(read_file(target) == "by name");
  CHECK(names_in(s.dir) == std::set<std::string>{"still.png"});
}

TEST_CASE("nothing is left behind when a write is abandoned or fails") {
  const Scratch s("abandoned");
  const fs::path target = s.dir / "walk.csv";
  write_plain(target, "old");
  {
    AtomicFile file(target.string());
    file.write("half a timeline");
    // no commit: an exception or an error return
  }
  CHECK(read_file(target) == "old");
  CHECK(names_in(s.dir) == std::set<std::string>{"walk.csv"});

  SECTION("a temporary replaced under its name is refused, and the stranger left alone") {
    AtomicFile file(target.string());
    const std::string temporary = file.path();
    fs::remove(temporary);
    write_plain(temporary, "someone else's");
    CHECK_THROWS_AS(file.commit(), InputError);
    CHECK(read_file(target) == "old");
  }
  SECTION("a device that refuses the bytes leaves no staged copy") {
    fs::create_symlink("/dev/full", s.dir / "full.csv");
    CHECK_THROWS_WITH(write_file_atomically(s.dir / "full.csv", std::string(100000, 'x')),
                      Catch::Contains("No space left"));
    CHECK(fs::is_empty(s.staging));
  }
}

}  // namespace
}  // namespace walk

namespace walk {
namespace {

// A temporary as a killed writer leaves it: the child makes one and ends without a word
// (no destructor, no unlink), as SIGKILL would end it.
std::string temporary_of_a_killed_writer(const fs::path& target) {
  int pipe_fds[2];
  REQUIRE(::pipe(pipe_fds) == 0);
  const pid_t child = ::fork();
  if (child == 0) {
    ::close(pipe_fds[0]);
    auto* file = new AtomicFile(target.string());  // never destroyed: _exit below
    const std::string name = file->path();
    const ssize_t wrote = ::write(pipe_fds[1], name.data(), name.size());
    ::_exit(wrote == static_cast<ssize_t>(name.size()) ? 0 : 1);
  }
  ::close(pipe_fds[1]);
  std::string name;
  char buffer[512];
  for (ssize_t n; (n = ::read(pipe_fds[0], buffer, sizeof buffer)) > 0;)
    name.append(buffer, size_t(n));
  ::close(pipe_fds[0]);
  int status = 0;
  ::waitpid(child, &status, 0);
  REQUIRE(WIFEXITED(status));
  REQUIRE(WEXITSTATUS(status) == 0);
  return name;
}

}  // namespace

TEST_CASE("a temporary is removed as abandoned only once its writer is gone") {
  const Scratch s("abandoned-by-owner");
  const fs::path target = s.dir / "frame.png";
  {
    AtomicFile live(target.string());
    std::ofstream(live.path()) << "half a frame";
    // A writer in this very process still holds it: another run must leave it.
    CHECK_FALSE(remove_abandoned_temporary(live.path()));
    CHECK(fs::exists(live.path()));
    std::ofstream(live.path(), std::ios::app) << ", the rest";
    live.commit();
  }
  CHECK(read_file(target) == "half a frame, the rest");
  const std::string left = temporary_of_a_killed_writer(target);
  REQUIRE(fs::exists(left));
  CHECK(remove_abandoned_temporary(left));
  CHECK_FALSE(fs::exists(left));
  CHECK_FALSE(remove_abandoned_temporary(left));         // gone already: nothing to say
  CHECK(read_file(target) == "half a frame, the rest");  // the finished file is no temporary
}

}  // namespace walk
