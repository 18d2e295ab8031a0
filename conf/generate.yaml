# `python -m dfx.generate task=<suite> episodes_per_task=N root=<dir>`
defaults:
  - task: mt10
  - paths: default
  - _self_
episodes_per_task: ${task.episodes_per_task}
expert: ${task.expert}
root: null    # null = <paths.data_dir>/<suite>-<expert>-<N>ep-<settings hash>
