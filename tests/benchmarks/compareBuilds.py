#!/usr/bin/python3
"""Speed of two builds side by side: runs each build's damBreakBench in turn, alternated over
several rounds (this machine's load drifts, so only figures from one run are compared), and
prints each round's particle-steps/s and the new/old ratio per spacing and thread count.

usage: compareBuilds.py OLD_BENCH NEW_BENCH [-rounds N] [any damBreakBench options]
e.g.   compareBuilds.py /tmp/old/build/tests/benchmarks/damBreakBench \\
           build/tests/benchmarks/damBreakBench -rounds 3 -dx 0.01,0.005 -threads 2 -steps 300
"""
import os
import re
import statistics
import subprocess
import sys


def run(bench, options):
    # each build reads its own source tree's etc/ (SPH_SOURCE_DIR), not the caller's SPH_ETC
    env = {k: v for k, v in os.environ.items() if k != "SPH_ETC"}
    out = subprocess.run([bench] + options, check=True, capture_output=True, text=True, env=env).stdout
    rows = {}
    for line in out.splitlines():
        f = line.split()
        if len(f) >= 7 and re.fullmatch(r"[0-9.e+-]+", f[0]) and f[0][0].isdigit():
            rows[(f[0], f[3])] = float(f[5])  # (dx, threads) -> particle-steps/s
            if len(f) >= 9:
                rows[("bytes", f[0], f[3])] = float(f[8])
    return rows


def main(argv):
    if len(argv) < 2:
        sys.exit(__doc__)
    old, new, options = argv[0], argv[1], argv[2:]
    rounds = 3
    if "-rounds" in options:
        k = options.index("-rounds")
        rounds = int(options[k + 1])
        del options[k:k + 2]
    ratios = {}
    best = ({}, {})  # every round's figure, old and new: the best is the least disturbed by the machine's load
    for r in range(rounds):
        a = run(old, options)
        b = run(new, options)
        for figures, rows in zip(best, (a, b)):
            for key, value in rows.items():
                figures.setdefault(key, []).append(value)
        for key in a:
            if key[0] == "bytes" or key not in b:
                continue
            memory = "".join(f", {x[('bytes',) + key]:.0f} bytes/particle ({name})" for x, name in ((a, "old"), (b, "new"))
                             if ("bytes",) + key in x)
            ratios.setdefault(key, []).append(b[key] / a[key])
            print(f"round {r + 1}: dx {key[0]} threads {key[1]}: old {a[key]:.3g}, new {b[key]:.3g} "
                  f"particle-steps/s, new/old {b[key] / a[key]:.2f}{memory}", flush=True)
    for key, v in ratios.items():
        print(f"dx {key[0]} threads {key[1]}: new/old median {statistics.median(v):.2f} "
              f"(rounds {', '.join(f'{x:.2f}' for x in v)}); best new / best old "
              f"{max(best[1][key]) / max(best[0][key]):.2f} ({max(best[0][key]):.3g}, {max(best[1][key]):.3g})")


if __name__ == "__main__":
    main(sys.argv[1:])
