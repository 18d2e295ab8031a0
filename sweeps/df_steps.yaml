# DF@k [dfx] (issue 53): the discrete pass, then k − 1 Euler steps of the continuous branch from S along
# γ = 1 → 0 (DF@1 = the discrete pass alone, DF@2 = DF). L_FM trains the continuous branch at every γ on
# the path from S to A, so the finer path is defined; the paper runs k = 2 only. Evaluation only: df_small
# is trained as main / field_twin train it, and its training evaluation runs NFE 2, 1, 3 and 5 (DF@2 first:
# episode by episode the same as an evaluation at NFE 2 alone). Next to FM and the few-step field at the
# same NFE: mode_candidates' and field_twin's runs on twin, main's and field's on hard_mixed.
#   make table-df_steps
defaults:
  - train
  - override task: twin
  - _self_
eval:
  nfe: [2, 1, 3, 5]
table:
  include: [field_twin, mode_candidates, field, main]
  include_rows: [model=fm_small, model=regression, model=mip, model=shortcut, model=meanflow]
  include_suites: [twin, hard_mixed]
  delta_vs: model=df_small@2
  standing: true   # the reading: where DF@2 stands against each row (dfx/report/standing.py)
  standing_vs:     # and DF@3 against the rows that spend as many evaluations or more
    model=fm_small@10: model=df_small@3
    model=fm_small@4: model=df_small@3
    model=shortcut@4: model=df_small@3
    model=meanflow@2: model=df_small@3
  across:          # DF@5 against DF@3: does a finer path keep paying?
    model=df_small@5: model=df_small@3
  plot: nfe
  bench: results/bench/calls.json   # batch-1 call per row: python -m dfx.bench mode=calls out=results/bench
  title: "DF@k: the discrete pass then k − 1 continuous Euler steps (success rate, mean over seeds, 95% CI; Δ vs DF@2)"
hydra:
  mode: MULTIRUN
  sweeper:
    params:
      seed: 0,1,2
      task: twin,hard_mixed
      model: df_small
