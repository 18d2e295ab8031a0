# LeRobot's PushT (gym-pusht, dfx/envs/pusht.py) with its keypoint state: the agent's xy (observation.state)
# and the T block's keypoints (observation.environment_state), joined into an 18-dim state; actions are
# target positions in pixels. No scripted expert: pass data.root=<a LeRobotDataset in that schema>, e.g.
# lerobot/pusht_keypoints (README, "LeRobot's simulators").
name: pusht
env: pusht
tasks: [pusht]
expert: none              # no scripted expert (the generator says what to pass instead)
episodes_per_task: 200    # lerobot/pusht_keypoints holds 206 episodes
state_dim: 18
agent_state_dim: 2
action_dim: 2
fps: 10                   # LeRobot's PushtEnv control rate
max_episode_steps: 300    # LeRobot's PushtEnv episode length
