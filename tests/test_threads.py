"""Thread choice from the free cores (issue 10, item 15)."""

import torch

from dfx import threads


def test_bench_threads_leave_the_busy_cores_alone(monkeypatch):
    monkeypatch.delenv("OMP_NUM_THREADS", raising=False)
    monkeypatch.setattr(threads, "cores", lambda: 2)
    monkeypatch.setattr(threads.os, "getloadavg", lambda: (1.1, 1.0, 1.0))
    before = torch.get_num_threads()
    try:
        n, message = threads.choose_threads(apply=True)
        assert n == 1 and torch.get_num_threads() == 1 and "busy" in message
    finally:
        torch.set_num_threads(before)


def test_training_keeps_its_threads_but_warns_when_they_oversubscribe(monkeypatch):
    monkeypatch.delenv("OMP_NUM_THREADS", raising=False)
    monkeypatch.setattr(threads, "cores", lambda: 2)
    monkeypatch.setattr(threads.os, "getloadavg", lambda: (1.0, 1.0, 1.0))
    monkeypatch.setattr(torch, "get_num_threads", lambda: 2)
    n, message = threads.choose_threads(apply=False)
    assert n == 2 and "oversubscribe" in message and "OMP_NUM_THREADS=1" in message


def test_omp_num_threads_wins(monkeypatch):
    monkeypatch.setenv("OMP_NUM_THREADS", "1")
    assert "OMP_NUM_THREADS" in threads.choose_threads(apply=True)[1]
