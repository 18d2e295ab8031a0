# LIBERO-Long (LIBERO-10): 10 tasks (<suite>_<i> in LIBERO's task order; dfx/envs/libero.py), from camera frames.
defaults:
  - _libero
  - _self_
name: libero_10
tasks:
  - libero_10_0   # put both the alphabet soup and the tomato sauce in the basket
  - libero_10_1   # put both the cream cheese box and the butter in the basket
  - libero_10_2   # turn on the stove and put the moka pot on it
  - libero_10_3   # put the black bowl in the bottom drawer of the cabinet and close it
  - libero_10_4   # put the white mug on the left plate and put the yellow and white mug on the right plate
  - libero_10_5   # pick up the book and place it in the back compartment of the caddy
  - libero_10_6   # put the white mug on the plate and put the chocolate pudding to the right of the plate
  - libero_10_7   # put both the alphabet soup and the cream cheese box in the basket
  - libero_10_8   # put both moka pots on the stove
  - libero_10_9   # put the yellow and white mug in the microwave and close it
max_episode_steps: 520   # LeRobot's episode length for the suite
