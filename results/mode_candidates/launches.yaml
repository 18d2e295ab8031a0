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
- time: '2026-12-18T19:15:14'
  runs:
  - - seed=1
    - task=twin
    - model=fm_small
- time: '2026-12-18T19:15:35'
  runs:
  - - seed=1
    - task=twin
    - model=regression
- time: '2026-12-18T19:21:51'
  runs:
  - - seed=2
    - task=twin
    - model=fm_small
- time: '2026-12-18T19:27:24'
  runs:
  - - seed=2
    - task=twin
    - model=regression
- time: '2026-12-20T23:26:07'
  runs:
  - - task=twin
    - seed=3
    - model=fm_small
- time: '2026-12-20T23:37:24'
  runs:
  - - task=twin
    - seed=4
    - model=fm_small
- time: '2026-12-20T23:48:55'
  runs:
  - - task=twin
    - seed=3
    - model=regression
- time: '2026-12-20T23:50:10'
  runs:
  - - task=twin
    - seed=4
    - model=regression
- time: '2026-12-21T06:08:20'
  runs:
  - - seed=0
    - task=bimodal
    - model=fm_small
- time: '2026-12-21T06:20:17'
  runs:
  - - seed=0
    - task=bimodal
    - model=regression
