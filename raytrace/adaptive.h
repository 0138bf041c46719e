// Adaptive sampling's error estimate and stopping rule, from two half-buffers: the
// difference of two half-sized estimates of a pixel measures the error of their average
// (Dammertz et al. 2010, "A Hierarchical Automatic Stopping Condition for Monte Carlo
// Global Illumination"; Cycles and RenderMan use the same idea). Unlike the samples'
// variance, it sees what the Sobol' points cancel: a sky or a lit patch of ground whose
// points stratify well has halves that agree after a dozen samples, where the variance
// still says σ/√n.
//
// The halves must each be as good as the sampler makes n/2 samples: the first and the
// second half of a pixel's first 2^m samples are each a (0, m−1, 2)-net in every 2-D draw
// (sampler.h; the even and the odd samples are not: each is a random half of the net, so
// their difference is plain Monte Carlo noise, several times the real error). So a pixel
// keeps the sum of its first 2^m samples and of those since, and at each doubling of its
// count compares the two; between doublings the estimate is carried forward as 1/n.
//
// One pixel's difference is a single draw of its error, so the rule is taken over a small
// window: a pixel stops when the mean squared relative error of the window around it is
// below the target, and a pixel whose halves agree by chance is not trusted alone.
#pragma once

#include <cstddef>
#include <limits>
#include <span>

namespace walk::rt {

// A pixel's luminance sums for the half-buffer estimate. Samples must arrive in index
// order (the renderer adds them so).
class HalfBuffers {
 public:
  void add(double value) {
    recent_ += value;
    if (++samples_ == 1 || samples_ == 2 * prefix_count_) {
      if (samples_ > 1) {
        const double a = prefix_ / prefix_count_, b = recent_ / prefix_count_;
        difference_squared_ = (a - b) * (a - b);
        estimated_at_ = samples_;
      }
      prefix_ += recent_;
      recent_ = 0.0;
      prefix_count_ = samples_;
    }
  }
  int samples() const { return samples_; }
  double mean() const { return samples_ > 0 ? (prefix_ + recent_) / samples_ : 0.0; }
  // The squared standard error of the pixel's mean. At the doubling from 2^(m−1) to 2^m
  // samples the halves A and B are two estimates of n/2 samples each, so E[(A − B)²] =
  // 2 σ²/(n/2) and the mean of all n has the squared error σ²/n = E[(A − B)²]/4 (for
  // Monte Carlo; Sobol' points do better, so it is an upper bound). After it, it is taken
  // to fall as 1/n until the next doubling measures it again. +infinity before 2 samples.
  double squared_standard_error() const {
    if (estimated_at_ == 0) return std::numeric_limits<double>::infinity();
    return 0.25 * difference_squared_ * estimated_at_ / samples_;
  }

 private:
  double prefix_ = 0.0;  // the first prefix_count_ samples (a power of 2)
  double recent_ = 0.0;  // the samples since
  int prefix_count_ = 0, samples_ = 0;
  double difference_squared_ = 0.0;  // (A − B)² at the last doubling
  int estimated_at_ = 0;             // the sample count at that doubling
};

// The squared error relative to √(L·M), L the pixel's luminance (at least floor·M) and M
// the image's mean: the relative error at the image's mean brightness, weighted for the
// eye elsewhere (sRGB encodes about √L, so an error dL shows as about dL/√L). Brighter
// pixels may keep more absolute noise, darker ones less, down to the floor, so near-black
// pixels are not chased forever. 0 for a black image.
double relative_squared_error(const HalfBuffers& h, double image_mean, double floor);

// The mean of the pixels' luminance.
double image_mean_luminance(std::span<const HalfBuffers> pixels);

// out[p] = the mean of values[q] over the (2·radius + 1)² window around p, clipped to
// the image (a corner pixel averages its in-image neighbours only).
void window_mean(std::span<const double> values, int width, int height, int radius,
                 std::span<double> out);

// The stopping rule's constants, the defaults documented in docs/render.md.
struct StoppingRule {
  double target = 0.01;  // the window's RMS relative standard error to stop at
  int min_samples = 8;   // never before this many samples
  int radius = 1;        // a 3×3 window
  double floor = 0.05;   // × the image's mean luminance: darker pixels count as this bright
  // The sample cap (0: none) and the share of the image's mean squared relative error at
  // the cap below which a window stops even above the target (see projected_error).
  int cap = 0;
  double cap_share = 2.0;
};

// The image's mean squared relative error at the cap, as the halves see it now: a pixel
// still sampling is taken to fall as 1/n until the cap, a stopped one keeps its own.
// +infinity while some pixel has no estimate yet. A low cap keeps the image's error above
// a tight target: the figure's edges and highlights cannot reach it in 16 samples, and
// they hold most of the error. A pixel already well below the error the image will have
// gains it little by going on, so the rule stops a window once it is below
// cap_share × this, even above the target (at high caps the target is the lower bound).
double projected_error(std::span<const HalfBuffers> pixels, std::span<const double> relative_errors,
                       std::span<const unsigned char> converged, int cap);

// Marks converged[p] = 1 for every pixel whose window's RMS relative error is below the
// rule's target (or below cap_share × projected_error) and that has at least min_samples;
// a converged pixel stays converged.
// `relative_errors` is scratch space (the pixels' own errors), `window` the windowed ones.
// Returns how many pixels have converged.
size_t update_converged(std::span<const HalfBuffers> pixels, int width, int height,
                        const StoppingRule& rule, std::span<double> relative_errors,
                        std::span<double> window, std::span<unsigned char> converged);

}  // namespace walk::rt
