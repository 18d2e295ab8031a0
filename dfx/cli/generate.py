"""``python -m dfx.generate task=<suite> [episodes_per_task=N] [expert=...] [root=DIR]``.

Runs the task's scripted experts and writes a LeRobotDataset v3 (reused when it already exists
with the same settings; a dataset left half-written by a killed run is rebuilt).
"""

from __future__ import annotations

from dfx.cli.compose import compose_cli
from dfx.data.demos import ensure_demos
from dfx.data.writer import read_manifest
from dfx.errors import report_errors


@report_errors
def main(argv: list[str] | None = None) -> None:
    import logging

    logging.basicConfig(level=logging.INFO, format="[%(name)s] %(message)s")
    cfg = compose_cli("generate", argv)
    root = ensure_demos(cfg.task, cfg.paths.data_dir, cfg.root, cfg.episodes_per_task, cfg.expert)
    manifest = read_manifest(root)
    print(f"dataset {root}: {manifest['episodes']} episodes, {manifest['frames']} frames")
    for task, s in (manifest.get("summary") or {}).get("expert_success", {}).items():
        print(f"  {task:<28} expert success {s['success']:.2f} ({s['kept']}/{s['attempts']} kept)")

