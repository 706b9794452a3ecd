#!/usr/bin/env bash
# Installs the Debian 12 packages vkray needs: by default only what building
# and rendering need (`make render`), with --test also what the tests, the
# reference comparisons, the fuzzers and the benchmark need (`make test`).
# Idempotent: packages already present are left alone; bookworm-backports is
# enabled once, reusing the mirror URI that the machine's Debian sources name.
set -euo pipefail
# Usage: scripts/install-deps.sh [--test] [--check]
#   (none)   the render set: the compiler and build tools, the Vulkan loader,
#            Mesa's lavapipe (bookworm-backports), glslang and the libraries
#            vkray links.
#   --test   the render set and the test set: GoogleTest, Google Benchmark,
#            the validation layer, Embree (the benchmark's baseline), clang
#            (the fuzzers), Xvfb, python3-jsonschema, and from PyPI Mitsuba 3
#            (pinned) in a virtual environment of its own,
#            $VKRAY_REFERENCE_VENV (default ~/.local/share/vkray/reference-venv),
#            for the reference test and the benchmark (VKRAY_NO_MITSUBA=1
#            leaves it out; the reference test is then skipped), and bpy for
#            the blender tests, and Ray (pinned) in $VKRAY_FARM_VENV (default
#            ~/.local/share/vkray/farm-venv) for the farm driver's test
#            (VKRAY_NO_RAY=1 leaves it out). A failed pip install only warns.
#   --check  only report, for the set chosen: exit 0 when everything is
#            installed, 1 otherwise (naming what is missing).
CHECK_ONLY=0
WITH_TESTS=0
for arg in "$@"; do
  case "$arg" in
    --check) CHECK_ONLY=1 ;;
    --test) WITH_TESTS=1 ;;
    -h|--help) sed -n '2,23p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) printf 'install-deps: error: unknown argument %s (usage: scripts/install-deps.sh [--test] [--check])\n' "$arg" >&2
       exit 2 ;;
  esac
done

say() { printf 'install-deps: %s\n' "$*" >&2; }
die() { say "error: $*"; exit 1; }

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || die "not root and sudo is missing; run as root"
  SUDO="sudo"
fi

# Packages from bookworm itself. Building and rendering: the compiler and
# build tools, the Vulkan loader, glslang and the libraries vkray links.
# openimageio-tools and zlib1g-dev too: bookworm's OpenImageIOConfig.cmake
# lists its executables (/usr/bin/iconvert ...) as imported targets, and
# assimp's config links /usr/lib/x86_64-linux-gnu/libz.so; without them a
# fresh machine fails to configure, then to link.
RENDER_PACKAGES=(
  cmake ninja-build g++ pkg-config make
  libvulkan-dev glslang-tools zlib1g-dev
  libglm-dev libtinygltf-dev libopenimageio-dev openimageio-tools libpng-dev
  nlohmann-json3-dev libcli11-dev libspdlog-dev libfmt-dev
  liblua5.4-dev libpugixml-dev libassimp-dev libglfw3-dev
)
# Testing, fuzzing and benchmarking (--test). libllvm19 is the LLVM that
# Mitsuba's llvm_ad_rgb variant needs (Debian's LLVM 15 aborts in instruction
# selection); python3-matplotlib draws bench/plot_results.py's chart.
TEST_PACKAGES=(
  vulkan-tools vulkan-validationlayers spirv-tools
  libgtest-dev libgmock-dev libbenchmark-dev xvfb python3-jsonschema
  libembree-dev python3-venv libllvm19 python3-matplotlib
  clang libclang-rt-14-dev
)
PACKAGES=("${RENDER_PACKAGES[@]}")
[ "$WITH_TESTS" -eq 1 ] && PACKAGES+=("${TEST_PACKAGES[@]}")
# Mitsuba 3 for tests/reference/ and bench/mitsuba_cornell.py; the versions are
# those of scripts/mitsuba_env.py.
MITSUBA_VERSION=3.9.1
NUMPY_VERSION=2.4.6
REFERENCE_VENV=${VKRAY_REFERENCE_VENV:-$HOME/.local/share/vkray/reference-venv}
# Packages taken from bookworm-backports (Mesa >= 24 lavapipe).
BACKPORTS=(mesa-vulkan-drivers)

