# @package _global_
# w/ predicted discrete source in training (one extra forward).
train_source: predicted
