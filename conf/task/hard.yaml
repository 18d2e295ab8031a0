# Meta-World 'hard' (6 tasks). Reporting suite.
defaults:
  - _metaworld
  - _self_
name: hard
tasks: [assembly-v3, hand-insert-v3, pick-out-of-hole-v3, pick-place-v3, push-v3, push-back-v3]
