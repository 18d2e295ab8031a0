# The flow-matching baseline's base: the defaults of dfx.policies.configuration.FlowMatchingConfig (their
# one home, registered as model/_fm_defaults), then what every fm_* preset adds.
defaults:
  - _fm_defaults
  - _self_
method: fm
eval_nfe: [10, 4, 2, 1]          # NFE settings the closed-loop evaluation runs
betas: [0.9, 0.95]       # AdamW (SPEC §4.6); optim.* reads them, so a preset can carry its own
weight_decay: 1.0e-8
