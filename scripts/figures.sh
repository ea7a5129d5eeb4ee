#!/usr/bin/env bash
# The main job: every figure and table of the paper that mfstab reproduces, then one table of the
# paper's numbers beside ours (figures/paper_table.md). Run from the top of a built checkout
# (scripts/bootstrap.sh figures does the installing and building first).
#   bash scripts/figures.sh          the quick default (a few minutes on 2 cores)
#   bash scripts/figures.sh --full   also the long studies: the Taylor bar at the paper's
#                                    resolution and the 86,940-atom nanoplate, LAMMPS beside the
#                                    meshfree models (an hour)
#   ... --update-reference           also replace the committed timings (wall times, speed-ups, the
#                                    speed chart) with this run's
# The committed files under figures/ change only where a result changes: the date and git revision
# of this run and its timings go to the run record figures/run_record/ (not committed; run/ holds
# this run's own version of every file it rewrote, paper_table.md this run's table with its
# timings), and the committed timings are the reference, replaced only with --update-reference
# (scripts/publish_figures.py).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
full=0
publish=()
for arg in "$@"; do
  case "$arg" in
    --full) full=1 ;;
    --update-reference) publish=(--update-reference) ;;
    *) echo "usage: bash scripts/figures.sh [--full] [--update-reference]" >&2; exit 2 ;;
  esac
done
record=figures/run_record
/usr/bin/python3 scripts/publish_figures.py keep figures "$record"
m=./build/cli/mfstab
export OPENBLAS_NUM_THREADS=1 # see the README's Limits (OpenBLAS 0.3.21 on this kind of machine)
step() { echo; echo "== $* ($(date -u +%H:%M:%S))"; }
t0=$SECONDS
step "Figure 1: stable domains, Lagrangian and Eulerian kernels"
"$m" figure1 --output-dir figures
step "Three stable domains of the LJ lattice (section 3.1)"
"$m" lattice-map --output-dir figures/nanoscale
step "Figures 7-8: the molecular chain, bridging domain against handshake (section 3.2, 4.2)"
for what in figure7 figure8 energy spectrum; do "$m" bridging "$what" --output-dir figures/bridging; done
step "Table 1, Figure 6: the Taylor bar (section 4.1)"
if [ "$full" = 1 ]; then
  "$m" taylor-bar --resolution coarse,paper --methods --output-dir figures/taylor_bar
else
  "$m" taylor-bar --resolution coarse --methods --output-dir figures/taylor_bar
fi
if [ "$full" = 1 ]; then
  step "Figures 9-11: the nanoplate, meshfree against LAMMPS on the paper-size plate (section 4.2)"
  "$m" nanoplate --output-dir figures/nanoplate --work-dir build/nanoplate
else
  # the quick plate: the same shape, 90 x 108 = 9,720 atoms (the paper's: 270 x 322), labelled so
  # in its figures and paper_numbers rows
  step "Figures 9-11: the nanoplate, meshfree against LAMMPS on a quick 9,720-atom plate"
  "$m" nanoplate --nx 90 --ny 108 --output-dir figures/nanoplate/quick \
    --paper-numbers figures/nanoplate/paper_numbers.json --work-dir build/nanoplate_quick
fi
step "The paper's numbers beside ours"
"$m" paper-table --input-dir figures --output "$record/paper_table.md"
step "The committed figures: results of this run, the reference's timings"
/usr/bin/python3 scripts/publish_figures.py publish figures "$record" "${publish[@]}"
"$m" paper-table --input-dir figures --output figures/paper_table.md > /dev/null
echo
echo "figures: done in $((SECONDS - t0)) s"
