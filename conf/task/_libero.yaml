# LIBERO defaults shared by its suites (hf-libero through LeRobot's LiberoEnv, dfx/envs/libero.py): LeRobot's
# 8-dim LIBERO state (eef position, eef axis-angle, gripper fingers), the agent-view camera's frame
# (observation.image, 64 × 64 here; LeRobot's LIBERO datasets store 256 × 256), 7-dim relative actions.
# No scripted expert: train on LeRobot's LIBERO datasets (data.repo_id=...) or your own; the scene assets
# come from the hub once (README, "LeRobot's simulators").
env: libero
expert: none
episodes_per_task: 50     # LIBERO's 50 demonstrations (and 50 initial states) per task
state_dim: 8
action_dim: 7
fps: 20                   # LeRobot's LiberoEnv control rate (robosuite's control_freq)
image_size: 64
camera: agentview         # agentview | eye_in_hand
