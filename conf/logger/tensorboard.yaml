# TensorBoard event files in <run dir>/tensorboard (`tensorboard --logdir outputs`).
name: tensorboard
