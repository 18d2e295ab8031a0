- time: '2026-12-18T19:32:58'
  runs:
  - - seed=0
    - model=df_small
- time: '2026-12-18T19:33:18'
  runs:
  - - seed=1
    - model=df_small
- time: '2026-12-18T19:52:38'
  runs:
  - - seed=2
    - model=df_small
- time: '2026-12-18T19:53:13'
  runs:
  - - seed=0
    - model=mip
- time: '2026-12-18T20:09:02'
  runs:
  - - seed=0
    - model=shortcut
- time: '2026-12-18T20:14:05'
  runs:
  - - seed=0
    - model=meanflow
- time: '2026-12-18T20:21:43'
  runs:
  - - seed=1
    - model=mip
- time: '2026-12-18T20:30:04'
  runs:
  - - seed=1
    - model=shortcut
- time: '2026-12-18T20:37:14'
  runs:
  - - seed=1
    - model=meanflow
- time: '2026-12-18T20:40:33'
  runs:
  - - seed=2
    - model=mip
- time: '2026-12-18T20:51:44'
  runs:
  - - seed=2
    - model=shortcut
- time: '2026-12-18T20:55:05'
  runs:
  - - seed=2
    - model=meanflow
- time: '2026-12-20T10:25:03'
  runs:
  - - seed=0
    - model=mip
- time: '2026-12-20T10:28:43'
  runs:
  - - seed=1
    - model=mip
- time: '2026-12-20T10:38:35'
  runs:
  - - seed=2
    - model=mip
- time: '2026-12-20T10:58:40'
  runs:
  - - seed=0
    - model=shortcut
- time: '2026-12-20T11:08:01'
  runs:
  - - seed=1
    - model=shortcut
- time: '2026-12-20T11:08:23'
  runs:
  - - seed=2
    - model=shortcut
- time: '2026-12-20T11:45:02'
  runs:
  - - seed=0
    - model=meanflow
- time: '2026-12-20T11:47:37'
  runs:
  - - seed=1
    - model=meanflow
- time: '2026-12-20T13:39:22'
  runs:
  - - seed=2
    - model=meanflow
- time: '2026-12-20T23:00:59'
  runs:
  - - seed=3
    - model=df_small
- time: '2026-12-20T23:25:44'
  runs:
  - - seed=4
    - model=df_small
- time: '2026-12-21T01:09:07'
  runs:
  - - seed=3
    - model=mip
- time: '2026-12-21T01:09:26'
  runs:
  - - seed=3
    - model=shortcut
- time: '2026-12-21T03:15:28'
  runs:
  - - seed=3
    - model=mip
- time: '2026-12-21T03:17:36'
  runs:
  - - seed=3
    - model=meanflow
- time: '2026-12-21T03:36:17'
  runs:
  - - seed=4
    - model=mip
- time: '2026-12-21T03:38:47'
  runs:
  - - seed=4
    - model=shortcut
- time: '2026-12-21T03:48:58'
  runs:
  - - seed=4
    - model=meanflow
