# A second camera suite that needs its pixels (issue 58), where the object is not the goal: push-v3 (push the
# puck to the goal), the corner camera's 64×64 frame (it shows the red puck and the green goal), and of the
# state only what the robot knows about itself, as reach_pixels_proprio: the puck (entries 4-10) and the goal
# (36-38) are seen, never read.
defaults:
  - reach_pixels_proprio
  - _self_
name: push_pixels_proprio
tasks: [push-v3]
