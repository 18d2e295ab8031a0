# The Minimal Iterative Policy (dfx/policies/mip.py): fm_small's network, two supervised passes, t* = 0.9
# (the authors' default). lr 1e-3, chosen by its mt10 grid (results/field_tuning, one seed: 90.4 / 91.0 /
# 94.2 / 95.2 at 2.5e-4 / 5e-4 / 1e-3 / 2e-3; 2e-3's +1.0 [-0.8, +2.8] does not separate, so 1e-3 stays).
defaults:
  - _fm
  - _small
  - _mip_defaults   # its own fields' defaults (dfx/policies/configuration.py)
  - _self_
name: mip
method: mip
eval_nfe: [2]
lr: 1.0e-3
