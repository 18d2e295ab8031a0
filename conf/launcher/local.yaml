# @package _global_
# The submitit launcher's local executor: the same code path as launcher=slurm, on this machine
# (each run in its own process). Useful to try a sweep before sending it to a cluster.
defaults:
  - override /hydra/launcher: submitit_local
hydra:
  launcher:
    submitit_folder: ${hydra.sweep.dir}/.submitit/%j
    timeout_min: 120
    nodes: 1
    tasks_per_node: 1
    gpus_per_node: 0
    cpus_per_task: 2
