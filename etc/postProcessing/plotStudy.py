#!/usr/bin/python3
"""Charts of a sphStudy table (run by sphStudy; Debian's python3-matplotlib).

Usage: plotStudy.py <study folder>/study.csv
Writes <score>.png beside the table for each score: the error against the wall time, one
point per finished run (a failed run marked at the bottom of the chart), the Pareto front
(the runs no other run beats in both) drawn and the case's default marked; where the study
has two spacings or more, a second panel: the error against the spacing per variant, with
the order p of a fit |error| = C dx^p over its spacings. Peers (rows with status peer: other
codes' figures from studyDict's peers) are drawn as labelled black diamonds on both panels,
outside the Pareto front. A stability map's table (its
stable column) also gets stability.png: per variant and spacing, the values run, stable or
not (with the time a run stopped), and the stable range drawn as a bar.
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


def draw_peer(ax, x, error, label):
    """A peer's point: a labelled black diamond (errors below 1e-3 % drawn at it, as the runs')"""
    ax.plot(x, max(error, 1e-3), "D", color="k", ms=7)
    ax.annotate(label, (x, max(error, 1e-3)), fontsize=7, xytext=(-6, -10), textcoords="offset points", ha="right")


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
peers = [r for r in rows if r["status"] == "peer"]
rows = [r for r in rows if r["status"] != "peer"]
names = [c[: -len("_error_percent")] for c in rows[0].keys() if c.endswith("_error_percent")] if rows else []
spacings = sorted({number(r["dx"]) for r in rows})
variants = list(dict.fromkeys(r["variant"] for r in rows))
folder = os.path.dirname(os.path.abspath(table))
for score in names:
    finished = [r for r in rows if r["status"] == "finished" and math.isfinite(number(r[score + "_error_percent"]))]
    failed = [r for r in rows if r not in finished and r["status"] != "skipped" and number(r["wallTime_s"]) > 0]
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
        ax.annotate(r["run"] + f" ({r['status']})", (number(r["wallTime_s"]), low / 2), fontsize=7, xytext=(4, 3),
                    textcoords="offset points")
    for r in peers:
        e = abs(number(r[score + "_error_percent"]))
        if math.isfinite(e):
            dx = f", dx {r['dx']} m" if math.isfinite(number(r["dx"])) else ""
            draw_peer(ax, number(r["wallTime_s"]), e, f"{r['run']} (peer{dx})")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("wall time [s] (sphSolve; a peer's whole run)")
    ax.set_ylabel(f"|{score} - reference| / reference [%]")
    ax.set_title(f"{score}: error against cost (star: the case's default)")
    ax.grid(True, which="both", alpha=0.3)
    if front:
        ax.legend(loc="best", fontsize=8, framealpha=0.6)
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
        for r in peers:
            e, d = abs(number(r[score + "_error_percent"])), number(r["dx"])
            if math.isfinite(e) and math.isfinite(d):
                draw_peer(ax, d, e, r["run"] + " (peer)")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("dx [m]")
        ax.set_ylabel(f"|{score} - reference| / reference [%]")
        ax.set_title(f"{score}: convergence, fitted |error| = C dx^p")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(folder, score + ".png"), dpi=110)
    plt.close(fig)

if rows and "stable" in rows[0]:
    ladders = list(dict.fromkeys(r["ladder"] for r in rows))
    parameter = rows[0]["stability_parameter"]
    fig, ax = plt.subplots(figsize=(8, 0.55 * len(ladders) + 1.8))
    for y, ladder in enumerate(ladders):
        mine = [r for r in rows if r["ladder"] == ladder]
        stable = [number(r["stability_value"]) for r in mine if r["stable"] == "1"]
        if stable:
            ax.plot([number(mine[0]["stability_value"]), stable[-1]], [y, y], "-", color="C2", lw=8, alpha=0.35,
                    solid_capstyle="butt")
        for r in mine:
            v = number(r["stability_value"])
            if r["stable"] == "1":
                ax.plot(v, y, "o", color="C2")
            elif r["stable"] == "0":
                ax.plot(v, y, "x", color="C3", ms=9, mew=2)
                stop = ("stopped at t = " + r["endTime_s"] + " s") if r["status"] == "failed" else "scores moved"
                ax.annotate(stop, (v, y), fontsize=7, xytext=(5, 5), textcoords="offset points", color="C3")
            elif r["status"] == "error":
                ax.plot(v, y, "s", color="0.4", mfc="none")
                ax.annotate("error", (v, y), fontsize=7, xytext=(5, 5), textcoords="offset points")
            else:
                ax.plot(v, y, ".", color="0.6")
    ax.set_yticks(range(len(ladders)))
    ax.set_yticklabels(ladders, fontsize=8)
    ax.set_ylim(len(ladders) - 0.5, -0.5)
    ax.set_xlabel(parameter + " (in the order run)")
    ax.set_title(f"stability map: {parameter}\n(green: stable, red x: the first unstable run, grey: not run, "
                 "square: an error)", fontsize=9)
    ax.grid(True, axis="x", alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "stability.png"), dpi=110)
    plt.close(fig)
