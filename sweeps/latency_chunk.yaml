# Chunk length against delay (issue 31): DF@2 and the baseline at NFE 10/4/2 on `moving` with H = 16 next to
# the latency sweep's H = 8 (not retrained), charged the paper's latencies in both execution modes, so a reader
# sees when a slow method starves (its delay against its chunk's duration: FM@10's 12 steps against 8 or 16)
# and whether asynchronous execution rescues it. H = 32 is left out: on five mixed-operator tasks fm_small
# lost 15-30 points at H = 32 already without latency (issue 33), so its row would measure the chunk, not the delay.
#   python -m dfx.train --config-dir sweeps --config-name latency_chunk
#   for L in paper paper_e2e, M in sync async:
#     python -m dfx.reevaluate sweep=outputs/sweeps/latency_chunk latency=$L latency_mode=$M nfe=[10,4,2]
#   make table-latency_chunk
defaults:
  - train
  - override task: moving
  - _self_
table:
  include: [latency]
  include_rows:
    model=df_small: data.horizon=8,model=df_small
    model=fm_small: data.horizon=8,model=fm_small
  delta_vs: data.horizon=8,model=df_small@2
  title: "Chunk length against delay on moving (success rate, mean over seeds, 95% CI; Δ vs DF@2 at H = 8)"
  evaluations:
    "Paper's action latency, synchronous": evals/latency_paper.json
    "Paper's action latency, asynchronous": evals/latency_paper-async.json
    "Paper's end-to-end latency, synchronous": evals/latency_paper_e2e.json
    "Paper's end-to-end latency, asynchronous": evals/latency_paper_e2e-async.json
hydra:
  mode: MULTIRUN
  sweeper:
    params:
      seed: 0,1,2
      data.horizon: 16
      model: df_small,fm_small
