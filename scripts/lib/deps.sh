# Sourced by the scripts: makes sure the Debian packages ILK needs are
# installed, installing missing ones when running as root.

ILK_DEB_PACKAGES=(
  cmake ninja-build g++ clang-14 clang-format-14 libclang-rt-14-dev python3
  llvm-14-tools libgtest-dev libgmock-dev libbenchmark-dev
  libeigen3-dev libyaml-cpp-dev liburdfdom-dev libtinyxml-dev libconsole-bridge-dev
  liborocos-kdl-dev libsleef-dev make cppcheck libmujoco-dev asn1c
  help2man pkg-config
)

# What the Python back ends' tests need (docs/Python.md), and GNU Octave for
# the Octave back end's, which run with them (docs/Octave.md), and Dask for
# the cluster example's test (examples/reachability): scripts/test.sh and
# scripts/bench.sh install them; python3-torch is large (~175 packages,
# about a minute), so nothing else does.
ILK_PYTHON_PACKAGES=(
  python3-dev python3-numpy python3-pytest python3-pykdl pybind11-dev
  python3-torch
  octave
  python3-distributed
)

ilk_missing_packages() {
  local p
  for p in "${ILK_DEB_PACKAGES[@]}" "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" \
      || echo "$p"
  done
}

# ilk_ensure_deps [extra Debian packages...]
ilk_ensure_deps() {
  local missing
  missing=$(ilk_missing_packages "$@" | tr '\n' ' ')
  [ -z "${missing// /}" ] && return 0
  if [ "$(id -u)" -ne 0 ]; then
    echo "error: missing Debian packages: $missing" >&2
    echo "       run as root, or: sudo apt-get install -y $missing" >&2
    return 1
  fi
  echo "Installing: $missing"
  export DEBIAN_FRONTEND=noninteractive
  # shellcheck disable=SC2086
  apt-get install -y --no-install-recommends $missing >/dev/null \
    || { apt-get update >/dev/null && apt-get install -y --no-install-recommends $missing >/dev/null; }
}
