#!/usr/bin/env python3
"""What adaptive sampling could save at a cap, against what its stopping rule saves.

Pure Python 3 standard library; pixels through `oiiotool --dumpdata` (image_rmse.py).

    python3 tools/adaptive_oracle.py DIR [--caps 16,32,64,128,256] [--targets 0.01,...]
        [--min-spp 8] [--radius 1] [--floor 0.05]

DIR holds `--noise 0` renders of one still and one seed at 1, 2, 4, ... spp (r_N.exr) and
two reference halves of other seeds (ref_a.exr, ref_b.exr), e.g. for the bench's still:

    R="walk-render still --figure stick --at step:0.5 --size 320x180 -q --noise 0"
    for n in 1 2 4 8 16 32 64 128 256; do $R --spp $n -o DIR/r_$n.exr; done
    $R --spp 512 --seed 1001 -o DIR/ref_a.exr; $R --spp 512 --seed 2001 -o DIR/ref_b.exr

A pixel's first n samples do not depend on how many follow, so r_N holds every pixel's
value after N samples, and a stopping rule can be replayed on them: a pixel stopped at n
keeps r_n's value. The replay decides at n = 2, 4, 8, ... from min-spp on, as
raytrace/renderer.cpp does, with two error estimates:

  halves  the renderer's (raytrace/adaptive.h): at n samples the two halves' difference
          gives the squared error (L(n) - L(n/2))^2, the same number HalfBuffers computes;
  oracle  the pixel's true squared error against the reference, (L(n) - L_ref)^2.

Both are then weighted and windowed as adaptive.h does and stopped at the same target. So
the oracle is the best that any estimate could do with this rule (the window, the
weighting, the powers of two); 'oracle, per pixel' (radius 0) drops the window too: it
knows each pixel's own error, luck included, so no rule that reads samples can match it.

Each replay prints its mean spp, its linear relative RMSE (RMSE of luminance / mean, the
reference's own noise taken out, as walk-render --bench does) and the camera samples it
saves against --noise 0 at the same error (log-log between the powers of two, as the
bench). Camera samples, not rays: the replay does not know a pixel's rays per sample
(sky pixels, which stop first, cost fewer), so compare the rule with the oracle in this
column, and the bench's 'samples' column with it.
"""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from image_rmse import lum, read_rgb  # noqa: E402


def window_mean(values, width, height, radius):
    """adaptive.cpp window_mean(): the mean over the clipped (2r+1)^2 window."""
    if radius == 0:
        return list(values)
    rows = [0.0] * len(values)
    for y in range(height):
        base = y * width
        for x in range(width):
            rows[base + x] = sum(values[base + max(0, x - radius):base + min(width, x + radius + 1)])
    out = [0.0] * len(values)
    for y in range(height):
        y0, y1 = max(0, y - radius), min(height - 1, y + radius)
        for x in range(width):
            x0, x1 = max(0, x - radius), min(width - 1, x + radius)
            s = sum(rows[j * width + x] for j in range(y0, y1 + 1))
            out[y * width + x] = s / ((x1 - x0 + 1) * (y1 - y0 + 1))
    return out


def relative_rmse(image, reference):
    n = len(reference)
    return math.sqrt(sum((a - b) ** 2 for a, b in zip(image, reference)) / n) / (sum(reference) / n)


