# LIBERO from state (issue 58): LIBERO-Object and LIBERO-Spatial with the scripted pick-and-place expert's
# demonstrations (25 per task from initial states 25-49; `python -m dfx.generate task=libero_object_state`),
# evaluated from initial states 0-24 (25 episodes per task) without cameras. DF@2 against the flow-matching
# baseline at each NFE, regression and MeanFlow (the few-step field's best on twin), at mt10's hyperparameters.
# The paper's values are its Table 5 (LIBERO with a 1.5B VLA on LIBERO's human demonstrations: these are
# scripted, so the comparison is of shape, not of values). Not yet piloted: run one seed first.
#   make table-libero
defaults:
  - train
  - _self_
table:
  delta_vs: model=df_small@2
  standing: true   # the reading: where DF@2 stands against each row, per suite
  paper_source: "Table 5, mean of LIBERO-Spatial and LIBERO-Object, StarVLA (flow matching, NFE 2) vs DF"
  paper:
    model=fm_small@2: -2.0   # Spatial 96.2 vs 98.8, Object 98.0 vs 99.4
  title: "LIBERO from state, scripted demonstrations (success rate, mean over seeds, 95% CI; Δ vs DF@2)"
hydra:
  mode: MULTIRUN
  sweeper:
    params:
      seed: 0,1,2
      task: libero_object_state,libero_spatial_state
      model: df_small,fm_small,regression,meanflow
