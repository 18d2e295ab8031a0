# Regression (dfx/policies/regression.py): fm_small's network predicting the chunk directly, MSE, 1
# evaluation. Repeats 1 (nothing random to redraw per copy). lr: fm_small's 5e-4, kept by its mt10 grid
# (results/field_tuning, one seed: 93.2 / 94.2 / 94.2 / 92.0 at 2.5e-4 / 5e-4 / 1e-3 / 2e-3; the tie keeps fm_small's).
defaults:
  - _fm
  - _small
  - _self_
name: regression
method: regression
repeats: 1
eval_nfe: [1]