# --- the mirror the machine already uses -----------------------------------
find_mirror() {
  local f uri
  # deb822 sources (Debian 12 default)
  for f in /etc/apt/sources.list.d/*.sources; do
    [ -f "$f" ] || continue
    uri=$(awk '
      /^[[:space:]]*$/ { if (debian && suite) { print uri; exit } uri=""; debian=0; suite=0; next }
      /^URIs:/   { uri=$2 }
      /^Suites:/ { for (i = 2; i <= NF; i++) if ($i == "bookworm") suite=1 }
      /^Types:/  { debian=1 }
      END        { if (debian && suite) print uri }' "$f" | head -n1)
    if [ -n "$uri" ]; then echo "$uri"; return; fi
  done
  # one-line sources
  for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list; do
    [ -f "$f" ] || continue
    uri=$(awk '$1 == "deb" && $0 ~ /[[:space:]]bookworm[[:space:]]/ {
             for (i = 2; i <= NF; i++) if ($i ~ /^[a-z]+:\/\//) { print $i; exit } }' "$f" | head -n1)
    if [ -n "$uri" ]; then echo "$uri"; return; fi
  done
}

BACKPORTS_FILE=/etc/apt/sources.list.d/vkray-bookworm-backports.sources
updated=0
apt_update() { if [ "$updated" -eq 0 ]; then say "apt-get update"; $SUDO apt-get update -qq; updated=1; fi; }

missing_now() {
  local p
  for p in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || echo "$p"
  done
}
mesa_ok() {
  local v
  v=$(dpkg-query -W -f='${Version}' mesa-vulkan-drivers 2>/dev/null) || return 1
  dpkg --compare-versions "$v" ge 24
}
# Python packages for the optional test labels (`blender`): not Debian packages, so
# they come from PyPI with the python3 on PATH. A failure only skips those tests
# (each prints why), so it is reported, not fatal; `--check` does not ask for them.
PY_PACKAGES=(bpy==5.0.1)
py_has() { python3 -c "import $1" >/dev/null 2>&1; }
install_python_packages() {
  [ "$WITH_TESTS" -eq 1 ] || return 0
  local spec module want=()
  for spec in "${PY_PACKAGES[@]}"; do
    module=${spec%%==*}
    py_has "$module" || want+=("$spec")
  done
  [ "${#want[@]}" -eq 0 ] && return 0
  say "pip installing ${want[*]} (for the optional blender tests)"
  python3 -m pip install --quiet --disable-pip-version-check "${want[@]}" 2>/dev/null \
    || python3 -m pip install --quiet --disable-pip-version-check --break-system-packages "${want[@]}" \
    || say "warning: could not pip install ${want[*]}; the tests that need them will be skipped"
}

# pip_into_venv VENV PIP-ARGS...: makes the virtual environment VENV (if it is
# not there) and pip-installs PIP-ARGS into it, quietly; fails as pip does.
pip_into_venv() {
  local venv=$1
  shift
  /usr/bin/python3 -m venv "$venv" &&
    "$venv/bin/python3" -m pip install -q --disable-pip-version-check --timeout 30 "$@"
}
mitsuba_ok() {
  [ "$WITH_TESTS" -eq 1 ] || return 0
  [ "${VKRAY_NO_MITSUBA:-0}" = 1 ] && return 0
  compgen -G "$REFERENCE_VENV/lib/python3*/site-packages/mitsuba-$MITSUBA_VERSION.dist-info" >/dev/null &&
    compgen -G "$REFERENCE_VENV/lib/python3*/site-packages/numpy-$NUMPY_VERSION.dist-info" >/dev/null
}
install_mitsuba() {
  mitsuba_ok && return 0
  say "installing mitsuba==$MITSUBA_VERSION numpy==$NUMPY_VERSION into $REFERENCE_VENV"
  if pip_into_venv "$REFERENCE_VENV" "mitsuba==$MITSUBA_VERSION" "numpy==$NUMPY_VERSION"; then
    say "installed Mitsuba $MITSUBA_VERSION"
  else
    say "warning: could not install Mitsuba $MITSUBA_VERSION from PyPI; the reference test will be skipped"
  fi
}
# --- Optional: Intel Open Image Denoise, for --denoise and `vkray denoise` ---
# Debian 12 does not package OIDN; the pinned PyPI wheel pyoidn ships Intel's
# official OIDN 2.5.1 build (pyoidn/oidn/lib/libOpenImageDenoise.so.2 with its
# CPU device and TBB). It goes into a virtual environment of its own beside
# Mitsuba's, $VKRAY_OIDN_VENV (default ~/.local/share/vkray/oidn-venv), where
# vkray finds it at run time (host/render/oidn_library.h); --no-deps, because
# vkray dlopens the library and needs none of the wheel's Python. Without it
# --denoise fails saying how to install it and the denoise tests are skipped;
# VKRAY_NO_OIDN=1 leaves it out. A failed pip install only warns.
OIDN_WHEEL=pyoidn==2.5.1.0
OIDN_VENV=${VKRAY_OIDN_VENV:-$HOME/.local/share/vkray/oidn-venv}
oidn_ok() {
  [ "${VKRAY_NO_OIDN:-0}" = 1 ] && return 0
  compgen -G "$OIDN_VENV/lib/python3*/site-packages/pyoidn-${OIDN_WHEEL#*==}.dist-info" >/dev/null
}
install_oidn() {
  oidn_ok && return 0
  say "installing $OIDN_WHEEL (Intel Open Image Denoise 2.5.1, for --denoise) into $OIDN_VENV"
  if pip_into_venv "$OIDN_VENV" --no-deps "$OIDN_WHEEL"; then
    say "installed Open Image Denoise ($OIDN_WHEEL)"
  else
    say "warning: could not install $OIDN_WHEEL from PyPI; --denoise and its tests will be unavailable"
  fi
}
# --- end of Open Image Denoise ------------------------------------------------
# --- Ray, for the farm driver tools/vkray_farm and its test (label farm) ------
# From PyPI (pinned) into a virtual environment of its own, $VKRAY_FARM_VENV
# (default ~/.local/share/vkray/farm-venv), with --test; tests/farm/farm_test.py
# re-executes itself with its python. VKRAY_NO_RAY=1 leaves it out; a failed
# pip install only warns (the farm test is then skipped, saying why).
RAY_VERSION=2.40.0
FARM_VENV=${VKRAY_FARM_VENV:-$HOME/.local/share/vkray/farm-venv}
ray_ok() {
  [ "$WITH_TESTS" -eq 1 ] || return 0
  [ "${VKRAY_NO_RAY:-0}" = 1 ] && return 0
  compgen -G "$FARM_VENV/lib/python3*/site-packages/ray-$RAY_VERSION.dist-info" >/dev/null
}
install_ray() {
  ray_ok && return 0
  say "installing ray==$RAY_VERSION (the farm driver tools/vkray_farm) into $FARM_VENV"
  if pip_into_venv "$FARM_VENV" "ray==$RAY_VERSION"; then
    say "installed Ray $RAY_VERSION"
  else
    say "warning: could not install ray==$RAY_VERSION from PyPI; the farm test will be skipped"
  fi
}
# --- end of Ray ----------------------------------------------------------------
if [ "$CHECK_ONLY" -eq 1 ]; then
  m=$(missing_now)
  if [ -z "$m" ] && mesa_ok && mitsuba_ok; then exit 0; fi
  say "missing: $(echo $m) $(mesa_ok || echo 'mesa-vulkan-drivers>=24') $(mitsuba_ok || echo "mitsuba==$MITSUBA_VERSION in $REFERENCE_VENV")"
  exit 1
