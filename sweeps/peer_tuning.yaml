# Tuning the LeRobot peers on mt10 (the tuning suite), one seed: a learning-rate grid around each
# policy's LeRobot default (Diffusion Policy 1e-4, ACT 1e-5), then the task signal off at each chosen lr.
#   python -m dfx.train --config-dir sweeps --config-name peer_tuning            # the lr grid (8 runs)
#   python -m dfx.train --config-dir sweeps --config-name peer_tuning model=<peer> model.lr=<chosen> model.task_signal=none
#   python -m dfx.aggregate outputs/sweeps/peer_tuning
# The chosen lr goes into conf/model/lerobot_*.yaml; RESULTS.md records every run of this grid.
defaults:
  - train
  - _self_
eval:
  nfe: ${model.eval_nfe[0]}   # tuning reads one setting: Diffusion Policy at DDIM 10, ACT at its one pass
table:
  title: "Peer tuning on mt10 (success rate, one seed)"
  delta_vs:   # the task signal's effect: each peer without it against the same lr with it, paired episode by episode
    model.lr=0.0001,model.task_signal=none,model=lerobot_act: model.lr=0.0001,model=lerobot_act@1
    model.lr=0.0003,model.task_signal=none,model=lerobot_diffusion: model.lr=0.0003,model=lerobot_diffusion@10
hydra:
  mode: MULTIRUN
  sweeper:
    params:
      model: lerobot_diffusion,lerobot_act
      model.lr: 1e-5,1e-4,3e-4,1e-3
