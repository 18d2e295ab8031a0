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
- time: '2026-12-20T17:46:54'
  runs:
  - - seed=1
    - model=regression
- time: '2026-12-20T17:56:48'
  runs:
  - - seed=2
    - model=regression
- time: '2026-12-20T18:12:04'
  runs:
  - - seed=1
    - model=mip
- time: '2026-12-20T18:19:45'
  runs:
  - - seed=1
    - model=shortcut
- time: '2026-12-20T20:25:38'
  runs:
  - - seed=2
    - model=mip
- time: '2026-12-20T20:25:58'
  runs:
  - - seed=2
    - model=shortcut
- time: '2026-12-20T20:51:59'
  runs:
  - - seed=1
    - model=meanflow
- time: '2026-12-20T20:53:09'
  runs:
  - - seed=2
    - model=meanflow
