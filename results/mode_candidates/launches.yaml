- time: '2026-12-18T18:30:12'
  runs:
  - - seed=0
    - task=twin
    - model=regression
- time: '2026-12-18T18:30:21'
  runs:
  - - seed=0
    - task=twin
    - model=fm_small
