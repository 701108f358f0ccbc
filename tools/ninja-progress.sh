#!/usr/bin/env bash
# Filters a CMake/Ninja build's output (stdin) into one progress line at every
# STEP percent, as the build goes:
#   cmake --build DIR 2>&1 | tools/ninja-progress.sh LABEL [STEP]
# Debian's awk is mawk, which reads a pipe in blocks unless -W interactive:
# the lines would otherwise arrive all at once at the end of the build.
set -euo pipefail
label=$1 step=${2:-5}
awk_cmd=(awk)
awk -W version 2>&1 | grep -q mawk && awk_cmd=(awk -W interactive)
"${awk_cmd[@]}" -v label="$label" -v step="$step" '/^\[[0-9]+\/[0-9]+\]/ {
    split(substr($1, 2, length($1) - 2), m, "/"); p = int(100 * m[1] / m[2]);
    if (p >= next_p) { printf "kinegen: %s %3d %% (%d/%d)\n", label, p, m[1], m[2]; fflush(); next_p = p - p % step + step } }'
