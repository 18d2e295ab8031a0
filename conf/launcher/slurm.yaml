# @package _global_
# Send any run or sweep to SLURM through hydra-submitit-launcher: add `launcher=slurm` (and `-m`).
# One task per device; Lightning reads the SLURM environment (no process spawning); requeue on
# timeout or preemption is submitit's, and the requeued job resumes from its run dir's last.ckpt.
defaults:
  - override /hydra/launcher: submitit_slurm
hydra:
  launcher:
    submitit_folder: ${hydra.sweep.dir}/.submitit/%j
    timeout_min: 1440
    nodes: ${trainer.num_nodes}
    tasks_per_node: ${trainer.devices}
    gpus_per_node: ${trainer.devices}
    cpus_per_task: 8
    mem_gb: 200
    partition: null          # set yours: launcher=slurm hydra.launcher.partition=gpu
    max_num_timeout: 5       # times submitit requeues a run that hit the time limit
