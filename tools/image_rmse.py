#!/usr/bin/env python3
"""Noise of walk-render and Cycles renders, each against its own converged reference.

Pure Python 3 standard library; pixels are read through OpenImageIO's `oiiotool
--dumpdata` (openimageio-tools), images written as PPM and turned into PNG by oiiotool.

    python3 tools/image_rmse.py RUNS.tsv [--side-by-side OUT.png] [--target 0.01]

RUNS.tsv, tab separated, one render a line (a header line starting with '#' is skipped):
    renderer  kind  samples  seconds  seconds_total  exr
kind is `rung` (a ladder rung) or `ref` (one of two independent halves of the
reference, different seeds). The reference is the mean of the halves; its own noise,
RMSE(half_a - half_b) / 2, is subtracted in quadrature from every rung's error (as
walk-render --bench does).

Relative RMSE = RMSE of luminance (Rec. 709 weights) / mean luminance of the reference:
  lin   on linear EXR radiance;
  disp  on displayed 8-bit sRGB values (code values / 255) after ONE display transform for
        both renderers: walk-render's PNG curve (Khronos PBR Neutral, sRGB, no dither);
  own   on the display transform each renderer's PNG uses: walk-render PBR Neutral,
        Cycles 'Standard' (sRGB, clipped at 1, no tone curve).
Time to TARGET: log-log interpolation of error against seconds between the rungs that
bracket it (extrapolated from the last two rungs when none does, and then marked so).
"""
import argparse
import math
import os
import subprocess
import sys
import tempfile

W = (0.2126, 0.7152, 0.0722)


def read_rgb(path):
    """Linear RGB floats of an image, row-major, top row first, and (width, height)."""
    info = subprocess.run(["oiiotool", "--info", "-v", path], check=True,
                          capture_output=True, text=True).stdout
    if "channel list: R, G, B" not in info:
        raise SystemExit(f"image_rmse.py: {path} does not start with channels R, G, B")
    out = subprocess.run(["oiiotool", "--dumpdata", "--info", path],
                         check=True, capture_output=True, text=True).stdout
    px, width, height = [], 0, 0
    for line in out.splitlines():
        line = line.strip()
        if line.startswith("Pixel ("):
            head, vals = line.split("):", 1)
            x, y = head[7:].split(",")
            width, height = max(width, int(x) + 1), max(height, int(y) + 1)
            px.extend(float(v) for v in vals.split()[:3])
    if not px:
        raise SystemExit(f"image_rmse.py: no pixels read from {path}")
    return px, width, height


def srgb_encode(v):
    v = min(max(v, 0.0), 1.0)
    return 12.92 * v if v <= 0.0031308 else 1.055 * v ** (1 / 2.4) - 0.055


def pbr_neutral(r, g, b):
    """raytrace/tonemap.cpp tone_map(), the Khronos PBR Neutral curve."""
    start, desat = 0.8 - 0.04, 0.15
    r, g, b = max(r, 0.0), max(g, 0.0), max(b, 0.0)
    x = min(r, g, b)
    off = x - 6.25 * x * x if x < 0.08 else 0.04
    r, g, b = r - off, g - off, b - off
    peak = max(r, g, b)
    if peak < start:
        return r, g, b
    d = 1.0 - start
    new_peak = 1.0 - d * d / (peak + d - start)
    s = new_peak / peak
    r, g, b = r * s, g * s, b * s
    k = 1.0 - 1.0 / (desat * (peak - new_peak) + 1.0)
    return (r + (new_peak - r) * k, g + (new_peak - g) * k, b + (new_peak - b) * k)


def display(px, transform):
    """8-bit code values / 255 of each channel."""
    out = []
    for i in range(0, len(px), 3):
        r, g, b = px[i], px[i + 1], px[i + 2]
        if transform == "neutral":
            r, g, b = pbr_neutral(r, g, b)
        out.extend(round(srgb_encode(c) * 255.0) / 255.0 for c in (r, g, b))
    return out


def lum(px):
    return [W[0] * px[i] + W[1] * px[i + 1] + W[2] * px[i + 2] for i in range(0, len(px), 3)]


def mse(a, b):
    return sum((x - y) ** 2 for x, y in zip(a, b)) / len(a)


