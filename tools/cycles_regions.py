#!/usr/bin/env python3
"""walk-render against Cycles region by region: the mean luminance of each region of the
picture in both renders, and their ratio (docs/cycles.md, "Materials").

    python3 tools/cycles_regions.py WALK.exr CYCLES.exr [CYCLES2.exr ...]
    python3 tools/cycles_regions.py --regions WALK.exr BASE.exr OTHER.exr [OTHER2.exr ...]

WALK.exr is a converged walk-render EXR (its layers name the regions); each CYCLES.exr a
converged Cycles render of the same scene (tools/cycles_scene.py --exr). Each ratio is that
column's image over the first image (CYCLES / WALK). With --regions the regions come from
WALK.exr's layers and the first image is BASE.exr (its RGB only), so `--regions wr.exr
cy.exr wr.exr wr_unbiased.exr` gives walk-render's default and --unbiased over Cycles'.
Regions, from walk-render's first-hit layers:
  sky          Z = +inf (nothing hit)
  figure       hit, normal not straight up (the ground's normal is exactly +y)
  ground       the ground nearer than 1.5x the median ground distance, lit
  shadow       that near ground darker than half its median luminance
  far ground   the ground beyond 1.5x the median ground distance
Pure Python 3 standard library; pixels through `oiiotool --dumpdata` (openimageio-tools).
"""
import math
import os
import subprocess
import sys
import tempfile

W = (0.2126, 0.7152, 0.0722)


def channels(path, names):
    """The named channels of every pixel, row-major, as tuples."""
    with tempfile.TemporaryDirectory() as tmp:
        picked = os.path.join(tmp, "picked.tif")  # EXR would sort the channels by name
        subprocess.run(["oiiotool", path, "--ch", ",".join(names), "-o", picked], check=True)
        out = subprocess.run(["oiiotool", "--dumpdata", "--info", picked],
                             check=True, capture_output=True, text=True).stdout
    px = []
    for line in out.splitlines():
        line = line.strip()
        if line.startswith("Pixel ("):
            vals = line.split("):", 1)[1].split()
            px.append(tuple(float(v) for v in vals[:len(names)]))
    if not px:
        raise SystemExit(f"cycles_regions.py: no pixels read from {path}")
    return px


def luminance(p):
    return W[0] * p[0] + W[1] * p[1] + W[2] * p[2]


def regions(walk_exr):
    layers = channels(walk_exr, ["R", "G", "B", "normal.Y", "Z"])
    ground = [i for i, p in enumerate(layers) if math.isfinite(p[4]) and p[3] > 0.9999]
    depths = sorted(layers[i][4] for i in ground)
    far = 1.5 * depths[len(depths) // 2]
    near = [i for i in ground if layers[i][4] <= far]
    lum = sorted(luminance(layers[i]) for i in near)
    dark = 0.5 * lum[len(lum) // 2]
    label = {}
    for i, p in enumerate(layers):
        if not math.isfinite(p[4]):
            label[i] = "sky"
        elif p[3] <= 0.9999:
            label[i] = "figure"
        elif p[4] > far:
            label[i] = "far ground"
        else:
            label[i] = "shadow" if luminance(p) < dark else "ground"
    return label, layers


def main():
    args = sys.argv[1:]
    if args[:1] == ["--regions"]:
        if len(args) < 4:
            raise SystemExit(__doc__)
        label, _ = regions(args[1])
        base_name, walk = args[2], channels(args[2], ["R", "G", "B"])
        paths = args[3:]
    else:
        if len(args) < 2:
            raise SystemExit(__doc__)
        label, walk = regions(args[0])
        base_name, paths = "walk-render", args[1:]
    others = [(path, channels(path, ["R", "G", "B"])) for path in paths]
    names = ["ground", "shadow", "far ground", "sky", "figure"]
    print(f"| region | pixels | {base_name} | " +
          " | ".join(f"{p} | ratio | median pixel diff" for p, _ in others) + " |")
    print("|---|---|---|" + "---|---|---|" * len(others))
    for name in names:
        idx = [i for i, r in label.items() if r == name]
        if not idx:
            continue
        w = sum(luminance(walk[i]) for i in idx) / len(idx)
        row = f"| {name} | {len(idx)} | {w:.4f} |"
        for _, px in others:
            c = sum(luminance(px[i]) for i in idx) / len(idx)
            # Per pixel: |this / the first image - 1|, its median over the region (noise
            # of both references included).
            diffs = sorted(abs(luminance(px[i]) / max(luminance(walk[i]), 1e-9) - 1.0)
                           for i in idx)
            row += f" {c:.4f} | {c / w:.4f} | {100 * diffs[len(diffs) // 2]:.1f} % |"
        print(row)


if __name__ == "__main__":
    main()
