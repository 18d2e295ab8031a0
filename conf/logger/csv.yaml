# Plain CSV metrics in <run dir>/csv.
_target_: lightning.pytorch.loggers.CSVLogger
save_dir: null              # the run directory (dfx.training.run passes it)
name: csv
version: ""
