"""Latency measurement for ``dfx.bench``: the timing harness, twin policies and the profiler."""
