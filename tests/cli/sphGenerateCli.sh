#!/bin/bash
# sphGenerate from the command line: exit status, error messages naming file and key, and
# a case whose 0/ survives every failed run untouched. Also the Allrun/Allclean functions.
# Usage: sphGenerateCli.sh <bin dir> <source dir>
set -u
bin=$1; src=$2
export SPH_ETC="$src/etc" PATH="$bin:$PATH"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
chmod 755 "$work"  # the read-only case check runs as nobody, who must reach the case
failures=0
check() { if eval "$2"; then echo "ok   - $1"; else echo "FAIL - $1"; failures=$((failures + 1)); fi; }

sphCloneCase "$src/tutorials/damBreak" "$work/case" > /dev/null || exit 1
cd "$work/case" && ./Allclean
sed -i 's/^dx: .*/dx: 0.05/' system/sphGenerateDict

sphGenerate > out 2>&1; rc=$?
check "sphGenerate succeeds" "[ $rc -eq 0 ]"
check "writes 0/fluid.vtp, 0/walls.vtp and the series" "[ -f 0/fluid.vtp ] && [ -f 0/walls.vtp ] && [ -f fluid.pvd ] && [ -f walls.pvd ]"
check "prints the summary" "grep -q 'fluid  *fluid  *800' out"
sum() { md5sum 0/*.vtp ./*.pvd; }
before=$(sum)
cp system/sphGenerateDict good

failing() {  # failing NAME EXPECTED-TEXT: sphGenerate must fail, say EXPECTED-TEXT, keep 0/
    sphGenerate > out 2> err; rc=$?
    check "$1: non-zero exit" "[ $rc -ne 0 ]"
    check "$1: message names it" "grep -qF -- \"$2\" err || { cat err; false; }"
    check "$1: 0/ and series untouched" "[ \"\$(sum)\" = \"$before\" ]"
    cp good system/sphGenerateDict
}
sed -i 's/^dx:/dxx:/' system/sphGenerateDict
failing "unknown key" "system/sphGenerateDict:4: 'dxx': unknown key; did you mean 'dx'?"
printf 'dx: 0.05\nfluid: [\n' > system/sphGenerateDict
failing "malformed file" "system/sphGenerateDict:3"
sed -i 's/max: \[1, 2\]/max: [5, 2]/' system/sphGenerateDict
failing "fluid outside the tank" "'fluid[0]': fluid region 'column' reaches outside the tank"
sed -i 's/^dx: .*/dx: 0/' system/sphGenerateDict
failing "dx out of range" "'dx': value 0 is out of range: expected a value in (0, inf) m"
sed -i 's/^dx: .*/dx: 1e-6/' system/sphGenerateDict
start=$(date +%s)
failing "a dx too fine for the machine's memory (refused at once)" "system/sphGenerateDict: 'dx' = 1e-06 m would make up to"
check "the refusal came within 5 s" "[ \$(( \$(date +%s) - start )) -lt 5 ]"
mv constant/fluidProperties props
failing "missing file" "constant/fluidProperties"
mv props constant/fluidProperties

# 3D bodies from surface meshes: a missing file, an open mesh, a body outside the tank
cube() {  # cube FILE SKIP: the unit cube's 12 facets facing out as ASCII STL, facet SKIP left out
    local f=0
    echo "solid cube" > "$1"
    while read -r a b c; do
        f=$((f + 1)); [ "$f" = "$2" ] && continue
        printf ' facet normal 0 0 0\n  outer loop\n   vertex %s\n   vertex %s\n   vertex %s\n  endloop\n endfacet\n' \
            "$a" "$b" "$c" >> "$1"
    done <<'FACETS'
0,0,0 0,1,0 1,1,0
0,0,0 1,1,0 1,0,0
0,0,1 1,0,1 1,1,1
0,0,1 1,1,1 0,1,1
0,0,0 1,0,0 1,0,1
0,0,0 1,0,1 0,0,1
0,1,0 0,1,1 1,1,1
0,1,0 1,1,1 1,1,0
0,0,0 0,0,1 0,1,1
0,0,0 0,1,1 0,1,0
1,0,0 1,1,0 1,1,1
1,0,0 1,1,1 1,0,1
FACETS
    echo "endsolid cube" >> "$1"
    sed -i 's/,/ /g' "$1"
}
sphCloneCase "$src/tutorials/sphereEntry" "$work/hull" > /dev/null || exit 1
cd "$work/hull" || exit 1
mkdir -p constant/geometry
cube constant/geometry/box.stl 0
sed -i 's/^dx: .*/dx: 0.025/' system/sphGenerateDict
sed -i 's|    shape: {type: circle, centre: \[0, 0, 0.3\], radius: 0.1}|    shape: {type: stl, file: constant/geometry/box.stl, scale: 0.1, translate: [0, 0, 0.22]}|' system/sphGenerateDict
sphGenerate > out 2>&1; rc=$?
check "an STL body: sphGenerate succeeds" "[ $rc -eq 0 ] && [ -f 0/sphere.vtp ] || { cat out; false; }"
before=$(sum)
cp system/sphGenerateDict good
sed -i 's|constant/geometry/box.stl|constant/geometry/none.stl|' system/sphGenerateDict
failing "a missing STL file" "'bodies[0].shape.file': cannot read ./constant/geometry/none.stl: no such file"
cube constant/geometry/open.stl 5
sed -i 's|constant/geometry/box.stl|constant/geometry/open.stl|' system/sphGenerateDict
failing "an open mesh" "the surface is not closed: 3 edges with a triangle on one side only"
sed -i 's|translate: \[0, 0, 0.22\]|translate: [0.2, 0.2, 0.1]|' system/sphGenerateDict
failing "a body in the tank's wall" "body 'sphere' reaches into the tank wall"
# hullPressure on that body: a surface file that is missing, a patch that holds no face
cp system/controlDict controlDict.good
hullFails() {  # hullFails NAME ENTRY EXPECTED-TEXT: sphSolve -dryRun with this entry must fail saying it
    cp controlDict.good system/controlDict
    printf '  - %s\n' "$2" >> system/controlDict
    sphSolve -dryRun > out 2> err; rc=$?
    check "hullPressure: $1: non-zero exit and the message" "[ $rc -ne 0 ] && grep -qF -- \"$3\" err"
}
hullFails "a missing surface file" "{type: hullPressure, body: sphere, surface: {file: constant/geometry/none.stl}}" \
    "'functions[1].surface.file': cannot read"
hullFails "a patch that holds no face" "{type: hullPressure, body: sphere, surface: {file: constant/geometry/box.stl, \
scale: 0.1, translate: [0, 0, 0.22]}, patches: [{name: keel, min: [1, 1, 1], max: [2, 2, 2]}]}" "patch 'keel' holds no face"
check "hullPressure: nothing written by the failed runs" "[ \"\$(sum)\" = \"$before\" ] && [ ! -e postProcessing ]"
cp controlDict.good system/controlDict
cd "$work/case" || exit 1

sphGenerate -help > out; rc=$?
check "-help exits 0 and shows -case" "[ $rc -eq 0 ] && grep -q -- '-case DIR' out"
sphGenerate -cse . > out 2> err; rc=$?
check "unknown option fails with the closest" "[ $rc -ne 0 ] && grep -q \"did you mean '-case'\" err"
sphGenerate -case "$work/none" > out 2> err; rc=$?
check "missing case fails" "[ $rc -ne 0 ] && grep -q 'does not exist' err"

./Allclean
check "Allclean removes 0/, series and logs" "[ ! -e 0 ] && [ ! -e fluid.pvd ] && [ -f system/sphGenerateDict ]"
./Allrun > out 2>&1; rc=$?
check "Allrun runs sphGenerate into log.sphGenerate" "[ $rc -eq 0 ] && grep -q 'Wrote' log.sphGenerate"
./Allrun > out 2>&1; rc=$?
check "Allrun refuses to rerun over an existing log" "[ $rc -ne 0 ] && grep -q 'remove log.sphGenerate' out"

# sphSolve's errors: no start time, a bad dictionary; nothing written on failure
./Allclean
sphSolve > out 2> err; rc=$?
check "sphSolve without 0/ fails and says to run sphGenerate" "[ $rc -ne 0 ] && grep -q 'run sphGenerate first' err"
sphGenerate > /dev/null
cp system/sphSchemes schemes
echo "kernal: cubicSpline" >> system/sphSchemes
line=$(wc -l < system/sphSchemes)  # the appended key's line
before=$(sum)
sphSolve > out 2> err; rc=$?
check "sphSolve: unknown scheme key names file, line and the closest key" "[ $rc -ne 0 ] && grep -q \"system/sphSchemes:$line: 'kernal': unknown key; did you mean 'kernel'?\" err"
check "sphSolve: nothing written on failure" "[ \"\$(sum)\" = \"$before\" ] && [ ! -d 0.02 ]"
cp schemes system/sphSchemes
SPH_MEMORY_LIMIT=1e6 sphSolve > out 2> err; rc=$?
check "sphSolve: a run past the memory available is refused before it allocates" "[ $rc -ne 0 ] && grep -q 'fluid particles need about .* of memory to run' err"
check "sphSolve: nothing written on that failure" "[ \"\$(sum)\" = \"$before\" ] && [ ! -d 0.02 ]"
# a write that fails (a file size limit standing in for a full disk; a read-only case):
# a message, exit non-zero, the time folders written before intact, no staging folder left
sed -i 's/^endTime: .*/endTime: 0.05/' system/controlDict
(trap '' XFSZ; exec prlimit --fsize=20000 sphSolve) > out 2> err; rc=$?
check "sphSolve: a time folder that cannot be written whole stops the run with a message" "[ $rc -ne 0 ] && grep -q 'cannot write time folder .*0.02' err"
check "sphSolve: the earlier time folders intact, nothing half-written left" "[ \"\$(sum)\" = \"$before\" ] && [ ! -d 0.02 ] && [ -z \"\$(ls -A | grep '^\\.')\" ]"
asNobody() { setpriv --reuid=nobody --regid=nogroup --clear-groups "$@"; }
if [ "$(id -u)" -eq 0 ] && command -v setpriv > /dev/null &&
   asNobody sphSolve -help > /dev/null 2>&1 && asNobody test -r "$SPH_ETC/caseDicts/controlDict.yaml" -a -r system/controlDict; then
    chmod a-w . && asNobody sphSolve > out 2> err; rc=$?
    chmod u+w .
    check "sphSolve in a read-only case: a message, exit non-zero, 0/ intact" "[ $rc -ne 0 ] && grep -q 'cannot write time folder' err && [ \"\$(sum)\" = \"$before\" ]"
else
    echo "skip - the read-only case (needs root, setpriv, and a build and case the user nobody can reach)"
fi
sed -i 's/^endTime: .*/endTime: -1/' system/controlDict
sphSolve > out 2> err; rc=$?
check "sphSolve: endTime out of range" "[ $rc -ne 0 ] && grep -q \"'endTime': value -1 is out of range\" err"
sphSolve -help > out; rc=$?
check "sphSolve -help exits 0" "[ $rc -eq 0 ] && grep -q 'Ctrl-C writes the current state' out"

# sphCloneCase copies the inputs only: no time folders, postProcessing/, series or logs
mkdir -p "$work/ran/system" "$work/ran/constant" "$work/ran/0" "$work/ran/0.5" "$work/ran/postProcessing/forces/0" "$work/ran/reference"
touch "$work/ran/system/controlDict" "$work/ran/constant/fluidProperties" "$work/ran/0.5/fluid.vtp" "$work/ran/fluid.pvd" \
      "$work/ran/log.sphSolve" "$work/ran/reference/data.csv" "$work/ran/postProcessing/forces/0/forces.dat"
sphCloneCase "$work/ran" "$work/clone" > /dev/null; rc=$?
check "sphCloneCase copies system/, constant/ and other inputs" "[ $rc -eq 0 ] && [ -f $work/clone/system/controlDict ] && [ -f $work/clone/constant/fluidProperties ] && [ -f $work/clone/reference/data.csv ]"
check "sphCloneCase leaves out time folders, postProcessing/, series and logs" "[ ! -e $work/clone/0 ] && [ ! -e $work/clone/0.5 ] && [ ! -e $work/clone/postProcessing ] && [ ! -e $work/clone/fluid.pvd ] && [ ! -e $work/clone/log.sphSolve ]"
sphCloneCase "$work/ran" "$work/clone" > out 2> err; rc=$?
check "sphCloneCase refuses an existing destination" "[ $rc -ne 0 ] && grep -q 'exists' err"

# sphSlamLoads' errors: no dictionary, an unknown body, no recorded forces
sphCloneCase "$src/tutorials/wedgeEntry" "$work/wedge" > /dev/null || exit 1
cd "$work/wedge"
sed -i 's/^dx: .*/dx: 0.02/' system/sphGenerateDict
sphGenerate > /dev/null
mv system/slamLoadsDict slamLoadsDict
sphSlamLoads > out 2> err; rc=$?
check "sphSlamLoads without system/slamLoadsDict names the file" "[ $rc -ne 0 ] && grep -q 'slamLoadsDict' err"
sed 's/^body: wedge/body: wegde/' slamLoadsDict > system/slamLoadsDict
sphSlamLoads > out 2> err; rc=$?
check "sphSlamLoads: unknown body names the key and the closest body" "[ $rc -ne 0 ] && grep -q \"'body': no body 'wegde' in system/sphGenerateDict; did you mean 'wedge'?\" err"
cp slamLoadsDict system/slamLoadsDict
sphSlamLoads > out 2> err; rc=$?
check "sphSlamLoads before a run says which function object is missing" "[ $rc -ne 0 ] && grep -q \"function object named 'forces'\" err"
sphSlamLoads -listKeys > out; rc=$?
check "sphSlamLoads -listKeys documents surfacePressure" "[ $rc -eq 0 ] && grep -q 'surfacePressure' out"

echo "$failures failure(s)"
[ $failures -eq 0 ]
