# Candidates for the suite where the conditional mean fails (issue 33), one seed first: regression and the
# baseline (FM@10 ... FM@1) at mt10's hyperparameters. A suite qualifies when regression and FM@1 both
# score at least 15 points below FM@10 with a paired interval that excludes 0 at 3 seeds. Five seeds: twin's runs
# are also the FM and regression rows of sweeps/field_twin.yaml, whose verdicts hinge on them (`dfx.queue
# mode_candidates` is seed-major, so a new candidate's pilot seed comes first).
#   make table-mode_candidates
defaults:
  - train
  - _self_
table:
  title: "Mode-failure candidates (success rate; Δ vs the baseline at NFE 10)"
  delta_vs: model=fm_small@10
  qualify: {below: 15, rows: [model=regression@1, model=fm_small@1]}   # dfx/report/qualify.py
hydra:
  mode: MULTIRUN
  sweeper:
    params:
      seed: 0,1,2,3,4
      task: twin,bimodal
      model: fm_small,regression
