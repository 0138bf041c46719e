// Adaptive sampling's error estimate and stopping rule, from two half-buffers: each pixel
// keeps its even-numbered and its odd-numbered samples' luminance apart, and the
// difference of the two means measures the error of their average (Dammertz et al. 2010,
// "A Hierarchical Automatic Stopping Condition for Monte Carlo Global Illumination";
// Cycles and RenderMan use the same idea). Unlike the samples' variance, it sees what the
// Sobol' points already cancelled: a sky or a lit patch of ground whose points stratify
// well has two halves that agree after a dozen samples, where its variance still says 1/√n.
//
// One pixel's difference is a single draw of the error, so the rule is taken over a
// small window: a pixel stops when the mean squared relative error of the window around
// it is below the target, so a pixel whose halves agree by chance is not trusted alone.
#pragma once

#include <cstddef>
#include <span>

namespace walk::rt {

// A pixel's luminance sums, its samples split by the parity of their index.
struct HalfBuffers {
  double even_sum = 0.0, odd_sum = 0.0;
  int even = 0, odd = 0;

  void add(int sample_index, double value) {
    if (sample_index % 2 == 0) {
      even_sum += value;
      ++even;
    } else {
      odd_sum += value;
      ++odd;
    }
  }
  int samples() const { return even + odd; }
  // The pixel's estimate, each half weighted by its count.
  double mean() const { return samples() > 0 ? (even_sum + odd_sum) / samples() : 0.0; }
};

// The squared standard error of the pixel's mean. The halves A and B are independent
// means of n_A and n_B samples of variance σ², so E[(A − B)²] = σ² (1/n_A + 1/n_B), and
// the mean of all n = n_A + n_B samples has the squared error σ²/n. (With Sobol' points
// the halves are more alike than independent draws, and so is the estimate, correctly.)
// +infinity until each half has a sample.
double squared_standard_error(const HalfBuffers& h);

// The same relative to the pixel's luminance, or to `floor` where the pixel is darker,
// so near-black pixels (shadow, night sky) are not chased forever.
double relative_squared_error(const HalfBuffers& h, double floor);

// out[p] = the mean of values[q] over the (2·radius + 1)² window around p, clipped to
// the image (a corner pixel averages its in-image neighbours only).
void window_mean(std::span<const double> values, int width, int height, int radius,
                 std::span<double> out);

// The stopping rule's constants, the defaults documented in docs/render.md.
struct StoppingRule {
  double target = 0.01;  // the window's RMS relative standard error to stop at
  int min_samples = 16;  // never before this many samples
  int radius = 1;        // a 3×3 window
  double floor = 0.05;   // luminance below which the error counts as if it were this bright
};

// Marks converged[p] = 1 for every pixel whose window's RMS relative error is below the
// rule's target and that has at least min_samples; a converged pixel stays converged.
// `relative_errors` is scratch space (the pixels' own errors), `window` the windowed ones.
// Returns how many pixels have converged.
size_t update_converged(std::span<const HalfBuffers> pixels, int width, int height,
                      const StoppingRule& rule, std::span<double> relative_errors,
                      std::span<double> window, std::span<unsigned char> converged);

}  // namespace walk::rt
