- time: '2026-12-18T16:48:28'
  runs:
  - - seed=0
    - data.horizon=16
    - model=df_small
- time: '2026-12-18T17:03:33'
  runs:
  - - seed=0
    - data.horizon=16
    - model=fm_small
- time: '2026-12-18T17:19:56'
  runs:
  - - seed=1
    - data.horizon=16
    - model=df_small
- time: '2026-12-18T17:27:58'
  runs:
  - - seed=1
    - data.horizon=16
    - model=fm_small
- time: '2026-12-18T17:45:15'
  runs:
  - - seed=2
    - data.horizon=16
    - model=df_small
- time: '2026-12-18T17:59:35'
  runs:
  - - seed=2
    - data.horizon=16
    - model=fm_small
