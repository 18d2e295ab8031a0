#!/usr/bin/env bash
# make gpu-check: every check that needs a GPU, in one go (< 8 minutes on one H100), into one report.
#   the gpu tests; the CUDA latency table at the paper's LIBERO scale; one optimizer step of df_1b and,
#   where the memory estimate fits the device, df_5b (bf16), each with measured peak memory and step time.
# Report: outputs/gpu_check/report.md (+ steps.jsonl, bench output). Exit status: the first failure.
set -uo pipefail
cd "$(dirname "$0")/.."
PY=.venv/bin/python
OUT=${GPU_CHECK_OUT:-outputs/gpu_check}
mkdir -p "$OUT"; : > "$OUT/steps.jsonl"
REPORT="$OUT/report.md"
status=0
{
  echo "# dfx GPU check, $(date -u +%Y-%m-%dT%H:%MZ), commit $(git rev-parse --short HEAD 2>/dev/null)"
  nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader 2>&1 | sed 's/^/device: /'
  echo; echo "## gpu tests"; echo '```'
  timeout 180 $PY -m pytest -m gpu -q -p no:cacheprovider 2>&1 | tail -15; s=${PIPESTATUS[0]}; [ $status = 0 ] && status=$s
  echo '```'; echo; echo "## CUDA latency (make bench-gpu)"; echo '```'
  timeout 150 $PY -m dfx.bench model=df_libero task.action_dim=7 context=random context_dim=2048 context_tokens=300 \
    device=cuda bf16=true cuda_graphs=true calls=50 warmup=10 out="$OUT/bench" 2>&1 | tail -25; s=${PIPESTATUS[0]}; [ $status = 0 ] && status=$s
  echo '```'; echo; echo "## one optimizer step (peak memory vs dfx's estimate)"; echo '```'
  timeout 120 $PY scripts/gpu_step.py model=df_1b data.batch_size=8 out="$OUT/steps.jsonl" 2>&1 | tail -3; s=${PIPESTATUS[0]}; [ $status = 0 ] && status=$s
  if $PY -m dfx.params model=df_5b trainer=gpu data.batch_size=2 format=json 2>/dev/null | grep -q '"fits": true'; then
    timeout 150 $PY scripts/gpu_step.py model=df_5b data.batch_size=2 out="$OUT/steps.jsonl" 2>&1 | tail -3
  else
    echo "df_5b: skipped, the estimate does not fit this device:"; $PY -m dfx.params model=df_5b trainer=gpu data.batch_size=2 | tail -1
  fi
  echo '```'
  echo; echo "exit status: $status"
} 2>&1 | tee "$REPORT"
exit $status
