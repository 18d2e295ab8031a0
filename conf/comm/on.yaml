# Ablation "w/ branch communication": self-attention layers see both branches' tokens. [dfx]
branch_comm: true
