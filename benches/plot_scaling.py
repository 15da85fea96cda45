#!/usr/bin/env python3
"""Log-log SVG of benches/data/scaling.csv (from benches/scaling.sh): CPU
seconds of `amdm solve` against digits (3 modes) and against modes (20
digits), one line per binary.  Standard library only.

Usage: benches/plot_scaling.py benches/data/scaling.csv docs/performance.svg [BINARY ...]
(only the binaries named, when any are)
"""
import csv
import math
import sys

W, H, M = 420, 320, 60  # panel size and margin
COLOURS = ["#0072b2", "#d55e00", "#009e73", "#cc79a7"]


def panel(x0, title, xlabel, curves, xticks, yticks):
    out = [f'<g transform="translate({x0},0)">']
    lx = [math.log10(v) for v in xticks]
    ly = [math.log10(v) for v in yticks]
    def px(x):
        return M + (math.log10(x) - lx[0]) / (lx[-1] - lx[0]) * (W - 2 * M)
    def py(y):
        return H - M - (math.log10(y) - ly[0]) / (ly[-1] - ly[0]) * (H - 2 * M)
    out.append(f'<rect x="{M}" y="{M}" width="{W-2*M}" height="{H-2*M}" fill="none" stroke="black"/>')
    for t in xticks:
        out.append(f'<text x="{px(t):.1f}" y="{H-M+16}" text-anchor="middle">{t:g}</text>')
    for t in yticks:
        out.append(f'<line x1="{M}" x2="{W-M}" y1="{py(t):.1f}" y2="{py(t):.1f}" stroke="#ddd"/>')
        out.append(f'<text x="{M-6}" y="{py(t)+4:.1f}" text-anchor="end">{t:g}</text>')
    out.append(f'<text x="{W/2}" y="{M-20}" text-anchor="middle" font-weight="bold">{title}</text>')
    out.append(f'<text x="{W/2}" y="{H-M+36}" text-anchor="middle">{xlabel}</text>')
    out.append(f'<text transform="translate({M-44},{H/2}) rotate(-90)" text-anchor="middle">CPU seconds (whole process)</text>')
    for i, (name, pts) in enumerate(curves):
        c = COLOURS[i % len(COLOURS)]
        path = " ".join(f"{px(x):.1f},{py(y):.1f}" for x, y in sorted(pts))
        out.append(f'<polyline points="{path}" fill="none" stroke="{c}" stroke-width="2"/>')
        for x, y in pts:
            out.append(f'<circle cx="{px(x):.1f}" cy="{py(y):.1f}" r="3" fill="{c}"/>')
        out.append(f'<text x="{M+10}" y="{M+18+16*i}" fill="{c}">{name}</text>')
    out.append("</g>")
    return out


def main():
    src, dst, only = sys.argv[1], sys.argv[2], set(sys.argv[3:])
    digits, modes = {}, {}
    with open(src) as f:
        for row in csv.DictReader(f):
            if only and row["binary"] not in only:
                continue
            d, m, s = int(row["digits"]), int(row["modes"]), float(row["seconds"])
            if m == 3:
                digits.setdefault(row["binary"], []).append((d, s))
            if d == 20:
                modes.setdefault(row["binary"], []).append((m, s))
    yt = [0.01, 0.1, 1, 10, 100]
    svg = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{2*W}" height="{H}" font-family="sans-serif" font-size="12">',
           '<rect width="100%" height="100%" fill="white"/>']
    svg += panel(0, "cone α = 1/4, 3 modes", "digits", list(digits.items()), [10, 20, 50, 100, 200, 300], yt)
    svg += panel(W, "cone α = 1/4, 20 digits", "modes", list(modes.items()), [3, 6, 12, 24], yt)
    svg.append("</svg>")
    with open(dst, "w") as f:
        f.write("\n".join(svg) + "\n")


if __name__ == "__main__":
    main()
