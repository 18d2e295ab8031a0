# LIBERO-Object from state: the 8-dim proprioceptive state and the poses the scripted expert reads (the
# item's and the basket's positions: 14 dims), stepped without cameras or renderer (dfx/envs/libero.py).
defaults:
  - libero_object
  - _self_
name: libero_object_state
state_dim: 14
image_size: null
camera: null
env_options:
  cameras: false
  poses: true
