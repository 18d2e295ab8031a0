- time: '2026-12-21T20:46:07'
  runs:
  - - seed=0
    - alpha=0.5
- time: '2026-12-21T20:46:28'
  runs:
  - - seed=0
    - alpha=0.7
