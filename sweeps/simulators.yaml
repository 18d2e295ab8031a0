# DF against the baseline beyond Meta-World (issue 34): LeRobot's ALOHA cube transfer from state (14 joints
# + the cube's pose, 14-dim joint actions), on 50 scripted demonstrations (dfx/envs/aloha_expert.py), at the
# presets' mt10 hyperparameters (not tuned here: a reporting suite). Pilot one seed, then 0,1,2.
#   make table-simulators
defaults:
  - train
  - _self_
table:
  delta_vs: model=df_small@2
  extra_eval: {rows: [model=df_small], nfe: [1], name: df_nfe_1}   # DF@1, the discrete pass alone: dfx.reevaluate extra_eval=true
  # batch-1 call per row: python -m dfx.bench mode=calls task=aloha_transfer_cube 'models=[df_small,fm_small]' out=results/bench/aloha_transfer_cube
  bench: results/bench/aloha_transfer_cube/calls.json
  title: "Beyond Meta-World: ALOHA cube transfer from state (success rate, mean over seeds, 95% CI; Δ vs DF@2)"
hydra:
  mode: MULTIRUN
  sweeper:
    params:
      seed: 0,1,2
      task: aloha_transfer_cube
      model: df_small,fm_small
