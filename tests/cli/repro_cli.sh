#!/usr/bin/env bash
# usage: repro_cli.sh HEXCUT REPRO_DIR
#
# The reproducers of ../shared/repro/inputs (inputs that once crashed, hung, over-read or cut
# invalidly): each must end within 60 s in exit 0, 2 or 3 as listed, with one stderr line on
# 2 and 3, no output file on 2 and 3, and never a signal. Exit 0 runs are valid by the cut's
# own check (an invalid cut exits 3). Prints one line per input; exits 0 iff all are as listed.
set -uo pipefail
cut=${1:?usage: repro_cli.sh HEXCUT REPRO_DIR}
dir=${2:?usage: repro_cli.sh HEXCUT REPRO_DIR}/inputs
[[ -d "$dir" ]] || { echo "no $dir: skipped"; exit 77; }
source "$(dirname "${BASH_SOURCE[0]}")/check_lib.sh" repro
ln -s /dev/zero "$tmp/zero.stl"
mkfifo "$tmp/fifo.stl"
check() {  # mesh tool allowed-exit-codes
  local m=$1 t=$2 allowed=$3 rc lines
  timeout 60 "$cut" "$m" "$t" -o "$tmp/out.vtk" -q > /dev/null 2> "$tmp/err"; rc=$?
  lines=$(grep -c . "$tmp/err")
  local verdict=ok
  [[ ",$allowed," == *",$rc,"* ]] || verdict="FAIL (exit $rc, expected $allowed)"
  if [[ $rc -ne 0 && $verdict == ok ]]; then
    [[ $lines -eq 1 ]] || verdict="FAIL ($lines stderr lines)"
    [[ -e "$tmp/out.vtk" ]] && verdict="FAIL (output written on exit $rc)"
  fi
  [[ $verdict == ok ]] || fail=1
  printf '%-6s %-30s %-26s exit %s  %s\n' "${verdict%% *}" "$(basename "$m")" "$(basename "$t")" "$rc" "$(head -c 110 "$tmp/err")"
  [[ $verdict == ok ]] || echo "       $verdict"
  rm -f "$tmp/out.vtk"
}
cd "$dir"
check plate.vtk ply_segv.ply 2
check plate.vtk ply_hang.ply 2
check plate.vtk ply_hang2.ply 2
check plate.vtk off_oom.off 2
check plate.vtk off_oom2.off 2
check plate.vtk "$tmp/zero.stl" 2
check plate.vtk "$tmp/fifo.stl" 2
check fpe_coord_1e300.vtk cylinder.stl 2
check fpe_coord_-1e308.vtk cylinder.stl 2
check fpe_mesh_x1e10.vtk cylinder.stl 0,2
check vtk_bin_cells_overread.vtk cylinder.stl 2
check vtk_bin_cells_overread_eof.vtk cylinder.stl 2
check plate.vtk cylinder_spike.off 0,3
check plate.vtk two_box_tool.stl 0,3
check plate.vtk two_one_solid.stl 0,3
check plate16.vtk neck_two_boxes.off 0,3
check plate16.vtk void_inside_one_hex.off 0,2,3
check plate16_all_inverted.vtk pocket_box.off 0,2,3
check plate_at_1e6.vtk cylinder_at_1e6.off 0
exit $fail
