# dfx — run `make help` for the targets.
.DEFAULT_GOAL := help
PY := .venv/bin/python
ARGS ?=

LATENCY_SWEEPS := latency latency_chunk
# sweeps whose table evaluates some rows at more NFE settings after training (table.extra_eval: DF@1)
EXTRA_EVAL_SWEEPS := $(basename $(notdir $(shell grep -l '^  extra_eval:' sweeps/*.yaml)))
SWEEPS := $(filter-out $(LATENCY_SWEEPS) $(EXTRA_EVAL_SWEEPS) peer_tuning,$(basename $(notdir $(wildcard sweeps/*.yaml))))

.PHONY: help install lock train test test-fast test-gpu gpu-check record results lint clean-outputs table-peer_tuning $(addprefix table-,$(LATENCY_SWEEPS) $(EXTRA_EVAL_SWEEPS)) $(addprefix table-,$(SWEEPS))

help: ## show this help
	@awk 'BEGIN {FS = ":.*## "} /^[$$(a-zA-Z_%-][^:]*:.*## / {sub(/^\$$\(addprefix table-,\$$\(LATENCY.*/, "table-latency*", $$1); sub(/^\$$\(addprefix table-,\$$\(EXTRA_EVAL.*/, "table-field*", $$1); sub(/^\$$\(addprefix table-.*/, "table-<sweep>", $$1); \
		printf "  \033[36m%-16s\033[0m %s\n", $$1, $$2}' $(MAKEFILE_LIST)

install: ## create the Python 3.12 environment (.venv) and install dfx into it
	@scripts/install.sh

lock: install ## pin every package .venv holds into requirements.lock (install.sh installs with it)
	@scripts/lock.sh

train: install ## the main job: generate MT10 demos if missing, train DF, evaluate (ARGS="key=value ...")
	$(PY) -m dfx.train $(ARGS)

test: install ## the test suite CI runs: every CPU test, the slow (subprocess) ones included, on both cores (pytest-xdist)
	$(PY) -m pytest -n 2 --durations=15

test-fast: install ## the CPU tests without the slow ones (subprocess training: kill/resume, DDP, submitit, lerobot-train)
	$(PY) -m pytest -n 2 -m "not slow and not gpu"

test-gpu: install ## the CUDA tests (on a machine with a GPU)
	$(PY) -m pytest -m gpu

$(addprefix table-,$(SWEEPS)): table-%: install ## run a paper table's sweep, diagnose its twin runs, aggregate: table-main table-ablation table-shared_layers table-alpha table-scaling table-df_steps table-peers
	$(PY) -m dfx.train --config-dir sweeps --config-name $* $(ARGS)
	$(PY) -m dfx.diagnose sweep=outputs/sweeps/$* suites=[twin]
	$(PY) -m dfx.aggregate outputs/sweeps/$*

$(addprefix table-,$(EXTRA_EVAL_SWEEPS)): table-%: install ## tables whose sweep file has table.extra_eval (table-field, table-field_twin, table-simulators, table-pixels): train, add DF@1 to DF's evaluation, aggregate
	$(PY) -m dfx.train --config-dir sweeps --config-name $* $(ARGS)
	$(PY) -m dfx.reevaluate sweep=outputs/sweeps/$* extra_eval=true
	$(PY) -m dfx.aggregate outputs/sweeps/$*

table-field: table-field_twin  # the field table is on hard_mixed and on twin, the suite where the conditional mean fails

$(addprefix table-,$(LATENCY_SWEEPS)): table-%: install ## the latency tables (table-latency, table-latency_chunk): train on the dynamic task, re-evaluate under the paper's action and end-to-end latency in sync and async execution, aggregate each (Δ vs DF@2, and vs the same run without latency)
	$(PY) -m dfx.train --config-dir sweeps --config-name $* $(ARGS)
	for M in sync async; do for L in paper paper_e2e; do \
		T=$$L$$( [ $$M = async ] && echo -async ); \
		$(PY) -m dfx.reevaluate sweep=outputs/sweeps/$* latency=$$L latency_mode=$$M nfe=[10,4,2] && \
		$(PY) -m dfx.aggregate outputs/sweeps/$* --eval-file evals/latency_$$T.json && \
		$(PY) -m dfx.aggregate outputs/sweeps/$* --eval-file evals/latency_$$T.json \
			--vs-eval-file results.json || exit 1; \
	done; done

table-peer_tuning: install ## the LeRobot peers' lr grid on mt10, then each peer without the task signal at its chosen lr (conf/model/lerobot_*.yaml)
	$(PY) -m dfx.train --config-dir sweeps --config-name peer_tuning $(ARGS)
	$(PY) -m dfx.train --config-dir sweeps --config-name peer_tuning model=lerobot_act model.lr=1e-4 model.task_signal=none $(ARGS)
	$(PY) -m dfx.train --config-dir sweeps --config-name peer_tuning model=lerobot_diffusion model.lr=3e-4 model.task_signal=none $(ARGS)
	$(PY) -m dfx.aggregate outputs/sweeps/peer_tuning

record: install ## copy a finished sweep's compact records into results/ to commit (make record SWEEP=main)
	@test -n "$(SWEEP)" || { echo "usage: make record SWEEP=<sweep name under outputs/sweeps>"; exit 1; }
	$(PY) -m dfx.record outputs/sweeps/$(SWEEP)

results: install ## write RESULTS.md from the records in results/ (a test fails if the page differs)
	$(PY) -m dfx.results

bench: install ## CPU latency table: DF@2 vs baseline@10/4/2 at the CPU preset (outputs/bench/df_small)
	$(PY) -m dfx.bench model=df_small $(ARGS)

bench-gpu: install ## CUDA latency table at the paper's LIBERO scale (L=24, d=1024, H=8, D=7), bf16 ± CUDA graphs
	timeout 300 $(PY) -m dfx.bench model=df_libero task.action_dim=7 context=random context_dim=2048 \
		context_tokens=300 device=cuda bf16=true cuda_graphs=true calls=100 warmup=20 $(ARGS)

gpu-check: install ## on a GPU machine: gpu tests, CUDA latency, one df_1b (and df_5b) optimizer step with peak memory; one report (outputs/gpu_check/report.md)
	scripts/gpu_check.sh

lint: install ## ruff
	$(PY) -m ruff check dfx tests

clean-outputs: ## delete what runs wrote under outputs/ (runs, sweeps, tables, bench); data/ and outputs/README.md are kept
	find outputs -mindepth 1 -maxdepth 1 ! -name README.md -exec rm -rf {} +
