#!/usr/bin/env bash
# The installed package works for a project outside this tree: install the build into a fresh
# prefix, configure and build tests/package/consumer with find_package(vfc) against it, run it.
# usage: package_test.sh BUILD_DIR SOURCE_DIR WORK_DIR
set -euo pipefail
build=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
for f in include/vfc/cull/registry.h include/vfc/math/frustum.h include/vfc/scene/hierarchy_builder.h \
         lib/cmake/vfc/vfcConfig.cmake $([ -e "$build/vfcview" ] && echo bin/vfcview); do
    [ -e "$work/prefix/$f" ] || { echo "FAIL: $f not installed"; exit 1; }
done
# Internal headers stay out of the package.
[ ! -e "$work/prefix/include/vfc/cull/traversal.h" ] || { echo "FAIL: an internal header was installed"; exit 1; }
cmake -S "$src/tests/package/consumer" -B "$work/consumer" -G Ninja -DCMAKE_PREFIX_PATH="$work/prefix" \
    -DCMAKE_BUILD_TYPE=Release > "$work/configure.log"
cmake --build "$work/consumer" > "$work/build.log"
"$work/consumer/vfc_consumer"
