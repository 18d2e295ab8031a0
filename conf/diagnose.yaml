# `python -m dfx.diagnose run=RUN_DIR [nfe=...] [rollouts=true] [chunks=true] [root=DATASET_COPY]`
run: null                 # a run directory of dfx.train (its checkpoints/last.ckpt and results.json are read); or
sweep: null               # every finished run of a sweep folder (outputs/sweeps/<name>) not diagnosed yet
suites: null              # with sweep=: only runs on these suites, e.g. [twin]
nfe: null                 # null = the NFE settings of the run's record (results.json); a number; or a list [1,2,3,5]
episodes_per_task: null   # null = the record's (so its successes are reproduced episode by episode)
batch_size: null          # null = the run's eval.batch_size
rollouts: true            # the closed-loop evaluation again, watched (twin: goal choice and where failures end)
chunks: true              # offline figures on the run's validation chunks (MSE, jitter, DF's pass-1 tokens)
val_batches: 8            # validation batches the chunk figures read
root: null                # read the dataset from this copy (so that no second process opens a root a training uses)
out: null                 # null = <run>/evals/diagnose.json (dfx.record carries it into results/)
overwrite: false          # replace an existing out file
