# A learnable toy (2-D point reaching or fleeing a goal, by instruction) for tests and smoke runs.
# No simulator: training only, no closed-loop evaluation. Create it with `python -m dfx.generate task=synthetic`.
name: synthetic
env: null
tasks: [reach the goal, move away from the goal]
expert: clean
episodes_per_task: 20
state_dim: 6
agent_state_dim: 2        # the point's position; goal and previous action are the environment state (peers)
action_dim: 2
fps: 10
max_episode_steps: 40
