#!/usr/bin/env bash
# Installs fcdeform's build dependencies from Debian 12's packages (as root, or through sudo).
set -euo pipefail
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
PACKAGES=(
  build-essential cmake ninja-build pkg-config
  libcli11-dev nlohmann-json3-dev libtinyobjloader-dev libvalijson-dev libgtest-dev
  libxxhash-dev xxhash libtbb-dev python3
  libopenmesh-dev libdraco-dev draco libtinygltf-dev
  parallel slurm-wlm munge
  libcairo2-dev fonts-dejavu-core libexpat1-dev
  clang libclang-rt-14-dev
  help2man gzip dpkg-dev file zsh
)
# help2man makes the man page at build time (a build without it just has none); dpkg-dev's
# dpkg-shlibdeps and file let `cpack -G DEB` work out the .deb's Depends; zsh checks the zsh
# completion script (packaging/, tests/package/).
# Only the interop tests need these, and Blender is large: `setup.sh --interop` (what
# scripts/test.sh runs) adds Blender with the NumPy its glTF importer needs, and npm for the
# Khronos glTF validator.
if [ "${1:-}" = "--interop" ]; then
  PACKAGES+=(blender python3-numpy)
  # npm only where there is none (a NodeSource nodejs brings its own and conflicts with it).
  command -v npm >/dev/null || PACKAGES+=(npm)
fi
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
