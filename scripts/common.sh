# Shared by setup.sh and test.sh: system packages, the virtual environment, the CMake build.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
VENV="${HEXAPOD_VENV:-$ROOT/.venv}"
BUILD="${HEXAPOD_BUILD_DIR:-$ROOT/build/dev}"
APT_PACKAGES="g++ libeigen3-dev libnlopt-cxx-dev doctest-dev python3-venv clang libclang-rt-14-dev"
APT_PACKAGES="$APT_PACKAGES pkg-config"  # tests/consumer builds against hexapod.pc too

ensure_system_packages() {
  local missing=()
  for pkg in $APT_PACKAGES; do
    dpkg -s "$pkg" >/dev/null 2>&1 || missing+=("$pkg")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "== installing Debian packages: ${missing[*]}"
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}"
}

ensure_venv() {
  if [ ! -x "$VENV/bin/python" ]; then
    echo "== creating virtual environment $VENV"
    python3 -m venv "$VENV"
  fi
  # shellcheck disable=SC1091
  source "$VENV/bin/activate"
  local stamp="$VENV/.requirements-installed"
  if [ ! -f "$stamp" ] || [ "$ROOT/requirements-dev.txt" -nt "$stamp" ]; then
    echo "== installing Python requirements"
    python -m pip install -q --upgrade pip
    python -m pip install -q -r "$ROOT/requirements-dev.txt"
    touch "$stamp"
  fi
}

# Configure and build the C++ library, tests, benchmarks, examples and the in-tree Python module.
build_tree() {
  cmake -S "$ROOT" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release -DHEXAPOD_BUILD_PYTHON=ON \
    -DPython_EXECUTABLE="$VENV/bin/python" "$@" >/dev/null
  cmake --build "$BUILD" -j "$(nproc)"
}
