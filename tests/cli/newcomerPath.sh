#!/bin/bash
# A newcomer's path on a scratch clone of the repository: the README's first command's
# essence (a tutorial cloned into run/ and run there, at a coarse spacing), then, as an
# earlier README had it, the same tutorial run inside the source tree; after both, the
# tests that copy tutorials must still run on their own results (the command-line test
# and a regression case), and the tracked tree must be as it was.
# Usage: newcomerPath.sh <bin dir> <source dir>
set -u
bin=$1; src=$2
if ! git -C "$src" rev-parse --git-dir > /dev/null 2>&1; then
    echo "the source dir is not a git repository: skipped"
    exit 77
fi
export PATH="$bin:$PATH"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
chmod 755 "$work"
failures=0
check() { if eval "$2"; then echo "ok   - $1"; else echo "FAIL - $1"; failures=$((failures + 1)); fi; }

git clone --quiet "$src" "$work/suite" || exit 1
cd "$work/suite" || exit 1
export SPH_ETC="$PWD/etc"
coarse() {  # a quick version of the wedge entry: dx 0.02 m, 4 ms
    sed -i 's/^dx: .*/dx: 0.02/' "$1/system/sphGenerateDict"
    sed -i 's/^endTime: .*/endTime: 0.004/; s/^writeInterval: .*/writeInterval: 0.002/' "$1/system/controlDict"
    sed -i 's/^window: .*/window: [0.001, 0.004]/' "$1/system/slamLoadsDict"
    echo "plots: false" >> "$1/system/slamLoadsDict"
}
sphCloneCase tutorials/wedgeEntry run/wedgeEntry > /dev/null && coarse run/wedgeEntry
run/wedgeEntry/Allrun > "$work/out" 2>&1; rc=$?
check "the README's first command: the tutorial runs in run/ (sphGenerate, sphSolve, sphSlamLoads)" \
      "[ $rc -eq 0 ] && [ -f run/wedgeEntry/postProcessing/sphSlamLoads/wedge/summary.txt ]"
check "and the source tree is as cloned (run/ ignored)" "[ -z \"\$(git status --porcelain)\" ]"

# the old way: the tutorial run where it lies, leaving results in tutorials/wedgeEntry
coarse tutorials/wedgeEntry
tutorials/wedgeEntry/Allrun > "$work/out" 2>&1; rc=$?
check "the tutorial also runs inside the source tree" "[ $rc -eq 0 ] && [ -d tutorials/wedgeEntry/0.004 ]"
git checkout --quiet -- tutorials/wedgeEntry  # its dictionaries back, its results left in place
bash tests/cli/sphGenerateCli.sh "$bin" "$PWD" > "$work/out" 2>&1; rc=$?
check "the command-line test passes beside those results" "[ $rc -eq 0 ] || { grep FAIL "$work/out"; false; }"
/usr/bin/python3 - "$bin" "$PWD" > "$work/out" 2>&1 <<'PY'
import os, sys
sys.path.insert(0, os.path.join(sys.argv[2], "tests", "regression"))
from caseTools import Case
c = Case(sys.argv[1], sys.argv[2], "wedgeEntry")
left = [e for e in os.listdir(c.root) if e[0].isdigit() or e in ("postProcessing",) or e.endswith(".pvd") or e.startswith("log.")]
print("copied results:", left)
sys.exit(1 if left else 0)
PY
rc=$?
check "a test's copy of the tutorial holds none of those results" "[ $rc -eq 0 ] || { cat "$work/out"; false; }"

echo "$failures failure(s)"
[ $failures -eq 0 ]
