# S = (1 - alpha)·eps + alpha·Q^-1(Z): the continuous branch starts from the discrete structure.
name: discrete_guided
