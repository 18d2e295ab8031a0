# LIBERO defaults shared by its suites (hf-libero through LeRobot's LiberoEnv, dfx/envs/libero.py): LeRobot's
# 8-dim LIBERO state (eef position, eef axis-angle, gripper fingers), the agent-view camera's frame
# (observation.image, 64 × 64 here; LeRobot's LIBERO datasets store 256 × 256), 7-dim relative actions.
# Initial states 0-24 evaluate, 25-49 start the demonstrations (dfx/envs/libero.py, DEMO_FIRST). A scripted
# expert for LIBERO-Object and -Spatial (expert: pick_place, dfx/envs/libero_expert.py; set by their suite
# files); the other suites train on LeRobot's LIBERO datasets
# (data.repo_id=..., fetched once with the hub) or your own. The scene assets install with `make install`.
env: libero
expert: none
episodes_per_task: 25     # one per demonstration initial state (LIBERO's own datasets hold 50 per task)
eval_episodes_per_task: 25  # eval.episodes_per_task's default here: the evaluation states (more is refused before training)
state_dim: 8
action_dim: 7
fps: 20                   # LeRobot's LiberoEnv control rate (robosuite's control_freq)
image_size: 64
camera: agentview         # agentview | eye_in_hand
