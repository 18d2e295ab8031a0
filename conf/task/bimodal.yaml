# Wall tasks with a two-route expert: per episode it passes the wall on the left or on the right,
# so the mean of the demonstrated actions runs into the wall (where few-step flow matching loses).
defaults:
  - _metaworld
  - _self_
name: bimodal
tasks: [reach-wall-v3, pick-place-wall-v3]
expert: bimodal
episodes_per_task: 100
