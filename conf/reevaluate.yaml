# `python -m dfx.reevaluate sweep=outputs/sweeps/<name> latency=...`: every finished run of a sweep
# (and of the sweeps its table includes) evaluated again, e.g. under a latency setting.
sweep: ???                # a sweep folder (outputs/sweeps/<name>)
latency: none             # none | measured | <ms> | paper_action (paper) | paper_e2e | {ms_per_nfe: a, fixed_ms: b} | {method: {nfe: ms}}
latency_mode: sync        # sync | async | lerobot_async (dfx/eval/closed_loop.py)
control_hz: null          # null: the task's own control rate
nfe: null                 # null = each run's own eval.nfe; or a number / list, e.g. [10,4,2] (DF keeps [2])
episodes_per_task: null   # null = each run's own eval.episodes_per_task (the training evaluation's: 50)
batch_size: 50
name: null                # results file <run>/evals/<name>.json; null = latency_<setting>
where: null               # only the runs launched with these overrides, e.g. {task:mt10,seed:0}
extra_eval: false         # true: the evaluation the sweep's table.extra_eval names (its rows, nfe and name)
overwrite: false          # redo runs whose results file was made with other settings (else: refused, naming both)
