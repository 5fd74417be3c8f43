#!/usr/bin/python3
"""Bad-input corpus: every tutorial's dictionaries mutated (emptied, binary garbage, cut
short, removed; keys deleted, duplicated, unknown, of the wrong type; numbers made NaN, inf,
negative, zero, huge; unicode; very long lists; bodies outside the tank or overlapping;
endTime before the start), and sphGenerate, sphSolve -dryRun and sphSlamLoads run on each
mutant. Each must exit by itself (no signal, no hang past the timeout) and, when it refuses,
say so in a message naming the mutated file, leaving every file that was there unchanged.

Each tutorial is first cut down to a coarse base case (a few hundred particles; the slamming
cases also run a few steps so that sphSlamLoads has forces to read); the three applications
must succeed on the unmutated base, or the corpus would test nothing.

Usage: badInputCorpus.py <bin dir> <source dir> [--count N] [--jobs J] [--seed S] [--keep DIR]
  --count N   mutants to run, drawn evenly over all of them (default 600; 0: all)
"""
import argparse
import concurrent.futures
import hashlib
import os
import random
import re
import shutil
import subprocess
import sys
import tempfile

import yaml

TIMEOUT = 30  # seconds per application run

# what makes each tutorial's base case small: sphGenerateDict dx, and for the slamming
# cases a short run with the sphSlamLoads window inside it
BASE = {
    "coneEntry": {"dx": "0.025", "endTime": "0.002", "window": "[0.0005, 0.002]"},
    "cylinderEntry": {"dx": "0.04", "endTime": "0.004", "window": "[0.001, 0.004]"},
    "damBreak": {"dx": "0.1"},
    "hydrostaticTank": {"dx": "0.1"},
    "lidDrivenCavity": {"dx": "0.025"},
    "poiseuilleFlow": {},
    "shearCavity": {},
    "shockTube": {},
    "sphereEntry": {"dx": "0.025", "endTime": "0.001", "window": "[0.0002, 0.001]"},
    "wedgeDrop": {"dx": "0.0125", "endTime": "0.004", "window": "[0.001, 0.004]"},
    "wedgeEntry": {"dx": "0.04", "endTime": "0.004", "window": "[0.001, 0.004]"},
}
DICTIONARIES = ["system/controlDict", "system/sphSchemes", "system/sphGenerateDict", "system/slamLoadsDict",
                "constant/fluidProperties", "constant/bodies"]
APPLICATIONS = [["sphGenerate"], ["sphSolve", "-dryRun"], ["sphSlamLoads"]]


def set_key(text, key, value):
    """Set a top-level key (its line and the lines under it) or append it."""
    line = f"{key}: {value}\n"
    pattern = re.compile(rf"^{re.escape(key)}:.*\n(?:[ \t-].*\n|[ \t]*\n)*", re.M)
    if not text.endswith("\n"):
        text += "\n"
    return pattern.sub(lambda m: line, text, count=1) if pattern.search(text) else text + line


def top_keys(text):
    return re.findall(r"^([A-Za-z_][\w]*):", text, re.M)


def top_block(text, key):
    m = re.search(rf"^{re.escape(key)}:.*\n(?:[ \t-].*\n|[ \t]*\n)*", text, re.M)
    return m.group(0) if m else ""


def prepare_base(bindir, srcdir, tutorial, root):
    """A coarse copy of the tutorial with 0/ generated (and a short run for sphSlamLoads)."""
    case = os.path.join(root, tutorial)
    subprocess.run([os.path.join(bindir, "sphCloneCase"), os.path.join(srcdir, "tutorials", tutorial), case],
                   check=True, capture_output=True)
    edits = BASE[tutorial]
    path = lambda d: os.path.join(case, d)  # noqa: E731
    def edit(dictionary, key, value):
        text = set_key(open(path(dictionary)).read(), key, value)
        open(path(dictionary), "w").write(text)
    if "dx" in edits:
        edit("system/sphGenerateDict", "dx", edits["dx"])
    slam = os.path.exists(path("system/slamLoadsDict"))
    if slam:
        edit("system/controlDict", "endTime", edits["endTime"])
        edit("system/controlDict", "writeInterval", edits["endTime"])
        edit("system/slamLoadsDict", "window", edits["window"])
        edit("system/slamLoadsDict", "plots", "false")
    run = lambda *a: subprocess.run([os.path.join(bindir, a[0]), "-case", case, *a[1:]], capture_output=True,  # noqa: E731
                                    text=True, timeout=600)
    for app in (["sphGenerate"],) + ((["sphSolve"],) if slam else ()):
        r = run(*app)
        if r.returncode != 0:
            sys.exit(f"base case {tutorial}: {' '.join(app)} failed:\n{r.stderr}")
    for app in APPLICATIONS if slam else APPLICATIONS[:2]:
        r = run(*app)
        if r.returncode != 0:
            sys.exit(f"base case {tutorial}: {' '.join(app)} fails on the unmutated case:\n{r.stderr}")
    return case, slam  # its files, the short run's postProcessing/ included, are what must survive


