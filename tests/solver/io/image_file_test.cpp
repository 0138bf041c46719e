// The one image writer (solver/io/image_file.h): what it writes reads back as the pixels given,
// it refuses to keep a file that does not, and a full disk is one line saying so, with no
// temporary left and the old file kept.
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

// PNG's CRC-32 (ISO 3309, as the spec's annex D computes it), to build hostile files.
std::uint32_t crc32_of(std::string_view bytes) {
  std::uint32_t crc = 0xFFFFFFFFu;
  for (const char c : bytes) {
    crc ^= static_cast<std::uint8_t>(c);
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return crc ^ 0xFFFFFFFFu;
}

std::string be32(std::uint32_t v) {
  return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8),
          static_cast<char>(v)};
}

// A chunk: its length, type, data and CRC.
std::string chunk(const std::string& type, const std::string& data) {
  return be32(static_cast<std::uint32_t>(data.size())) + type + data + be32(crc32_of(type + data));
}

// `png` with its IHDR's fields replaced (and the CRC fixed): a file whole but for them.
std::string with_header(const std::string& png, std::uint32_t width, std::uint32_t height,
                        std::uint8_t depth, std::uint8_t colour) {
  const std::string header = be32(width) + be32(height) +
                             std::string{static_cast<char>(depth), static_cast<char>(colour)} +
                             png.substr(26, 3);
  return png.substr(0, 8) + chunk("IHDR", header) + png.substr(33);
}

// The refusal `decode_png` gives for `bytes`: one line, not empty. "" when it decodes.
std::string refusal(const std::string& bytes, bool pixels = true) {
  std::string why;
  const bool decoded = walk::decode_png(bytes, &why, pixels).has_value();
  if (decoded) return "";
  CHECK_FALSE(why.empty());
  CHECK(why.find('\n') == std::string::npos);
  return why;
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

TEST_CASE("image file: a PNG cut short anywhere is refused in one line") {
  const std::vector<std::uint8_t> rgb = noise(16 * 16 * 3);
  const std::string png = walk::encode_png(16, 16, rgb, {{"k", "v"}});
  REQUIRE(refusal(png).empty());
  for (size_t keep = 0; keep < png.size(); ++keep) {
    INFO("cut to " << keep << " of " << png.size() << " bytes");
    CHECK_FALSE(refusal(png.substr(0, keep)).empty());
  }
  // Cut in its pixels, it still says what made it: the header and the text before them.
  const size_t idat = png.find("IDAT");
  const std::string cut = png.substr(0, idat + 100);
  std::string why;
  const std::optional<walk::PngImage> head = walk::decode_png(cut, &why, false);
  REQUIRE(head.has_value());
  CHECK(head->width == 16);
  CHECK(head->text == walk::PngText{{"k", "v"}});
  CHECK(refusal(cut) == "cut short");
}

TEST_CASE("image file: a PNG with a wrong CRC, in any chunk, is refused in one line") {
  const std::string png = walk::encode_png(16, 16, noise(16 * 16 * 3), {{"k", "v"}});
  // The last byte of each chunk's CRC: IHDR's, the text's, IDAT's, IEND's.
  for (const char* type : {"IHDR", "tEXt", "IDAT", "IEND"}) {
    INFO(type);
    const size_t at = png.find(type);
    REQUIRE(at != std::string::npos);
    const size_t crc_end =
        at + 4 +
        (static_cast<std::uint8_t>(png[at - 1]) | static_cast<std::uint8_t>(png[at - 2]) << 8) + 4;
    std::string damaged = png;
    damaged[crc_end - 1] = static_cast<char>(damaged[crc_end - 1] ^ 1);
    CHECK(refusal(damaged) == "invalid chunk checksum");
  }
  // A flipped bit in the pixels' compressed bytes: zlib or the CRC, whichever sees it first.
  std::string flipped = png;
  flipped[png.size() / 2] = static_cast<char>(flipped[png.size() / 2] ^ 1);
  CHECK_FALSE(refusal(flipped).empty());
}

TEST_CASE("image file: huge dimensions are refused in one line before any pixel is allocated") {
  const std::string png = walk::encode_png(16, 16, noise(16 * 16 * 3));
  // More pixels than the largest render, in a file of a few hundred bytes.
  CHECK(refusal(with_header(png, 100000, 100000, 8, 2)) ==
        "100000x100000 pixels, more than 268435456 (16384x16384)");
  // Within that, but more than its bytes could inflate to.
  CHECK(refusal(with_header(png, 16384, 16384, 8, 2)) ==
        "16384x16384 pixels cannot fit in its " + std::to_string(png.size()) + " bytes");
  // PNG's own limit: a side of at most 2^31 - 1.
  CHECK(refusal(with_header(png, 0x80000000u, 1, 8, 2)) == "invalid image width");
  CHECK(refusal(with_header(png, 16, 0, 8, 2)) == "invalid image height");
  // The header alone is still read when the pixels are not asked for.
  CHECK(refusal(with_header(png, 16384, 16384, 8, 2), false).empty());
}

TEST_CASE("image file: not a PNG, or a PNG without IHDR or IEND, is refused in one line") {
  const std::string png = walk::encode_png(4, 4, noise(4 * 4 * 3));
  CHECK(refusal("") == "cut short");
  CHECK(refusal("GIF89a: not a PNG at all, though long enough to be one") == "invalid signature");
  CHECK_FALSE(refusal(png.substr(0, 8) + chunk("IEND", "")).empty());
  const size_t iend = png.find("IEND") - 4;
  CHECK(refusal(png.substr(0, iend)) == "cut short");
  // A bad header field: 16 bits a channel is fine, 7 is not.
  CHECK(refusal(with_header(png, 4, 4, 7, 2)) == "invalid bit depth");
}

TEST_CASE("image file: another kind of PNG (grey, 16-bit, with alpha) reads as 8-bit RGB(A)") {
  // 2 x 1 grey, 16 bits: 0x0000 and 0xFFFF; unfiltered rows, deflate's stored block.
  const std::string raw = std::string("\0", 1) + std::string("\0\0\xff\xff", 4);
  const std::string stored = std::string("\x78\x01\x01", 3) + std::string{5, 0, ~5, ~0} + raw;
  auto adler = [](const std::string& data) {
    std::uint32_t a = 1, b = 0;
    for (const char c : data) a = (a + static_cast<std::uint8_t>(c)) % 65521, b = (b + a) % 65521;
    return b << 16 | a;
  };
  const std::string grey = std::string("\x89PNG\r\n\x1a\n", 8) +
                           chunk("IHDR", be32(2) + be32(1) + std::string{16, 0, 0, 0, 0}) +
                           chunk("IDAT", stored + be32(adler(raw))) + chunk("IEND", "");
  std::string why;
  const std::optional<walk::PngImage> image = walk::decode_png(grey, &why);
  INFO(why);
  REQUIRE(image.has_value());
  CHECK(image->channels == 3);
  CHECK(image->pixels == std::vector<std::uint8_t>{0, 0, 0, 255, 255, 255});
  // Grey with alpha: four channels.
  const std::string ga = with_header(grey, 1, 1, 16, 4);  // 1 pixel of grey 0x0000, alpha 0xFFFF
  const std::optional<walk::PngImage> alpha = walk::decode_png(ga, &why);
  INFO(why);
  REQUIRE(alpha.has_value());
  CHECK(alpha->channels == 4);
  CHECK(alpha->pixels == std::vector<std::uint8_t>{0, 0, 0, 255});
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
