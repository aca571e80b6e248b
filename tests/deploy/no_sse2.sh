#!/usr/bin/env bash
# The robot build has no SSE or SSE2 instruction in the binaries that go onto the Nao V3 (issue
# 19): its AMD Geode LX has MMX and 3DNow! only (report §3.1.2), so one such instruction is a
# SIGILL on the robot. Each binary must be 32-bit x86, and its disassembly must name no XMM/YMM
# register and none of the SSE2 instructions that use none (fences, clflush, movnti).
#   no_sse2.sh BINARY...
set -euo pipefail
status=0
for f in "$@"; do
  if [ ! -f "$f" ]; then echo "FAIL: no $f"; status=1; continue; fi
  if ! file -b "$f" | grep -q 'ELF 32-bit LSB.*Intel 80386'; then
    echo "FAIL: $f is not a 32-bit x86 binary: $(file -b "$f")"; status=1; continue
  fi
  insns="$(objdump -d --no-show-raw-insn "$f" | grep -c $'\t' || true)"
  [ "$insns" -gt 10 ] || { echo "FAIL: objdump found only $insns instructions in $f"; status=1; continue; }
  bad="$(objdump -d --no-show-raw-insn "$f" |
         grep -E '%[xy]mm[0-9]|[[:space:]](mfence|lfence|sfence|clflush|movnti|maskmovq|maskmovdqu|ldmxcsr|stmxcsr|fxsave|fxrstor)([[:space:]]|$)' || true)"
  if [ -n "$bad" ]; then
    echo "FAIL: $f has $(echo "$bad" | wc -l) SSE/SSE2 instructions, e.g.:"
    printf "%s\n" "$bad" | sed -n 1,5p
    status=1
  else
    echo "ok: $f: $insns instructions, none SSE or SSE2"
  fi
done
exit $status
