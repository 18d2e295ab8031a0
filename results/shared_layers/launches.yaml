- time: '2026-12-22T14:53:30'
  runs:
  - - seed=0
    - task=twin
    - shared_layers=0
