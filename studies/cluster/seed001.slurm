#!/bin/bash
# Seed 001's whole study on a Slurm cluster: one MPI job whose rank 0 writes the store and whose
# other ranks each run one trial at a time on --cpus-per-task threads (docs/cluster.md).
#
# Submit from the repository root, on K nodes with R trials at once per node of T threads each:
#   sbatch --nodes=K --ntasks-per-node=R --cpus-per-task=T studies/cluster/seed001.slurm
# Rank 0 takes one of the K x R task slots to coordinate, so K x R - 1 trials run at once.
# Size the allocation first from a store with a few finished trials:
#   demcal validate studies/seed001_overnight.json --workers W --threads T --db seed001.sqlite
# Watch it while it runs, from a login node, read-only:
#   demcal rank seed001.sqlite --top 10
#SBATCH --job-name=demcal-seed001
#SBATCH --nodes=2
#SBATCH --ntasks-per-node=2
#SBATCH --cpus-per-task=8
#SBATCH --time=12:00:00
#SBATCH --output=demcal-seed001-%j.log
set -euo pipefail

STUDY=${STUDY:-studies/seed001_overnight.json}
STORE=${STORE:-seed001.sqlite}

# Each trial runs on OMP_NUM_THREADS threads: rank 0 sends every worker the count a local run with
# --jobs 1 would use, OMP_NUM_THREADS / 1, so the trials are the bits `OMP_NUM_THREADS=T demcal run
# STUDY --jobs 1` stores on one machine (docs/cluster.md, "Same answers as one machine").
export OMP_NUM_THREADS=${SLURM_CPUS_PER_TASK}
export OMP_PLACES=cores OMP_PROC_BIND=close

# --mpi=pmix: Debian's Open MPI speaks PMIx; a site whose Slurm lacks it can use
#   mpirun -x OMP_NUM_THREADS ./build/app/demcal run ...
# inside the same allocation instead (Open MPI reads the allocation from Slurm).
srun --mpi=pmix --cpu-bind=cores ./build/app/demcal run "$STUDY" --db "$STORE" --jobs 1
