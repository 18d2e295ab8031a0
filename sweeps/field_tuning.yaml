# Tuning the few-step field on mt10 (the tuning suite), one seed, as the peers were: a learning-rate grid
# around fm_small's 5e-4 for each method; the chosen lr goes into conf/model/<method>.yaml.
# 2e-3 was added after mip, shortcut and meanflow all peaked at 1e-3, the first grid's edge.
#   python -m dfx.train --config-dir sweeps --config-name field_tuning
#   python -m dfx.aggregate outputs/sweeps/field_tuning
defaults:
  - train
  - _self_
eval:
  nfe: ${model.eval_nfe[0]}   # tuning reads each method's first NFE setting
table:
  title: "Few-step field tuning on mt10 (success rate, one seed)"
hydra:
  mode: MULTIRUN
  sweeper:
    params:
      model: regression,mip,shortcut,meanflow
      model.lr: 2.5e-4,5e-4,1e-3,2e-3
