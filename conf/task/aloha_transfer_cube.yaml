# LeRobot's ALOHA transfer_cube (gym-aloha, dfx/envs/aloha.py): the 14 joint positions (observation.state) and
# the cube's pose (7) (observation.environment_state), joined into a 21-dim state; actions are the 14 joint
# targets. `dfx.generate task=aloha_transfer_cube` writes scripted demonstrations (dfx/envs/aloha_expert.py).
name: aloha_transfer_cube
env: aloha
tasks: [transfer_cube]
expert: scripted          # dfx/envs/aloha_expert.py (end-effector waypoints, replayed in joint space)
episodes_per_task: 50
state_dim: 21
agent_state_dim: 14
action_dim: 14
fps: 50                   # LeRobot's AlohaEnv control rate
max_episode_steps: 400    # LeRobot's AlohaEnv episode length
