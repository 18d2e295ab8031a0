# LIBERO-Goal: 10 tasks (<suite>_<i> in LIBERO's task order; dfx/envs/libero.py), from camera frames.
defaults:
  - _libero
  - _self_
name: libero_goal
tasks:
  - libero_goal_0   # open the middle drawer of the cabinet
  - libero_goal_1   # put the bowl on the stove
  - libero_goal_2   # put the wine bottle on top of the cabinet
  - libero_goal_3   # open the top drawer and put the bowl inside
  - libero_goal_4   # put the bowl on top of the cabinet
  - libero_goal_5   # push the plate to the front of the stove
  - libero_goal_6   # put the cream cheese in the bowl
  - libero_goal_7   # turn on the stove
  - libero_goal_8   # put the bowl on the plate
  - libero_goal_9   # put the wine bottle on the rack
max_episode_steps: 300   # LeRobot's episode length for the suite
