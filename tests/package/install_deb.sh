#!/usr/bin/env bash
# The package a farm installs (issue 16): makes the .deb from an existing build folder with
# `cpack -G DEB`, installs it with apt-get as a user would, and checks what it installed:
# /usr/bin/fcdeform deforms the bundled example, the man page and the schema are there, the
# bash completion loads and completes, the zsh one parses. Removes the package again unless it
# was installed before. Needs root and apt-get: exits 77 (skipped) elsewhere.
#   bash tests/package/install_deb.sh [BUILD_DIR]     (default build-ci; built already)
set -euo pipefail
cd "$(dirname "$0")/../.."
build="${1:-build-ci}"
skip() { echo "package: skipped: $*" >&2; exit 77; }
fail() { echo "package: FAIL: $*" >&2; exit 1; }

[ "$(id -u)" -eq 0 ] || skip "installing a package needs root"
command -v apt-get >/dev/null && command -v dpkg >/dev/null || skip "no apt-get/dpkg here"
command -v dpkg-shlibdeps >/dev/null || fail "dpkg-shlibdeps (dpkg-dev) is missing: run scripts/setup.sh"
[ -x "$build/cli/fcdeform" ] && [ -f "$build/CPackConfig.cmake" ] ||
  fail "$build holds no build: cmake --preset ci && cmake --build --preset ci first"

was_installed=0
dpkg-query -W -f='${Status}' fcdeform 2>/dev/null | grep -q "install ok installed" && was_installed=1

# The .deb, from the build as it is (cpack installs into its own staging folder).
rm -f "$build"/fcdeform_*.deb
(cd "$build" && cpack -G DEB >cpack.log 2>&1) || { cat "$build/cpack.log" >&2; fail "cpack -G DEB"; }
debs=("$build"/fcdeform_*.deb)
[ -f "${debs[0]}" ] || fail "cpack made no $build/fcdeform_*.deb"
deb="${debs[0]}"
echo "package: made $deb" >&2
dpkg-deb -I "$deb" | sed 's/^/package:   /' >&2
contents=$(dpkg-deb -c "$deb")
for f in ./usr/bin/fcdeform ./usr/share/fcdeform/animation.schema.json \
         ./usr/share/man/man1/fcdeform.1.gz ./usr/share/bash-completion/completions/fcdeform \
         ./usr/share/zsh/vendor-completions/_fcdeform; do
  grep -q " $f\$" <<<"$contents" || fail "$deb lacks $f (dpkg-deb -c)"
done
depends=$(dpkg-deb -f "$deb" Depends)
for lib in libdraco libtbb libcairo libc6 libstdc++; do
  grep -q "$lib" <<<"$depends" || fail "Depends lacks $lib: $depends"
done

cleanup() {
  if [ "$was_installed" -eq 0 ]; then
    DEBIAN_FRONTEND=noninteractive apt-get remove -y -qq fcdeform >/dev/null 2>&1 || true
  fi
  rm -rf "$out"
}
out=$(mktemp -d)
trap cleanup EXIT
DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "./$deb" >"$out/apt.log" 2>&1 ||
  { cat "$out/apt.log" >&2; fail "apt-get install ./$deb"; }
[ -x /usr/bin/fcdeform ] || fail "/usr/bin/fcdeform is not there after installing"

# The bundled example (README's quick start) with the installed program.
/usr/bin/fcdeform -q deform testdata/anim/taper_twist.json testdata/meshes/spot.obj -o "$out" ||
  fail "/usr/bin/fcdeform deform of the bundled example"
for f in "$out/spot.0001.obj" "$out/spot.0048.obj" "$out/spot.obj.manifest.json"; do
  [ -s "$f" ] || fail "the example wrote no $f"
done
/usr/bin/fcdeform compare "$out" "$out" >/dev/null || fail "fcdeform compare of the frames"
[ "$(/usr/bin/fcdeform --version)" = "fcdeform $(sed -n 's/^project(fcdeform VERSION \([0-9.]*\).*/\1/p' CMakeLists.txt)" ] ||
  fail "/usr/bin/fcdeform --version is not this checkout's version"
cmp -s /usr/share/fcdeform/animation.schema.json schemas/animation.schema.json ||
  fail "/usr/share/fcdeform/animation.schema.json differs from schemas/"

# The man page (man -w needs man-db; the file is checked either way). A minimal image whose
# dpkg excludes /usr/share/man drops it on install: then only the .deb's copy is checked.
man_page=/usr/share/man/man1/fcdeform.1.gz
if grep -qs '^path-exclude=/usr/share/man' /etc/dpkg/dpkg.cfg.d/*; then
  echo "package: dpkg here excludes /usr/share/man; checking the man page inside the .deb" >&2
  man_page="$out/fcdeform.1.gz"
  dpkg-deb --fsys-tarfile "$deb" | tar -xO ./usr/share/man/man1/fcdeform.1.gz >"$man_page"
else
  [ -s "$man_page" ] || fail "no $man_page"
  if command -v man >/dev/null; then
    man -w fcdeform >/dev/null || fail "man -w fcdeform"
  fi
fi
zcat "$man_page" | grep 'fcdeform deform' >/dev/null || fail "the man page has no section for fcdeform deform"

# Bash completion: loads, registers, completes a subcommand, an option and a format name.
bash -c 'source /usr/share/bash-completion/completions/fcdeform && complete -p fcdeform' >/dev/null ||
  fail "sourcing the bash completion"
complete_words() {  # the words bash offers for the command line "$@" (last word being typed)
  bash -c 'source /usr/share/bash-completion/completions/fcdeform
           COMP_WORDS=("$@"); COMP_CWORD=$(($# - 1)); _fcdeform; printf "%s\n" "${COMPREPLY[@]}"' \
    _ "$@"
}
complete_words fcdeform de | grep -x deform >/dev/null || fail "bash completion: fcdeform de<TAB>"
complete_words fcdeform deform --form | grep -x -- --format >/dev/null || fail "bash completion: --form<TAB>"
complete_words fcdeform deform --format "" | grep -x pc2 >/dev/null || fail "bash completion: --format <TAB>"
complete_words fcdeform info --input-format "" | grep -x obj >/dev/null || fail "bash completion: --input-format <TAB>"
complete_words fcdeform deform --normals "" | grep -x recompute >/dev/null || fail "bash completion: --normals <TAB>"
(cd testdata/meshes && complete_words fcdeform info sp | grep -x spot.obj) >/dev/null ||
  fail "bash completion: a file name"
if command -v zsh >/dev/null; then
  zsh -n /usr/share/zsh/vendor-completions/_fcdeform || fail "zsh -n _fcdeform"
fi
echo "package: $deb installs and works (Depends: $depends)" >&2
