#!/usr/bin/env bash
# Bilayer strip: softgrain::fem against CalculiX 2.20 (Debian's calculix-ccx), same geometry, mesh
# and mismatch, same machine. Prints both curvatures, Timoshenko's and both wall times.
#
#   benchmarks/fem/runCalculixBilayer.sh [mismatch=0.002] [work directory]
#
# Needs: apt-get install -y --no-install-recommends calculix-ccx; python3; a configured build
# (BUILD_DIR, default build-fem) where the femBenchmark target is built.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=${BUILD_DIR:-$root/build-fem}
mismatch=${1:-0.002}
work=${2:-$build/benchmarks/bilayer}
mkdir -p "$work"
cmake --build "$build" --target femBenchmark -j2 >/dev/null 2>&1
"$build/benchmarks/femBenchmark" --bilayer "$mismatch"
for element in C3D8I C3D8R; do
    python3 "$here/calculixBilayer.py" write "$work" "$mismatch" "$element"
    start=$(date +%s.%N)
    (cd "$work" && OMP_NUM_THREADS=1 ccx bilayer > ccx.log 2>&1)
    end=$(date +%s.%N)
    printf 'CalculiX %s (static, NLGEOM): kappa %s /m, %.3f s (1 thread)\n' "$element" \
        "$(python3 "$here/calculixBilayer.py" curvature "$work")" "$(echo "$end - $start" | bc -l)"
done
