#!/usr/bin/env bash
# `bidacl selftest` on Oclgrind, a second OpenCL implementation: a simulated GPU-typed
# device (32 KiB of local memory, so every op takes its GPU plan) that checks every
# memory access. Fails on a selftest mismatch or on any message Oclgrind logs (invalid
# accesses, API errors, uninitialised values, data races): Oclgrind writes its reports,
# and nothing else, to the --log file.
# usage: selftest.sh BIDACL [OCLGRIND OPTION...] -- [SELFTEST OPTION...]
set -uo pipefail
bidacl=$1
shift
oclgrind_options=()
while [ $# -gt 0 ] && [ "$1" != -- ]; do
  oclgrind_options+=("$1")
  shift
done
[ $# -gt 0 ] && shift
log=$(mktemp --suffix=.oclgrind.log)
trap 'rm -f "$log"' EXIT
oclgrind --log "$log" --num-threads 2 "${oclgrind_options[@]}" "$bidacl" selftest --device oclgrind "$@"
status=$?
# A report starts at column 0; its detail lines are indented.
reports=$(grep -c '^[^[:space:]]' "$log")
if [ "$reports" -gt 0 ]; then
  echo "Oclgrind reported $reports error(s); the first:"
  head -n 40 "$log"
  exit 1
fi
echo "Oclgrind reported no errors"
exit $status
