# Meta-World 'easy' (28 tasks, the standard difficulty split). Reporting suite.
defaults:
  - _metaworld
  - _self_
name: easy
tasks: [button-press-v3, button-press-topdown-v3, button-press-topdown-wall-v3, button-press-wall-v3, coffee-button-v3, dial-turn-v3, door-close-v3, door-lock-v3, door-open-v3, door-unlock-v3, drawer-close-v3, drawer-open-v3, faucet-close-v3, faucet-open-v3, handle-press-v3, handle-press-side-v3, handle-pull-v3, handle-pull-side-v3, lever-pull-v3, plate-slide-v3, plate-slide-back-v3, plate-slide-back-side-v3, plate-slide-side-v3, reach-v3, reach-wall-v3, window-close-v3, window-open-v3, peg-unplug-side-v3]
