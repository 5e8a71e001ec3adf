#!/usr/bin/env bash
# cmake --install into a fresh prefix: the programs, meshpro's man page, its bash completion and
# the documentation are there; the installed meshpro runs from the prefix (no RUNPATH into the build tree, no library of
# the build tree loaded); the man page lists every registered operation.
#   tests/cli/install_test.sh BUILD_DIR
set -euo pipefail
build=$(cd "$1" && pwd)
prefix=$build/install-test
rm -rf "$prefix"
fail() { echo "install_test: $*" >&2; exit 1; }
cmake --install "$build" --prefix "$prefix" > "$build/install-test.log" || fail "cmake --install: $(tail -n 3 "$build/install-test.log")"
for program in meshpro meshstress; do
  [ -x "$prefix/bin/$program" ] || fail "no $prefix/bin/$program"
  if readelf -d "$prefix/bin/$program" | grep -qE "RPATH|RUNPATH"; then
    fail "$program has a run path: $(readelf -d "$prefix/bin/$program" | grep -E 'RPATH|RUNPATH')"
  fi
  if ldd "$prefix/bin/$program" | grep -qF "$build"; then fail "$program loads a library of the build tree"; fi
done
[ -f "$prefix/share/doc/meshpro/README.md" ] && [ -f "$prefix/share/doc/meshpro/LICENSE" ] &&
  [ -f "$prefix/share/doc/meshpro/docs/cli.md" ] || fail "the documentation is not installed"
version=$(cd / && "$prefix/bin/meshpro" -version)
[[ "$version" == "meshpro "* ]] || fail "the installed meshpro says '$version'"
page=$prefix/share/man/man1/meshpro.1
[ -f "$page" ] || fail "no man page at $page"
count=0
while read -r op; do
  grep -qF -- "\\-${op//-/\\-}" "$page" || fail "the man page lacks -$op"
  count=$((count + 1))
done < <("$prefix/bin/meshpro" -help markdown | sed -n 's/^| `-\([a-z0-9]*\)`.*/\1/p')
[ "$count" -ge 40 ] || fail "only $count operations read from -help markdown"
# Bash completion: "-fixh" completes to -fixholes, "-" offers every operation.
completion=$prefix/share/bash-completion/completions/meshpro
[ -f "$completion" ] || fail "no bash completion at $completion"
complete_words() {
  bash -c 'source "$1"; COMP_WORDS=(meshpro in.off out.off "$2"); COMP_CWORD=3; _meshpro; printf "%s\n" "${COMPREPLY[@]}"' _ "$completion" "$1"
}
[ "$(complete_words -fixh)" = "-fixholes" ] || fail "-fixh completes to '$(complete_words -fixh)'"
[ "$(complete_words - | wc -l)" -eq $((count + 3)) ] || fail "'-' offers $(complete_words - | wc -l) words, not $((count + 3))"
if command -v man > /dev/null; then
  man -l "$page" 2> /dev/null | grep -q "^OPERATIONS" || fail "man cannot format the page"
fi
rm -rf "$prefix"
echo "install_test: $count operations in the man page; programs and docs installed under a prefix"
