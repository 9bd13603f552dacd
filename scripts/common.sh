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

# The venv with only CMake and Ninja (the versions requirements-dev.txt asks for), so that a build can
# start while pip installs the rest (ensure_venv).
ensure_build_tools() {
  if [ ! -x "$VENV/bin/python" ]; then
    echo "== creating virtual environment $VENV"
    python3 -m venv "$VENV"
  fi
  # shellcheck disable=SC1091
  source "$VENV/bin/activate"
  if [ ! -x "$VENV/bin/cmake" ] || [ ! -x "$VENV/bin/ninja" ]; then
    mapfile -t tools < <(grep -E '^(cmake|ninja)([<>=! ;]|$)' "$ROOT/requirements-dev.txt")
    python -m pip install -q "${tools[@]}"
  fi
}

# The libFuzzer targets (clang + ASan + UBSan, $FUZZ_BUILD; docs/reliability.md), log $FUZZ_BUILD.log.
# scripts/test.sh starts this early (while pip installs the Python requirements, the machine is
# otherwise idle) and scripts/fuzz.sh calls it again: a lock makes the later call wait for the
# earlier one, whose work it then finds done.
FUZZ_BUILD="${HEXAPOD_FUZZ_BUILD_DIR:-$ROOT/build/fuzz}"
build_fuzz_targets() {
  local jobs="${1:-$(nproc)}"
  mkdir -p "$FUZZ_BUILD"
  (
    flock 9
    cmake -S "$ROOT" -B "$FUZZ_BUILD" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
      -DCMAKE_CXX_COMPILER=clang++ \
      -DHEXAPOD_BUILD_FUZZ=ON -DHEXAPOD_BUILD_TESTS=OFF -DHEXAPOD_BUILD_BENCH=OFF -DHEXAPOD_BUILD_PYTHON=OFF \
      -DHEXAPOD_BUILD_NLOPT=OFF -DHEXAPOD_BUILD_EXAMPLES=OFF && cmake --build "$FUZZ_BUILD" -j "$jobs"
  ) 9>"$FUZZ_BUILD.lock" >"$FUZZ_BUILD.log" 2>&1
}

ensure_venv() {
  ensure_build_tools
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
