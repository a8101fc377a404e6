#!/bin/bash
# The ballast box's loading (run/ballast_box/ballast_box.toml, docs/ballast.md) on 2 nodes x 32
# MPI tasks. Submit from the repository root, after building polydem (bash tools/setup.sh):
#
#   sbatch run/slurm/ballast_box.slurm                      # 3 Hz into out/ballast_box/3hz
#   FREQ=6 sbatch run/slurm/ballast_box.slurm               # 6 Hz into out/ballast_box/6hz
#   sbatch --nodes=1 --ntasks-per-node=16 run/slurm/ballast_box.slurm   # any other size
#
# The results (final.h5, series.h5, cycles.csv) are the same bit for bit whatever the number of
# tasks; only the wall time changes. A job that reaches its time limit checkpoints, resubmits
# itself and the next job continues exactly (a chain until the run is done). The job packs first (on all its tasks, the same packing as
# on one) when out/ballast_box/packing.h5 is missing. Everything here is explained in
# run/slurm/README.md.
#
#SBATCH --job-name=ballast_box
#SBATCH --nodes=2
#SBATCH --ntasks-per-node=32
#SBATCH --cpus-per-task=1
#SBATCH --time=08:00:00
# 5 minutes before the limit Slurm sends SIGUSR1 to the tasks: polydem checkpoints and exits 3.
#SBATCH --signal=USR1@300
#SBATCH --output=%x-%j.out
## Your site's partition and account, if it needs them:
##SBATCH --partition=compute
##SBATCH --account=myproject

set -euo pipefail

# The toolchain polydem was built with: the same MPI, parallel HDF5 and METIS at run time.
# module purge
# module load gcc/12 openmpi/4.1 hdf5/1.12-mpi metis/5.1

cd "${SLURM_SUBMIT_DIR:-.}"
polydem=${POLYDEM:-build/src/app/polydem}   # or an installed polydem
deck=${DECK:-run/ballast_box/ballast_box.toml}
out=${OUT:-out/ballast_box}
freq=${FREQ:-3}                               # Hz: the deck's load.frequency is 3
set_freq=()
[[ $freq == 3 ]] || set_freq=(--set "load.frequency=$freq")

echo "ballast box: $deck at $freq Hz on ${SLURM_NTASKS:-?} tasks, ${SLURM_JOB_NUM_NODES:-?} nodes, into $out/${freq}hz"

# 1. Pack once, on every task (skipped when the packing exists; the same packing on any count).
if [[ ! -f $out/packing.h5 ]]; then
  srun "$polydem" pack "$deck" -o "$out"
fi

# 2. Load on every task of the job, or continue from the last checkpoint of an earlier job of the
# chain (on any number of tasks: the same results). Exit status 2: the run went unstable
# (log.txt says where); 3: it stopped before the time limit with a checkpoint: the job
# resubmits itself, and the next one continues.
walltime=${WALLTIME:-07:50:00}               # a little less than --time
run_dir=$out/${freq}hz
if compgen -G "$run_dir/checkpoints/ckpt_*.h5" > /dev/null; then
  step=(restart "$run_dir" --ranks-any)
else
  step=(run "$deck" --packing "$out/packing.h5" ${set_freq[@]+"${set_freq[@]}"} -o "$run_dir")
fi
rc=0
srun "$polydem" "${step[@]}" --walltime "$walltime" || rc=$?
if [[ $rc == 3 ]]; then
  echo "stopped with a checkpoint: resubmitting to continue"
  sbatch --export=ALL "$0"
  exit 0
fi
exit $rc
