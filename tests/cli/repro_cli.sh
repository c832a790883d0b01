#!/usr/bin/env bash
# usage: repro_cli.sh HEXCUT REPRO_DIR
#
# The reproducers of ../shared/repro (inputs that once crashed, hung, over-read, ran out of
# memory, chattered or cut invalidly; their rows are in REPRO_DIR/README.md): each must end in
# the exit codes listed, with one stderr line on 2 and 3 (and, where a row says "no chatter",
# none on 0: runs are -q), no output file on 2 and 3, and never a signal. inputs/ rows get 60 s;
# inputs2/ rows 20 s and 1.5 GiB of address space. Exit 0 runs are valid by the cut's own check
# (an invalid cut exits 3). A row marked pending (a fix that has not landed) is run and shown,
# but does not fail this test.
# Prints one line per input; exits 0 iff all are as listed, 77 (skipped) without REPRO_DIR.
set -uo pipefail
cut=${1:?usage: repro_cli.sh HEXCUT REPRO_DIR}
repro=${2:?usage: repro_cli.sh HEXCUT REPRO_DIR}
case $cut in /*) ;; */*) cut=$PWD/$cut ;; esac  # the rows run in the inputs' folders
[[ -d "$repro/inputs" || -d "$repro/inputs2" ]] || { echo "repro_cli: no $repro/inputs or inputs2: skipped"; exit 77; }
source "$(dirname "${BASH_SOURCE[0]}")/check_lib.sh" repro
ln -s /dev/zero "$tmp/zero.stl"
mkfifo "$tmp/fifo.stl"
secs=60 limit=unlimited
# check MESH TOOL ALLOWED_EXIT_CODES [quiet|pending] [WORD]: quiet: exit 0 with nothing on
# stderr; pending: shown, not failing; WORD: the refusal's line must say it
check() {
  local m=$1 t=$2 allowed=$3 mode=${4:-} word=${5:-} rc lines out=$tmp/out.vtk
  ( ulimit -v "$limit"; timeout "$secs" "$cut" "$m" "$t" -o "$out" -q ) > /dev/null 2> "$tmp/err"; rc=$?
  lines=$(grep -c . "$tmp/err")
  local verdict=ok
  [[ ",$allowed," == *",$rc,"* ]] || verdict="FAIL (exit $rc, expected $allowed; 124: over $secs s)"
  if [[ $rc -ne 0 && $verdict == ok ]]; then
    [[ $lines -eq 1 ]] || verdict="FAIL ($lines stderr lines)"
    [[ -e "$out" ]] && verdict="FAIL (output written on exit $rc)"
    [[ -n $word ]] && ! grep -qF -- "$word" "$tmp/err" && verdict="FAIL (the line does not say '$word')"
  fi
  [[ $rc -eq 0 && $mode == quiet && $lines -gt 0 && $verdict == ok ]] && verdict="FAIL (exit 0 with $lines stderr lines)"
  if [[ $mode == pending && $verdict != ok ]]; then verdict="pending ${verdict#FAIL }"
  elif [[ $verdict != ok ]]; then fail=1; fi
  printf '%-7s %-38s %-30s exit %-3s %s\n' "${verdict%% *}" "$(basename "$m")" "$(basename "$t")" "$rc" "$(head -c 110 "$tmp/err" | head -1)"
  [[ $verdict == ok ]] || echo "        $verdict"
  rm -f "$out"
}
if [[ -d "$repro/inputs" ]]; then
  cd "$repro/inputs"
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
else
  echo "repro_cli: no $repro/inputs: those rows skipped"
fi
if [[ -d "$repro/inputs2" ]]; then
  cd "$repro/inputs2"
  secs=20 limit=1572864
  for f in p2_exo_segv_num_el_in_blk1_2e32.exo p2_exo_segv_num_side_ss1_2e32.exo p2_exo_segv_num_nod_ns1_2e32.exo; do
    check $f cylinder.stl 2 "" "4294967301"
  done
  check p1_fpe_scaled_1e150.vtk cylinder.stl 0,2
  check p2_exo_cdf2_num_el_blk_2e31.exo cylinder.stl 2 "" "2147483647"
  check p2_exo_nc4_num_nodes_2e26.exo cylinder.stl 2 "" "67108864"
  check p2_exo_nc4_num_el_blk_2e26.exo cylinder.stl 2 "" "67108864"
  check p2_exo_cdf2_num_nodes_2e26.exo cylinder.stl 2 "" "67108864"
  check p2_inp_amp_surface.inp cylinder.stl 2 "" "line "
  check p2_exo_nc4_truncated.exo cylinder.stl 2 "" "p2_exo_nc4_truncated.exo"
  check p1_rc0_openmesh_stderr.vtk cylinder.stl 0,2,3 quiet
  check p2_exo_flip_rc0_openmesh_stderr.e cylinder.stl 0,2,3 quiet
  check p1_hang_dup_crack.vtk cylinder.stl 0,2,3
  check p2_vtu_conn_hang.vtu cylinder.stl 2 "" "overlaps other hexes"
  check p2_inp_include_main.inp cylinder.stl 0 quiet
  check p2_inp_include_etc_passwd.inp cylinder.stl 2 "" "outside the deck's folder"
  check p2_inp_meshio_c3d8rh.inp cylinder.stl 0
  check plate.vtk p1_slow_ply.ply 0
  check plate.vtk p1_slow_two_components.off 0
  check p1_slow_mesh_bin_openmesh.vtk cylinder.stl 2 "" "overlaps other hexes"
  check p4_plate_cut1.vtk cylinder.stl 0
  check p4_through_hole_cut1.vtk p4_through_hole_tool.stl 0
  check p4_nut_chamfer_cut1.vtk p4_nut_chamfer_tool.stl 0
  check plate.vtk p4_huge_box_all_but_top_sliver.stl 0,3 "" "cannot resolve"
  # the Exodus writer's scratch file: links planted at its old, predictable names change nothing
  if [[ -f exo_tmp_symlink.sh ]]; then
    got=$(HEXCUT="$cut" bash exo_tmp_symlink.sh 2>&1)
    if [[ $got == *"rc=0"* && $got == *"victim.txt: 7 bytes"* ]]; then echo "ok      exo_tmp_symlink.sh: rc 0, the planted links' target untouched"
    else echo "FAIL    exo_tmp_symlink.sh: $got"; fail=1; fi
  fi
else
  echo "repro_cli: no $repro/inputs2: those rows skipped"
fi
exit $fail
