# DF against the baseline from camera frames (issue 34): reach_pixels (reach-v3 with the corner camera's 64×64
# frame besides the state, a small CNN stem from random init in the observation encoder), at the state presets'
# mt10 hyperparameters. A training step costs about twice a state run's (`dfx.bench mode=pixels`); pilot one seed.
# reach_pixels' state holds the goal, so its frame is redundant there; reach_pixels_proprio (issue 58) gives the
# policy only the hand's and gripper's entries, so the frame must show the goal: the suite that needs its pixels.
#   make table-pixels
defaults:
  - train
  - _self_
table:
  delta_vs: model=df_small_pixels@2
  extra_eval: {rows: [model=df_small_pixels], nfe: [1], name: df_nfe_1}   # DF@1: dfx.reevaluate extra_eval=true
  # batch-1 call per row: python -m dfx.bench mode=calls task=reach_pixels 'models=[df_small_pixels,fm_small_pixels]' out=results/bench/reach_pixels
  bench: results/bench/reach_pixels/calls.json
  standing: true   # the reading: where DF@2 stands against each row, per suite
  title: "From camera frames: reach_pixels_proprio (frames + proprioception) and reach_pixels (frames + full state) (success rate, mean over seeds, 95% CI; Δ vs DF@2)"
hydra:
  mode: MULTIRUN
  sweeper:
    params:
      seed: 0,1,2
      task: reach_pixels_proprio,reach_pixels
      model: df_small_pixels,fm_small_pixels
