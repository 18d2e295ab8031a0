# Ablation "w/o discrete-guided source": S = eps.
name: gaussian
