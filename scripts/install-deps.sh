#!/usr/bin/env bash
# Installs the Debian 12 packages vkray needs to build, render and test.
# Idempotent: packages already present are left alone; bookworm-backports is
# enabled once, reusing the mirror URI that the machine's Debian sources name.
set -euo pipefail
# Usage: scripts/install-deps.sh [--check]
#   --check  only report: exit 0 when everything is installed, 1 otherwise.
CHECK_ONLY=0
[ "${1:-}" = "--check" ] && CHECK_ONLY=1

say() { printf 'install-deps: %s\n' "$*" >&2; }
die() { say "error: $*"; exit 1; }

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || die "not root and sudo is missing; run as root"
  SUDO="sudo"
fi

# Packages from bookworm itself.
PACKAGES=(
  cmake ninja-build g++ pkg-config make
  libvulkan-dev vulkan-tools vulkan-validationlayers glslang-tools spirv-tools
  libglm-dev libglfw3-dev libtinygltf-dev libopenimageio-dev openimageio-tools
  nlohmann-json3-dev libcli11-dev libspdlog-dev libfmt-dev
  liblua5.4-dev libpugixml-dev libtinyobjloader-dev libassimp-dev
  libgtest-dev libgmock-dev libbenchmark-dev xvfb python3-jsonschema
  libembree-dev
  clang libclang-rt-14-dev
)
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
if [ "$CHECK_ONLY" -eq 1 ]; then
  m=$(missing_now)
  if [ -z "$m" ] && mesa_ok; then exit 0; fi
  say "missing: $(echo $m) $(mesa_ok || echo 'mesa-vulkan-drivers>=24')"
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
  say "all dependencies are installed"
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
say "done; mesa-vulkan-drivers $(dpkg-query -W -f='${Version}' mesa-vulkan-drivers)"
