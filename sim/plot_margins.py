#!/usr/bin/python3
"""Plots the constraint margins of `mtmr simulate` over time.

Usage:
  plot_margins.py CSV PREFIX

Reads CSV (margins.csv: a time column, then one column per task constraint
"TASK/KIND ENDS", empty while the task does not exist, then "separation") and
writes PREFIX.png and PREFIX.svg: one panel per task, one line per
constraint, the zero line marking where a constraint breaks.  Sight margins
are clipped to [-100, 100] m for readability.  The same CSV gives the same
bytes (fixed SVG hash salt, no dates or versions in the metadata); each file
goes to a temporary name first and is renamed into place.

Exit status: 0 success, 2 bad arguments or CSV, 3 matplotlib is missing.
"""
import csv
import math
import os
import sys


def main():
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    csv_path, prefix = sys.argv[1], sys.argv[2]
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as error:
        print("plot_margins.py: matplotlib is not available: %s" % error, file=sys.stderr)
        return 3
    with open(csv_path, newline="") as f:
        rows = list(csv.reader(f))
    if len(rows) < 2 or rows[0][0] != "time":
        print("plot_margins.py: %s has no data rows" % csv_path, file=sys.stderr)
        return 2
    header, data = rows[0], rows[1:]
    time = [float(r[0]) for r in data]
    tasks = []  # in column order
    columns = {}
    for k, name in enumerate(header[1:], start=1):
        task = name.split("/")[0] if "/" in name else name
        if task not in columns:
            tasks.append(task)
            columns[task] = []
        columns[task].append(k)

    def value(text, sight):
        if text == "":
            return math.nan
        v = float(text)
        if sight or math.isinf(v):
            v = max(-100.0, min(100.0, v))
        return v

    matplotlib.rcParams.update({
        "svg.hashsalt": "mtmr",
        "svg.fonttype": "path",
        "font.size": 9,
        "savefig.dpi": 100,
    })
    fig, axes = plt.subplots(len(tasks), 1, sharex=True,
                             figsize=(7.0, 1.6 + 1.5 * len(tasks)), squeeze=False)
    for ax, task in zip(axes[:, 0], tasks):
        for k in columns[task]:
            name = header[k]
            label = name.split("/", 1)[1] if "/" in name else name
            sight = "sight" in label
            ax.plot(time, [value(r[k], sight) for r in data], linewidth=1.1,
                    linestyle="--" if sight else "-",
                    label=label + (" (clipped)" if sight else ""))
        ax.axhline(0.0, color="#d62728", linewidth=0.8)
        ax.set_ylabel("margin (m)")
        ax.set_title(task if task != "separation" else "separation (closest pair)", fontsize=9)
        ax.grid(True, linewidth=0.4, alpha=0.5)
        ax.legend(loc="best", fontsize=7)
    axes[-1, 0].set_xlabel("time (s)")
    fig.suptitle("constraint margins at the vehicles' positions (< 0: violated)", fontsize=10)
    fig.tight_layout()
    for extension, metadata in (("png", {"Software": None}),
                                ("svg", {"Date": None, "Creator": None})):
        path = "%s.%s" % (prefix, extension)
        temporary = "%s.tmp.%d.%s" % (prefix, os.getpid(), extension)
        fig.savefig(temporary, format=extension, metadata=metadata)
        os.replace(temporary, path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
