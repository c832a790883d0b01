#!/usr/bin/env bash
# usage: paths_cli.sh HEXCUT DATA_DIR
#
# The command line never destroys a file it was not asked to write, and never leaves a temporary:
#  1. an output path (-o, --report, --nages) naming an input, the same file as another output, a
#     folder, a special file or a file in a missing folder: exit 2, one line, before any work,
#     and every input byte-identical afterwards;
#  2. an unknown output extension, --binary with .msh, a tool that is not a regular file
#     (/dev/zero, a FIFO): exit 2, one line;
#  3. a run that fails at its last write (a report whose temporary cannot be created) leaves
#     the earlier -o file untouched and no *.tmp-* file;
#  4. a good run writes -o, --report and --nages, and leaves no *.tmp-* file;
#  5. --min-sj above the output's least scaled Jacobian: exit 1, output written, one line.
# Prints one line per check; exits 0 iff every check passed.
set -uo pipefail
cut=${1:?usage: paths_cli.sh HEXCUT DATA_DIR}
data=${2:?usage: paths_cli.sh HEXCUT DATA_DIR}
source "$(dirname "${BASH_SOURCE[0]}")/check_lib.sh" paths
cp "$data/plate.vtk" "$tmp/in.vtk"
cp "$data/cylinder.stl" "$tmp/tool.stl"
sum_in=$(md5sum < "$tmp/in.vtk")
sum_tool=$(md5sum < "$tmp/tool.stl")
cd "$tmp"
ln -s in.vtk link.vtk
mkfifo fifo.stl

refuse() {  # name, expected stderr fragment, args...
  local name=$1 want=$2; shift 2
  local err rc
  err=$(timeout 60 "$cut" "$@" 2>&1 >/dev/null); rc=$?
  local lines; lines=$(printf '%s\n' "$err" | grep -c .)
  if [[ $rc -ne 2 ]]; then bad "$name" "exit $rc, expected 2 ($err)"; return; fi
  if [[ $lines -ne 1 ]]; then bad "$name" "$lines stderr lines"; return; fi
  if [[ "$err" != *"$want"* ]]; then bad "$name" "stderr '$err' lacks '$want'"; return; fi
  if [[ $(md5sum < in.vtk) != "$sum_in" || $(md5sum < tool.stl) != "$sum_tool" ]]; then bad "$name" "an input changed"; return; fi
  if ls ./*.tmp* >/dev/null 2>&1; then bad "$name" "a temporary was left"; return; fi
  ok "$name"
}
refuse "-o is the input"            "is the INPUT file"  in.vtk tool.stl -o in.vtk --report /nonexistent/r.json
refuse "-o is a link to the input"  "is the INPUT file"  in.vtk tool.stl -o link.vtk
refuse "-o is the tool"             "is the TOOL file"   in.vtk tool.stl -o tool.stl
refuse "--report is the input"      "is the INPUT file"  in.vtk tool.stl -o out.vtk --report in.vtk
refuse "--report is -o"             "name the same file" in.vtk tool.stl -o out.vtk --report ./out.vtk
refuse "--nages is -o"              "name the same file" in.vtk tool.stl -o out.vtk --nages out.vtk
refuse "--report is a folder"       "is a folder"        in.vtk tool.stl -o out.vtk --report "$tmp"
refuse "-o is a special file"       "special file"       in.vtk tool.stl -o /dev/null
refuse "--report in a missing folder" "does not exist"   in.vtk tool.stl -o out.vtk --report missing/r.json
refuse "unknown output extension"   "unknown output format" in.vtk tool.stl -o out.xyz
refuse "--binary with .msh"         "--binary"           in.vtk tool.stl -o out.msh --binary
refuse "tool is /dev/zero"          "not a regular file" in.vtk /dev/zero -o out.vtk
refuse "tool is a FIFO"             "not a regular file" in.vtk fifo.stl -o out.vtk
[[ -e out.vtk || -e out.msh ]] && bad "no output after refusals" "an output file exists" || ok "no output after refusals"

# 3. an earlier result survives a run that fails at its last write: a report name of 248
# characters is valid, its temporary (name + ".tmp-XXXXXX") exceeds NAME_MAX, even for root
echo "earlier result" > out.vtk
long=$(printf 'r%.0s' $(seq 1 243)).json
err=$("$cut" in.vtk tool.stl -o out.vtk --report "$long" 2>&1 >/dev/null); rc=$?
if [[ $rc -eq 2 && $(cat out.vtk) == "earlier result" ]] && ! ls ./*.tmp* >/dev/null 2>&1 && [[ ! -e "$long" ]]; then ok "failed report write keeps the earlier -o, no temporaries"
else bad "failed report write keeps the earlier -o, no temporaries" "rc $rc, out.vtk: $(head -c 20 out.vtk), $err"; fi

# 4. a good run
rm -f out.vtk
if "$cut" in.vtk tool.stl -o out.vtk --report r.json --nages n.vtk -q && [[ -s out.vtk && -s r.json && -s n.vtk ]] && ! ls ./*.tmp* >/dev/null 2>&1; then ok "good run writes all three, no temporaries"
else bad "good run writes all three, no temporaries" "missing output or temporary left"; fi
# 5. --min-sj: below it the output is still written and the run exits 1 with one line
rm -f out.vtk
err=$("$cut" in.vtk tool.stl -o out.vtk -q --min-sj 1 2>&1); rc=$?
if [[ $rc -eq 1 && -s out.vtk && $(printf '%s\n' "$err" | grep -c .) -eq 1 && "$err" == *"below --min-sj 1"* ]]; then ok "--min-sj 1: exit 1, output written, one line"
else bad "--min-sj 1: exit 1, output written, one line" "rc $rc: $err"; fi
rm -f out.vtk
if "$cut" in.vtk tool.stl -o out.vtk -q --min-sj 0.2 && [[ -s out.vtk ]]; then ok "--min-sj 0.2: exit 0"
else bad "--min-sj 0.2: exit 0" "rc $?"; fi
refuse "--min-sj above 1"            "from 0 to 1"        in.vtk tool.stl -o out2.vtk --min-sj 1.5
exit $fail
