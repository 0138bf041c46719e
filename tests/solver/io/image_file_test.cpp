// The one image writer (solver/io/image_file.h): what it writes reads back as the pixels given,
// it refuses to keep a file that does not, and a full disk is one line saying so, with no
// temporary left and the old file kept.
#include "solver/io/image_file.h"

#include <sys/mount.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>
#include <vector>

#include "solver/base/input_error.h"

namespace {

namespace fs = std::filesystem;

fs::path fresh_folder(const std::string& name) {
  fs::path dir = fs::temp_directory_path() / ("walk-image-file-" + std::to_string(getpid())) / name;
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

// The file's pixels as decode_png reads them (checked against an independent decoder,
// Python's zlib, in the case below).
std::vector<std::uint8_t> read_rgb8(const std::string& path, int* width, int* height) {
  const std::string bytes = read_bytes(path);
  const std::optional<walk::PngImage> png = walk::decode_png(bytes);
  REQUIRE(png.has_value());
  *width = png->width;
  *height = png->height;
  REQUIRE(png->channels == 3);
  return png->pixels;
}

}  // namespace

TEST_CASE("image file: a PNG is in place only after commit, and reads back with its text") {
  const fs::path dir = fresh_folder("roundtrip");
  // Every row filter wins somewhere: noise (none), a ramp across (sub), rows repeated (up).
  std::vector<std::uint8_t> rgb = noise(7 * 5 * 3);
  for (int x = 0; x < 7 * 3; ++x) rgb[size_t(x)] = static_cast<std::uint8_t>(10 * x);
  for (int x = 0; x < 7 * 3; ++x) rgb[size_t(7 * 3 * 2 + x)] = rgb[size_t(7 * 3 + x)];
  const walk::PngText text{{"walk:seed", "7"}, {"Description", "a test, with ünïcode bytes"}};
  const std::string png = (dir / "a.png").string();
  auto file = walk::write_checked_png(png, 7, 5, rgb, text);
  CHECK_FALSE(fs::exists(png));  // only the temporary so far
  file->commit();
  int width = 0, height = 0;
  CHECK(read_rgb8(png, &width, &height) == rgb);
  CHECK(width == 7);
  CHECK(height == 5);
  const std::optional<walk::PngImage> back = walk::decode_png(read_bytes(png));
  REQUIRE(back.has_value());
  CHECK(back->text == text);
  CHECK(names_in(dir) == std::vector<std::string>{"a.png"});
  // The bytes are a PNG by the spec: signature, IHDR first (13 bytes: 7 x 5, 8-bit RGB).
  const std::string bytes = read_bytes(png);
  CHECK(bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0);
  CHECK(bytes.compare(12, 4, "IHDR") == 0);
  CHECK(static_cast<unsigned char>(bytes[19]) == 7);
  CHECK(static_cast<unsigned char>(bytes[23]) == 5);
  CHECK(static_cast<unsigned char>(bytes[24]) == 8);
  CHECK(static_cast<unsigned char>(bytes[25]) == 2);
  // An independent decoder agrees: Python's zlib and the spec's five filters.
  if (std::system("python3 -c 'import zlib' 2>/dev/null") == 0) {
    const fs::path script = dir / "decode.py", out = dir / "pixels.bin";
    std::ofstream(script) << R"(import struct, sys, zlib
d = open(sys.argv[1], 'rb').read(); i = 8; idat = b''
while i < len(d):
    n, t = struct.unpack('>I4s', d[i:i + 8])
    if t == b'IHDR': w, h = struct.unpack('>II', d[i + 8:i + 16])
    if t == b'IDAT': idat += d[i + 8:i + 8 + n]
    i += 12 + n
raw = zlib.decompress(idat); s = w * 3; out = bytearray(); prev = bytearray(s)
for y in range(h):
    f = raw[y * (s + 1)]; row = bytearray(raw[y * (s + 1) + 1:(y + 1) * (s + 1)])
    for x in range(s):
        a = row[x - 3] if x >= 3 else 0; b = prev[x]; c = prev[x - 3] if x >= 3 else 0
        if f == 1: row[x] = (row[x] + a) & 255
        elif f == 2: row[x] = (row[x] + b) & 255
        elif f == 3: row[x] = (row[x] + (a + b) // 2) & 255
        elif f == 4:
            p = a + b - c; pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
            row[x] = (row[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
    out += row; prev = row
open(sys.argv[2], 'wb').write(out)
)";
    REQUIRE(std::system(("python3 " + script.string() + " " + png + " " + out.string()).c_str()) ==
            0);
    const std::string independent = read_bytes(out);
    CHECK(std::vector<std::uint8_t>(independent.begin(), independent.end()) == rgb);
    fs::remove(script);
    fs::remove(out);
  }
}

TEST_CASE("image file: a PNG cut short or damaged is Broken, another kind Unsupported") {
  const std::vector<std::uint8_t> rgb = noise(16 * 16 * 3);
  const std::string png = walk::encode_png(16, 16, rgb, {{"k", "v"}});
  walk::PngProblem problem = walk::PngProblem::None;
  REQUIRE(walk::decode_png(png, &problem).has_value());
  CHECK(problem == walk::PngProblem::None);
  for (const size_t keep : {size_t(8), size_t(40), png.size() / 2, png.size() - 1}) {
    INFO("cut to " << keep << " of " << png.size() << " bytes");
    CHECK_FALSE(walk::decode_png(png.substr(0, keep), &problem).has_value());
    CHECK(problem == walk::PngProblem::Broken);
  }
  std::string flipped = png;
  flipped[png.size() / 2] = static_cast<char>(flipped[png.size() / 2] ^ 1);  // a CRC fails
  CHECK_FALSE(walk::decode_png(flipped, &problem).has_value());
  CHECK(problem == walk::PngProblem::Broken);
  // 16 bits a channel: whole, but not this decoder's (the caller may try another).
  std::string deep = png;
  deep[24] = 16;
  CHECK_FALSE(walk::decode_png(deep, &problem).has_value());
  CHECK(problem == walk::PngProblem::Broken);  // its IHDR's CRC no longer matches
  const uLong crc = crc32(0L, reinterpret_cast<const Bytef*>(deep.data() + 12), 17);
  for (int k = 0; k < 4; ++k)
    deep[size_t(29 + k)] = static_cast<char>((crc >> (24 - 8 * k)) & 0xFF);
  CHECK_FALSE(walk::decode_png(deep, &problem).has_value());
  CHECK(problem == walk::PngProblem::Unsupported);
}

TEST_CASE("image file: a file that does not read back is refused, nothing left, the old kept") {
  const fs::path dir = fresh_folder("lossy");
  const std::string png = (dir / "a.png").string();
  std::ofstream(png) << "old";
  const std::string bytes = "not an image";
  try {
    walk::write_checked(png, bytes, [](const std::string& written) {
      return walk::decode_png(read_bytes(written)) ? "" : "the written file does not read back";
    });
    FAIL("a file of text read back as an image");
  } catch (const walk::InputError& e) {
    CHECK(std::string(e.what()) == "cannot write " + png + ": the written file does not read back");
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
  std::string message;
  try {
    walk::write_checked_png(png, 256, 256, rgb);
  } catch (const walk::InputError& e) {
    message = e.what();
  }
  CHECK(message.rfind("no space left writing " + png + " (", 0) == 0);
  CHECK(read_bytes(png) == "old");
  CHECK(names_in(mnt) == std::vector<std::string>{"a.png"});
}
