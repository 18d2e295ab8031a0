# Discrete Forcing's base: the defaults of dfx.policies.configuration.DiscreteForcingConfig (their one
# home, registered as model/_df_defaults), then what every df_* preset adds.
defaults:
  - _df_defaults
  - _self_
method: df
eval_nfe: [2]          # NFE settings the closed-loop evaluation runs
betas: [0.9, 0.95]       # AdamW (SPEC §4.6); optim.* reads them, so a preset can carry its own
weight_decay: 1.0e-8
