- time: '2026-12-18T21:01:39'
  runs:
  - - model=regression
    - model.lr=0.00025
- time: '2026-12-18T21:09:03'
  runs:
  - - model=regression
    - model.lr=0.0005
- time: '2026-12-18T21:09:22'
  runs:
  - - model=regression
    - model.lr=0.001
- time: '2026-12-18T21:19:31'
  runs:
  - - model=mip
    - model.lr=0.00025
- time: '2026-12-20T09:42:57'
  runs:
  - - model=mip
    - model.lr=0.00025
- time: '2026-12-20T09:43:17'
  runs:
  - - model=mip
    - model.lr=0.0005
- time: '2026-12-20T09:58:35'
  runs:
  - - model=mip
    - model.lr=0.001
- time: '2026-12-20T09:58:58'
  runs:
  - - model=shortcut
    - model.lr=0.00025
- time: '2026-12-20T10:12:21'
  runs:
  - - model=shortcut
    - model.lr=0.0005
- time: '2026-12-20T10:16:07'
  runs:
  - - model=shortcut
    - model.lr=0.001
- time: '2026-12-20T10:42:29'
  runs:
  - - model=meanflow
    - model.lr=0.00025
- time: '2026-12-20T10:52:00'
  runs:
  - - model=meanflow
    - model.lr=0.0005
- time: '2026-12-20T11:16:44'
  runs:
  - - model=meanflow
    - model.lr=0.001
- time: '2026-12-20T13:39:46'
  runs:
  - - model=mip
    - model.lr=0.002
- time: '2026-12-20T14:00:30'
  runs:
  - - model=regression
    - model.lr=0.002
- time: '2026-12-20T14:05:38'
  runs:
  - - model=shortcut
    - model.lr=0.002
- time: '2026-12-20T14:10:12'
  runs:
  - - model=meanflow
    - model.lr=0.002
