# Discrete Forcing: discrete pass from all-[MASK], then one continuous step from the guided source.
name: d2c
