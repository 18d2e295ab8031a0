- time: '2026-12-20T11:17:03'
  runs:
  - - seed=0
    - task=twin
    - data.horizon=16
    - model=df_small
- time: '2026-12-20T11:32:18'
  runs:
  - - seed=0
    - task=twin
    - data.horizon=16
    - model=fm_small
- time: '2026-12-20T12:00:14'
  runs:
  - - seed=0
    - task=twin
    - data.horizon=16
    - model=regression
