// image_io's EXR writer, which hands the encoder's bytes straight to the temporary file a
// piece at a time: every value lands bit for bit (read by oiiotool, not by our own
// reader), and the line-block offset table that OpenEXR goes back to fill in when it closes
// the file points at each block (checked from the file's bytes, by the format's layout).
// The text goes under the names other tools read, 8-bit images as half floats, and the
// module brings OpenEXR's few libraries, not OpenImageIO's.
#include <unistd.h>
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "raytrace/app/image_io.h"
#include "raytrace/app/options.h"
#include "solver/base/input_error.h"
#include "solver/io/atomic_file.h"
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

  const walk::testing::ShellRun listing =
      walk::testing::run_command("oiiotool --info -v --dumpdata " + exr.string());
  REQUIRE(listing.status == 0);
  std::istringstream in(listing.out);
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

namespace {

// The shared objects mapped into this process, by file name.
std::set<std::string> mapped_libraries() {
  std::ifstream maps("/proc/self/maps");
  std::set<std::string> names;
  for (std::string line; std::getline(maps, line);) {
    const size_t slash = line.rfind('/');
    if (slash != std::string::npos && line.find(".so", slash) != std::string::npos) {
      names.insert(line.substr(slash + 1));
    }
  }
  return names;
}

}  // namespace

TEST_CASE("an EXR's text is kept under the names other tools read it by") {
  const fs::path folder = fresh_folder("text");
  const fs::path exr = folder / "still.exr";
  walk::rt::write_image(exr.string(), pattern(), {},
                        {{"ImageDescription", "a still of the stick"}, {"walk:frame", "7"}});
  // The description is EXR's standard `comments` attribute, the date its `capDate`, as
  // OpenImageIO stores them (and oiiotool shows them under their TIFF names).
  const std::string bytes = read_bytes(exr);
  CHECK(bytes.find(std::string("comments\0string\0", 16)) != std::string::npos);
  CHECK(bytes.find(std::string("capDate\0string\0", 15)) != std::string::npos);
  const walk::testing::ShellRun info =
      walk::testing::run_in(folder, "oiiotool --info -v still.exr");
  REQUIRE(info.status == 0);
  CHECK(info.out.find("ImageDescription: \"a still of the stick\"") != std::string::npos);
  CHECK(info.out.find("walk:frame: \"7\"") != std::string::npos);
  CHECK(info.out.find("Software: \"walk-render\"") != std::string::npos);
  const size_t date = info.out.find("DateTime: \"");
  REQUIRE(date != std::string::npos);
  int year = 0, month = 0, day = 0, hour = 0, minute = 0, second = 0;
  CHECK(std::sscanf(info.out.c_str() + date, "DateTime: \"%4d:%2d:%2d %2d:%2d:%2d\"", &year, &month,
                    &day, &hour, &minute, &second) == 6);
  CHECK(year >= 2024);
  // Our own reader gives the same names back.
  const auto metadata = walk::rt::read_metadata(exr.string());
  REQUIRE(metadata.has_value());
  CHECK(metadata->at("ImageDescription") == "a still of the stick");
  CHECK(metadata->at("walk:frame") == "7");
  CHECK(metadata->at("Software") == "walk-render");
  CHECK(metadata->count("DateTime") == 1);
  CHECK(metadata->count("comments") == 0);
}

TEST_CASE("8-bit pixels go to EXR as half floats v/255 and read back as the same bytes") {
  const fs::path folder = fresh_folder("bytes");
  const fs::path exr = folder / "bytes.exr";
  // 16 x 16 pixels of three channels: every byte value in every channel.
  const int width = 16, height = 16;
  std::vector<uint8_t> rgb(size_t(width) * height * 3);
  for (size_t i = 0; i < rgb.size(); ++i) rgb[i] = uint8_t((i / 3 + 85 * (i % 3)) % 256);
  walk::rt::write_srgb8(exr.string(), width, height, rgb, {});
  int w = 0, h = 0;
  const auto back = walk::rt::read_srgb8(exr.string(), &w, &h);
  REQUIRE(back.has_value());
  CHECK(w == width);
  CHECK(h == height);
  CHECK(*back == rgb);
  // As another reader sees it: half floats within half's rounding (10 stored bits of
  // mantissa: within 2^-11 of the value, relative) of v/255.
  const walk::testing::ShellRun dump =
      walk::testing::run_in(folder, "oiiotool --info -v --dumpdata bytes.exr");
  REQUIRE(dump.status == 0);
  CHECK(dump.out.find("half openexr") != std::string::npos);
  std::stringstream lines(dump.out);
  int pixels = 0;
  for (std::string line; std::getline(lines, line);) {
    int x = 0, y = 0, used = 0;
    if (std::sscanf(line.c_str(), " Pixel (%d, %d):%n", &x, &y, &used) != 2) continue;
    std::stringstream values(line.substr(size_t(used)));
    for (size_t c = 0; c < 3; ++c) {
      float v = -1.0f;
      values >> v;
      const float want = float(rgb[(size_t(y) * width + size_t(x)) * 3 + c]) / 255.0f;
      INFO("pixel (" << x << ", " << y << ") channel " << c);
      CHECK(std::abs(v - want) <= want * 0x1p-11f);
    }
    ++pixels;
  }
  CHECK(pixels == width * height);
}

