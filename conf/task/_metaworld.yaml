# Meta-World defaults shared by every suite (goal-observable, 39-dim state, 4-dim action).
env: metaworld
expert: clean             # clean | noisy | multimodal | mixed | bimodal
episodes_per_task: 50     # demonstrations generated per task
state_dim: 39
agent_state_dim: 4        # hand xyz + gripper: LeRobot's observation.state; the other 35 are its environment_state
action_dim: 4
fps: 80                   # Meta-World control rate (frame_skip 5 × 2.5 ms)
max_episode_steps: 500
