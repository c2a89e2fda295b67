# Shared by scripts/run and scripts/test: installs the Debian packages FlexTeach needs (only the
# missing ones; with sudo when not root) and configures + builds a build tree.
set -euo pipefail

FLEXTEACH_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

# Every Debian 12 package the build, the tests and the comparison scripts use.
FLEXTEACH_PACKAGES=(
  build-essential cmake ninja-build pkg-config git
  qt6-base-dev libqcustomplot-dev libgl-dev
  libeigen3-dev libsqlite3-dev nlohmann-json3-dev libcli11-dev libexpected-dev
  libgtest-dev libgmock-dev libbenchmark-dev libmatio-dev libfftw3-dev
  xvfb xauth fonts-dejavu-core poppler-utils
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

# flexteach_build <build-dir> [cmake options...]: configures once (ninja re-runs CMake by itself
# when a CMakeLists changes), then builds with every core.
flexteach_build() {
  local dir="$1"
  shift
  local werror=OFF
  [ "${CI:-}" = "true" ] && werror=ON
  if [ ! -f "$dir/build.ninja" ]; then
    cmake -S "$FLEXTEACH_ROOT" -B "$dir" -G Ninja -DFLEXTEACH_WERROR="$werror" "$@"
  else
    cmake "$dir" -DFLEXTEACH_WERROR="$werror" "$@" >/dev/null
  fi
  cmake --build "$dir" -j "$(nproc)"
}
