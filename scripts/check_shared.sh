#!/usr/bin/env bash
# The C++ package as shared libraries (HYPERSPRING_BUILD_SHARED), in two shapes:
# 1. without the optional simulator component (HYPERSPRING_WITH_SIMULATOR=OFF) and with Box2D
#    made unfindable, so nothing but the simulator may need it. Installs it, checks what the
#    libraries export (namespace hyperspring only: no yaml-cpp or Eigen instantiations, no
#    Box2D at all), builds and runs the examples against it with find_package(hyperspring),
#    and checks that asking for the missing component fails.
# 2. with the simulator: the same build folder reconfigured (only libhyperspring_simulator.so
#    is new), installed to a second prefix; its libraries export namespace hyperspring only,
#    only the simulator library needs Box2D, the installed libraries find each other ($ORIGIN),
#    and the examples, the simulator one included
#    (find_package(hyperspring COMPONENTS simulator), a closed-loop run of the doorway
#    scenario, well under a second), build and run against the shared libraries.
# Called by scripts/test.sh.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
jobs="${HYPERSPRING_JOBS:-2}"
prefix="$root/build/prefix-shared"

cmake -S . -B build/shared -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX="$prefix" \
  -DHYPERSPRING_BUILD_SHARED=ON -DHYPERSPRING_WITH_SIMULATOR=OFF -DCMAKE_DISABLE_FIND_PACKAGE_box2d=ON \
  -DHYPERSPRING_BUILD_TESTS=OFF -DHYPERSPRING_BUILD_BENCHMARKS=OFF -DHYPERSPRING_BUILD_EXAMPLES=OFF \
  -DHYPERSPRING_WERROR=ON > /dev/null
cmake --build build/shared -j"$jobs"
rm -rf "$prefix"
cmake --install build/shared > /dev/null
# check_exports LIBDIR LIB...: each LIB exists and exports namespace hyperspring only.
check_exports() {
  local dir="$1" lib f exported
  shift
  for lib in "$@"; do
    f="$dir/$lib"
    [ -f "$f" ] || { echo "missing $f"; exit 1; }
    exported="$(nm -D --defined-only "$f" | awk '{print $3}' | c++filt)"
    [ "$(grep -c 'hyperspring::' <<< "$exported")" -gt 50 ] || { echo "$lib exports too few hyperspring symbols"; exit 1; }
    if grep -v -E 'hyperspring::|^_init$|^_fini$' <<< "$exported" | grep -E 'YAML::|b2[A-Z]|Eigen::|^std::' ; then
      echo "$lib exports symbols outside namespace hyperspring (above)"; exit 1
    fi
  done
}
# no_box2d LIBDIR LIB...: none of them needs Box2D.
no_box2d() {
  local dir="$1" lib
  shift
  for lib in "$@"; do
    if readelf -d "$dir/$lib" | grep NEEDED | grep -i box2d; then echo "$lib needs Box2D"; exit 1; fi
  done
}
# run_examples BUILD LIBDIR: runs every example built in BUILD; each must use LIBDIR's libraries.
run_examples() {
  local exe deps
  for exe in "$1"/example_*; do
    echo "-- running $exe (shared)"; "$exe" > /dev/null
    deps="$(ldd "$exe")"
    grep -q "$2/libhyperspring" <<< "$deps" || { echo "$exe does not use the shared library"; exit 1; }
  done
}

libdir="$(dirname "$(find "$prefix" -name 'libhyperspring.so' | head -1)")"
check_exports "$libdir" libhyperspring.so libhyperspring_io.so
no_box2d "$libdir" libhyperspring.so libhyperspring_io.so
[ -z "$(find "$prefix" -name 'libhyperspring_simulator*')" ] || { echo "simulator library installed although off"; exit 1; }
echo "-- shared libraries export namespace hyperspring only; no Box2D anywhere"

