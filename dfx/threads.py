"""CPU threads for a process, from the cores other processes leave free.

torch uses every core by default; beside another busy process that oversubscribes the machine and
a benchmark or a training run can slow down many times (seen here: a bench that takes 31 s with
one thread did not finish in 7 minutes with two threads beside another single-thread run).
"""

from __future__ import annotations

import os


def cores() -> int:
    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count() or 1


def busy_cores() -> int:
    """Cores other processes keep busy: the 1-minute load average, rounded (0 where it is unknown)."""
    try:
        return round(os.getloadavg()[0])
    except OSError:
        return 0


def free_cores() -> int:
    return max(1, cores() - busy_cores())


def describe(chosen: int) -> str:
    return f"{chosen} threads ({cores()} cores, load average {os.getloadavg()[0]:.1f})"


def choose_threads(apply: bool) -> tuple[int, str]:
    """``(threads, message)``. ``OMP_NUM_THREADS`` wins when set; else, with ``apply``, torch gets the free
    cores; without it, the thread count is left alone and the message warns when the machine is loaded."""
    import torch

    if os.environ.get("OMP_NUM_THREADS"):
        return torch.get_num_threads(), f"{torch.get_num_threads()} threads (OMP_NUM_THREADS)"
    free = free_cores()
    if apply:
        torch.set_num_threads(free)
        note = "" if free == cores() else "; the machine is busy, set OMP_NUM_THREADS to choose"
        return free, f"{describe(free)}{note}"
    n = torch.get_num_threads()
    if n > free:
        return n, (
            f"{describe(n)}: other processes keep ~{busy_cores()} cores busy, so {n} threads oversubscribe the "
            f"machine and may run many times slower; set OMP_NUM_THREADS={free} (two runs side by side: 1 each)"
        )
    return n, describe(n)