TEST_CASE("writing an EXR maps OpenEXR's few libraries, not OpenImageIO's hundreds") {
  // OpenImageIO, which wrote EXRs before, brought some 260 libraries and 0.35-0.4 s of
  // loading into every process that wrote one; OpenEXR's are a handful.
  const std::set<std::string> before = mapped_libraries();
  walk::rt::write_image((fresh_folder("libraries") / "a.exr").string(), pattern(), {}, {});
  const std::set<std::string> after = mapped_libraries();
  const auto has = [&](const std::string& part) {
    return std::any_of(after.begin(), after.end(),
                       [&](const std::string& n) { return n.find(part) != std::string::npos; });
  };
  CHECK(has("walk_image_codec.so"));
  CHECK(has("libOpenEXR-"));
  CHECK_FALSE(has("libOpenImageIO"));
  INFO(before.size() << " libraries before the first EXR, " << after.size() << " after");
  CHECK(after.size() <= before.size() + 12);
}

namespace {

// walk-render --help, as parse_options prints it.
std::string render_help() {
  std::vector<std::string> words{"walk-render", "--help"};
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  std::ostringstream captured;
  std::streambuf* saved = std::cout.rdbuf(captured.rdbuf());
  const auto parsed = walk::rt::parse_options(static_cast<int>(argv.size()), argv.data());
  std::cout.rdbuf(saved);
  CHECK_FALSE(parsed.has_value());
  return captured.str();
}

std::string upper(std::string_view text) {
  std::string out(text);
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

}  // namespace

TEST_CASE("image codecs: each extension and name finds its row, --format both every row") {
  const auto codecs = walk::rt::image_codecs();
  REQUIRE(codecs.size() >= 2);
  std::set<std::string_view> names, extensions;
  for (const walk::rt::ImageCodec& codec : codecs) {
    INFO(codec.name);
    names.insert(codec.name);
    extensions.insert(codec.extension);
    CHECK(&walk::rt::codec_of("out/a" + std::string(codec.extension)) == &codec);
    CHECK(&walk::rt::codec_of("A" + upper(codec.extension)) == &codec);  // any case
    CHECK(walk::rt::codec_named(codec.name) == &codec);
    CHECK(walk::rt::codecs_of_format(codec.name) ==
          std::vector<const walk::rt::ImageCodec*>{&codec});
    // A one-image driver writes the file -o names, and with --format both the others too.
    const std::string path = "out/a" + std::string(codec.extension);
    CHECK(walk::rt::image_paths(path, codec.name) == std::vector<std::string>{path});
    const std::vector<std::string> every = walk::rt::image_paths(path, walk::rt::kEveryFormat);
    REQUIRE(every.size() == codecs.size());
    CHECK(every.front() == path);
    std::set<const walk::rt::ImageCodec*> seen;
    for (const std::string& p : every) seen.insert(&walk::rt::codec_of(p));
    CHECK(seen.size() == codecs.size());
  }
  CHECK(names.size() == codecs.size());
  CHECK(extensions.size() == codecs.size());
  CHECK(walk::rt::codecs_of_format(walk::rt::kEveryFormat).size() == codecs.size());
  CHECK(walk::rt::codec_named(walk::rt::kEveryFormat) == nullptr);
  CHECK(walk::rt::find_codec_of("a.tif") == nullptr);
  try {
    walk::rt::codec_of("a.tif");
    FAIL("a .tif had a codec");
  } catch (const walk::InputError& e) {
    CHECK(std::string(e.what()) == "-o a.tif: unknown image type '.tif' (allowed: .png, .exr)");
  }
}

TEST_CASE("image codecs: --help's --format set and its -o extensions are the table's rows") {
  const std::string help = render_help();
  // "--format TEXT:{png,exr,both}": every codec's name, then both.
  std::string set;
  for (const std::string& name : walk::rt::image_format_names())
    set += (set.empty() ? "" : ",") + name;
  CHECK(set == "png,exr,both");
  CHECK(help.find("{" + set + "}") != std::string::npos);
  // The still's "-o FILE.png|FILE.exr" is written by hand: a codec without a row there, or a
  // row without its codec, fails here.
  const size_t at = help.find("-o FILE.");
  REQUIRE(at != std::string::npos);
  const std::string files = help.substr(at + 3, help.find(' ', at + 3) - at - 3);
  std::string expected;
  for (const walk::rt::ImageCodec& codec : walk::rt::image_codecs()) {
    expected += (expected.empty() ? "FILE" : "|FILE") + std::string(codec.extension);
  }
  CHECK(files == expected);
}

TEST_CASE("image codecs: every row writes its file and reads it back, pixels and text") {
  const fs::path folder = fresh_folder("codecs");
  const int width = 16, height = 8;
  std::vector<uint8_t> rgb(size_t(width) * height * 3);
  for (size_t i = 0; i < rgb.size(); ++i) rgb[i] = uint8_t(i * 7 % 256);
  const walk::rt::Metadata metadata{{"walk:seed", "9"}, {"ImageDescription", "a test"}};
  for (const walk::rt::ImageCodec& codec : walk::rt::image_codecs()) {
    INFO(codec.name);
    const std::string path = (folder / ("a" + std::string(codec.extension))).string();
    codec.write_srgb8(path, width, height, rgb, metadata, walk::Naming::User)->commit();
    CHECK(codec.reads_whole(path));
    int w = 0, h = 0;
    CHECK(codec.read_srgb8(path, &w, &h) == rgb);
    CHECK(w == width);
    CHECK(h == height);
    const auto back = codec.read_metadata(path);
    REQUIRE(back.has_value());
    CHECK(back->at("walk:seed") == "9");
    CHECK(back->at("ImageDescription") == "a test");
    CHECK(back->at("Software") == "walk-render");
    // Cut short, it is not whole, and the top-level readers say so through the row.
    fs::resize_file(path, fs::file_size(path) / 2);
    CHECK_FALSE(codec.reads_whole(path));
    CHECK_FALSE(walk::rt::reads_whole(path));
    const walk::rt::Image image = pattern();
    codec.write_image(path, image, {}, metadata, walk::Naming::User)->commit();
    CHECK(walk::rt::reads_whole(path));
  }
}
