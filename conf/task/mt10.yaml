# Meta-World MT10, the default suite. Tune hyperparameters here and on `bimodal` only.
defaults:
  - _metaworld
  - _self_
name: mt10
tasks: [reach-v3, push-v3, pick-place-v3, door-open-v3, drawer-open-v3, drawer-close-v3,
        button-press-topdown-v3, peg-insert-side-v3, window-open-v3, window-close-v3]
