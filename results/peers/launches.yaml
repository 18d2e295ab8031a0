- time: '2026-12-24T16:51:57'
  runs:
  - - seed=0
    - task=twin
    - model=lerobot_act
- time: '2026-12-24T17:03:56'
  runs:
  - - seed=0
    - task=twin
    - model=lerobot_diffusion
