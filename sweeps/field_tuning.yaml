# Tuning the few-step field on mt10 (the tuning suite), one seed, as the peers were: a learning-rate grid
# around fm_small's 5e-4 for each method; the chosen lr goes into conf/model/<method>.yaml.
# 2e-3 was added after mip, shortcut and meanflow all peaked at 1e-3, the first grid's edge. Rule, set
# before its runs were read: 2e-3 replaces a preset's lr only where it beats it by a paired 95% interval
# that excludes 0 (500 paired episodes); otherwise the edge is flat and the preset keeps its lr.
#   python -m dfx.train --config-dir sweeps --config-name field_tuning
#   python -m dfx.aggregate outputs/sweeps/field_tuning
defaults:
  - train
  - _self_
eval:
  nfe: ${model.eval_nfe[0]}   # tuning reads each method's first NFE setting
table:
  title: "Few-step field tuning on mt10 (success rate, one seed; Δ vs the lr each preset takes)"
  delta_vs:   # every lr of a method against the one its preset takes (episode bootstrap: one seed)
    model.lr=0.00025,model=regression: model.lr=0.0005,model=regression
    model.lr=0.001,model=regression: model.lr=0.0005,model=regression
    model.lr=0.002,model=regression: model.lr=0.0005,model=regression
    model.lr=0.00025,model=mip: model.lr=0.001,model=mip
    model.lr=0.0005,model=mip: model.lr=0.001,model=mip
    model.lr=0.002,model=mip: model.lr=0.001,model=mip
    model.lr=0.00025,model=shortcut: model.lr=0.001,model=shortcut
    model.lr=0.0005,model=shortcut: model.lr=0.001,model=shortcut
    model.lr=0.002,model=shortcut: model.lr=0.001,model=shortcut
    model.lr=0.00025,model=meanflow: model.lr=0.001,model=meanflow
    model.lr=0.0005,model=meanflow: model.lr=0.001,model=meanflow
    model.lr=0.002,model=meanflow: model.lr=0.001,model=meanflow
hydra:
  mode: MULTIRUN
  sweeper:
    params:
      model: regression,mip,shortcut,meanflow
      model.lr: 2.5e-4,5e-4,1e-3,2e-3
