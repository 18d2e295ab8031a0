# @package _global_
# Discrete Forcing as specified (the reference row of the ablation table).
