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
