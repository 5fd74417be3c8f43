#!/bin/bash
# Runs a test command on the sanitizer variant and fails if any sanitizer reported anything,
# even where the command expected a failure (an error path exits 1 by design, which would
# hide a finding's exit status, and the test keeps the applications' stderr to itself).
# Every application of BIN DIR is run through a wrapper that copies its stderr to a log;
# "{bin}" in the command stands for the wrappers' folder.
# Usage: sanitized.sh BINDIR COMMAND [ARGS...]
bindir=$1; shift
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
chmod 755 "$work"
log="$work/stderr.log"
mkdir "$work/bin"
for app in "$bindir"/*; do
    [ -f "$app" ] || continue
    name=${app##*/}
    if [ -x "$app" ] && [ "$(head -c 4 "$app" | tail -c 3)" = "ELF" ]; then
        printf '#!/bin/bash\n"%s" "$@" 2> >(tee -a "%s" >&2)\nstatus=$?\nwait\nexit $status\n' "$app" "$log" > "$work/bin/$name"
        chmod 755 "$work/bin/$name"
    else
        cp -p "$app" "$work/bin/$name"
    fi
done
touch "$log" && chmod 666 "$log"
export ASAN_OPTIONS="detect_leaks=1:exitcode=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
args=()
for a in "$@"; do args+=("${a//\{bin\}/$work/bin}"); done
"${args[@]}" 2> >(tee -a "$log" >&2); status=$?
wait
if grep -qE "runtime error:|ERROR: AddressSanitizer|ERROR: LeakSanitizer|SUMMARY: UndefinedBehaviorSanitizer" "$log"; then
    echo "FAIL - sanitizer findings:"
    grep -E -A12 "runtime error:|ERROR: AddressSanitizer|ERROR: LeakSanitizer" "$log" | head -80
    exit 1
fi
echo "no sanitizer findings"
exit $status
