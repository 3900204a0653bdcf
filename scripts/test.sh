#!/usr/bin/env bash
# The whole test suite, as CI runs it: install, then three builds.
#  1. -Wall -Wextra -Werror, all tests under ctest;
#  2. ASan+UBSan, all tests again;
#  3. the clang libFuzzer targets (parser; world and meshes), 60 s each,
#     side by side (in the fuzz build).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
jobs=$(nproc)

cmake -S . -B build-ci -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVRML_WERROR=ON > /dev/null
cmake --build build-ci -j"$jobs"
(cd build-ci && ctest --output-on-failure -j"$jobs")

cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DVRML_WERROR=ON -DVRML_SANITIZE=ON > /dev/null
cmake --build build-asan -j"$jobs"
(cd build-asan && ctest --output-on-failure -j"$jobs")

CC=clang-14 cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVRML_WERROR=ON -DVRML_FUZZ=ON > /dev/null
cmake --build build-fuzz -j"$jobs"
(cd build-fuzz && ctest --output-on-failure -R fuzz -j2)
