"""What a run trained with besides its config: Python, platform, CPU and every installed package's version
(``<run>/environment.txt``) and the dfx commit (``commit.txt``), written at a run's first start and compared
on a resume; ``python -m dfx.provenance`` (the command line) compares two runs' records.
"""

from __future__ import annotations

import importlib.metadata
import logging
import platform
from pathlib import Path

from packaging.version import InvalidVersion, Version

log = logging.getLogger("dfx.provenance")


# The test and lint tools (the `dev` extra and what it pulls in) never run in a training: a run recorded
# with pytest-xdist installed and one without it (before 2026-12-20) trained in the same environment.
TOOLING = frozenset({"pytest", "pytest-xdist", "execnet", "iniconfig", "pluggy", "ruff"})


def canonical(name: str) -> str:
    """A distribution's name as pip compares it (``Jinja2`` = ``jinja2``, ``a_b`` = ``a-b``)."""
    return name.strip().lower().replace("_", "-")


def cpu_description() -> str:
    """The CPU and the kernels PyTorch dispatches to on it (e.g. ``AMD EPYC, family 25 model 17, torch AVX512``):
    two machines with other kernels differ in the last float32 digit from the first step on."""
    import torch

    info = {}
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            key, _, value = line.partition(":")
            info.setdefault(key.strip(), value.strip())
    except OSError:
        pass
    name = info.get("model name") or platform.processor() or platform.machine()
    model = f", family {info['cpu family']} model {info['model']}" if "cpu family" in info and "model" in info else ""
    return f"{name}{model}, torch {torch.backends.cpu.get_cpu_capability()}"


def environment_lines() -> list[str]:
    """``python==X``, ``platform==X``, ``cpu==X`` and ``name==version`` of every installed distribution, sorted."""
    packages = {}
    for dist in importlib.metadata.distributions():
        name = dist.metadata["Name"] or ""
        if name.strip():  # the first on sys.path is the one imported (pkg_resources appends setuptools' vendored
            packages.setdefault(canonical(name), dist.version)  # copies, e.g. an older importlib_metadata)
    head = [f"python=={platform.python_version()}", f"platform=={platform.platform()}", f"cpu=={cpu_description()}"]
    return head + [f"{name}=={version}" for name, version in sorted(packages.items())]


def git_commit(folder: str | Path) -> str | None:
    """The commit ``folder``'s checkout is at (``<sha>-dirty`` with uncommitted changes), None outside git."""
    import subprocess

    try:
        sha = subprocess.run(["git", "-C", str(folder), "rev-parse", "HEAD"], capture_output=True, text=True,
                             check=True, timeout=10).stdout.strip()
        dirty = subprocess.run(["git", "-C", str(folder), "status", "--porcelain", "--untracked-files=no"],
                               capture_output=True, text=True, check=True, timeout=10).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return None
    return f"{sha}-dirty" if dirty else sha


def record_commit(path: Path, folder: str | Path) -> None:
    """``<run>/commit.txt``: the commit the run first trained at (kept on a resume)."""
    path = Path(path)
    commit = git_commit(folder)
    if commit and not path.is_file():
        path.write_text(commit + "\n")


def parse(text: str) -> dict[str, str]:
    """``name==version`` lines (an environment.txt, a ``pip freeze``) → {canonical name: normalized version}."""
    pairs = (line.split("==", 1) for line in text.splitlines() if "==" in line and not line.startswith("#"))
    return {canonical(name): normalized(version.strip()) for name, version in pairs}


def normalized(version: str) -> str:
    """PEP 440's form of a version (pip freeze writes thop's ``0.1.1-2209072238`` as ``0.1.1.post2209072238``);
    a string that is no version (``python==``'s platform lines) as it is."""
    try:
        return str(Version(version))
    except InvalidVersion:
        return version


def differences(old: dict[str, str], new: dict[str, str]) -> list[str]:
    """``name: old -> new`` for every entry that differs (``-`` where one side lacks it)."""
    return [
        f"{k}: {old.get(k, '-')} -> {new.get(k, '-')}"
        for k in sorted(old.keys() | new.keys())
        if old.get(k) != new.get(k)
    ]


def record_environment(path: Path) -> list[str]:
    """Write this process's environment to ``path`` the first time; on a resume, keep the first record
    and return (and log) how the environment changed since, [] if it did not."""
    path = Path(path)
    now = environment_lines()
    if not path.is_file():
        path.write_text("\n".join(now) + "\n")
        return []
    changed = differences(parse(path.read_text()), parse("\n".join(now)))
    if changed:
        log.warning(
            "resumed in a different environment than %s records (a rerun may not match to the last digit): %s",
            path,
            "; ".join(changed),
        )
    return changed
