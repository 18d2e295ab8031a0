- time: '2026-12-20T11:17:03'
  runs:
  - - seed=0
    - task=twin
    - data.horizon=16
    - model=df_small
- time: '2026-12-20T11:32:18'
  runs:
  - - seed=0
    - task=twin
    - data.horizon=16
    - model=fm_small
- time: '2026-12-20T12:00:14'
  runs:
  - - seed=0
    - task=twin
    - data.horizon=16
    - model=regression
- time: '2026-12-20T15:15:31'
  runs:
  - - seed=0
    - task=twin
    - data.horizon=32
    - model=regression
- time: '2026-12-20T15:30:55'
  runs:
  - - seed=1
    - task=twin
    - data.horizon=16
    - model=regression
- time: '2026-12-20T15:55:26'
  runs:
  - - seed=1
    - task=twin
    - data.horizon=32
    - model=regression
- time: '2026-12-20T15:55:44'
  runs:
  - - seed=1
    - task=twin
    - data.horizon=16
    - model=fm_small
- time: '2026-12-20T18:48:54'
  runs:
  - - seed=2
    - task=twin
    - data.horizon=32
    - model=regression
- time: '2026-12-20T18:51:31'
  runs:
  - - seed=2
    - task=twin
    - data.horizon=16
    - model=regression
- time: '2026-12-20T21:19:43'
  runs:
  - - seed=0
    - task=twin
    - data.horizon=32
    - model=df_small
- time: '2026-12-20T21:20:26'
  runs:
  - - seed=0
    - task=twin
    - data.horizon=32
    - model=fm_small
- time: '2026-12-20T21:54:31'
  runs:
  - - seed=2
    - task=twin
    - data.horizon=16
    - model=regression
- time: '2026-12-20T22:38:46'
  runs:
  - - seed=0
    - task=twin
    - data.horizon=32
    - model=df_small
- time: '2026-12-20T22:39:06'
  runs:
  - - seed=2
    - task=twin
    - data.horizon=16
    - model=fm_small
- time: '2026-12-20T23:56:06'
  runs:
  - - seed=2
    - task=twin
    - data.horizon=32
    - model=regression
- time: '2026-12-20T23:56:43'
  runs:
  - - seed=1
    - task=twin
    - data.horizon=16
    - model=df_small
- time: '2026-12-21T00:11:00'
  runs:
  - - seed=1
    - task=twin
    - data.horizon=32
    - model=fm_small
- time: '2026-12-21T08:45:30'
  runs:
  - - seed=2
    - task=twin
    - data.horizon=32
    - model=fm_small
- time: '2026-12-21T09:11:27'
  runs:
  - - seed=2
    - task=twin
    - data.horizon=16
    - model=df_small
- time: '2026-12-21T09:16:41'
  runs:
  - - seed=1
    - task=twin
    - data.horizon=32
    - model=df_small
- time: '2026-12-21T10:16:45'
  runs:
  - - seed=2
    - task=twin
    - data.horizon=16
    - model=df_small
- time: '2026-12-21T10:17:06'
  runs:
  - - seed=1
    - task=twin
    - data.horizon=32
    - model=df_small
- time: '2026-12-21T10:35:28'
  runs:
  - - seed=2
    - task=twin
    - data.horizon=32
    - model=df_small
- time: '2026-12-21T11:40:41'
  runs:
  - - seed=0
    - task=hard_mixed
    - data.horizon=16
    - model=fm_small
- time: '2026-12-21T13:09:37'
  runs:
  - - seed=0
    - task=hard_mixed
    - data.horizon=32
    - model=fm_small
- time: '2026-12-21T13:09:57'
  runs:
  - - seed=0
    - task=hard_mixed
    - data.horizon=16
    - model=df_small
- time: '2026-12-21T13:10:49'
  runs:
  - - seed=0
    - task=hard_mixed
    - data.horizon=32
    - model=df_small
- time: '2026-12-21T14:07:55'
  runs:
  - - seed=0
    - task=hard_mixed
    - data.horizon=32
    - model=fm_small
- time: '2026-12-21T14:56:12'
  runs:
  - - seed=0
    - task=hard_mixed
    - data.horizon=16
    - model=regression
- time: '2026-12-21T14:56:22'
  runs:
  - - seed=0
    - task=hard_mixed
    - data.horizon=32
    - model=regression
- time: '2026-12-21T15:10:48'
  runs:
  - - seed=1
    - task=hard_mixed
    - data.horizon=16
    - model=df_small
- time: '2026-12-21T15:18:23'
  runs:
  - - seed=1
    - task=hard_mixed
    - data.horizon=16
    - model=fm_small
- time: '2026-12-21T16:13:26'
  runs:
  - - seed=1
    - task=hard_mixed
    - data.horizon=16
    - model=df_small
- time: '2026-12-21T16:13:46'
  runs:
  - - seed=2
    - task=hard_mixed
    - data.horizon=16
    - model=df_small
- time: '2026-12-21T17:01:20'
  runs:
  - - seed=1
    - task=hard_mixed
    - data.horizon=16
    - model=fm_small
- time: '2026-12-21T17:01:38'
  runs:
  - - seed=2
    - task=hard_mixed
    - data.horizon=16
    - model=fm_small
- time: '2026-12-21T17:25:11'
  runs:
  - - seed=1
    - task=hard_mixed
    - data.horizon=16
    - model=regression
- time: '2026-12-21T17:26:40'
  runs:
  - - seed=2
    - task=hard_mixed
    - data.horizon=16
    - model=regression
- time: '2026-12-21T17:38:55'
  runs:
  - - seed=1
    - task=hard_mixed
    - data.horizon=32
    - model=regression
- time: '2026-12-21T17:40:47'
  runs:
  - - seed=2
    - task=hard_mixed
    - data.horizon=32
    - model=regression
- time: '2026-12-21T17:57:54'
  runs:
  - - seed=1
    - task=hard_mixed
    - data.horizon=32
    - model=fm_small
- time: '2026-12-21T17:59:15'
  runs:
  - - seed=2
    - task=hard_mixed
    - data.horizon=32
    - model=fm_small
- time: '2026-12-21T19:05:03'
  runs:
  - - seed=1
    - task=hard_mixed
    - data.horizon=32
    - model=df_small
- time: '2026-12-21T19:05:23'
  runs:
  - - seed=2
    - task=hard_mixed
    - data.horizon=32
    - model=df_small
