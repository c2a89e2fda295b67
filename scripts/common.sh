# Shared by scripts/run and scripts/test: installs the Debian packages FlexTeach needs (only the
# missing ones; with sudo when not root) and configures + builds a build tree.
set -euo pipefail

FLEXTEACH_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

# Every Debian 12 package the build, the tests and the comparison scripts use.
FLEXTEACH_PACKAGES=(
  build-essential cmake ninja-build pkg-config git ccache mold
  qt6-base-dev libqcustomplot-dev libgl-dev
  libeigen3-dev libsqlite3-dev nlohmann-json3-dev libcli11-dev libexpected-dev
  libgtest-dev libgmock-dev libbenchmark-dev libmatio-dev libfftw3-dev
  xvfb xauth fonts-dejavu-core poppler-utils
  linuxcnc-uspace  # halrun/halstreamer/halsampler: the LinuxCNC export's HAL round-trip test
)

flexteach_install_packages() {
  local missing=()
  for p in "${FLEXTEACH_PACKAGES[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$p")
    fi
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "FlexTeach: installing ${missing[*]}"
  local sudo=()
  [ "$(id -u)" -ne 0 ] && sudo=(sudo)
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -qq
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
    "${missing[@]}"
}

# Phase timing: flexteach_phase NAME CMD... runs CMD and records how long it took;
# flexteach_phase_report prints the table (scripts/test ends with it, docs/build.md quotes it).
FLEXTEACH_PHASES=()
flexteach_phase() {
  local name="$1"
  shift
  local start ms status=0
  start=$(date +%s%N)
  "$@" || status=$?
  ms=$((($(date +%s%N) - start) / 1000000))
  FLEXTEACH_PHASES+=("$(printf '%-30s %6d.%01d s%s' "$name" $((ms / 1000)) $((ms % 1000 / 100)) \
    "$([ "$status" -eq 0 ] || echo "  (failed: exit $status)")")")
  return "$status"
}
flexteach_phase_report() {
  echo "== time per phase"
  printf '%s\n' "${FLEXTEACH_PHASES[@]}"
  printf '%-30s %6d s\n' "total (since the script started)" "$SECONDS"
}

# flexteach_configure <build-dir> [cmake options...]: configures once (ninja re-runs CMake by
# itself when a CMakeLists changes; new options are applied to an existing tree).
flexteach_configure() {
  local dir="$1"
  shift
  local werror=OFF
  [ "${CI:-}" = "true" ] && werror=ON
  if [ ! -f "$dir/build.ninja" ]; then
    cmake -S "$FLEXTEACH_ROOT" -B "$dir" -G Ninja -DFLEXTEACH_WERROR="$werror" "$@"
  else
    cmake "$dir" -DFLEXTEACH_WERROR="$werror" "$@" >/dev/null
  fi
}

# flexteach_build <build-dir> [cmake options...]: configures, then builds with every core.
flexteach_build() {
  flexteach_configure "$@"
  cmake --build "$1" -j "$(nproc)"
}

# flexteach_ctest <build-dir>: runs the tree's tests with ctest. Outside CI a passed test
# executable is not run again while nothing it depends on changed (a test-result cache, as
# Bazel's): its key is the SHA-256 of the executable, of the FlexTeach programs it starts
# (flexteach-cli for test_cli; flexteach and flexteach-cli for test_ui), of the data the tests
# read at run time (resources/, the non-source files under tests/), of these scripts, of the
# sanitizer and Qt environment and of the installed package versions. Every test of a changed
# or failed executable runs. CI=true (unless FLEXTEACH_TEST_CACHE=1) or FLEXTEACH_TEST_CACHE=0
# runs every test; the cache lives in <build-dir>/test-cache/ (delete it to force a full run).
flexteach_ctest() {
  local dir="$1"
  shift
  local use_cache=1
  [ "${CI:-}" = "true" ] && use_cache=0
  if [ "${FLEXTEACH_TEST_CACHE:-$use_cache}" = "0" ]; then
    ctest --test-dir "$dir" --output-on-failure "$@"
    return
  fi
  local cache="$dir/test-cache" salt labels=() stale=() fresh=0 label key status=0
  mkdir -p "$cache"
  salt="$({
    find "$FLEXTEACH_ROOT/resources" "$FLEXTEACH_ROOT/tests" -type f \
      ! -name '*.cpp' ! -name '*.hpp' -print0 | sort -z | xargs -0 sha256sum
    sha256sum "$FLEXTEACH_ROOT/scripts/common.sh" "$FLEXTEACH_ROOT/scripts/test"
    env | grep -E '^(ASAN|LSAN|UBSAN|QT_QPA)_' | sort
    dpkg-query -W 2>/dev/null
  } | sha256sum | cut -c1-64)"
  mapfile -t labels < <(ctest --test-dir "$dir" --print-labels | sed -n 's/^  //p')
  for label in "${labels[@]}"; do
    key="$(flexteach_test_key "$dir" "$label" "$salt")"
    if [ -n "$key" ] && [ -f "$cache/$label" ] && [ "$(cat "$cache/$label")" = "$key" ]; then
      fresh=$((fresh + $(ctest --test-dir "$dir" -N -L "^$label\$" | sed -n 's/^Total Tests: //p')))
    else
      stale+=("$label")
    fi
  done
  # Unlabelled tests (Architecture.Includes: it reads the sources) always run.
  ctest --test-dir "$dir" --output-on-failure -LE '.' "$@" || status=$?
  local lstatus=0 failed="$dir/Testing/Temporary/LastTestsFailed.log"
  if [ ${#stale[@]} -eq 0 ]; then
    echo "FlexTeach: the other $fresh tests are cached (executables and inputs unchanged since" \
      "they passed; CI=true or FLEXTEACH_TEST_CACHE=0 runs them)"
  else
    [ "$fresh" -gt 0 ] && echo "FlexTeach: $fresh tests cached (unchanged since they passed);" \
      "running ${stale[*]}"
    local regex
    regex="^($(IFS='|'; echo "${stale[*]}"))\$"
    rm -f "$failed"
    ctest --test-dir "$dir" --output-on-failure -L "$regex" "$@" || lstatus=$?
  fi
  for label in "${stale[@]}"; do
    key="$(flexteach_test_key "$dir" "$label" "$salt")"
    rm -f "$cache/$label"
    [ -n "$key" ] || continue
    if [ "$lstatus" -ne 0 ]; then
      [ -f "$failed" ] || continue
      # Passed only when none of its tests is in ctest's list of failures.
      if ctest --test-dir "$dir" -N -L "^$label\$" | sed -n 's/^ *Test *#[0-9]*: //p' |
        grep -qxFf <(sed 's/^[0-9]*://' "$failed"); then
        continue
      fi
    fi
    echo "$key" >"$cache/$label"
  done
  [ "$lstatus" -eq 0 ] || status=$lstatus
  return "$status"
}

# The cache key of one test executable (label = its target name); empty when it is missing.
flexteach_test_key() {
  local dir="$1" label="$2" salt="$3" files=()
  files+=("$dir/tests/$label")
  case "$label" in
    test_cli) files+=("$dir/app/flexteach-cli") ;;
    test_ui) files+=("$dir/app/flexteach" "$dir/app/flexteach-cli") ;;
  esac
  for f in "${files[@]}"; do [ -f "$f" ] || return 0; done
  { echo "$salt"; sha256sum "${files[@]}"; } | sha256sum | cut -c1-64
}
