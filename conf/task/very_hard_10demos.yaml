# very_hard with 10 demonstrations per task instead of 50 (a reporting-suite candidate: less data).
defaults:
  - very_hard
  - _self_
name: very_hard_10demos
episodes_per_task: 10
