# Sourced by the tests/cli/*.sh checks: a scratch folder $tmp removed on exit, and the
# one-line verdicts ok NAME / bad NAME WHY (bad sets fail=1, the script's exit code).
# usage: source check_lib.sh NAME   (NAME names the scratch folder)
tmp=$(mktemp -d "${TMPDIR:-/tmp}/hexcut_${1:?check_lib.sh needs a name}.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
fail=0
ok() { echo "ok   $1"; }
bad() { echo "FAIL $1: $2"; fail=1; }