rm -rf build/consumer-shared
cmake -S examples -B build/consumer-shared -G Ninja -DCMAKE_PREFIX_PATH="$prefix" -DHYPERSPRING_WERROR=ON > /dev/null
cmake --build build/consumer-shared -j"$jobs"
[ ! -e build/consumer-shared/example_simulate_doorway ] || { echo "simulator example built without it"; exit 1; }
run_examples build/consumer-shared "$libdir"

probe="$(mktemp -d)"
trap 'rm -rf "$probe"' EXIT
cat > "$probe/CMakeLists.txt" <<'CMAKE'
cmake_minimum_required(VERSION 3.21)
project(probe LANGUAGES CXX)
find_package(hyperspring CONFIG REQUIRED COMPONENTS simulator)
CMAKE
if cmake -S "$probe" -B "$probe/build" -DCMAKE_PREFIX_PATH="$prefix" > "$probe/log" 2>&1; then
  echo "find_package(hyperspring COMPONENTS simulator) succeeded without the simulator"; exit 1
fi
grep -q "simulator" "$probe/log"
echo "-- find_package(hyperspring COMPONENTS simulator) fails cleanly where it was not built"

echo "-- shared libraries with the simulator component"
prefix_sim="$root/build/prefix-shared-sim"
cmake -S . -B build/shared -DCMAKE_INSTALL_PREFIX="$prefix_sim" -DHYPERSPRING_WITH_SIMULATOR=ON \
  -DCMAKE_DISABLE_FIND_PACKAGE_box2d=OFF > /dev/null
cmake --build build/shared -j"$jobs"
rm -rf "$prefix_sim"
cmake --install build/shared > /dev/null
libdir_sim="$(dirname "$(find "$prefix_sim" -name 'libhyperspring.so' | head -1)")"
check_exports "$libdir_sim" libhyperspring.so libhyperspring_io.so libhyperspring_simulator.so
no_box2d "$libdir_sim" libhyperspring.so libhyperspring_io.so
readelf -d "$libdir_sim/libhyperspring_simulator.so" | grep NEEDED | grep -q -i box2d ||
  { echo "libhyperspring_simulator.so does not name Box2D"; exit 1; }
readelf -d "$libdir_sim/libhyperspring_simulator.so" | grep NEEDED | grep -q 'libhyperspring\.so' ||
  { echo "libhyperspring_simulator.so does not link the shared core"; exit 1; }
# The simulator example links only hyperspring::simulator and hyperspring::io, so the loader finds
# libhyperspring.so through their RUNPATH ($ORIGIN), not the program's (CMakeLists.txt).
for lib in libhyperspring_io.so libhyperspring_simulator.so; do
  readelf -d "$libdir_sim/$lib" | grep -E 'R(UN)?PATH' | grep -q '\$ORIGIN' || { echo "$lib has no \$ORIGIN runpath"; exit 1; }
done

cmake -S "$probe" -B "$probe/build-sim" -DCMAKE_PREFIX_PATH="$prefix_sim" > "$probe/log-sim" 2>&1 ||
  { cat "$probe/log-sim"; echo "find_package(hyperspring COMPONENTS simulator) failed although built"; exit 1; }

rm -rf build/consumer-shared-sim
cmake -S examples -B build/consumer-shared-sim -G Ninja -DCMAKE_PREFIX_PATH="$prefix_sim" -DHYPERSPRING_WERROR=ON > /dev/null
cmake --build build/consumer-shared-sim -j"$jobs"
[ -x build/consumer-shared-sim/example_simulate_doorway ] || { echo "simulator example not built"; exit 1; }
ldd build/consumer-shared-sim/example_simulate_doorway | grep -q "$libdir_sim/libhyperspring_simulator\.so" ||
  { echo "example_simulate_doorway does not use the shared simulator library"; exit 1; }
run_examples build/consumer-shared-sim "$libdir_sim"
echo "-- shared libraries with the simulator: exports, Box2D in the simulator only, examples run"
