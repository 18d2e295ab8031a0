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
