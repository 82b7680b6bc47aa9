#!/usr/bin/env bash
# Instructions per simulated millisecond of `seatsim iso7096` (the loop and the criteria),
# counted by callgrind, which counts the same on any load: the difference of a 20 s and a
# 10 s run over 10 000 ms, per seat kind. Needs valgrind and the built tool
# (`cargo xtask seatsim`); docs/history.md#speed has the figures.
#
#   bash tests/benches/instructions.sh [SEATSIM] [FMU_DIR]
set -euo pipefail
cd "$(dirname "$0")/../.."
seatsim="${1:-target/seatsim}"
fmu_dir="${2:-target/fmu}"
command -v valgrind >/dev/null || { echo "valgrind is missing: apt-get install -y valgrind" >&2; exit 1; }
[ -x "$seatsim" ] || { echo "$seatsim is missing: cargo xtask seatsim" >&2; exit 1; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
count() { # kind duration -> instructions
    valgrind --tool=callgrind --callgrind-out-file="$work/out" "$seatsim" iso7096 \
        --fmu-dir "$fmu_dir" --kind "$1" --duration "$2" >/dev/null 2>"$work/log" \
        || { cat "$work/log" >&2; exit 1; }
    grep -m1 '^summary:' "$work/out" | awk '{ print $2 }'
}
for kind in passive semi-active active; do
    long=$(count "$kind" 20)
    short=$(count "$kind" 10)
    echo "$kind: $(( (long - short) / 10000 )) instructions per simulated ms"
done
