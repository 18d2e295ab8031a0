# A pixel suite that needs its pixels (issue 58): reach_pixels' frames, and of the 39-dim state only what the
# robot knows about itself, the hand's position and the gripper's opening now and one step before (entries
# 0-3 and 18-21). The goal (entries 36-38) and the objects are not read: the camera has to show them.
defaults:
  - reach_pixels
  - _self_
name: reach_pixels_proprio
policy_state: [0, 1, 2, 3, 18, 19, 20, 21]
