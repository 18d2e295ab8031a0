- time: '2026-12-18T07:41:48'
  runs:
  - - seed=0
    - task=hard_mixed
    - model=df_small
- time: '2026-12-18T07:42:00'
  runs:
  - - seed=0
    - task=hard_mixed
    - model=fm_small
- time: '2026-12-18T08:08:55'
  runs:
  - - seed=1
    - task=hard_mixed
    - model=df_small
- time: '2026-12-18T08:17:22'
  runs:
  - - seed=1
    - task=hard_mixed
    - model=fm_small
- time: '2026-12-18T08:44:48'
  runs:
  - - seed=2
    - task=hard_mixed
    - model=df_small
- time: '2026-12-18T08:45:14'
  runs:
  - - seed=2
    - task=hard_mixed
    - model=fm_small
- time: '2026-12-18T09:16:29'
  runs:
  - - seed=3
    - task=hard_mixed
    - model=df_small
- time: '2026-12-18T09:26:27'
  runs:
  - - seed=3
    - task=hard_mixed
    - model=fm_small
- time: '2026-12-18T10:17:16'
  runs:
  - - seed=4
    - task=hard_mixed
    - model=df_small
- time: '2026-12-18T10:17:36'
  runs:
  - - seed=4
    - task=hard_mixed
    - model=fm_small
- time: '2026-12-18T10:47:33'
  runs:
  - - seed=0
    - task=mt10
    - model=df_small
- time: '2026-12-18T10:55:04'
  runs:
  - - seed=0
    - task=mt10
    - model=fm_small
- time: '2026-12-18T11:20:48'
  runs:
  - - seed=1
    - task=mt10
    - model=df_small
- time: '2026-12-18T11:22:15'
  runs:
  - - seed=1
    - task=mt10
    - model=fm_small
- time: '2026-12-18T11:52:35'
  runs:
  - - seed=2
    - task=mt10
    - model=df_small
- time: '2026-12-18T12:01:10'
  runs:
  - - seed=2
    - task=mt10
    - model=fm_small
- time: '2026-12-18T13:10:13'
  runs:
  - - seed=3
    - task=mt10
    - model=df_small
- time: '2026-12-18T13:10:32'
  runs:
  - - seed=3
    - task=mt10
    - model=fm_small
- time: '2026-12-18T13:34:14'
  runs:
  - - seed=4
    - task=mt10
    - model=df_small
- time: '2026-12-18T13:41:02'
  runs:
  - - seed=4
    - task=mt10
    - model=fm_small
- time: '2026-12-20T14:21:20'
  runs:
  - - seed=0
    - task=hard_mixed
    - model=df_small
- time: '2026-12-20T16:37:32'
  runs:
  - - seed=1
    - task=hard_mixed
    - model=df_small
- time: '2026-12-20T17:03:45'
  runs:
  - - seed=2
    - task=hard_mixed
    - model=df_small
