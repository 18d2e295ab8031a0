- time: '2026-12-21T20:46:07'
  runs:
  - - seed=0
    - alpha=0.5
- time: '2026-12-21T20:46:28'
  runs:
  - - seed=0
    - alpha=0.7
- time: '2026-12-24T05:38:07'
  runs:
  - - seed=0
    - task=twin
    - alpha=0.15
- time: '2026-12-24T06:09:53'
  runs:
  - - seed=0
    - task=twin
    - alpha=0.5
- time: '2026-12-24T06:41:20'
  runs:
  - - seed=0
    - task=twin
    - alpha=0.7
- time: '2026-12-24T18:01:08'
  runs:
  - - seed=1
    - task=twin
    - alpha=0.15
- time: '2026-12-24T18:21:29'
  runs:
  - - seed=1
    - task=twin
    - alpha=0.5
- time: '2026-12-24T18:32:09'
  runs:
  - - seed=1
    - task=twin
    - alpha=0.7
- time: '2026-12-24T19:47:21'
  runs:
  - - seed=2
    - task=twin
    - alpha=0.15
- time: '2026-12-24T20:01:20'
  runs:
  - - seed=2
    - task=twin
    - alpha=0.5
- time: '2026-12-24T20:13:39'
  runs:
  - - seed=2
    - task=twin
    - alpha=0.7
