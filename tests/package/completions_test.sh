#!/usr/bin/env bash
# The completion scripts the build made (packaging/, from `fcdeform completions bash|zsh`) offer
# what `--help` lists: every subcommand, each subcommand's options, and `fcdeform formats`'
# names for --format and --input-format; and bash's completes for real. So they cannot drift.
#   bash completions_test.sh FCDEFORM PACKAGING_BUILD_DIR
set -euo pipefail
prog=$(realpath "$1") dir=$(realpath "$2")
bash_script="$dir/completions.bash" zsh_script="$dir/completions.zsh"
fail() { echo "completions: FAIL: $*" >&2; exit 1; }
[ -s "$bash_script" ] && [ -s "$zsh_script" ] || fail "no $bash_script or $zsh_script"

complete_words() {  # what bash offers for the command line "$@", its last word being typed
  bash -c 'source "$0"; COMP_WORDS=("$@"); COMP_CWORD=$(($# - 1)); _fcdeform
           printf "%s\n" "${COMPREPLY[@]}"' "$bash_script" "$@"
}
bash -c 'source "$0" && complete -p fcdeform' "$bash_script" | grep -- '-F _fcdeform fcdeform' >/dev/null ||
  fail "sourcing $bash_script does not register _fcdeform"

# The subcommands --help lists (CLI11: "Subcommands:" then "  name  description" lines).
subs=$("$prog" --help | sed -n '/^Subcommands:/,/^$/p' | sed -n 's/^  \([a-z][a-z-]*\) .*/\1/p')
[ -n "$subs" ] || fail "no subcommands in fcdeform --help"
offered=$(complete_words fcdeform "")
for s in $subs; do
  grep -qx "$s" <<<"$offered" || fail "bash: fcdeform <TAB> does not offer $s"
  grep -q "^        '$s:" "$zsh_script" || fail "zsh: no subcommand $s"
  # Each option its --help names (long and short), offered after the subcommand.
  # (CLI11: "  -o,--output TEXT REQUIRED  description", the names first.)
  opts=$("$prog" "$s" --help | sed -n '/^Options:/,/^$/p' | sed -n 's/^  \(-[^ ]*\).*/\1/p' |
         tr ',' '\n' | sort -u)
  [ -n "$opts" ] || fail "no options in fcdeform $s --help"
  offered_opts=$(complete_words fcdeform "$s" -)
  for o in $opts; do
    grep -qx -- "$o" <<<"$offered_opts" || fail "bash: fcdeform $s -<TAB> does not offer $o"
    grep -q -- "$o" "$zsh_script" || fail "zsh: no $o"
  done
done
grep -q completions <<<"$offered" && fail "the hidden completions subcommand is offered"

# Format names: `fcdeform formats` lists them, a name at the start of a line.
formats=$("$prog" formats | sed -n '2,$s/^\([a-z0-9]\+\) .*/\1/p')
[ -n "$formats" ] || fail "no formats in fcdeform formats"
for f in $formats; do
  row=$("$prog" formats | grep "^$f ")
  if [ "$(awk '{print $2}' <<<"$row")" = yes ]; then  # a mesh reader
    complete_words fcdeform info --input-format "" | grep -x "$f" >/dev/null || fail "bash: --input-format $f"
  else
    complete_words fcdeform info --input-format "" | grep -x "$f" >/dev/null && fail "bash: --input-format offers $f"
  fi
  if [ "$(awk '{print $3}' <<<"$row")" != "-" ]; then  # a writer
    complete_words fcdeform deform --format "" | grep -x "$f" >/dev/null || fail "bash: --format $f"
  fi
done
complete_words fcdeform deform --normals "" | grep -x analytic >/dev/null || fail "bash: --normals"
complete_words fcdeform preview --view "" | grep -x iso >/dev/null || fail "bash: --view"
[ -z "$(complete_words fcdeform deform --frames "")" ] || fail "bash: --frames offers something"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
touch "$tmp/shot one.json"
(cd "$tmp" && complete_words fcdeform validate sh | grep -x "shot one.json" >/dev/null) ||
  fail "bash: a file name with a space"
if command -v zsh >/dev/null; then
  zsh -n "$zsh_script" || fail "zsh -n $zsh_script"
  # Loads under compinit as an fpath function.
  mkdir "$tmp/fpath" && cp "$zsh_script" "$tmp/fpath/_fcdeform"
  HOME="$tmp" zsh -fc 'fpath=("$1" $fpath); autoload -Uz compinit; compinit -u -d "$1/.zcd"
                      [[ $_comps[fcdeform] == _fcdeform ]]' _ "$tmp/fpath" ||
    fail "zsh: compinit does not pick up _fcdeform"
else
  echo "completions: zsh is not installed; the zsh script is not parsed" >&2
fi
echo "completions: ok" >&2
