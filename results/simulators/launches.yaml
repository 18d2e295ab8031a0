- time: '2026-12-20T14:39:10'
  runs:
  - - seed=0
    - task=aloha_transfer_cube
    - model=df_small
- time: '2026-12-20T14:52:43'
  runs:
  - - seed=0
    - task=aloha_transfer_cube
    - model=fm_small
- time: '2026-12-21T01:42:05'
  runs:
  - - seed=1
    - task=aloha_transfer_cube
    - model=df_small
- time: '2026-12-21T02:49:31'
  runs:
  - - seed=2
    - task=aloha_transfer_cube
    - model=fm_small
- time: '2026-12-21T03:02:27'
  runs:
  - - seed=1
    - task=aloha_transfer_cube
    - model=fm_small
- time: '2026-12-21T04:37:58'
  runs:
  - - seed=2
    - task=aloha_transfer_cube
    - model=df_small