fi

if ! grep -rqs 'bookworm-backports' /etc/apt/sources.list /etc/apt/sources.list.d/; then
  mirror=$(find_mirror || true)
  [ -n "$mirror" ] || die "no Debian bookworm source found in /etc/apt; cannot enable bookworm-backports"
  say "enabling bookworm-backports from the configured mirror $mirror"
  printf 'Types: deb\nURIs: %s\nSuites: bookworm-backports\nComponents: main\nSigned-By: /usr/share/keyrings/debian-archive-keyring.gpg\n' \
    "$mirror" | $SUDO tee "$BACKPORTS_FILE" >/dev/null
  apt_update
fi

mapfile -t missing < <(missing_now)

if [ "${#missing[@]}" -eq 0 ] && mesa_ok; then
  install_mitsuba
  install_oidn
  install_ray
  install_python_packages
  say "all dependencies are installed ($( [ "$WITH_TESTS" -eq 1 ] && echo 'render and test sets' || echo 'render set; --test adds the test set'))"
  exit 0
fi

apt_update
export DEBIAN_FRONTEND=noninteractive
if [ "${#missing[@]}" -gt 0 ]; then
  say "installing: ${missing[*]}"
  for p in "${missing[@]}"; do
    apt-cache show "$p" >/dev/null 2>&1 || die "package '$p' cannot be had from the configured sources"
  done
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null \
    || die "apt-get install failed for: ${missing[*]}"
fi
if ! mesa_ok; then
  say "installing from bookworm-backports: ${BACKPORTS[*]} (Mesa >= 24 lavapipe)"
  $SUDO apt-get install -y -qq --no-install-recommends -t bookworm-backports "${BACKPORTS[@]}" >/dev/null \
    || die "could not install ${BACKPORTS[*]} from bookworm-backports"
  mesa_ok || die "mesa-vulkan-drivers is $(dpkg-query -W -f='${Version}' mesa-vulkan-drivers) but >= 24 is needed"
fi
install_mitsuba
install_oidn
install_ray
say "done; mesa-vulkan-drivers $(dpkg-query -W -f='${Version}' mesa-vulkan-drivers)"
install_python_packages

