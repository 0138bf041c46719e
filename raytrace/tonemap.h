// From linear radiance to display bytes: exposure, the Khronos PBR Neutral tone curve
// (keeps base colours true up to the shoulder, then rolls highlights off to white),
// the sRGB transfer function, and a triangular dither so gradients in the sky do not band.
#pragma once

#include <cstdint>
#include <vector>

#include "raytrace/image.h"

namespace walk::rt {

struct ToneSettings {
  float exposure_ev = 0.0f;  // stops; the image is scaled by 2^ev first
};

Color tone_map(const Color& linear);
float srgb_encode(float linear);  // [0,1] → [0,1]
// RGB, 8 bits a channel, row-major, top row first.
std::vector<uint8_t> to_srgb8(const Image& image, const ToneSettings& settings);

}  // namespace walk::rt
