- time: '2026-12-18T14:04:45'
  runs:
  - - seed=0
    - model=df_small
- time: '2026-12-18T14:04:50'
  runs:
  - - seed=0
    - model=fm_small
- time: '2026-12-18T14:29:01'
  runs:
  - - seed=1
    - model=df_small
- time: '2026-12-18T14:29:44'
  runs:
  - - seed=1
    - model=fm_small
- time: '2026-12-18T14:39:06'
  runs:
  - - seed=2
    - model=df_small
- time: '2026-12-18T14:48:32'
  runs:
  - - seed=2
    - model=fm_small