class Reference:
    def __init__(self, halves, own_transform):
        (a, w, h), (b, _, _) = halves
        self.width, self.height = w, h
        self.linear = [(x + y) / 2 for x, y in zip(a, b)]
        self.own_transform = own_transform
        self.lum = {}
        self.noise2 = {}
        self.mean = {}
        for mode in ("lin", "disp", "own"):
            ha, hb, ref = self.prepare(a, mode), self.prepare(b, mode), self.prepare(self.linear, mode)
            self.lum[mode] = lum(ref)
            self.noise2[mode] = mse(lum(ha), lum(hb)) / 4.0  # the mean of two halves
            self.mean[mode] = sum(self.lum[mode]) / len(self.lum[mode])

    def prepare(self, px, mode):
        if mode == "lin":
            return px
        return display(px, "neutral" if mode == "disp" else self.own_transform)

    def rel_rmse(self, px, mode):
        e2 = mse(lum(self.prepare(px, mode)), self.lum[mode]) - self.noise2[mode]
        return math.sqrt(max(e2, 0.0)) / self.mean[mode]

    def ref_rel_rmse(self, mode):
        return math.sqrt(self.noise2[mode]) / self.mean[mode]


def time_to(target, rungs):
    """rungs: [(seconds, error)] by samples. Log-log interpolation; (t, extrapolated?)."""
    pts = [(t, e) for t, e in rungs if t > 0 and e > 0]
    for (t0, e0), (t1, e1) in zip(pts, pts[1:]):
        if (e0 - target) * (e1 - target) <= 0 and e0 != e1:
            f = (math.log(target) - math.log(e0)) / (math.log(e1) - math.log(e0))
            return math.exp(math.log(t0) + f * (math.log(t1) - math.log(t0))), False
    if len(pts) >= 2:
        (t0, e0), (t1, e1) = pts[-2], pts[-1]
        if e0 > e1 > target or target > e0 > e1:
            f = (math.log(target) - math.log(e0)) / (math.log(e1) - math.log(e0))
            return math.exp(math.log(t0) + f * (math.log(t1) - math.log(t0))), True
    return float("nan"), True


