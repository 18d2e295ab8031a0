# Shortcut model (dfx/policies/shortcut.py): fm_small's network + a step-size embedding; evaluated at 1, 2 and 4 steps.
# lr 1e-3, chosen by its mt10 grid at NFE 4 (results/field_tuning, one seed: 92.8 / 94.4 / 95.4 / 96.8 at 2.5e-4 /
# 5e-4 / 1e-3 / 2e-3; 2e-3's +1.4 [-0.6, +3.4] does not separate, so 1e-3 stays).
defaults:
  - _fm
  - _small
  - _shortcut_defaults   # its own fields' defaults (dfx/policies/configuration.py)
  - _self_
name: shortcut
method: shortcut
eval_nfe: [4, 2, 1]
lr: 1.0e-3
