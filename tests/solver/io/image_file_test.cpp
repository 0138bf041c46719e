// The one image writer (solver/io/image_file.h): what it writes reads back as the pixels given,
// it refuses to keep a file that does not, and a full disk is one line saying so, with no
// temporary left and the old file kept.
#if WALK_HAVE_IMAGE_FILE
#include "solver/io/image_file.h"

#include <sys/mount.h>
#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "solver/model/input_error.h"

namespace {

namespace fs = std::filesystem;

fs::path fresh_folder(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("walk-image-file-" + std::to_string(getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename());
  std::sort(names.begin(), names.end());
  return names;
}

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Pixels no encoder can shrink much: a 32-bit LCG's high bytes.
std::vector<std::uint8_t> noise(size_t count) {
  std::vector<std::uint8_t> bytes(count);
  std::uint32_t state = 12345;
  for (std::uint8_t& b : bytes) {
    state = state * 1664525u + 1013904223u;
    b = static_cast<std::uint8_t>(state >> 24);
  }
  return bytes;
}

std::vector<std::uint8_t> read_rgb8(const std::string& path, int* width, int* height) {
  auto in = OIIO::ImageInput::open(path);
  REQUIRE(in);
  *width = in->spec().width;
  *height = in->spec().height;
  std::vector<std::uint8_t> rgb(size_t(*width) * size_t(*height) * 3);
  REQUIRE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, rgb.data()));
  return rgb;
}

}  // namespace

TEST_CASE("image file: a PNG and an EXR are in place only after commit, and read back") {
  const fs::path dir = fresh_folder("roundtrip");
  const std::vector<std::uint8_t> rgb = noise(5 * 3 * 3);
  const OIIO::ImageSpec spec(5, 3, 3, OIIO::TypeDesc::UINT8);
  const std::string png = (dir / "a.png").string();
  auto file = walk::write_checked_image(png, "png", spec, OIIO::TypeDesc::UINT8, rgb.data());
  CHECK_FALSE(fs::exists(png));  // only the temporary so far
  file->commit();
  int width = 0, height = 0;
  CHECK(read_rgb8(png, &width, &height) == rgb);
  CHECK(width == 5);
  CHECK(height == 3);

  // EXR keeps floats exactly, whatever order it stores the named channels in.
  OIIO::ImageSpec exr_spec(2, 2, 4, OIIO::TypeDesc::FLOAT);
  exr_spec.channelnames = {"R", "G", "B", "Z"};
  const std::vector<float> values = {0.1f, 0.2f, 0.3f, 7.f, 1e-7f, 2.f, 3.f, 1e5f,
                                     0.f,  0.5f, 1.f,  2.f, 4.f,   5.f, 6.f, 8.f};
  const std::string exr = (dir / "a.exr").string();
  walk::write_checked_image(exr, "exr", exr_spec, OIIO::TypeDesc::FLOAT, values.data())->commit();
  auto in = OIIO::ImageInput::open(exr);
  REQUIRE(in);
  std::vector<float> back(values.size());
  REQUIRE(in->read_image(0, 0, 0, 4, OIIO::TypeDesc::FLOAT, back.data()));
  std::vector<float> by_name(values.size());
  for (int p = 0; p < 4; ++p) {
    for (int c = 0; c < 4; ++c) {
      by_name[size_t(p * 4 + c)] =
          back[size_t(p * 4 + in->spec().channelindex(exr_spec.channelnames[size_t(c)]))];
    }
  }
  CHECK(by_name == values);
  CHECK(names_in(dir) == std::vector<std::string>{"a.exr", "a.png"});
}

TEST_CASE("image file: pixels the file cannot hold are refused, nothing left, the old kept") {
  const fs::path dir = fresh_folder("lossy");
  const std::string png = (dir / "a.png").string();
  std::ofstream(png) << "old";
  // 0.5 has no 8-bit value (127/255 and 128/255 straddle it): the PNG reads back otherwise.
  const std::vector<float> half(4 * 4 * 3, 0.5f);
  const OIIO::ImageSpec spec(4, 4, 3, OIIO::TypeDesc::UINT8);
  try {
    walk::write_checked_image(png, "png", spec, OIIO::TypeDesc::FLOAT, half.data());
    FAIL("a PNG of 0.5 read back as 0.5");
  } catch (const walk::InputError& e) {
    CHECK(std::string(e.what()) ==
          "cannot write " + png + ": the written file reads back with other pixels");
  }
  CHECK(read_bytes(png) == "old");
  CHECK(names_in(dir) == std::vector<std::string>{"a.png"});
}

TEST_CASE("image file: onto a full disk, 'no space left writing', no temporary, old kept") {
  const fs::path dir = fresh_folder("full");
  const fs::path mnt = dir / "mnt";
  fs::create_directories(mnt);
  if (::mount("tmpfs", mnt.c_str(), "tmpfs", 0, "size=64k") != 0) {
    WARN("cannot mount a tmpfs (" << std::strerror(errno) << "); skipped");
    return;
  }
  struct Unmount {
    const fs::path& at;
    ~Unmount() { ::umount2(at.c_str(), MNT_DETACH); }
  } unmount{mnt};
  const std::string png = (mnt / "a.png").string();
  std::ofstream(png) << "old";
  // 192 kB of noise: its PNG is larger than the whole disk.
  const std::vector<std::uint8_t> rgb = noise(256 * 256 * 3);
  const OIIO::ImageSpec spec(256, 256, 3, OIIO::TypeDesc::UINT8);
  std::string message;
  try {
    walk::write_checked_image(png, "png", spec, OIIO::TypeDesc::UINT8, rgb.data());
  } catch (const walk::InputError& e) {
    message = e.what();
  }
  CHECK(message.rfind("no space left writing " + png + " (", 0) == 0);
  CHECK(read_bytes(png) == "old");
  CHECK(names_in(mnt) == std::vector<std::string>{"a.png"});
}
#endif
