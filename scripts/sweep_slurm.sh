#!/usr/bin/env bash
# A Slurm array job planning a folder of scenarios, one scenario per task: task i plans the i-th
# file of the sorted DIR/*.json into OUT/<stem>/ (what `phplan sweep` writes there too). Submit
# one task per scenario, then merge the outputs into OUT/summary.csv once all have ended:
#
#   n=$(ls DIR/*.json | wc -l)
#   job=$(sbatch --parsable --array=0-$((n - 1)) scripts/sweep_slurm.sh DIR OUT)
#   sbatch --dependency=afterany:$job --wrap "phplan sweep --merge OUT DIR"
#
# OUT must be on a file system every node sees. A task fails (sacct shows it) only when its
# scenario is bad input or its outputs cannot be written; an infeasible plan is a result.
# PHPLAN=path/to/phplan when it is not on the nodes' PATH; limit the concurrent tasks with
# --array=0-$((n - 1))%K.
#SBATCH --job-name=phplan-sweep
#SBATCH --cpus-per-task=1
#SBATCH --time=01:00:00
#SBATCH --output=phplan-sweep-%A_%a.log
set -euo pipefail
dir=$1 out=$2
phplan=${PHPLAN:-phplan}
mapfile -t files < <(LC_ALL=C ls "$dir"/*.json)
file=${files[$SLURM_ARRAY_TASK_ID]}
code=0
"$phplan" plan "$file" --output "$out/$(basename "$file" .json)" --quiet --no-figures --timing || code=$?
[ "$code" -le 1 ]
