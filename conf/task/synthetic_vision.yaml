# The synthetic reach/flee task with a 28×28 camera showing the goal (for the VLM encoder).
defaults:
  - synthetic
  - _self_
name: synthetic_vision
image_size: 28
