#!/usr/bin/env bash
# Plans every scenario of a folder with GNU parallel (Debian's `parallel`), one `phplan plan`
# process per scenario, then joins the outputs into OUT/summary.csv with `phplan sweep --merge`:
# the same summary as `phplan sweep DIR --output OUT`. Add --sshloginfile to parallel to spread
# the processes over machines that share OUT.
# Usage: bash scripts/sweep_parallel.sh DIR OUT [JOBS]   (PHPLAN=path/to/phplan, default: phplan)
# Exit code: the merge's (README, "Sweeps").
set -euo pipefail
dir=$1 out=$2 jobs=${3:-$(nproc)}
phplan=${PHPLAN:-phplan}
# A plan's exit code 1 (infeasible) or 2 (bad input) is a result recorded by the merge; parallel
# exits with the number of failed jobs (at most 101), above that it failed itself.
ls "$dir"/*.json | parallel --will-cite -j"$jobs" "$phplan" plan {} --output "$out"/{/.} --quiet --no-figures --timing \
  || [ $? -le 101 ]
"$phplan" sweep --merge "$out" "$dir"
