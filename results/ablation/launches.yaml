- time: '2026-12-22T12:46:30'
  runs:
  - - seed=0
    - task=twin
    - variant=d2d
- time: '2026-12-22T12:46:51'
  runs:
  - - seed=0
    - task=twin
    - variant=c2c
- time: '2026-12-22T13:19:04'
  runs:
  - - seed=0
    - task=twin
    - variant=c2c
- time: '2026-12-22T13:19:37'
  runs:
  - - seed=0
    - task=twin
    - variant=d2d
- time: '2026-12-22T13:20:12'
  runs:
  - - seed=0
    - task=twin
    - variant=no_guided_source
- time: '2026-12-22T13:34:59'
  runs:
  - - seed=0
    - task=twin
    - variant=no_one_step
- time: '2026-12-22T13:49:19'
  runs:
  - - seed=0
    - task=twin
    - variant=branch_comm
- time: '2026-12-22T14:01:49'
  runs:
  - - seed=0
    - task=twin
    - variant=predicted_source
- time: '2026-12-24T16:34:55'
  runs:
  - - seed=1
    - task=twin
    - variant=d2d
- time: '2026-12-24T16:35:16'
  runs:
  - - seed=1
    - task=twin
    - variant=c2c
- time: '2026-12-24T17:06:37'
  runs:
  - - seed=1
    - task=twin
    - variant=no_guided_source
- time: '2026-12-24T17:11:24'
  runs:
  - - seed=1
    - task=twin
    - variant=no_one_step
- time: '2026-12-24T17:59:00'
  runs:
  - - seed=1
    - task=twin
    - variant=predicted_source
- time: '2026-12-24T20:26:18'
  runs:
  - - seed=2
    - task=twin
    - variant=d2d
- time: '2026-12-24T20:44:22'
  runs:
  - - seed=2
    - task=twin
    - variant=c2c
- time: '2026-12-24T21:10:14'
  runs:
  - - seed=2
    - task=twin
    - variant=no_guided_source
- time: '2026-12-24T21:13:06'
  runs:
  - - seed=2
    - task=twin
    - variant=no_one_step
