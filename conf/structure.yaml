# `python -m dfx.structure ckpt=DF_CKPT baseline=FM_CKPT [out=DIR]`
ckpt: ???             # a Discrete Forcing checkpoint
baseline: ???         # a flow-matching baseline checkpoint (trained on the same data)
tasks: 5              # tasks of the DF checkpoint's dataset (the first ones)
chunks_per_task: 40
seed: 0
out: null             # null = <DF run dir>/structure
