- time: '2026-12-20T15:05:37'
  runs:
  - - seed=0
    - model=regression
