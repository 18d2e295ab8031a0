# Meta-World 'very hard' (5 tasks). Reporting suite.
defaults:
  - _metaworld
  - _self_
name: very_hard
tasks: [shelf-place-v3, disassemble-v3, stick-pull-v3, stick-push-v3, pick-place-wall-v3]
