# LeRobot's ALOHA transfer_cube (gym-aloha, dfx/envs/aloha.py): the 14 joint positions (observation.state) and
# the cube's pose (7) (observation.environment_state), joined into a 21-dim state; actions are the 14 joint
# targets. No scripted expert yet: pass data.root=<a LeRobotDataset in that schema> (README, "LeRobot's simulators").
name: aloha_transfer_cube
env: aloha
tasks: [transfer_cube]
expert: none              # no scripted expert yet (the generator says what to pass instead)
episodes_per_task: 50
state_dim: 21
agent_state_dim: 14
action_dim: 14
fps: 50                   # LeRobot's AlohaEnv control rate
max_episode_steps: 400    # LeRobot's AlohaEnv episode length
