# LIBERO-Object: 10 tasks (<suite>_<i> in LIBERO's task order; dfx/envs/libero.py), from camera frames and
# the 8-dim proprioceptive state; demonstrations by the scripted pick-and-place expert.
defaults:
  - _libero
  - _self_
name: libero_object
expert: pick_place
tasks:
  - libero_object_0   # pick up the alphabet soup and place it in the basket
  - libero_object_1   # pick up the cream cheese and place it in the basket
  - libero_object_2   # pick up the salad dressing and place it in the basket
  - libero_object_3   # pick up the bbq sauce and place it in the basket
  - libero_object_4   # pick up the ketchup and place it in the basket
  - libero_object_5   # pick up the tomato sauce and place it in the basket
  - libero_object_6   # pick up the butter and place it in the basket
  - libero_object_7   # pick up the milk and place it in the basket
  - libero_object_8   # pick up the chocolate pudding and place it in the basket
  - libero_object_9   # pick up the orange juice and place it in the basket
max_episode_steps: 280   # LeRobot's episode length for the suite
