- time: '2026-12-21T01:41:46'
  runs:
  - - seed=0
    - task=reach_pixels
    - model=df_small_pixels
- time: '2026-12-21T02:40:42'
  runs:
  - - seed=0
    - task=reach_pixels
    - model=fm_small_pixels
- time: '2026-12-21T04:38:19'
  runs:
  - - seed=1
    - task=reach_pixels
    - model=df_small_pixels
- time: '2026-12-21T06:32:40'
  runs:
  - - seed=1
    - task=reach_pixels
    - model=fm_small_pixels
- time: '2026-12-21T07:23:58'
  runs:
  - - seed=1
    - task=reach_pixels
    - model=fm_small_pixels
- time: '2026-12-21T07:24:18'
  runs:
  - - seed=2
    - task=reach_pixels
    - model=df_small_pixels
- time: '2026-12-21T08:30:10'
  runs:
  - - seed=2
    - task=reach_pixels
    - model=fm_small_pixels
