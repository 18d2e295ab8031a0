# The dynamic task (dfx/envs/moving_goal.py): reach-v3 with a goal moving on a horizontal circle,
# its velocity in the state. For the latency table (sweeps/latency.yaml): a policy that reacts late
# aims where the goal was.
defaults:
  - _metaworld
  - _self_
name: moving
tasks: [reach-moving-v3]
env_options:
  goal_radius: 0.08       # metres
  goal_period_s: 4.0      # one turn of the circle (speed = 2π · radius / period ≈ 0.13 m/s)
