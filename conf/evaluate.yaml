# `python -m dfx.evaluate ckpt=PATH [nfe=...] [episodes_per_task=N] [task=NAME] [out=FILE]`
defaults:
  - task: null            # null = the suite the checkpoint was trained on; or any conf/task name
  - _self_
ckpt: ???                 # a checkpoint written by dfx.train (e.g. outputs/runs/default/seed=0/checkpoints/last.ckpt)
nfe: null                 # null = the method's default (DF: 2, baseline: 10); a number; or a list [10,4,2,1]
episodes_per_task: 50     # the paper's protocol: 50 rollouts per task
batch_size: 50            # episodes stepped together (policy batch)
max_steps: 500
out: null                 # null = <run dir>/evals/<suite>-nfe<...>-<N>ep.json (the run's results.json is training's)
overwrite: false          # replace an existing out file
latency: none             # none | measured | <ms> | paper_action (paper) | paper_e2e | {ms_per_nfe: a, fixed_ms: b} | {method: {nfe: ms}}
latency_mode: sync        # sync: hold still during a call, then the new chunk from its start | async: keep running the queue | lerobot_async: LeRobot's client
control_hz: null          # the control rate latency is charged at (null: the task's own, Meta-World 80 Hz)
unfinished: false         # evaluate a checkpoint of a run still training or stopped before its last step (file named by its step, final: false)
