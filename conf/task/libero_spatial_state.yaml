# LIBERO-Spatial from state: the 8-dim proprioceptive state and the poses the scripted expert reads (the
# black bowl's and the plate's positions: 14 dims), stepped without cameras or renderer (dfx/envs/libero.py).
defaults:
  - libero_spatial
  - _self_
name: libero_spatial_state
state_dim: 14
image_size: null
camera: null
env_options:
  cameras: false
  poses: true
