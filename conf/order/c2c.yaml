# Ablation: two continuous passes; pass 2 starts from (1 - alpha)·eps' + alpha·(pass-1 estimate). [dfx]
name: c2c
