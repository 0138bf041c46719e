// walk-render's outputs when something goes wrong: every output path is checked before the
// work starts, a run's outputs are written all or none, Ctrl-C never replaces a complete
// image with a partial one, stale temporaries of killed runs are removed, and a full disk
// is one line, no temporary left and the old file untouched (issue 16).
#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>
#include <catch2/catch.hpp>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "raytrace/app/image_io.h"
#include "solver/base/input_error.h"
#include "solver/io/process.h"
#include "tests/support/shell_run.h"
#include "tests/support/signal_wait.h"
#include "tests/support/tool_check.h"

namespace fs = std::filesystem;
using walk::rt::read_metadata;

namespace {

const std::string kRender = std::string(WALK_BINARY_DIR) + "/walk-render";
const char* kTiny = " --size 32x18 --spp 1 --noise 0 --steps 1";

using Outcome = walk::testing::ShellRun;
using walk::testing::is_one_line;

Outcome run(const std::string& args, const std::string& env = "") {
  return walk::testing::run_command(env + kRender + " " + args + " -q");
}

fs::path fresh_folder(const std::string& name) {
  return walk::testing::scratch_folder("walk-render-outputs", name);
}

std::string read_bytes(const fs::path& file) {
  return walk::testing::read_text(file);
}

std::vector<std::string> names_in(const fs::path& folder) {
  std::vector<std::string> names;
  for (const auto& entry : fs::recursive_directory_iterator(folder)) {
    names.push_back(fs::relative(entry.path(), folder).string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace

TEST_CASE("a batch of outputs that fails on one leaves none of them") {
  const fs::path folder = fresh_folder("batch");
  walk::rt::Image image;
  image.width = 2, image.height = 1;
  image.color.assign(2, walk::rt::Color(0.5f));
  image.albedo.assign(2, walk::rt::Color(0.5f));
  image.normal.assign(2, walk::rt::Vec3f(0.0f, 1.0f, 0.0f));
  image.depth.assign(2, 1.0f);
  image.samples.assign(2, 1);
  {
    walk::rt::OutputBatch batch;
    batch.add_text((folder / "scene.json").string(), "{}\n");
    batch.add_image((folder / "a.png").string(), image, {}, {});
    CHECK_THROWS_AS(batch.add_image((folder / "missing" / "a.exr").string(), image, {}, {}),
                    walk::InputError);
  }
  CHECK(names_in(folder).empty());  // neither the JSON nor the PNG, nor a temporary
  walk::rt::OutputBatch batch;
  batch.add_text((folder / "scene.json").string(), "{}\n");
  batch.add_image((folder / "a.png").string(), image, {}, {});
  batch.commit();
  CHECK(names_in(folder) == std::vector<std::string>{"a.png", "scene.json"});
}

TEST_CASE("every output is checked before rendering: one line, exit 2, nothing written") {
  const fs::path folder = fresh_folder("check-first");
  const fs::path old_png = folder / "s.png";
  REQUIRE(run("still -o " + old_png.string() + kTiny).status == 0);
  const std::string old_bytes = read_bytes(old_png);
  fs::create_directories(folder / "s.exr");  // the EXR of --format both cannot be written
  const Outcome both = run("still --format both -o " + old_png.string() + kTiny);
  CHECK(both.status == 2);
  CHECK(both.err.find("s.exr") != std::string::npos);
  CHECK(is_one_line(both.err));
  CHECK(read_bytes(old_png) == old_bytes);  // was replaced, though the EXR failed

  const fs::path out = fresh_folder("check-first-out");
  const Outcome dump = run("still --dump-scene " + (out / "none" / "f.json").string() + " -o " +
                           (out / "x.png").string() + kTiny);
  CHECK(dump.status == 2);
  CHECK(dump.err.find("--dump-scene") != std::string::npos);
  CHECK(is_one_line(dump.err));
  CHECK(names_in(out).empty());

  // Found only after every frame had rendered, in two lines.
  const Outcome video =
      run("turntable --turntable-frames 2 --video " + (out / "none" / "t.mp4").string() + " -o " +
          (out / "t").string() + kTiny);
  CHECK(video.status == 2);
  CHECK(video.err.find("--video") != std::string::npos);
  CHECK(video.err.find("none") != std::string::npos);
  CHECK(is_one_line(video.err));
  CHECK((!fs::exists(out / "t") || fs::is_empty(out / "t")));
}

TEST_CASE("Ctrl-C on a still keeps the complete image and writes the partial one beside it") {
  const fs::path folder = fresh_folder("interrupt-beside");
  const fs::path out = folder / "still.png";
  REQUIRE(run("still -o " + out.string() + kTiny).status == 0);
  const std::string complete = read_bytes(out);
  const fs::path err = folder / "err.txt";
  CHECK(walk::test::interrupted_long_still(kRender, out.string(), err.string()) == 130);
  CHECK(read_bytes(out) == complete);
  const auto m = read_metadata((folder / "still.partial.png").string());
  REQUIRE(m.has_value());
  CHECK(m->at("walk:partial") == "1");
  const std::string said = read_bytes(err);
  CHECK(said.find("still.partial.png") != std::string::npos);
  CHECK(is_one_line(said));
}

TEST_CASE("a run into a folder removes stale frame temporaries of killed runs, and only those") {
  const fs::path folder = fresh_folder("stale");
  const std::string args = "sequence --frames 0-1 -o " + folder.string() + kTiny;
  REQUIRE(run(args).status == 0);
  const fs::path stale = folder / ".frame_0001.tmp-a1B2c3D4e5F6.exr";   // a SIGKILL left it
  const fs::path own = folder / ".frame_0000.tmp-Z9y8X7w6V5u4.png";     // a second run's write
  const fs::path theirs = folder / ".frame_0005.tmp-Q9y8X7w6V5u4.png";  // another shard's
  const fs::path other = folder / ".notes.tmp-a1B2c3D4e5F6.txt";        // not ours
  for (const fs::path& p : {stale, own, theirs, other}) std::ofstream(p) << "half a frame";
  // A write in progress holds its temporary under AtomicFile's lock, here this process's,
  // whatever its age; a killed writer's lock is gone, so its temporary is stale at once.
  const int held = ::open(own.c_str(), O_RDONLY), held_too = ::open(theirs.c_str(), O_RDONLY);
  REQUIRE(::flock(held, LOCK_EX) == 0);
  REQUIRE(::flock(held_too, LOCK_EX) == 0);
  fs::last_write_time(own, fs::file_time_type::clock::now() - std::chrono::hours(1));
  REQUIRE(run(args).status == 0);
  CHECK_FALSE(fs::exists(stale));
  CHECK(fs::exists(own));  // even with --resume over its frame, and an hour old
  REQUIRE(run(args + " --resume").status == 0);
  CHECK(fs::exists(own));
  CHECK(fs::exists(theirs));
  CHECK(fs::exists(other));  // not a frame's temporary: never looked at
  // Its writer gone (the lock closed), the next run removes it.
  ::close(held);
  REQUIRE(run(args + " --resume").status == 0);
  CHECK_FALSE(fs::exists(own));
  CHECK(fs::exists(theirs));
  ::close(held_too);
}

namespace {

// A 64 KiB tmpfs mounted in the test's folder, unmounted when done; `mounted` is false
// (and `why` says why) where mounting is not permitted.
struct SmallDisk {
  fs::path root;
  bool mounted = false;
  std::string why;
  explicit SmallDisk(const fs::path& at) : root(at) {
    fs::create_directories(root);
    if (::mount("tmpfs", root.c_str(), "tmpfs", 0, "size=64k") == 0) {
      mounted = true;
    } else {
      why = std::string("cannot mount a tmpfs at ") + root.string() + " (" + std::strerror(errno) +
            "); run as root, or in a container with CAP_SYS_ADMIN";
    }
  }
  ~SmallDisk() {
    if (mounted) ::umount2(root.c_str(), MNT_DETACH);
  }
  SmallDisk(const SmallDisk&) = delete;
  SmallDisk& operator=(const SmallDisk&) = delete;

  // Writes a filler until the disk refuses another byte.
  void fill() const {
    std::ofstream filler(root / "filler", std::ios::binary);
    const std::string block(512, 'x');
    while (filler.write(block.data(), static_cast<std::streamsize>(block.size()))) filler.flush();
    filler.clear();
    const std::string byte(1, 'x');
    while (filler.write(byte.data(), 1) && filler.flush()) {
    }
  }
};

}  // namespace

TEST_CASE("onto a full disk: one line 'no space left writing', no temporary, the old file kept") {
  const fs::path folder = fresh_folder("full");
  SmallDisk disk(folder / "disk");
  if (!disk.mounted) {
    WARN("skipped: " << disk.why);
    return;
  }
  // Old files of every kind, rendered elsewhere and copied onto the small disk.
  const fs::path elsewhere = fresh_folder("full-old");
  REQUIRE(run("still --format both -o " + (elsewhere / "old.png").string() + kTiny).status == 0);
  fs::create_directories(disk.root / "seq");
  for (const char* name : {"old.png", "old.exr"})
    fs::copy_file(elsewhere / "old.png", disk.root / name);
  fs::copy_file(elsewhere / "old.exr", disk.root / "old.exr", fs::copy_options::overwrite_existing);
  fs::copy_file(elsewhere / "old.png", disk.root / "strip.png");
  fs::copy_file(elsewhere / "old.png", disk.root / "seq" / "frame_0000.png");
  std::ofstream(disk.root / "old.mp4") << "an old video";
  disk.fill();
  const std::vector<std::string> before = names_in(disk.root);

  struct Case {
    std::string args, target;
    std::string size = kTiny;
  };
  std::vector<Case> cases = {
      {"still -o " + (disk.root / "old.png").string(), "old.png"},
      {"still -o " + (disk.root / "old.exr").string(), "old.exr"},
      // Two steps hold two poses without a notice on stderr.
      {"strip --poses 2 -o " + (disk.root / "strip.png").string(), "strip.png",
       // two 45 x 58 panels, captioned; the contact sheet's 12 are 13 x 9
       " --size 96x100 --spp 1 --noise 0 --steps 2"},
      {"sequence --frames 0-0 -o " + (disk.root / "seq").string(), "seq/frame_0000.png"},
  };
  if (walk::testing::have_tools({"ffmpeg"}, "ffmpeg")) {
    cases.push_back({"turntable --turntable-frames 2 -o " + (elsewhere / "turn").string() +
                         " --video " + (disk.root / "old.mp4").string(),
                     "old.mp4"});
  }
  for (const Case& c : cases) {
    INFO("walk-render " << c.args);
    const std::string old_bytes = read_bytes(disk.root / c.target);
    const Outcome o = run(c.args + c.size);
    INFO(o.err);
    CHECK(o.status != 0);
    CHECK(o.err.rfind("walk-render: no space left writing ", 0) == 0);
    CHECK(o.err.find(c.target) != std::string::npos);
    CHECK(is_one_line(o.err));
    CHECK(read_bytes(disk.root / c.target) == old_bytes);
    CHECK(names_in(disk.root) == before);  // no temporary left behind
  }
}

TEST_CASE("a job that will not fit in memory is refused before it starts, naming the estimate") {
  const fs::path folder = fresh_folder("memory");
  const std::string cap = "WALK_RENDER_MEMORY_MB=100 ";
  // 16384x16384 needs ~40 GB and died with "internal error: std::bad_alloc".
  const Outcome big = run("still --size 4000x4000 -o " + (folder / "big.exr").string(), cap);
  CHECK(big.status == 2);
  // 16e6 pixels × (140 + 60 adaptive) B, and OpenEXR's 2 MB (run.cpp's measured costs):
  // 3.202 GB, to three figures.
  CHECK(big.err.find("--size 4000x4000 needs about 3.2 GB") != std::string::npos);
  CHECK(big.err.find("0.1 GB available") != std::string::npos);
  CHECK(is_one_line(big.err));
  CHECK(names_in(folder).empty());
  CHECK(run(std::string("still -o ") + (folder / "small.png").string() + kTiny, cap).status == 0);
}

TEST_CASE("the memory estimate covers what a render holds at its peak, with little to spare") {
  // Each kind of job at 1600x1600 (2.6 Mpx): the estimate it is refused with under a 1 MB
  // cap, against the peak resident set of the same job run. The estimate leaves out the
  // program itself and its small libraries (about 12 MB); it was 19 % short for the default
  // adaptive PNG and 65 % over for an EXR before the costs were measured again.
#if defined(__SANITIZE_ADDRESS__)
  // AddressSanitizer's shadow memory and redzones add ~120 MB to every peak: a sanitized
  // build measures the sanitizer, not the renderer (scripts/sanitize.sh).
  WARN("the memory estimate is not compared under AddressSanitizer");
  return;
#endif
  const fs::path folder = fresh_folder("estimate");
  for (const std::string& job : {std::string("-o big.png"), std::string("--noise 0 -o big.png"),
                                 std::string("-o big.exr")}) {
    const std::string args = "still --figure stick --size 1600x1600 --spp 1 --steps 1 " + job;
    INFO(args);
    const Outcome refused = run(args, "WALK_RENDER_MEMORY_MB=1 ");
    REQUIRE(refused.status == 2);
    const size_t at = refused.err.find("needs about ");
    REQUIRE(at != std::string::npos);
    const double estimate_mb = 1000.0 * std::stod(refused.err.substr(at + 12));
    const long peak_kb =
        walk::testing::max_rss_kb(folder, std::string(kRender) + " " + args + " -q");
    REQUIRE(peak_kb > 0);
    const double peak_mb = static_cast<double>(peak_kb) * 1024.0 / 1e6;
    INFO("estimate " << estimate_mb << " MB, peak " << peak_mb << " MB");
    CHECK(estimate_mb >= peak_mb - 24.0);
    CHECK(estimate_mb <= 1.5 * peak_mb);
  }
}

TEST_CASE("an -o the file system refuses is one line and exit 2, not an internal error") {
  const fs::path folder = fresh_folder("long-name");
  const std::string name = (folder / std::string(300, 'a')).string();
  for (const std::string& out : {name + ".png", name + "/x.png", name}) {
    const std::string driver = out == name ? "sequence --frames 0-0" : "still";
    INFO(driver << " -o " << out);
    const Outcome o = run(driver + " -o " + out + kTiny);
    CHECK(o.status == 2);  // was 1: "internal error: filesystem error: status: File name too long"
    CHECK(o.err.find("File name too long") != std::string::npos);
    CHECK(o.err.find("internal error") == std::string::npos);
    CHECK(is_one_line(o.err));
  }
  CHECK(names_in(folder).empty());
}
