#include "raytrace/tonemap.h"

#include "raytrace/sampler.h"

namespace walk::rt {

Color tone_map(const Color& linear) {
  constexpr float kStartCompression = 0.8f - 0.04f;
  constexpr float kDesaturation = 0.15f;
  Color c = glm::max(linear, Color(0.0f));
  const float x = std::min(c.r, std::min(c.g, c.b));
  const float offset = x < 0.08f ? x - 6.25f * x * x : 0.04f;
  c -= offset;
  const float peak = max_component(c);
  if (peak < kStartCompression) return c;
  const float d = 1.0f - kStartCompression;
  const float new_peak = 1.0f - d * d / (peak + d - kStartCompression);
  c *= new_peak / peak;
  const float g = 1.0f - 1.0f / (kDesaturation * (peak - new_peak) + 1.0f);
  return glm::mix(c, Color(new_peak), g);
}

float srgb_encode(float v) {
  v = std::clamp(v, 0.0f, 1.0f);
  return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
}

std::vector<uint8_t> to_srgb8(const Image& image, const ToneSettings& settings) {
  const float scale = std::exp2(settings.exposure_ev);
  std::vector<uint8_t> bytes(size_t(image.width) * image.height * 3);
  for (size_t i = 0; i < image.color.size(); ++i) {
    const Color mapped = tone_map(image.color[i] * scale);
    for (int c = 0; c < 3; ++c) {
      // Triangular dither of ±1 code value, the same for a pixel every time.
      const uint64_t h = mix64(i * 3 + c + 0x51ed270b27aa1d5dull);
      const float dither =
          (static_cast<float>(h & 0xffff) + static_cast<float>((h >> 16) & 0xffff)) / 65535.0f -
          1.0f;
      const float v = srgb_encode(mapped[c]) * 255.0f + dither;
      bytes[i * 3 + c] = static_cast<uint8_t>(std::clamp(std::lround(v), 0l, 255l));
    }
  }
  return bytes;
}

}  // namespace walk::rt
