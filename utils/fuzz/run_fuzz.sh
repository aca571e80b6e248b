#!/bin/sh
# run_fuzz.sh <fuzzer> <seed dir> <work dir> <runs> <max len>
# One fixed-length libFuzzer run for ctest: new inputs go to a fresh work dir so the seeds stay
# as generated; any crash, sanitizer report, timeout or FUZZ_CHECK failure exits non-zero.
set -e
rm -rf "$3"
mkdir -p "$3"
exec "$1" -runs="$4" -seed=1 -max_len="$5" -error_exitcode=77 -timeout=10 \
  -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$3/" "$3" "$2"
