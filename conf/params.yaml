# `python -m dfx.params model=NAME [format=json]`: the train config plus an output format.
defaults:
  - train
  - _self_
format: table   # table | json
