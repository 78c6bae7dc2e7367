# Run the study on a SLURM cluster through snakemake-executor-plugin-slurm (environment.txt):
#   snakemake --profile profiles/slurm                 # the paper's study
#   snakemake --profile profiles/slurm -n              # dry run: what would be submitted
#   snakemake --profile profiles/slurm --configfile config/landscape_full.yaml   # whole grid
# Every rule but the workflow's localrules becomes one sbatch job; Snakemake itself stays on the
# login node (use tmux/screen). docs/cluster.md: the set-up, a one-node test cluster, timings.
executor: slurm
jobs: 60                         # jobs queued or running at once
latency-wait: 60                 # seconds to wait for outputs on a shared file system
rerun-incomplete: true           # redo jobs whose outputs an interrupted run left incomplete
retries: 1                       # resubmit a failed job once (e.g. preempted nodes)
printshellcmds: true
# Job states from squeue, which lists a finished job for the cluster's MinJobAge (default 300 s);
# the plugin switches to sacct by itself when MinJobAge is shorter than 3 status intervals.
# squeue needs no accounting database (sacct fails without slurmdbd).
slurm-status-command: squeue

default-resources:
  # slurm_account: "my_account"  # uncomment when your cluster requires an account
  # slurm_partition: "cpu"       # uncomment to pick a partition (else the cluster default)
  runtime: 30                    # wall time per job [min]
  mem_mb: 4000                   # memory per job [MB]

set-threads:                     # at most the CPUs of one node (sbatch refuses more)
  optimize: 20                   # PSO evaluates particles in parallel: the paper used 20 cores
  pso_run: 20

set-resources:
  optimize:
    runtime: 1440                # one PSO run took up to 24 h in the paper
    mem_mb: 16000
  baseline:
    runtime: 1440
  smm:
    runtime: 120                 # one design on one task set, recording the SMM cache
    mem_mb: 8000
  pso_run:
    runtime: 1440
    mem_mb: 16000
  landscape_shard:
    runtime: 180                 # 18,206 designs per shard of config/landscape_full.yaml: about
    mem_mb: 2000                 # 11 min in the paper's model, 2-5 times more in the full model
  fidelity_job:
    runtime: 30
