#!/usr/bin/env bash
# The sweep on a real Slurm: a one-node cluster on this machine (one-node-cluster.sh), the
# small sweep submitted with --slurm, its job array and collect job waited for, and the
# results (and every run's trace) compared with the same sweep run locally with --jobs 2.
# Exit 77 (skipped) where Slurm cannot be started: not root, or slurm-wlm / munge missing.
set -euo pipefail
walksim=${1:?usage: slurm_sweep_test.sh WALKSIM_BINARY}
here=$(cd "$(dirname "$0")" && pwd)
spec="$here/../assets/sweep-small.yaml"
if [ "$(id -u)" -ne 0 ]; then echo "skipped: starting Slurm's daemons needs root"; exit 77; fi
for b in munged slurmctld slurmd sbatch squeue; do
  command -v "$b" >/dev/null || { echo "skipped: $b not found (scripts/install-deps.sh installs slurm-wlm and munge)"; exit 77; }
done

dir=$(mktemp -d /tmp/walksim-slurm-XXXXXX)
trap '"$here/one-node-cluster.sh" stop "$dir/cluster"' EXIT
"$here/one-node-cluster.sh" start "$dir/cluster"
export SLURM_CONF="$dir/cluster/slurm.conf"

"$walksim" sweep "$spec" --jobs 2 --quiet --out "$dir/local"
"$walksim" sweep "$spec" --slurm --array-max 3 --out "$dir/slurm"
job() { sed -n "s/.*\"$1\": \"\([0-9]*\)\".*/\1/p" "$dir/slurm/slurm/jobs.json"; }
jobs="$(job array) $(job collect)"
echo "jobs: $jobs"
for _ in $(seq 600); do
  [ -z "$(squeue -h -j "${jobs// /,}" 2>/dev/null)" ] && break
  sleep 0.5
done
if [ -n "$(squeue -h -j "${jobs// /,}" 2>/dev/null)" ]; then
  echo "FAIL: the jobs $jobs did not finish in 300 s"; squeue; exit 1
fi
cat "$dir/slurm/slurm/collect.log"
grep -q "collected 6 of 6 runs" "$dir/slurm/slurm/collect.log" || { echo "FAIL: the collect job did not merge all 6 runs"; exit 1; }

# the same rows, but for the timings (realtime_factor, wall_time_s: the last two columns)
untimed() { sed -E 's/,[^,]*,[^,]*$//' "$1"; }
if ! diff <(untimed "$dir/local/results.csv") <(untimed "$dir/slurm/results.csv"); then
  echo "FAIL: the Slurm sweep's results differ from the local sweep's"; exit 1
fi
[ "$(wc -l < "$dir/slurm/results.csv")" -eq 7 ] || { echo "FAIL: expected a header and 6 rows"; exit 1; }
for run in "$dir"/local/runs/*/; do
  id=$(basename "$run")
  cmp "$run/trace.csv" "$dir/slurm/runs/$id/trace.csv" || { echo "FAIL: run $id's trace differs"; exit 1; }
done
echo "PASS: 6 runs on Slurm (3 array tasks and a collect job) equal the local sweep's"
rm -rf "$dir/local" "$dir/slurm"
