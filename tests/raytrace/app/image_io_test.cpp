// image_io's EXR writer, which hands the encoder's bytes straight to the temporary file a
// piece at a time: every value lands bit for bit (read by oiiotool, not by our own
// reader), and the line-block offset table that OpenEXR goes back to fill in when it closes
// the file points at each block (checked from the file's bytes, by the format's layout).
#include <unistd.h>
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "raytrace/app/image_io.h"
#include "tests/support/shell_run.h"

namespace fs = std::filesystem;

namespace {

fs::path fresh_folder(const std::string& name) {
  return walk::testing::scratch_folder("walk-image-io", name);
}

std::string read_bytes(const fs::path& file) {
  return walk::testing::read_text(file);
}

// 37 x 40: three ZIP line blocks of 16, 16 and 8 lines. Every value a short binary
// fraction (exact in oiiotool's nine decimals), different in every pixel and channel; the
// depth is infinite (a miss) in every seventh pixel.
walk::rt::Image pattern() {
  walk::rt::Image image(37, 40);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const size_t i = size_t(y) * size_t(image.width) + size_t(x);
      const auto fx = float(x), fy = float(y);
      image.color[i] = walk::rt::Color(fx / 8, fy / 4, -(fx + fy));
      image.albedo[i] = walk::rt::Color(fx / 64, fy / 64, 0.5f);
      image.normal[i] = walk::rt::Vec3f(-fx / 32, 1.0f, fy / 32);
      image.depth[i] = i % 7 == 0 ? std::numeric_limits<float>::infinity() : 1 + fx + 100 * fy;
    }
  }
  return image;
}

uint64_t little_endian(const std::string& bytes, size_t at, int size) {
  uint64_t v = 0;
  for (int b = size - 1; b >= 0; --b) v = v << 8 | uint8_t(bytes.at(at + size_t(b)));
  return v;
}

}  // namespace

TEST_CASE("an EXR holds every value written, bit for bit, as another reader reads it") {
  const fs::path folder = fresh_folder("values");
  const fs::path exr = folder / "pattern.exr";
  const walk::rt::Image image = pattern();
  walk::rt::write_image(exr.string(), image, {}, {{"walk:seed", "3"}});
  REQUIRE(walk::rt::reads_whole(exr.string()));

  const fs::path listing = folder / "listing.txt";
  REQUIRE(std::system(("oiiotool --info -v --dumpdata " + exr.string() + " > " + listing.string())
                          .c_str()) == 0);
  std::ifstream in(listing);
  std::string line;
  std::vector<std::string> channels;  // in the order oiiotool prints them
  int pixels = 0;
  while (std::getline(in, line)) {
    if (const size_t at = line.find("channel list: "); at != std::string::npos) {
      std::stringstream list(line.substr(at + 14));
      for (std::string name; std::getline(list >> std::ws, name, ',');) channels.push_back(name);
      continue;
    }
    int x = 0, y = 0, used = 0;
    if (std::sscanf(line.c_str(), " Pixel (%d, %d):%n", &x, &y, &used) != 2) continue;
    REQUIRE(channels.size() == 10);
    const size_t i = size_t(y) * size_t(image.width) + size_t(x);
    const std::map<std::string, float> want = {
        {"R", image.color[i][0]},         {"G", image.color[i][1]},
        {"B", image.color[i][2]},         {"albedo.R", image.albedo[i][0]},
        {"albedo.G", image.albedo[i][1]}, {"albedo.B", image.albedo[i][2]},
        {"normal.X", image.normal[i][0]}, {"normal.Y", image.normal[i][1]},
        {"normal.Z", image.normal[i][2]}, {"Z", image.depth[i]}};
    std::stringstream values(line.substr(size_t(used)));
    for (const std::string& name : channels) {
      std::string text;
      values >> text;
      INFO("pixel (" << x << ", " << y << ") " << name << " = " << text);
      CHECK(std::strtof(text.c_str(), nullptr) == want.at(name));
    }
    ++pixels;
  }
  CHECK(pixels == image.width * image.height);
}

TEST_CASE("an EXR's offset table, filled in last, points at each of its line blocks") {
  const fs::path exr = fresh_folder("offsets") / "pattern.exr";
  const walk::rt::Image image = pattern();
  walk::rt::write_image(exr.string(), image, {}, {});
  const std::string bytes = read_bytes(exr);
  REQUIRE(little_endian(bytes, 0, 4) == 20000630);  // OpenEXR's magic number
  // The header: attributes (name, type, 4-byte size, value) up to an empty name.
  size_t at = 8;
  while (bytes.at(at) != '\0') {
    at = bytes.find('\0', at) + 1;  // the name
    at = bytes.find('\0', at) + 1;  // the type
    at += 4 + little_endian(bytes, at, 4);
  }
  ++at;
  // One 8-byte offset a block of 16 lines; each block is its first line's y, its size, and
  // its compressed lines, the blocks one after another up to the end of the file.
  const size_t blocks = (size_t(image.height) + 15) / 16;
  REQUIRE(blocks == 3);
  std::vector<uint64_t> offsets;
  for (size_t b = 0; b < blocks; ++b) offsets.push_back(little_endian(bytes, at + 8 * b, 8));
  CHECK(offsets[0] == at + 8 * blocks);
  for (size_t b = 0; b < blocks; ++b) {
    INFO("block " << b << " at " << offsets[b]);
    REQUIRE(offsets[b] + 8 <= bytes.size());
    CHECK(little_endian(bytes, offsets[b], 4) == 16 * b);
    const uint64_t end = offsets[b] + 8 + little_endian(bytes, offsets[b] + 4, 4);
    CHECK(end == (b + 1 < blocks ? offsets[b + 1] : bytes.size()));
  }
}
