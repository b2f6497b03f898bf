#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-3.0-or-later
# Copyright (c) 2026 Shape_interpolation contributors
"""Plots the error envelopes written by `table1 --envelopes FILE.csv` (paper Figs. 7-9).

    plot_envelopes.py ENVELOPES.csv OUTPUT_DIR

Writes OUTPUT_DIR/envelope_edge.svg (edge-length error: max, 99.9 %, 99 %),
envelope_dihedral.svg (dihedral error, same quantiles), envelope_edge_p99.svg and
envelope_dihedral_p99.svg (the 99 % curves alone) and envelope_volume.svg (signed volume
error), each against t, one colour per method. Plain SVG, no plotting library.
"""

import csv
import os
import sys

COLOURS = ["#d62728", "#1f77b4", "#7f7f7f", "#2ca02c", "#9467bd"]
DASHES = {"max": "", "p999": "6,3", "p99": "2,2"}
WIDTH, HEIGHT, LEFT, RIGHT, TOP, BOTTOM = 720, 420, 70, 210, 40, 50


def read(path):
    methods = {}
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            methods.setdefault(row["method"], []).append({k: float(v) for k, v in row.items() if k != "method"})
    return methods


def nice_ceiling(value):
    if value <= 0:
        return 1.0
    scale = 10 ** len(str(int(value))) if value >= 1 else 1.0
    while scale / 10 >= value:
        scale /= 10
    for step in (0.1, 0.2, 0.25, 0.5, 1.0):
        if step * scale >= value:
            return step * scale
    return scale


def plot(methods, series, title, unit, scale, path, symmetric=False):
    values = [abs(r[key]) * scale for rows in methods.values() for r in rows for key, _ in series]
    top = nice_ceiling(max(values) if values else 1.0)
    bottom = -top if symmetric else 0.0
    plot_w, plot_h = WIDTH - LEFT - RIGHT, HEIGHT - TOP - BOTTOM

    def x_of(t):
        return LEFT + t * plot_w

    def y_of(v):
        return TOP + (top - v) / (top - bottom) * plot_h

    out = ['<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" viewBox="0 0 %d %d" '
           'font-family="sans-serif" font-size="12">' % (WIDTH, HEIGHT, WIDTH, HEIGHT),
           '<rect width="100%" height="100%" fill="white"/>',
           '<text x="%d" y="22" font-size="15">%s</text>' % (LEFT, title)]
    for i in range(5):
        v = bottom + (top - bottom) * i / 4
        y = y_of(v)
        out.append('<line x1="%d" y1="%.1f" x2="%d" y2="%.1f" stroke="#ddd"/>' % (LEFT, y, LEFT + plot_w, y))
        out.append('<text x="%d" y="%.1f" text-anchor="end">%g</text>' % (LEFT - 6, y + 4, round(v, 6)))
    for i in range(6):
        t = i / 5
        out.append('<text x="%.1f" y="%d" text-anchor="middle">%g</text>' % (x_of(t), TOP + plot_h + 18, t))
    out.append('<text x="%.1f" y="%d" text-anchor="middle">t</text>' % (LEFT + plot_w / 2, HEIGHT - 8))
    out.append('<text x="16" y="%.1f" transform="rotate(-90 16 %.1f)" text-anchor="middle">%s</text>'
               % (TOP + plot_h / 2, TOP + plot_h / 2, unit))
    out.append('<rect x="%d" y="%d" width="%d" height="%d" fill="none" stroke="black"/>' % (LEFT, TOP, plot_w, plot_h))
    legend_y = TOP + 10
    for colour, (method, rows) in zip(COLOURS, methods.items()):
        for key, label in series:
            points = " ".join("%.1f,%.1f" % (x_of(r["t"]), y_of(r[key] * scale)) for r in rows)
            dash = DASHES.get(label, "") if len(series) > 1 else ""
            out.append('<polyline points="%s" fill="none" stroke="%s" stroke-width="1.6"%s/>'
                       % (points, colour, ' stroke-dasharray="%s"' % dash if dash else ""))
        out.append('<line x1="%d" y1="%d" x2="%d" y2="%d" stroke="%s" stroke-width="3"/>'
                   % (WIDTH - RIGHT + 12, legend_y, WIDTH - RIGHT + 32, legend_y, colour))
        out.append('<text x="%d" y="%d">%s</text>' % (WIDTH - RIGHT + 38, legend_y + 4, method))
        legend_y += 18
    if len(series) > 1:
        legend_y += 8
        for key, label in series:
            dash = DASHES.get(label, "")
            out.append('<line x1="%d" y1="%d" x2="%d" y2="%d" stroke="black"%s/>'
                       % (WIDTH - RIGHT + 12, legend_y, WIDTH - RIGHT + 32, legend_y,
                          ' stroke-dasharray="%s"' % dash if dash else ""))
            out.append('<text x="%d" y="%d">%s</text>' % (WIDTH - RIGHT + 38, legend_y + 4,
                                                          {"max": "max", "p999": "99.9 %", "p99": "99 %"}[label]))
            legend_y += 18
    out.append("</svg>")
    with open(path, "w") as f:
        f.write("\n".join(out) + "\n")


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    methods = read(sys.argv[1])
    os.makedirs(sys.argv[2], exist_ok=True)
    quantiles = lambda prefix: [(prefix + "_max", "max"), (prefix + "_p999", "p999"), (prefix + "_p99", "p99")]
    edge = [(k.replace("_deg", ""), label) for k, label in quantiles("edge")]
    dihedral = [(k + "_deg", label) for k, label in quantiles("dihedral")]
    plot(methods, edge, "Edge-length error (Fig. 7)", "relative error %", 100,
         os.path.join(sys.argv[2], "envelope_edge.svg"))
    plot(methods, dihedral, "Dihedral-angle error (Fig. 8)", "degrees", 1,
         os.path.join(sys.argv[2], "envelope_dihedral.svg"))
    plot(methods, [("edge_p99", "p99")], "Edge-length error, 99 % of the edges", "relative error %", 100,
         os.path.join(sys.argv[2], "envelope_edge_p99.svg"))
    plot(methods, [("dihedral_p99_deg", "p99")], "Dihedral-angle error, 99 % of the edges", "degrees", 1,
         os.path.join(sys.argv[2], "envelope_dihedral_p99.svg"))
    plot(methods, [("volume_relative", "volume")], "Volume error (Fig. 9)", "relative error %", 100,
         os.path.join(sys.argv[2], "envelope_volume.svg"), symmetric=True)


if __name__ == "__main__":
    main()
