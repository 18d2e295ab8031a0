"""The reporting protocol's constants, in one module that the tables, verdicts, readings and rules read."""

FULL_SEEDS = 3  # a table cell is a mean over 3 seeds; other counts are marked (n=k), verdicts on fewer "provisional"
NO_EFFECT = 0.5  # points: the paper's +0.1 for the predicted source is "no difference", not "better"
EQUIVALENCE_MARGIN = 3.0  # points: "no effect" is confirmed when the whole 95% interval lies within ±3
