# Latency in the loop: DF@2 and the baseline at NFE 10/4/2 on the dynamic task `moving` (trained here)
# and on mt10 (the main sweep's runs, not retrained), charged the paper's GPU latencies (Table 5, P50:
# action DF@2 24.91 ms, StarVLA@10/4/2 145.46 / 58.05 / 29.20 ms; end-to-end 78.95 and 200.43 / 119.86 /
# 93.29 ms) at the task's 80 Hz, in synchronous and asynchronous execution (dfx/eval/latency.py). Every
# re-evaluation writes <run>/evals/latency_<setting>[-async].json; the training evaluation (results.json)
# is the same row without latency (a re-evaluation with latency=none repeats it episode by episode).
#   make table-latency   (= this sweep, then for L in paper paper_e2e, M in sync async:
#     python -m dfx.reevaluate sweep=outputs/sweeps/latency latency=$L latency_mode=$M nfe=[10,4,2]
#     python -m dfx.aggregate outputs/sweeps/latency --eval-file evals/latency_$L[-async].json [--vs-eval-file results.json])
defaults:
  - train
  - override task: moving
  - _self_
table:
  include: [main]
  include_rows: [model=df_small, model=fm_small]
  include_suites: [mt10]    # not main's hard_mixed runs: this table is moving and mt10
  delta_vs: model=df_small@2
  title: "Latency in the loop (success rate, mean over seeds, 95% CI; Δ vs DF@2)"
  evaluations:   # RESULTS.md: a table for each (Δ vs DF@2, and against the same run without latency)
    "Paper's action latency, synchronous": evals/latency_paper.json
    "Paper's action latency, asynchronous": evals/latency_paper-async.json
    "Paper's end-to-end latency, synchronous": evals/latency_paper_e2e.json
    "Paper's end-to-end latency, asynchronous": evals/latency_paper_e2e-async.json
hydra:
  mode: MULTIRUN
  sweeper:
    params:
      seed: 0,1,2
      model: df_small,fm_small
