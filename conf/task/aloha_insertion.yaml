# LeRobot's ALOHA insertion (gym-aloha, dfx/envs/aloha.py): the 14 joint positions (observation.state) and
# the peg's and the socket's poses (2 × 7) (observation.environment_state), joined into a 28-dim state; actions are the 14 joint
# targets. `dfx.generate task=aloha_insertion` writes scripted demonstrations (dfx/envs/aloha_expert.py).
name: aloha_insertion
env: aloha
tasks: [insertion]
expert: scripted          # dfx/envs/aloha_expert.py (end-effector waypoints and a closed-loop insertion, replayed in joint space)
episodes_per_task: 50
state_dim: 28
agent_state_dim: 14
action_dim: 14
fps: 50                   # LeRobot's AlohaEnv control rate
max_episode_steps: 400    # LeRobot's AlohaEnv episode length
