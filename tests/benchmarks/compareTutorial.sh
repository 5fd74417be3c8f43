#!/bin/bash
# Wall time of a tutorial run by two builds side by side: each source tree's own copy of
# the tutorial, generated and solved by its own build (bin/ of build/), alternated over
# several rounds; prints each run's sphSolve wall time and phase times from its log, and its
# peak resident memory (/usr/bin/time).
# usage: compareTutorial.sh OLD_TREE NEW_TREE TUTORIAL [ROUNDS]
# e.g.   compareTutorial.sh /tmp/old /work/main damBreak 2
set -e
[ $# -ge 3 ] || { sed -n 2,6p "$0"; exit 1; }
old=$(cd "$1" && pwd) new=$(cd "$2" && pwd) tutorial=$3 rounds=${4:-2}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for r in $(seq "$rounds"); do
    for tree in "$old" "$new"; do
        run="$work/run"
        rm -rf "$run" && mkdir -p "$run"
        cp -r "$tree/tutorials/$tutorial/system" "$tree/tutorials/$tutorial/constant" "$run/"
        (cd "$run" && SPH_ETC="$tree/etc" "$tree/build/bin/sphGenerate" > log.sphGenerate &&
            SPH_ETC="$tree/etc" /usr/bin/time -f %M -o memory "$tree/build/bin/sphSolve" > log.sphSolve)
        echo "round $r $(basename "$tree") ($tree): $(grep -h '^End:' "$run/log.sphSolve")"
        echo "    $(grep -h '^Time in:' "$run/log.sphSolve"); peak resident memory $(cat "$run/memory") kB"
    done
done
