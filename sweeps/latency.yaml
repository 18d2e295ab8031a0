# Latency in the loop (issue 14): DF@2 and the baseline at NFE 10/4/2 on the dynamic task `moving`
# (trained here) and on mt10 (the main sweep's runs, not retrained), evaluated with the world waiting
# (none), with each call's measured time, and with the paper's GPU latencies (paper: DF@2 24.91 ms,
# StarVLA@10/4/2 145.46 / 58.05 / 29.20 ms). Every re-evaluation writes <run>/evals/latency_<setting>.json.
#   make table-latency   (= this sweep, then for L in none measured paper:
#     python -m dfx.reevaluate sweep=outputs/sweeps/latency latency=$L nfe=[10,4,2]
#     python -m dfx.aggregate outputs/sweeps/latency --eval-file evals/latency_$L.json)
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
hydra:
  mode: MULTIRUN
  sweeper:
    params:
      seed: 0,1,2
      model: df_small,fm_small
