# Peers (issue 13): LeRobot's Diffusion Policy and ACT on the same chunks, trainer, evaluator and
# evaluation seeds as DF, next to the main sweep's DF and baseline runs (not retrained: table.include).
#   make table-peers    (after make table-main; the peers' lr comes from sweeps/peer_tuning.yaml on mt10)
# Their inputs are LeRobot's Meta-World split (observation.state = hand + gripper, environment_state =
# the other 35) plus the task one-hot (model.task_signal, dfx's adaptation: they read no language).
defaults:
  - train
  - _self_
table:
  include: [main, field_twin, mode_candidates]   # df_small and fm_small: main's (mt10, hard_mixed), field_twin's DF and mode_candidates' FM (twin)
  include_rows: [model=df_small, model=fm_small]
  include_suites: [twin, mt10, hard_mixed]
  delta_vs:                           # every peer against DF@2 of the same suite
    model=lerobot_diffusion: model=df_small@2
    model=lerobot_act: model=df_small@2
    model=fm_small: model=df_small@2
  title: "Peers: LeRobot policies vs DF (success rate, mean over seeds, 95% CI; Δ vs DF@2)"
hydra:
  mode: MULTIRUN
  sweeper:
    params:
      seed: 0,1,2,3,4   # 5: at 3 seeds no peer-vs-DF verdict on twin was separated
      task: twin,mt10,hard_mixed   # twin first: where the conditional mean fails (issue 53)
      model: lerobot_diffusion,lerobot_act
