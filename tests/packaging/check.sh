#!/usr/bin/env bash
# Install srpgnc from BUILD_DIR into a temporary prefix, then configure, build and run a
# downstream project that uses find_package(srpgnc).
set -euo pipefail
build_dir="$1"; source_dir="$2"
cxx_flags="${3:-}"; link_flags="${4:-}"  # the build's own (the sanitizer leg links sanitized libraries)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build_dir" --prefix "$work/prefix" > /dev/null
cmake -S "$source_dir/tests/packaging/consumer" -B "$work/build" -G Ninja -DCMAKE_PREFIX_PATH="$work/prefix" \
      -DCMAKE_CXX_FLAGS="$cxx_flags" -DCMAKE_EXE_LINKER_FLAGS="$link_flags" > /dev/null
cmake --build "$work/build" > /dev/null
"$work/build/consumer_closed_loop"
"$work/build/consumer"
# The core and the ground tools alone, with SUNDIALS and yaml-cpp unfindable: the package must
# not look for them.
cmake -S "$source_dir/tests/packaging/consumer_core" -B "$work/build-core" -G Ninja -DCMAKE_PREFIX_PATH="$work/prefix" \
      --no-warn-unused-cli -DCMAKE_DISABLE_FIND_PACKAGE_SUNDIALS=TRUE -DCMAKE_DISABLE_FIND_PACKAGE_yaml-cpp=TRUE \
      -DCMAKE_CXX_FLAGS="$cxx_flags" -DCMAKE_EXE_LINKER_FLAGS="$link_flags" > /dev/null
cmake --build "$work/build-core" > /dev/null
"$work/build-core/consumer_core" > /dev/null
"$work/build-core/consumer_ground"
# The same two through pkg-config (srpgnc.pc) and the compiler alone.
pc="$work/prefix/lib/pkgconfig"
[ -d "$pc" ] || pc="$(dirname "$(find "$work/prefix" -name srpgnc.pc | head -1)")"
for consumer in consumer/main.cpp consumer_core/ground.cpp; do
  # shellcheck disable=SC2046,SC2086
  c++ $cxx_flags "$source_dir/tests/packaging/$consumer" -o "$work/pc_consumer" \
      $(PKG_CONFIG_PATH="$pc" pkg-config --define-prefix --cflags --libs srpgnc) $link_flags
  "$work/pc_consumer" > /dev/null
done
echo "pkg-config: core and ground consumers ok"
# The installed executable from outside the source and build trees; hidden (an empty tmpfs over
# each) when unshare can make a mount namespace, so that nothing there can be read.
prefix="$work/prefix"
cp "$source_dir/tests/packaging/installed_run.sh" "$work/"
if unshare -rm true 2> /dev/null; then
  unshare -rm bash -c "mount -t tmpfs none '$source_dir' && mount -t tmpfs none '$build_dir' 2> /dev/null; \
                       bash '$work/installed_run.sh' '$prefix' '$work'"
  hidden="source and build trees hidden"
else
  bash "$work/installed_run.sh" "$prefix" "$work"
  hidden="source tree present: this machine has no mount namespaces"
fi
echo "installed: run, scenario and campaign from $prefix ok ($hidden)"
