#!/usr/bin/env bash
# bidacl on an accelerator machine, in one go: builds the engine alone (BIDACL_VIDEO=OFF:
# a C++17 compiler, CMake, the OpenCL headers and ICD loader, zlib, and the header-only
# nlohmann-json and CLI11), runs `bidacl
# selftest` and times every network at 256×512 and 720p on the chosen device
# (BIDACL_DEVICE, default the first GPU) and, where PyTorch with CUDA is importable, the
# authors' release on the same frames; then prints one table. Sized to finish within 10
# minutes on one GPU.
#   bench/device_check.sh [--quick] [--sizes 256x512,720x1280] [--frames 4] [--iters N]
#                         [--build DIR] [--baseline DIR]
# --quick: the small selftest, 2 iterations (BiDAStereo's least), the first size only (checks the
# script on a CPU).
# --baseline: the release and its environment (default: baseline/ beside this script if
# it was copied there, else ../shared/baseline of the checkout).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$here")
build=$root/build-engine sizes=256x512,720x1280 frames=4 iters="" selftest_size=full baseline=""
while [ $# -gt 0 ]; do
  case $1 in
    --quick) selftest_size=small iters=2 quick=1 ;;
    --sizes) sizes=$2; shift ;;
    --frames) frames=$2; shift ;;
    --iters) iters=$2; shift ;;
    --build) build=$2; shift ;;
    --baseline) baseline=$2; shift ;;
    *) echo "device_check.sh: unknown option $1 (see the header of $0)" >&2; exit 2 ;;
  esac
  shift
done
[ -n "${quick:-}" ] && sizes=${sizes%%,*}
log=$build/device_check
mkdir -p "$log"

# An OpenCL driver for the device, and the headers and loader to build against.
if ! ls /etc/OpenCL/vendors/*.icd > /dev/null 2>&1; then
  echo "device_check.sh: no OpenCL ICD in /etc/OpenCL/vendors: install your GPU vendor's OpenCL driver" \
       "(NVIDIA: the driver's OpenCL part, e.g. Debian's nvidia-opencl-icd; AMD: rocm-opencl; Intel: intel-opencl-icd)" >&2
  exit 1
fi
for h in CL/cl.h:"opencl-headers ocl-icd-opencl-dev" CL/opencl.hpp:opencl-clhpp-headers \
         nlohmann/json.hpp:nlohmann-json3-dev CLI/CLI.hpp:libcli11-dev zlib.h:zlib1g-dev; do
  if ! echo "#include <${h%%:*}>" | ${CXX:-c++} -std=c++17 -x c++ -fsyntax-only - 2> /dev/null; then
    echo "device_check.sh: ${h%%:*} missing: apt-get install ${h#*:}" >&2
    exit 1
  fi
done

start=$(date +%s)
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DBIDACL_VIDEO=OFF > "$log/configure.txt"
cmake --build "$build" -j"$(nproc)" --target bidacl bench_networks > "$log/build.txt"
built=$(date +%s)

"$build/bidacl" selftest --size "$selftest_size" > "$log/selftest.txt" || true
selftest=$(tail -n 1 "$log/selftest.txt")
failures=$(grep -c '^FAIL' "$log/selftest.txt" || true)
tested=$(date +%s)

bench_args=(--sizes "$sizes" --frames "$frames")
[ -n "$iters" ] && bench_args+=(--iters "$iters")
"$build/bench/bench_networks" "${bench_args[@]}" > "$log/bidacl.txt"
device=$(head -n 1 "$log/bidacl.txt")
benched=$(date +%s)

# The release, where PyTorch has CUDA.
[ -z "$baseline" ] && { [ -d "$here/baseline" ] && baseline=$here/baseline || baseline=$root/../shared/baseline; }
: > "$log/release.txt"
release="release: not run (no PyTorch with CUDA here)"
if python3 -c 'import torch, sys; sys.exit(0 if torch.cuda.is_available() else 1)' 2> /dev/null; then
  if [ -f "$baseline/time_official.py" ]; then
    python3 "$here/release_cuda.py" "$baseline" "${bench_args[@]}" > "$log/release.txt" 2> "$log/release_err.txt" || true
    release=$(head -n 1 "$log/release.txt")
  else
    release="release: not run (no time_official.py in $baseline)"
  fi
fi
done_at=$(date +%s)

echo "## bidacl device check"
echo
echo "- $device"
failing=""
[ "$failures" -gt 0 ] && failing="; failing: $(grep '^FAIL' "$log/selftest.txt" | awk '{print $2}' | sort -u | tr '\n' ' ')"
echo "- selftest ($selftest_size): $selftest$failing"
echo "- $release"
echo "- time: build $((built - start)) s, selftest $((tested - built)) s, bidacl networks $((benched - tested)) s, release $((done_at - benched)) s"
echo "- logs: $log"
echo
echo "| network | size | iterations | frames | bidacl ms/frame | bidacl peak MB | release ms/frame | release peak MB |"
echo "| --- | --- | --- | --- | ---: | ---: | ---: | ---: |"
# bench_networks rows: network HxW iters frames ms peak; release rows: network HxW ms peak (or n/a why).
awk 'FILENAME == ARGV[1] { if (NF >= 4 && $2 ~ /x/) { k = $1 " " $2; r[k] = $3; p[k] = ($4 == "n/a") ? "" : $4 } next }
     NF == 6 && $2 ~ /^[0-9]+x[0-9]+$/ {
       k = $1 " " $2
       printf "| %s | %s | %s | %s | %s | %s | %s | %s |\n", $1, $2, $3, $4, $5, $6, (k in r) ? r[k] : "–", (k in p && p[k] != "nan") ? p[k] : "–"
     }' "$log/release.txt" "$log/bidacl.txt"
