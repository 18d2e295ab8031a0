# @package _global_
# w/o one-step loss.
model:
  lambda_1step: 0.0
