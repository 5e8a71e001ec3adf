"""Draws the benchmark plots from results.csv (benchmarks/run.sh calls it):
  plot_results.py results.csv PLOT_DIR
time-<family>.png: time against faces, log-log, one panel per operation, a line per tool, over
the generated spheres; ratio-<family>.png: peer / meshpro on the largest generated sphere of each
case, as bars (right of 1: meshpro is faster)."""
import csv
import math
import sys
from collections import OrderedDict, defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

FAMILIES = [("file-formats", "File formats"), ("double", "Double-precision operations"),
            ("exact", "Exact operations"), ("voxel", "Voxel operations")]


def family_of(operation):
    if operation.startswith(("read ", "write ", "build from soup", "whole process")):
        return "file-formats"
    if "(voxel" in operation:
        return "voxel"
    if operation.startswith(("union", "intersection", "difference", "crop", "stitch", "fill a ",
                             "count crossing")):
        return "exact"
    return "double"


def generated(name):
    return name.startswith(("sphere", "quadsphere"))


def main():
    csv_path, out_dir = sys.argv[1], sys.argv[2]
    rows = [r for r in csv.DictReader(open(csv_path)) if r["status"] == "ok" and float(r["median_seconds"]) > 0]
    for slug, title in FAMILIES:
        mine = [r for r in rows if family_of(r["operation"]) == slug and generated(r["input"])]
        operations = list(OrderedDict.fromkeys(r["operation"] for r in mine))
        operations = [op for op in operations if len({r["input"] for r in mine if r["operation"] == op}) >= 2]
        if operations:
            plot_times(out_dir, slug, title, mine, operations)
        plot_ratios(out_dir, slug, title, mine)


def plot_times(out_dir, slug, title, mine, operations):
    columns = min(3, len(operations))
    lines = math.ceil(len(operations) / columns)
    figure, axes = plt.subplots(lines, columns, figsize=(4.2 * columns, 3.3 * lines), squeeze=False)
    for k, operation in enumerate(operations):
        ax = axes[k // columns][k % columns]
        series = defaultdict(list)
        for r in mine:
            if r["operation"] == operation:
                series[r["tool"]].append((int(r["input_faces"]), float(r["median_seconds"])))
        for tool, points in series.items():
            points.sort()
            ax.plot([p[0] for p in points], [p[1] for p in points], marker="o", markersize=3,
                    linewidth=2.2 if tool == "meshpro" else 1.2, label=tool)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_title(operation, fontsize=10)
        ax.set_xlabel("input faces", fontsize=8)
        ax.set_ylabel("seconds (median)", fontsize=8)
        ax.tick_params(labelsize=7)
        ax.grid(True, which="both", alpha=0.25)
        ax.legend(fontsize=6.5)
    for k in range(len(operations), lines * columns):
        axes[k // columns][k % columns].axis("off")
    figure.suptitle(title + ": time against faces (log-log)", fontsize=12)
    figure.tight_layout()
    figure.savefig("%s/time-%s.png" % (out_dir, slug), dpi=90)
    plt.close(figure)


def plot_ratios(out_dir, slug, title, mine):
    """peer / meshpro on the largest generated input of each case."""
    largest = {}
    for r in mine:
        op = r["operation"]
        if op not in largest or int(r["input_faces"]) > largest[op]:
            largest[op] = int(r["input_faces"])
    bars = []
    for op in OrderedDict.fromkeys(r["operation"] for r in mine):
        at = [r for r in mine if r["operation"] == op and int(r["input_faces"]) == largest[op]]
        ours = [r for r in at if r["tool"] == "meshpro"]
        if not ours:
            continue
        for r in at:
            if r["tool"] != "meshpro":
                bars.append(("%s, %s: %s" % (op, r["input"], r["tool"]),
                             float(r["median_seconds"]) / float(ours[0]["median_seconds"])))
    if not bars:
        return
    figure, ax = plt.subplots(figsize=(9, 0.28 * len(bars) + 1.2))
    ax.barh(range(len(bars)), [b[1] for b in bars], color=["#2a7" if b[1] >= 1 else "#c44" for b in bars])
    for k, (_, ratio) in enumerate(bars):
        ax.text(ratio, k, " %.2f" % ratio, va="center", fontsize=6.5)
    ax.set_yticks(range(len(bars)))
    ax.set_yticklabels([b[0] for b in bars], fontsize=7)
    ax.invert_yaxis()
    ax.set_xscale("log")
    ax.axvline(1, color="black", linewidth=0.8)
    ax.set_xlabel("peer time / meshpro time (log; right of 1: meshpro is faster)", fontsize=8)
    ax.tick_params(axis="x", labelsize=7)
    ax.set_title(title + ": peer / meshpro on the largest generated sphere", fontsize=11)
    ax.grid(True, axis="x", which="both", alpha=0.25)
    figure.tight_layout()
    figure.savefig("%s/ratio-%s.png" % (out_dir, slug), dpi=90)
    plt.close(figure)


main()