def write_ppm(path, width, height, codes):
    with open(path, "wb") as f:
        f.write(b"P6\n%d %d\n255\n" % (width, height))
        f.write(bytes(max(0, min(255, round(c * 255))) for c in codes))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("runs")
    ap.add_argument("--side-by-side", default="")
    ap.add_argument("--target", type=float, default=0.01)
    ap.add_argument("--rows", default="", help="A-B: measure rows A..B-1 only (top row 0)")
    args = ap.parse_args()
    global read_rgb
    if args.rows:
        r0, r1 = (int(v) for v in args.rows.split("-"))
        full_read = read_rgb
        def read_rgb(path):
            px, w, h = full_read(path)
            return px[3 * w * r0:3 * w * min(r1, h)], w, min(r1, h) - r0
        print(f"rows {r0} to {r1 - 1} only")
    rows = []
    with open(args.runs) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            r, kind, spp, sec, total, exr = line.rstrip("\n").split("\t")
            rows.append(dict(renderer=r, kind=kind, spp=int(spp), sec=float(sec),
                             total=float(total), exr=exr))
    renderers = []
    for r in rows:
        if r["renderer"] not in renderers:
            renderers.append(r["renderer"])
    own = {"walk-render": "neutral", "walk-render-unbiased": "neutral"}
    refs, results = {}, {}
    for name in renderers:
        halves = [read_rgb(r["exr"]) for r in rows if r["renderer"] == name and r["kind"] == "ref"]
        if len(halves) != 2:
            raise SystemExit(f"image_rmse.py: {name} needs exactly two ref halves")
        ref = Reference(halves, own.get(name, "standard"))
        refs[name] = ref
        res = []
        for r in rows:
            if r["renderer"] == name and r["kind"] == "rung":
                px, _, _ = read_rgb(r["exr"])
                res.append((r, {m: ref.rel_rmse(px, m) for m in ("lin", "disp", "own")}, px))
        results[name] = res

    print(f"{'renderer':<22} {'spp':>6} {'render s':>9} {'total s':>8} {'lin':>8} {'disp':>8} {'own':>8}")
    for name in renderers:
        ref = refs[name]
        for r, e, _ in results[name]:
            label = name + (" (OIDN)" if "oidn" in r["exr"] else "")
            print(f"{label:<22} {r['spp']:>6} {r['sec']:>9.3f} {r['total']:>8.3f} "
                  f"{100*e['lin']:>7.2f}% {100*e['disp']:>7.2f}% {100*e['own']:>7.2f}%")
        refs_rows = [r for r in rows if r["renderer"] == name and r["kind"] == "ref"]
        print(f"{name + ' reference':<22} {sum(r['spp'] for r in refs_rows):>6} "
              f"{sum(r['sec'] for r in refs_rows):>9.3f} {sum(r['total'] for r in refs_rows):>8.3f} "
              f"{100*ref.ref_rel_rmse('lin'):>7.2f}% {100*ref.ref_rel_rmse('disp'):>7.2f}% "
              f"{100*ref.ref_rel_rmse('own'):>7.2f}%   (its own noise, subtracted above)")
        print(f"{name + ' mean lum':<22} linear {ref.mean['lin']:.5f}, displayed {ref.mean['disp']:.5f}")
    print()
    print(f"time to {100*args.target:g}% relative RMSE (log-log interpolation; * = extrapolated):")
    times = {}
    for mode in ("lin", "disp", "own"):
        for clock in ("sec", "total", "spp"):
            for name in renderers:
                rungs = [(r[clock], e[mode]) for r, e, _ in results[name] if "oidn" not in r["exr"]]
                times[(name, mode, clock)] = time_to(args.target, rungs)
    for mode in ("lin", "disp", "own"):
        # Samples as well as seconds: the load changes between rungs, the samples don't.
        for clock, what in (("sec", "render (Cycles: sampling only)"), ("total", "render incl. scene sync"),
                            ("spp", "samples per pixel")):
            cells = []
            for name in renderers:
                t, x = times[(name, mode, clock)]
                unit = " spp" if clock == "spp" else " s"
                cells.append(f"{name} {t:.3f}{unit}{'*' if x else ''}")
            # Every pair, later over earlier: with walk-render, walk-render-unbiased, cycles
            # that is the price of unbiasedness and the lead over Cycles both ways.
            ratios = []
            for i, a in enumerate(renderers):
                for b in renderers[i + 1:]:
                    ta, tb = times[(a, mode, clock)][0], times[(b, mode, clock)][0]
                    ratios.append(f"{b}/{a} = {tb / ta:.2f}x")
            ratio = ("  ratio " + ", ".join(ratios)) if ratios else ""
            print(f"  {mode:<4} {what:<31} " + ", ".join(cells) + ratio)

    # The bias itself: walk-render's rungs against the unbiased reference (the truth up to
    # its own noise, which is subtracted) instead of their own. A biased render's error
    # then stops falling at the bias; the time to the target is the honest one.
    truth = "walk-render-unbiased"
    if truth in refs:
        print()
        print(f"against {truth}'s reference (the bias counted; lin, disp):")
        for name in renderers:
            if not name.startswith("walk-render"):
                continue
            errs = {m: [] for m in ("lin", "disp")}
            for r, _, px in results[name]:
                for m in errs:
                    errs[m].append((r, refs[truth].rel_rmse(px, m)))
            own_ref = refs[name]
            # rel_rmse subtracts the unbiased reference's noise; take this one's off too.
            bias = {m: math.sqrt(max(refs[truth].rel_rmse(own_ref.linear, m) ** 2 -
                                     own_ref.ref_rel_rmse(m) ** 2, 0.0)) for m in errs}
            print(f"  {name:<22} rungs " + " ".join(
                f"{r['spp']}:{100*e:.2f}%/{100*d:.2f}%"
                for (r, e), (_, d) in zip(errs["lin"], errs["disp"])))
            print(f"  {name:<22} bias (its reference against the unbiased one, both references' "
                  f"noise subtracted): lin {100*bias['lin']:.2f}%, disp {100*bias['disp']:.2f}%; "
                  f"mean lum {own_ref.mean['lin'] / refs[truth].mean['lin']:.5f} of the unbiased")
            for m in errs:
                t, x = time_to(args.target, [(r["sec"], e) for r, e in errs[m]])
                print(f"  {name:<22} {m} time to {100*args.target:g}%: {t:.3f} s{'*' if x else ''}")

    if args.side_by_side:
        tmp = tempfile.mkdtemp()
        tiles = []
        for k, name in enumerate(renderers):
            ref = refs[name]
            path = os.path.join(tmp, f"ref{k}.ppm")
            write_ppm(path, ref.width, ref.height, display(ref.linear, "neutral"))
            tiles.append(path)
        low = []
        for k, name in enumerate(renderers):
            cands = [x for x in results[name] if "oidn" not in x[0]["exr"] and x[0]["spp"] == 16]
            if cands:
                path = os.path.join(tmp, f"low{k}.ppm")
                write_ppm(path, refs[name].width, refs[name].height, display(cands[0][2], "neutral"))
                low.append(path)
        files = tiles + (low if len(low) == len(tiles) else [])
        cmd = ["oiiotool"] + files + ["--mosaic:pad=4", f"{len(tiles)}x{len(files) // len(tiles)}",
                                      "-o", args.side_by_side]
        subprocess.run(cmd, check=True)
        print(f"\nside by side: {args.side_by_side} (top: the references of "
              f"{', '.join(renderers)}; bottom: their 16-sample rungs; both through walk-render's "
              f"PBR Neutral display transform)")


if __name__ == "__main__":
    main()
