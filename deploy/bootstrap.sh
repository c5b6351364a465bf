#!/usr/bin/env bash
# mocam bootstrap: installs what is missing on Debian 12, builds, and runs the main job or the tests.
#
#   deploy/bootstrap.sh main   # set up, build, run paper scenario 1 as DDS processes (out/...)
#   deploy/bootstrap.sh test   # set up (also Node.js and tests/ros2's npm packages), build, run
#                              # every test (Release suite with the lint checks + ASan/UBSan unit
#                              # tests)
#
# Environment: MOCAM_JOBS (parallel build jobs, default: nproc), MOCAM_SKIP_APT=1 (do not apt-get).
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$here"
jobs=${MOCAM_JOBS:-$(nproc)}

packages=(
  build-essential cmake git pkg-config
  libeigen3-dev libyaml-cpp-dev libboost-dev libcli11-dev nlohmann-json3-dev libspdlog-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  gnuplot-nox iproute2 procps python3
  clang-format-14 clang-tidy-14
)

install_packages() {
  [[ ${MOCAM_SKIP_APT:-0} == 1 ]] && return 0
  local missing=()
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  ((${#missing[@]} == 0)) && return 0
  echo "bootstrap: installing ${missing[*]}"
  local sudo=""
  [[ $(id -u) != 0 ]] && sudo=sudo
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

# Test only: the byte-level ROS 2 fixtures (tests/ros2) are written by a Node.js serialiser whose
# npm packages are pinned in tests/ros2/package-lock.json. Checked by command, not by package
# name: a Node.js from another source (e.g. one that bundles npm) is as good.
install_test_node() {
  if [[ ${MOCAM_SKIP_APT:-0} != 1 ]] && ! { command -v node && command -v npm; } >/dev/null; then
    echo "bootstrap: installing nodejs npm"
    local sudo=""
    [[ $(id -u) != 0 ]] && sudo=sudo
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends nodejs npm
  fi
  # Not fatal: without the packages ctest's ros2.fixtures.generate fails and says why, and the
  # other tests still run.
  if ! (cd tests/ros2 && npm ci --no-audit --no-fund); then
    echo "bootstrap: npm ci in tests/ros2 failed: the ROS 2 fixture tests will fail" >&2
  fi
}

build() {  # build DIR [cmake options...]
  local dir=$1; shift
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
  cmake --build "$dir" -j "$jobs"
}

case "${1:-}" in
  main)
    install_packages
    build build
    mkdir -p out
    # Paper scenario 1 with every robot its own process over DDS (loopback only): coordinator,
    # recorder and one agent per robot, lock-step, equal to `mocam simulate` of the same file.
    exec build/bin/mocam run deploy/scenarios/paper-scenario-1.yaml --out out/paper-scenario-1
    ;;
  test)
    install_packages
    install_test_node
    # The unit tests under AddressSanitizer and UndefinedBehaviorSanitizer first, then the whole
    # suite (unit, command-line and multi-process tests, and the format and clang-tidy checks)
    # in the Release build.
    build build-asan -DMOCAM_SANITIZE=ON -DMOCAM_WITH_DDS=OFF -DMOCAM_BUILD_BENCHMARKS=OFF
    (cd build-asan && ctest --output-on-failure -j "$jobs" -L unit --timeout 600)
    # compile_commands.json: lint.tidy runs clang-tidy with the build's flags.
    build build -DCMAKE_EXPORT_COMPILE_COMMANDS=ON
    # The multi-process DDS tests are timing-sensitive on a loaded 2-core machine (docs/DDS.md,
    # "Known limits"): a failed one is run again, up to 3 times; deterministic tests pass at once.
    (cd build && ctest --output-on-failure -j "$jobs" --timeout 600 --repeat until-pass:3)
    ;;
  *)
    echo "usage: deploy/bootstrap.sh main|test" >&2
    exit 2
    ;;
esac
