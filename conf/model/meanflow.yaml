# MeanFlow (dfx/policies/meanflow.py): fm_small's network + an interval embedding; evaluated at 1 and 2 steps.
# lr 1e-3, chosen by its mt10 grid at NFE 2 (results/field_tuning, one seed: 86.2 / 87.8 / 90.2 / 1.8 at 2.5e-4 /
# 5e-4 / 1e-3 / 2e-3; at 2e-3 training diverges: its unweighted MSE ends at 204 against 1.03 at 1e-3).
defaults:
  - _fm
  - _small
  - _meanflow_defaults   # its own fields' defaults (dfx/policies/configuration.py)
  - _self_
name: meanflow
method: meanflow
eval_nfe: [2, 1]
lr: 1.0e-3
