#!/usr/bin/env bash
# The CTest steps of the byte-level ROS 2 fixtures (tests/ros2/CMakeLists.txt):
#   fixtures.sh generate SOURCE_DIR OUT   write OUT with the independent serialiser
#   fixtures.sh compare SOURCE_DIR OUT    OUT equals the checked-in tests/ros2/fixtures.json
# Node.js and the pinned npm packages are required: without them this fails, never skips.
set -euo pipefail

mode=${1:?usage: fixtures.sh generate|compare SOURCE_DIR OUT}
src=${2:?SOURCE_DIR}
out=${3:?OUT}
here=$src/tests/ros2

case $mode in
  generate)
    if ! command -v node >/dev/null; then
      echo "ros2 fixtures: node is not installed. The byte-level ROS 2 checks need Node.js and" \
           "npm (deploy/bootstrap.sh test installs them: apt-get install nodejs npm, then" \
           "'npm ci' in tests/ros2)." >&2
      exit 1
    fi
    for pkg in @foxglove/rosmsg @foxglove/rosmsg2-serialization @foxglove/omgidl-parser; do
      if [[ ! -f $here/node_modules/$pkg/package.json ]]; then
        echo "ros2 fixtures: $pkg is not installed in $here/node_modules: run 'npm ci' in" \
             "tests/ros2 (deploy/bootstrap.sh test does)." >&2
        exit 1
      fi
    done
    mkdir -p "$(dirname "$out")"
    node "$here/generate_fixtures.js" --msg "$src/ros2/upstream" --idl "$src/idl/mocam.idl" --out "$out"
    echo "ros2 fixtures: wrote $out"
    ;;
  compare)
    if ! diff -u "$here/fixtures.json" "$out" >&2; then
      echo "ros2 fixtures: $out differs from the checked-in tests/ros2/fixtures.json (above)." \
           "If the change is intended, copy it: cp $out $here/fixtures.json" >&2
      exit 1
    fi
    echo "ros2 fixtures: regenerated fixtures equal tests/ros2/fixtures.json"
    ;;
  *)
    echo "usage: fixtures.sh generate|compare SOURCE_DIR OUT" >&2
    exit 2
    ;;
esac
