# Meta-World 'medium' (11 tasks). Reporting suite.
defaults:
  - _metaworld
  - _self_
name: medium
tasks: [basketball-v3, bin-picking-v3, box-close-v3, coffee-pull-v3, coffee-push-v3, hammer-v3, peg-insert-side-v3, push-wall-v3, soccer-v3, sweep-v3, sweep-into-v3]
