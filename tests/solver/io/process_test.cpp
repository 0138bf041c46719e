// The one process runner: exit statuses as the shell reports them, a program that cannot
// be started told apart from one that fails, output captured into a log, and arguments
// passed as they are (no shell in between).
#include "solver/io/process.h"

#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "solver/base/input_error.h"

namespace walk {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("walk-process-test-" + std::to_string(getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST_CASE("exit statuses are the program's own") {
  CHECK(run_process({"/bin/true"}) == 0);
  CHECK(run_process({"/bin/false"}) == 1);
  CHECK(run_process({"sh", "-c", "exit 3"}) == 3);  // found on PATH
  CHECK(run_process({"sh", "-c", "kill -KILL $$"}) == 128 + 9);
}

TEST_CASE("a program that cannot be started is an error naming it, not an exit status") {
  CHECK_THROWS_WITH(run_process({"walk-no-such-program"}),
                    Catch::Contains("walk-no-such-program") && Catch::Contains("No such file"));
  CHECK_THROWS_WITH(run_process({"/nonexistent/bin/tool"}),
                    Catch::Contains("/nonexistent/bin/tool"));
  CHECK_THROWS_AS(run_process({}), InputError);
  CHECK_FALSE(program_exists("walk-no-such-program"));
  CHECK(program_exists("sh"));
  CHECK(program_exists("/bin/true"));
}

TEST_CASE("stdout and stderr go into the log") {
  const fs::path dir = scratch("log");
  const fs::path log = dir / "run.log";
  std::ofstream(log) << "an old log that is replaced\n";
  CHECK(run_process({"sh", "-c", "echo out; echo err >&2; exit 5"}, {log.string()}) == 5);
  CHECK(read_file(log) == "out\nerr\n");
  // Throwing the output away, and a log that cannot be opened.
  CHECK(run_process({"sh", "-c", "echo discarded"}, {"/dev/null"}) == 0);
  CHECK_THROWS_WITH(run_process({"/bin/true"}, {(dir / "no" / "run.log").string()}),
                    Catch::Contains("no/run.log"));
  fs::remove_all(dir);
}

TEST_CASE("arguments with spaces, quotes and shell characters arrive intact") {
  const fs::path dir = scratch("args");
  const fs::path log = dir / "args.log";
  const std::vector<std::string> args = {"two words", "it's", "\"quoted\"", "$HOME", "*",
                                         "a;b",       ""};
  std::vector<std::string> argv = {"printf", "[%s]\\n"};
  argv.insert(argv.end(), args.begin(), args.end());
  REQUIRE(run_process(argv, {log.string()}) == 0);
  std::string expected;
  for (const std::string& a : args) expected += "[" + a + "]\n";
  CHECK(read_file(log) == expected);
  fs::remove_all(dir);
}

TEST_CASE("a child reads /dev/null, not our input") {
  const fs::path dir = scratch("stdin");
  CHECK(run_process({"sh", "-c", "test \"$(cat)\" = ''"}, {(dir / "log").string()}) == 0);
  fs::remove_all(dir);
}

TEST_CASE("a started program is polled without blocking, then reports its status") {
  const fs::path dir = scratch("poll");
  const fs::path flag = dir / "go";
  // It waits for a file we create, so the first poll certainly finds it running.
  ChildProcess child = ChildProcess::start(
      {"sh", "-c", "while [ ! -e \"$1\" ]; do sleep 0.01; done; exit 4", "sh", flag.string()});
  CHECK(child.running());
  CHECK_FALSE(child.poll().has_value());
  std::ofstream(flag) << "";
  std::optional<int> status;
  for (int i = 0; i < 1000 && !status; ++i) {
    status = child.poll();
    if (!status) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  CHECK(status == 4);
  CHECK_FALSE(child.running());
  CHECK(child.poll() == 4);  // asked again, the same answer
  CHECK(child.wait() == 4);
  fs::remove_all(dir);
}

TEST_CASE("a child with an input pipe reads what we write, then end-of-file at wait()") {
  const fs::path dir = scratch("pipe");
  const fs::path log = dir / "log";
  // wc -c counts what arrives, and ends only at end-of-file: wait() must close the pipe.
  ChildProcess child = ChildProcess::start({"wc", "-c"}, {log.string()}, ProcessInput::Pipe);
  REQUIRE(child.input() >= 0);
  const std::string bytes(100000, 'x');  // more than a pipe's buffer: wc must be reading
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(child.input(), bytes.data() + done, bytes.size() - done);
    REQUIRE(n > 0);
    done += static_cast<size_t>(n);
  }
  CHECK(child.wait() == 0);
  CHECK(child.input() == -1);
  CHECK(std::stoi(read_file(log)) == 100000);
  // Without a pipe there is no input to write.
  ChildProcess plain = ChildProcess::start({"/bin/true"});
  CHECK(plain.input() == -1);
  CHECK(plain.wait() == 0);
  fs::remove_all(dir);
}

TEST_CASE("the input pipe is not inherited by the next child, so end-of-file still comes") {
  const fs::path dir = scratch("pipe-cloexec");
  ChildProcess reader = ChildProcess::start({"cat"}, {"/dev/null"}, ProcessInput::Pipe);
  // A second child started while the pipe is open: if it held the write end, cat would
  // never see end-of-file and wait() would hang. The second one lives until its own input
  // ends, which the test closes only once the first has ended (or, were the first to hang,
  // until `timeout` ends it 5 s on: then the check of the time fails instead of the suite
  // hanging). It used to be a `sleep 5`, which held the test's output open, so ctest
  // waited out all five seconds every run.
  ChildProcess holder =
      ChildProcess::start({"timeout", "5", "cat"}, {"/dev/null"}, ProcessInput::Pipe);
  const auto start = std::chrono::steady_clock::now();
  CHECK(reader.wait() == 0);
  CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(4));
  CHECK(holder.wait() == 0);  // its input closed: it ends at once, and timeout exits 0
  fs::remove_all(dir);
}

}  // namespace
}  // namespace walk

namespace walk {
namespace {

TEST_CASE("process log: a child's stderr, its last line for a message, removed after") {
  std::string path;
  {
    const ProcessLog log("walk-process-log-test");
    path = log.path();
    REQUIRE_FALSE(path.empty());
    CHECK(std::filesystem::exists(path));
    const std::string long_line(300, 'x');
    CHECK(
        run_process({"sh", "-c", "echo first >&2; echo >&2; echo " + long_line + " >&2; echo >&2"},
                    {path}) == 0);
    CHECK(log.text() == "first\n\n" + long_line + "\n\n");
    CHECK(log.last_line() == std::string(200, 'x') + "...");  // blank lines skipped, cut
    CHECK(run_process({"sh", "-c", "echo 'ffmpeg: No space left on device' >&2; exit 1"}, {path}) ==
          1);
    CHECK(log.last_line() == "ffmpeg: No space left on device");
  }
  CHECK_FALSE(std::filesystem::exists(path));
}

}  // namespace
}  // namespace walk
