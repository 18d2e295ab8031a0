- time: '2026-12-22T13:08:01'
  runs:
  - - seed=0
    - task=twin
    - model=df_small
- time: '2026-12-22T14:54:41'
  runs:
  - - seed=1
    - task=twin
    - model=df_small
- time: '2026-12-22T15:15:05'
  runs:
  - - seed=2
    - task=twin
    - model=df_small
- time: '2026-12-24T05:03:53'
  runs:
  - - seed=2
    - task=twin
    - model=df_small
- time: '2026-12-24T06:41:25'
  runs:
  - - seed=3
    - task=twin
    - model=df_small
- time: '2026-12-24T07:07:03'
  runs:
  - - seed=4
    - task=twin
    - model=df_small