def replay(levels, reference, width, height, cap, target, min_spp, radius, floor, oracle,
           cap_share=0.0):
    """Each pixel's stopping count under the rule: decided after the passes ending at
    2, 4, 8, ... samples (from min_spp on), as the renderer's 1, 1, 2, 4, ... passes do."""
    count = width * height
    stopped_at = [0] * count  # 0: still sampling
    n = 2
    while n <= cap:
        if n >= min_spp and n < cap:
            now = [levels[stopped_at[i] or n][i] for i in range(count)]
            mean = sum(now) / count
            errors = [0.0] * count
            for i in range(count):
                m = stopped_at[i] or n
                if oracle:
                    e2 = (levels[m][i] - reference[i]) ** 2
                else:
                    e2 = (levels[m][i] - levels[m // 2][i]) ** 2
                scale = max(now[i], floor * mean) * mean
                errors[i] = e2 / scale if scale > 0 else 0.0
            window = window_mean(errors, width, height, radius)
            t2 = target * target
            if cap_share > 0.0:
                # The image's mean squared error at the cap, each sampling pixel's falling
                # as 1/n until then: a pixel well below it gains the image little.
                projected = sum(e * (n / cap if not stopped_at[i] else 1.0)
                                for i, e in enumerate(errors)) / count
                t2 = max(t2, cap_share * projected)
            for i in range(count):
                if not stopped_at[i] and window[i] < t2:
                    stopped_at[i] = n
        n *= 2
    return [m or cap for m in stopped_at]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("dir")
    ap.add_argument("--caps", default="16,32,64,128,256")
    ap.add_argument("--targets", default="0.005,0.007,0.01,0.014,0.02,0.028,0.04")
    ap.add_argument("--min-spp", type=int, default=8)
    ap.add_argument("--radius", type=int, default=1)
    ap.add_argument("--floor", type=float, default=0.05)
    ap.add_argument("--cap-share", type=float, default=0.0)
    ap.add_argument("--estimates", default="halves,oracle,per-pixel")
    args = ap.parse_args()
    caps = [int(c) for c in args.caps.split(",")]
    targets = [float(t) for t in args.targets.split(",")]

    def load(name):
        px, w, h = read_rgb(os.path.join(args.dir, name))
        return lum(px), w, h

    a, width, height = load("ref_a.exr")
    b, _, _ = load("ref_b.exr")
    reference = [0.5 * (x + y) for x, y in zip(a, b)]
    ref_noise = 0.5 * relative_rmse(a, b)
    levels = {}
    n = 1
    while n <= max(caps):
        levels[n], w, h = load(f"r_{n}.exr")
        if (w, h) != (width, height):
            raise SystemExit(f"adaptive_oracle.py: r_{n}.exr is {w}x{h}, ref_a.exr {width}x{height}")
        n *= 2

    def error(image):
        return math.sqrt(max(0.0, relative_rmse(image, reference) ** 2 - ref_noise ** 2))

    ladder = [(n, error(levels[n])) for n in sorted(levels)]
    print(f"reference noise {ref_noise:.4f}; --noise 0: " +
          ", ".join(f"{n} spp {e:.4f}" for n, e in ladder))

    def plain_spp(e):
        """--noise 0's spp at linear error e, log-log between the powers of two."""
        for i, (n, en) in enumerate(ladder):
            if en <= e:
                if i == 0:
                    return float(n)
                n0, e0 = ladder[i - 1]
                f = math.log(e0 / e) / math.log(e0 / en)
                return math.exp(math.log(n0) + f * (math.log(n) - math.log(n0)))
        return None

    print(f"min-spp {args.min_spp}, radius {args.radius}, floor {args.floor}, "
          f"cap share {args.cap_share}")
    print("  cap  estimate            target  mean spp  linear  samples saved at equal linear error")
    kinds = [k for k in [("halves", False, args.radius), ("oracle", True, args.radius),
                         ("oracle, per pixel", True, 0)]
             if k[0].replace("oracle, per pixel", "per-pixel") in args.estimates.split(",")]
    for cap in caps:
        for name, oracle, radius in kinds:
            best = None
            for target in targets:
                stops = replay(levels, reference, width, height, cap, target, args.min_spp,
                               radius, args.floor, oracle, args.cap_share)
                image = [levels[m][i] for i, m in enumerate(stops)]
                spp = sum(stops) / len(stops)
                e = error(image)
                plain = plain_spp(e)
                saved = 100.0 * (1.0 - spp / plain) if plain else float("nan")
                print(f"  {cap:4d}  {name:18s}  {target:6.3f}  {spp:8.1f}  {e:.4f}  {saved:5.0f}%")
                if plain and (best is None or saved > best[1]):
                    best = (target, saved)
            if best:
                print(f"  {cap:4d}  {name:18s}  best: {best[1]:.0f}% at --noise {best[0]}")
        sys.stdout.flush()


if __name__ == "__main__":
    main()
