- time: '2026-12-22T13:08:01'
  runs:
  - - seed=0
    - task=twin
    - model=df_small
