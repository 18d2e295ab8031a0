# Meta-World MT10 (the default suite; tune hyperparameters here and on `bimodal` only).
name: mt10
env: metaworld
tasks: [reach-v3, push-v3, pick-place-v3, door-open-v3, drawer-open-v3, drawer-close-v3,
        button-press-topdown-v3, peg-insert-side-v3, window-open-v3, window-close-v3]
expert: clean             # clean | noisy | multimodal | bimodal
episodes_per_task: 50     # demonstrations generated per task
state_dim: 39
action_dim: 4
fps: 80                   # Meta-World control rate (frame_skip 5 × 2.5 ms)
max_episode_steps: 500
