# Ablation: two discrete passes (keep the 50% most confident tokens, re-mask the rest). [dfx]
name: d2d
