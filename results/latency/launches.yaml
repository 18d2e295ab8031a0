- time: '2026-12-18T14:04:45'
  runs:
  - - seed=0
    - model=df_small
- time: '2026-12-18T14:04:50'
  runs:
  - - seed=0
    - model=fm_small