def mutants(tutorial, case, rng):
    """(description, file, new text or None to remove the file) for one base case."""
    out = []
    for d in DICTIONARIES:
        p = os.path.join(case, d)
        if not os.path.exists(p):
            continue
        text = open(p).read()
        add = lambda what, new: out.append((f"{tutorial}/{d}: {what}", d, new))  # noqa: E731
        add("empty file", "")
        add("removed", None)
        add("binary garbage", bytes(rng.randrange(256) for _ in range(400)).decode("latin-1"))
        add("cut at half", text[: len(text) // 2])
        add("invalid UTF-8 byte", text.replace(":", ":\udcff", 1))
        add("tab indentation", text.replace("  ", "\t"))
        add("unbalanced bracket", text.replace("]", "", 1) if "]" in text else text + "x: [1, 2\n")
        add("unknown key", text + "bogusKey: 1\n")
        add("unicode key", text + "d\u00e9bit\u6c34: 1\n")
        add("YAML document end", text + "---\nsecond: document\n")
        add("a list at the top", "- " + text.replace("\n", "\n  "))
        keys = top_keys(text)
        for k in keys:
            block = top_block(text, k)
            add(f"'{k}' deleted", text.replace(block, "", 1))
            add(f"'{k}' duplicated", text + block)
            for label, value in (("a string", '"text"'), ("a list", "[1, 2, 3]"), ("a map", "{bogus: 1}"),
                                 ("null", "~"), ("negative", "-1"), ("NaN", ".nan"), ("unicode", "\u00e9\u6c34\U0001f30a"),
                                 ("a huge number", "1e308"), ("a 100000-long list", "[" + ", ".join(["0"] * 100000) + "]"),
                                 ("nested 200 deep", "[" * 200 + "]" * 200)):
                add(f"'{k}' set to {label}", set_key(text, k, value))
        numbers = list(re.finditer(r"(?<![\w.])-?\d+(\.\d*)?([eE][-+]?\d+)?(?![\w.])", text))
        for m in numbers:
            for label, value in (("NaN", ".nan"), ("inf", ".inf"), ("-inf", "-.inf"), ("negative", "-" + m.group(0).lstrip("-")),
                                 ("zero", "0"), ("huge", "1e300"), ("tiny", "1e-300"), ("a word", "abc")):
                add(f"number '{m.group(0)}' at {m.start()} set to {label}", text[: m.start()] + value + text[m.end():])
        if d == "system/sphGenerateDict":
            try:
                data = yaml.safe_load(text)
            except yaml.YAMLError:
                data = None
            bodies = (data or {}).get("bodies") or []
            if bodies:
                moved = yaml.safe_load(text)
                for b in moved["bodies"]:
                    b["referencePoint"] = [x + 100 for x in b.get("referencePoint", [0, 0])]
                    shape = b["shape"]
                    for key in ("keel", "centre", "center", "min", "max"):
                        if key in shape:
                            shape[key] = [x + 100 for x in shape[key]]
                add("bodies outside the tank", yaml.safe_dump(moved))
                twice = yaml.safe_load(text)
                copy = dict(twice["bodies"][0])
                copy["name"] = copy["name"] + "Copy"
                twice["bodies"].append(copy)
                add("two overlapping bodies", yaml.safe_dump(twice))
            add("dx 1e-9 (a typo)", set_key(text, "dx", "1e-9"))
        if d == "system/controlDict":
            add("endTime before startTime", set_key(set_key(set_key(text, "startFrom", "startTime"), "startTime", "1"),
                                                   "endTime", "0.5"))
            add("startTime with no time folder", set_key(set_key(text, "startFrom", "startTime"), "startTime", "0.123"))
    return out


def snapshot(case):
    digests = {}
    for folder, _, files in os.walk(case):
        for f in files:
            p = os.path.join(folder, f)
            digests[os.path.relpath(p, case)] = hashlib.md5(open(p, "rb").read()).hexdigest()
    return digests


def run_mutant(bindir, base, slam, work, index, mutant):
    what, dictionary, text = mutant
    case = os.path.join(work, f"m{index}")
    shutil.copytree(base, case)
    target = os.path.join(case, dictionary)
    if text is None:
        os.remove(target)
    else:
        with open(target, "w", encoding="utf-8", errors="surrogateescape") as f:
            f.write(text)
    problems = []
    for app in APPLICATIONS if slam else APPLICATIONS[:2]:
        before = snapshot(case)
        try:
            r = subprocess.run([os.path.join(bindir, app[0]), "-case", case, *app[1:]], capture_output=True,
                               timeout=TIMEOUT)
        except subprocess.TimeoutExpired:
            problems.append(("hang", f"{' '.join(app)} did not finish within {TIMEOUT} s"))
            continue
        err = r.stderr.decode("utf-8", "replace")
        if r.returncode < 0 or r.returncode > 128:
            problems.append(("crash", f"{' '.join(app)} ended by signal / status {r.returncode}: {err[-400:]}"))
            continue
        if r.returncode == 0:
            continue
        name = os.path.basename(dictionary)
        if name not in err:
            problems.append(("unnamed", f"{' '.join(app)} failed without naming {dictionary}: {err.strip()[-300:]}"))
        if "internal error" in err:
            problems.append(("internal", f"{' '.join(app)}: {err.strip()[-300:]}"))
        after = snapshot(case)
        changed = [k for k in before if before[k] != after.get(k)]
        if changed:
            problems.append(("changed", f"{' '.join(app)} failed and changed {changed[:5]}"))
    shutil.rmtree(case, ignore_errors=True)
    return what, problems


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("bindir")
    parser.add_argument("srcdir")
    parser.add_argument("--count", type=int, default=600)
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 2)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--only", default="", help="only mutants whose description contains this")
    args = parser.parse_args()
    os.environ["SPH_ETC"] = os.path.join(args.srcdir, "etc")
    os.environ["OMP_NUM_THREADS"] = "1"
    rng = random.Random(args.seed)
    root = tempfile.mkdtemp(prefix="badInput")
    try:
        bases, corpus = {}, []
        for tutorial in sorted(BASE):
            case, slam = prepare_base(args.bindir, args.srcdir, tutorial, os.path.join(root, "base"))
            bases[tutorial] = (case, slam)
            corpus += [(tutorial, m) for m in mutants(tutorial, case, rng)]
        total = len(corpus)
        if args.only:
            corpus = [c for c in corpus if args.only in c[1][0]]
        elif 0 < args.count < total:
            step = total / args.count
            corpus = [corpus[int(i * step)] for i in range(args.count)]
        print(f"{total} mutants of {len(bases)} tutorials; running {len(corpus)}", flush=True)
        work = os.path.join(root, "work")
        os.makedirs(work)
        counts = {"crash": 0, "hang": 0, "unnamed": 0, "internal": 0, "changed": 0}
        with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
            jobs = [pool.submit(run_mutant, args.bindir, *bases[t], work, i, m) for i, (t, m) in enumerate(corpus)]
            for job in jobs:
                what, problems = job.result()
                for kind, text in problems:
                    counts[kind] += 1
                    print(f"FAIL - {what}: {kind}: {text}", flush=True)
        print(f"mutants run: {len(corpus)}; crashes {counts['crash']}, hangs {counts['hang']}, messages not naming "
              f"the file {counts['unnamed']}, internal errors {counts['internal']}, files changed by a failed run "
              f"{counts['changed']}")
        return 1 if any(counts.values()) else 0
    finally:
        shutil.rmtree(root, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
