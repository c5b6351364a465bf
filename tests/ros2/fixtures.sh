#!/usr/bin/env bash
# The CTest steps of the byte-level ROS 2 fixtures (tests/ros2/CMakeLists.txt):
#   fixtures.sh generate SOURCE_DIR OUT   write OUT with the independent serialiser
#   fixtures.sh compare SOURCE_DIR OUT    OUT equals the checked-in tests/ros2/fixtures.json
#   fixtures.sh mismatches SOURCE_DIR     the comparison of ros2/mocam with the IDL fails, naming
#                                          the cause, for each of a list of broken copies
#   fixtures.sh definitions SOURCE_DIR DUMP_TOOL FIXTURES
#                                          the definitions built into mocam (DUMP_TOOL prints
#                                          them) parse with Foxglove's parser and (de)serialise
#                                          FIXTURES (check_definitions.js)
# Node.js and the pinned npm packages are required: without them this fails, never skips.
set -euo pipefail

mode=${1:?usage: fixtures.sh generate|compare|definitions SOURCE_DIR ...}
src=${2:?SOURCE_DIR}
here=$src/tests/ros2

case $mode in
  generate|compare) out=${3:?OUT} ;;
  mismatches) ;;
  definitions) tool=${3:?DUMP_TOOL}; out=${4:?FIXTURES} ;;
esac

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
    node "$here/generate_fixtures.js" --msg "$src/ros2" --idl "$src/idl/mocam.idl" --out "$out"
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
  mismatches)
    # Each case: a file of ros2/mocam/msg, a sed edit, and what the failure must say.
    cases=(
      "IntegrationSettings|s/stall_l_rate/stall_L_rate/|Invalid field name: stall_L_rate"
      "Obstacle|s/string<=64 id/string<=65 id/|mocam::msg::Obstacle differs"
      "IntegrationSettings|s/METHOD_DOPRI5=1/METHOD_DOPRI5=2/|METHOD_DOPRI5=2, but"
      "RunControl|/COMMAND_DONE=4/d|COMMAND_DONE is in no message"
      "RobotState|s/^uint64 step /uint32 step /|mocam::msg::RobotState differs"
      "Scenario|s/^Obstacle\\[\\] obstacles/Obstacle[3] obstacles/|mocam::msg::Scenario differs"
      "ProcessStatus|s/^uint8 state /uint8 lambda /|mocam::msg::ProcessStatus differs"
      "Shadower|s/^string<=64 chases.*//|mocam::msg::Shadower differs"
      "Vec2|s/^float64 y/float64 y\\nfloat64 z/|mocam::msg::Vec2 differs"
    )
    tmp=$(mktemp -d)
    trap 'rm -rf "$tmp"' EXIT
    failed=0
    for c in "${cases[@]}"; do
      IFS='|' read -r file edit expect <<<"$c"
      rm -rf "$tmp/ros2"
      cp -r "$src/ros2" "$tmp/ros2"
      sed -i "$edit" "$tmp/ros2/mocam/msg/$file.msg"
      if cmp -s "$src/ros2/mocam/msg/$file.msg" "$tmp/ros2/mocam/msg/$file.msg"; then
        echo "ros2 fixtures: the edit '$edit' changed nothing in $file.msg" >&2
        failed=1
        continue
      fi
      if node "$here/generate_fixtures.js" --msg "$tmp/ros2" --idl "$src/idl/mocam.idl" \
          --out "$tmp/out.json" 2>"$tmp/err"; then
        echo "ros2 fixtures: $file.msg with '$edit' was accepted" >&2
        failed=1
      elif ! grep -qF -- "$expect" "$tmp/err"; then
        echo "ros2 fixtures: $file.msg with '$edit' failed without '$expect':" >&2
        cat "$tmp/err" >&2
        failed=1
      fi
    done
    [[ $failed == 0 ]] && echo "ros2 fixtures: all ${#cases[@]} broken copies of ros2/mocam rejected"
    exit $failed
    ;;
  definitions)
    dump=$(dirname "$out")/definitions.json
    "$tool" > "$dump"
    node "$here/check_definitions.js" --msg "$src/ros2" --definitions "$dump" --fixtures "$out"
    ;;
  *)
    echo "usage: fixtures.sh generate|compare|definitions SOURCE_DIR ..." >&2
    exit 2
    ;;
esac
