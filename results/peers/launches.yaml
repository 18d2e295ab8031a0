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
- time: '2026-12-24T17:32:51'
  runs:
  - - seed=1
    - task=twin
    - model=lerobot_act
- time: '2026-12-24T17:35:44'
  runs:
  - - seed=1
    - task=twin
    - model=lerobot_diffusion
- time: '2026-12-24T17:50:12'
  runs:
  - - seed=2
    - task=twin
    - model=lerobot_act
- time: '2026-12-24T17:52:23'
  runs:
  - - seed=2
    - task=twin
    - model=lerobot_diffusion
- time: '2026-12-24T19:28:50'
  runs:
  - - seed=3
    - task=twin
    - model=lerobot_diffusion
- time: '2026-12-24T19:29:11'
  runs:
  - - seed=3
    - task=twin
    - model=lerobot_act
- time: '2026-12-24T19:37:02'
  runs:
  - - seed=4
    - task=twin
    - model=lerobot_diffusion
- time: '2026-12-24T19:43:47'
  runs:
  - - seed=4
    - task=twin
    - model=lerobot_act
