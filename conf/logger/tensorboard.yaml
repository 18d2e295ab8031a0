# TensorBoard event files in <run dir>/tensorboard (`tensorboard --logdir outputs`).
_target_: lightning.pytorch.loggers.TensorBoardLogger
save_dir: null              # the run directory (dfx.training.run passes it)
name: tensorboard
version: ""
default_hp_metric: false
