- time: '2026-12-22T14:53:30'
  runs:
  - - seed=0
    - task=twin
    - shared_layers=0
- time: '2026-12-24T05:04:15'
  runs:
  - - seed=0
    - task=twin
    - shared_layers=2
- time: '2026-12-24T05:39:02'
  runs:
  - - seed=0
    - task=twin
    - shared_layers=3
- time: '2026-12-24T06:10:15'
  runs:
  - - seed=0
    - task=twin
    - shared_layers=4
