#!/usr/bin/python3
"""Charts of a sphStudy table (run by sphStudy; Debian's python3-matplotlib).

Usage: plotStudy.py <study folder>/study.csv
Writes <score>.png beside the table for each score: the error against the wall time, one
point per finished run (a failed run marked at the bottom of the chart), the Pareto front
(the runs no other run beats in both) drawn and the case's default marked; where the study
has two spacings or more, a second panel: the error against the spacing per variant, with
the order p of a fit |error| = C dx^p over its spacings.
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def number(text):
    try:
        return float(text)
    except ValueError:
        return float("nan")


def pareto(points):
    """The points (time, error) that no other point beats in both, sorted by time"""
    front, best = [], float("inf")
    for t, e in sorted(points):
        if e < best:
            front.append((t, e))
            best = e
    return front


def fitted_order(dx, err):
    """Least-squares slope of log|err| against log dx"""
    x = [math.log(d) for d in dx]
    y = [math.log(e) for e in err]
    mx, my = sum(x) / len(x), sum(y) / len(y)
    sxx = sum((a - mx) ** 2 for a in x)
    return sum((a - mx) * (b - my) for a, b in zip(x, y)) / sxx if sxx > 0 else float("nan")


table = sys.argv[1]
with open(table) as f:
    rows = list(csv.DictReader(f))
names = [c[: -len("_error_percent")] for c in rows[0].keys() if c.endswith("_error_percent")] if rows else []
spacings = sorted({number(r["dx"]) for r in rows})
variants = list(dict.fromkeys(r["variant"] for r in rows))
for score in names:
    finished = [r for r in rows if r["status"] == "finished" and math.isfinite(number(r[score + "_error_percent"]))]
    failed = [r for r in rows if r not in finished]
    panels = 2 if len(spacings) > 1 else 1
    fig, axes = plt.subplots(1, panels, figsize=(6.5 * panels, 5), squeeze=False)
    ax = axes[0][0]
    points = [(number(r["wallTime_s"]), abs(number(r[score + "_error_percent"]))) for r in finished]
    for r, (t, e) in zip(finished, points):
        default = r["default"] == "1"
        ax.plot(t, max(e, 1e-3), "*" if default else "o", color="C3" if default else "C0", ms=12 if default else 6)
        ax.annotate(r["run"], (t, max(e, 1e-3)), fontsize=7, xytext=(4, 3), textcoords="offset points")
    front = pareto(points)
    if front:
        ax.step([t for t, _ in front], [max(e, 1e-3) for _, e in front], where="post", color="C2",
                label="Pareto front")
    low = min([max(e, 1e-3) for _, e in points], default=1e-3)
    for r in failed:
        ax.plot(number(r["wallTime_s"]), low / 2, "x", color="k")
        ax.annotate(r["run"] + " (failed)", (number(r["wallTime_s"]), low / 2), fontsize=7, xytext=(4, 3),
                    textcoords="offset points")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("wall time of sphSolve [s]")
    ax.set_ylabel(f"|{score} - reference| / reference [%]")
    ax.set_title(f"{score}: error against cost (star: the case's default)")
    ax.grid(True, which="both", alpha=0.3)
    if front:
        ax.legend()
    if panels == 2:
        ax = axes[0][1]
        for k, v in enumerate(variants):
            mine = sorted((number(r["dx"]), abs(number(r[score + "_error_percent"]))) for r in finished
                          if r["variant"] == v)
            mine = [(d, e) for d, e in mine if e > 0]
            if not mine:
                continue
            label = v
            if len(mine) > 1:
                label += f" (order {fitted_order([d for d, _ in mine], [e for _, e in mine]):.2f})"
            ax.plot([d for d, _ in mine], [e for _, e in mine], "o-", color=f"C{k % 10}", label=label)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("dx [m]")
        ax.set_ylabel(f"|{score} - reference| / reference [%]")
        ax.set_title(f"{score}: convergence, fitted |error| = C dx^p")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(os.path.dirname(os.path.abspath(table)), score + ".png"), dpi=110)
    plt.close(fig)
