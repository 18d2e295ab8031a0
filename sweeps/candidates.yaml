# Reporting-suite candidates (issue 11): one seed of fm_small on each suite, at mt10's
# hyperparameters. The reporting suite is one on which FM@10 lands in [50%, 90%].
#   make table-candidates
defaults:
  - train
  - _self_
table:
  title: "Reporting-suite candidates (fm_small, seed 0; success rate)"
hydra:
  mode: MULTIRUN
  sweeper:
    params:
      model: fm_small
      seed: 0
      task: hard,very_hard,very_hard_mixed,medium,very_hard_10demos,hard_mixed,mt50
