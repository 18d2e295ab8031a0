- time: '2026-12-22T14:42:56'
  runs:
  - - seed=0
    - task=twin
    - model=df_tiny
- time: '2026-12-22T14:50:04'
  runs:
  - - seed=0
    - task=twin
    - model=fm_tiny
