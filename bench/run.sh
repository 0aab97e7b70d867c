#!/bin/bash
# Command-level benchmarks; each bench/b_*.sh gets the pnsim binary as $1.
set -eu
for b in "$(dirname "$0")"/b_*.sh; do [ -e "$b" ] && bash "$b" "$(realpath "$1")"; done
exit 0
