# LIBERO-Spatial: 10 tasks (<suite>_<i> in LIBERO's task order; dfx/envs/libero.py), from camera frames and
# the 8-dim proprioceptive state; demonstrations by the scripted pick-and-place expert (the bowl in the drawer,
# task 4, is beyond it: docs/suites.md).
defaults:
  - _libero
  - _self_
name: libero_spatial
expert: pick_place
tasks:
  - libero_spatial_0   # pick up the black bowl between the plate and the ramekin and place it on the plate
  - libero_spatial_1   # pick up the black bowl next to the ramekin and place it on the plate
  - libero_spatial_2   # pick up the black bowl from table center and place it on the plate
  - libero_spatial_3   # pick up the black bowl on the cookie box and place it on the plate
  - libero_spatial_4   # pick up the black bowl in the top drawer of the wooden cabinet and place it on the plate
  - libero_spatial_5   # pick up the black bowl on the ramekin and place it on the plate
  - libero_spatial_6   # pick up the black bowl next to the cookie box and place it on the plate
  - libero_spatial_7   # pick up the black bowl on the stove and place it on the plate
  - libero_spatial_8   # pick up the black bowl next to the plate and place it on the plate
  - libero_spatial_9   # pick up the black bowl on the wooden cabinet and place it on the plate
max_episode_steps: 280   # LeRobot's episode length for the suite
