# The reporting suite (issue 11; RESULTS.md says why): Meta-World `hard` demonstrated by a mix of
# operators (expert=mixed, robomimic "mixed human" style): per episode one of three operators that
# differ in route and speed, so the demonstrations have real modes. hand-insert-v3 is left out:
# the mixed expert succeeds on only 86% of its layouts (every kept task: >= 90%).
defaults:
  - hard
  - _self_
name: hard_mixed
tasks: [assembly-v3, pick-out-of-hole-v3, pick-place-v3, push-v3, push-back-v3]
expert: mixed
