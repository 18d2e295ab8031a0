- time: '2026-12-20T15:05:37'
  runs:
  - - seed=0
    - model=regression
- time: '2026-12-20T16:37:13'
  runs:
  - - seed=0
    - model=mip
- time: '2026-12-20T16:57:53'
  runs:
  - - seed=0
    - model=shortcut
- time: '2026-12-20T17:17:19'
  runs:
  - - seed=0
    - model=meanflow
