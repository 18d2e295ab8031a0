# Chunk length H (issues 31 and 33): DF@2, the baseline at every NFE and regression at H = 8, 16, 32 on the
# reporting suite and on twin (the suite where the conditional mean fails), every chunk executed whole
# before replanning, so a reader sees where the few-step penalty appears. H = 8 is not retrained: on
# hard_mixed the main sweep's DF and baseline and the field sweep's regression, on twin mode_candidates'
# baseline and regression and field_twin's DF. Under latency (issue 31) the same runs are re-evaluated:
#   python -m dfx.reevaluate sweep=outputs/sweeps/chunk_length latency=paper latency_mode=sync|async nfe=[10,4,2]
#   make table-chunk_length
defaults:
  - train
  - _self_
table:
  include: [main, field, mode_candidates, field_twin]
  include_rows:
    model=df_small: data.horizon=8,model=df_small
    model=fm_small: data.horizon=8,model=fm_small
    model=regression: data.horizon=8,model=regression
  include_suites: [hard_mixed, twin]
  # Each chunk length against the baseline at NFE 10 with the same H: the few-step penalty at that H (and
  # the reading below says, per H, which rows the baseline at 10 steps is above). Across H: the cells.
  delta_vs:
    data.horizon=8,model=df_small: data.horizon=8,model=fm_small@10
    data.horizon=8,model=fm_small: data.horizon=8,model=fm_small@10
    data.horizon=8,model=regression: data.horizon=8,model=fm_small@10
    data.horizon=16,model=df_small: data.horizon=16,model=fm_small@10
    data.horizon=16,model=fm_small: data.horizon=16,model=fm_small@10
    data.horizon=16,model=regression: data.horizon=16,model=fm_small@10
    data.horizon=32,model=df_small: data.horizon=32,model=fm_small@10
    data.horizon=32,model=fm_small: data.horizon=32,model=fm_small@10
    data.horizon=32,model=regression: data.horizon=32,model=fm_small@10
  standing: true
  # and where DF@2 stands against the other rows of its own H (in the reading only; the cells' Δ stay FM@10's)
  standing_vs:
    data.horizon=8,model=fm_small: data.horizon=8,model=df_small@2
    data.horizon=8,model=regression: data.horizon=8,model=df_small@2
    data.horizon=16,model=fm_small: data.horizon=16,model=df_small@2
    data.horizon=16,model=regression: data.horizon=16,model=df_small@2
    data.horizon=32,model=fm_small: data.horizon=32,model=df_small@2
    data.horizon=32,model=regression: data.horizon=32,model=df_small@2
  # across H: each row against the same row and NFE at the next shorter H (does it grow or fall with H?)
  across:
    data.horizon=16,model=df_small@2: data.horizon=8,model=df_small@2
    data.horizon=16,model=fm_small@10: data.horizon=8,model=fm_small@10
    data.horizon=16,model=fm_small@4: data.horizon=8,model=fm_small@4
    data.horizon=16,model=fm_small@2: data.horizon=8,model=fm_small@2
    data.horizon=16,model=fm_small@1: data.horizon=8,model=fm_small@1
    data.horizon=16,model=regression@1: data.horizon=8,model=regression@1
    data.horizon=32,model=df_small@2: data.horizon=16,model=df_small@2
    data.horizon=32,model=fm_small@10: data.horizon=16,model=fm_small@10
    data.horizon=32,model=fm_small@4: data.horizon=16,model=fm_small@4
    data.horizon=32,model=fm_small@2: data.horizon=16,model=fm_small@2
    data.horizon=32,model=fm_small@1: data.horizon=16,model=fm_small@1
    data.horizon=32,model=regression@1: data.horizon=16,model=regression@1
  title: "Chunk length H (success rate, mean over seeds, 95% CI; Δ vs the baseline at NFE 10 with the same H)"
hydra:
  mode: MULTIRUN
  sweeper:
    params:
      seed: 0,1,2
      task: hard_mixed,twin
      data.horizon: 16,32
      model: df_small,fm_small,regression
