"""``python -m dfx.structure ckpt=DF_CKPT baseline=FM_CKPT [out=DIR]``: does the first pass get the structure?

SPEC §7 / paper Fig. 5: direction similarity and normalized shape error of the translational part
of predicted chunks against demonstration chunks, for DF@1 (the discrete pass), DF@2, and the
baseline's clean-action estimate after each of the 10 passes of a 10-step run (baseline@n).
Chunks: 5 tasks × 40 chunks without padding, fixed seed; 95% percentile bootstrap (2,000).
"""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
import torch

from dfx.cli.compose import compose_cli
from dfx.errors import CheckpointError, report_errors
from dfx.eval.stats import bootstrap_ci
from dfx.eval.structure_metrics import direction_similarity, normalized_path, shape_error
from dfx.methods import baseline, proposed
from dfx.report.render import markdown_table
from dfx.rundir import RunDir


def sample_chunks(cfg, tasks: int = 5, per_task: int = 40, seed: int = 0):
    """(states, actions, instructions) of ``tasks × per_task`` demonstration chunks without padding."""
    from dfx.data.chunks import materialize
    from dfx.data.datasets import open_dataset
    from dfx.data.root import dataset_root

    root = dataset_root(cfg)
    meta = open_dataset(root).meta
    chunks = materialize(open_dataset(root, {"action": [i / meta.fps for i in range(cfg.data.horizon)]}))
    rng = np.random.default_rng(seed)
    full = ~chunks.action_is_pad.any(1)
    rows = []
    for t in range(min(tasks, len(chunks.tasks))):
        candidates = torch.nonzero(full & (chunks.task_index == t)).flatten().numpy()
        rows += rng.choice(candidates, size=min(per_task, len(candidates)), replace=False).tolist()
    rows = torch.tensor(rows)
    return chunks.state[rows], chunks.action[rows], [chunks.tasks[i] for i in chunks.task_index[rows].tolist()]


def predictions(df, fm, state, tasks, steps: int = 10, seed: int = 0) -> dict[str, np.ndarray]:
    """Raw-unit chunks: DF@1, DF@2 and baseline@1..steps (clean estimates of one ``steps``-step run)."""
    with torch.inference_mode():
        g = torch.Generator().manual_seed(seed)
        out = df.sample(df.encode(state, tasks), generator=g)
        g = torch.Generator().manual_seed(seed)
        base = fm.sample(fm.encode(state, tasks), nfe=steps, generator=g)
    raw = lambda p, a: p.action_normalizer.unnormalize(a.clamp(-1, 1)).numpy()  # noqa: E731
    preds = {"DF@1": raw(df, out["coarse"]), "DF@2": raw(df, out["actions"])}
    for n, est in enumerate(base["estimates"], start=1):
        preds[f"baseline@{n}"] = raw(fm, est)
    return preds


def metric_table(gt: np.ndarray, preds: dict[str, np.ndarray]) -> list[dict]:
    rows = []
    for name, pred in preds.items():
        s = direction_similarity(pred[..., :3], gt[..., :3])
        e = shape_error(pred[..., :3], gt[..., :3])
        (s_lo, s_hi), (e_lo, e_hi) = bootstrap_ci(s), bootstrap_ci(e)
        nfe = int(name.split("@")[1])
        rows.append(
            {
                "name": name,
                "nfe": nfe,
                "dir_sim": float(s.mean()),
                "dir_sim_lo": s_lo,
                "dir_sim_hi": s_hi,
                "shape_err": float(e.mean()),
                "shape_err_lo": e_lo,
                "shape_err_hi": e_hi,
                "chunks": len(s),
            }
        )
    return rows


def curves_figure(rows: list[dict]):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(9, 3.4))
    for ax, key, label in ((axes[0], "dir_sim", "direction similarity ↑"), (axes[1], "shape_err", "shape error ↓")):
        base = [r for r in rows if r["name"].startswith("baseline")]
        x = [r["nfe"] for r in base]
        ax.plot(x, [r[key] for r in base], "-o", color="tab:blue", ms=4, label="baseline@n")
        ax.fill_between(x, [r[key + "_lo"] for r in base], [r[key + "_hi"] for r in base], color="tab:blue", alpha=0.2)
        for r, marker in zip([r for r in rows if r["name"].startswith("DF")], ("s", "D")):
            ax.errorbar(
                r["nfe"],
                r[key],
                yerr=[[r[key] - r[key + "_lo"]], [r[key + "_hi"] - r[key]]],
                fmt=marker,
                color="tab:red",
                ms=7,
                capsize=3,
                label=r["name"],
            )
        ax.set_xlabel("NFE")
        ax.set_title(label, fontsize=10)
        ax.set_xticks(range(1, 11))
        ax.legend(fontsize=7)
    fig.tight_layout()
    return fig


def trajectories_figure(gt: np.ndarray, preds: dict[str, np.ndarray], n: int = 4):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    show = ["DF@1", "DF@2", "baseline@1", "baseline@10"]
    fig, axes = plt.subplots(1, n, figsize=(3.2 * n, 3.2))
    for k, ax in enumerate(np.atleast_1d(axes)):
        idx = k * (len(gt) // n)
        p = normalized_path(gt[idx : idx + 1, :, :3])[0]
        ax.plot(p[:, 0], p[:, 1], "k-o", lw=2, ms=3, label="ground truth")
        for name in show:
            q = normalized_path(preds[name][idx : idx + 1, :, :3])[0]
            ax.plot(q[:, 0], q[:, 1], "-o", lw=1.2, ms=2, label=name)
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_title(f"chunk {idx}", fontsize=8)
    np.atleast_1d(axes)[0].legend(fontsize=6)
    fig.suptitle("normalized trajectories p̄_h (x-y)", fontsize=9)
    fig.tight_layout()
    return fig


def markdown(rows: list[dict]) -> str:
    cells = [
        [r["name"], str(r["nfe"]), f"{r['dir_sim']:.3f} [{r['dir_sim_lo']:.3f}, {r['dir_sim_hi']:.3f}]",
         f"{r['shape_err']:.4f} [{r['shape_err_lo']:.4f}, {r['shape_err_hi']:.4f}]"]
        for r in rows
    ]
    return markdown_table(["output", "NFE", "direction similarity ↑ [95% CI]", "shape error ↓ [95% CI]"], cells)


@report_errors
def main(argv: list[str] | None = None) -> None:
    from torch.utils.tensorboard import SummaryWriter

    from dfx.policies.checkpoint import load_policy

    args = compose_cli("structure", argv)
    df, cfg = load_policy(args.ckpt)
    fm, fm_cfg = load_policy(args.baseline)

    if df.method != proposed().name or fm.method != baseline().name:
        raise CheckpointError(
            f"ckpt= must be a DF checkpoint and baseline= a baseline one (got {df.method}, {fm.method})"
        )
    if (cfg.task.state_dim, cfg.task.action_dim) != (fm_cfg.task.state_dim, fm_cfg.task.action_dim):
        raise CheckpointError("the two checkpoints were trained on tasks with different shapes")
    state, actions, tasks = sample_chunks(cfg, args.tasks, args.chunks_per_task, args.seed)
    preds = predictions(df, fm, state, tasks, seed=args.seed)
    gt = actions.numpy()
    rows = metric_table(gt, preds)
    run = RunDir.of_checkpoint(args.ckpt)
    out = Path(args.out) if args.out else run.path / "structure"
    out.mkdir(parents=True, exist_ok=True)
    with open(out / "structure.csv", "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    text = (
        f"### Structure of generated chunks ({len(gt)} demonstration chunks of {cfg.task.name}, "
        f"{len(set(tasks))} tasks; DF={cfg.model.name}, baseline={fm_cfg.model.name})\n\n{markdown(rows)}\n"
    )
    (out / "structure.md").write_text(text)
    curves, trajectories = curves_figure(rows), trajectories_figure(gt, preds)
    curves.savefig(out / "structure_metrics.png", dpi=150)
    trajectories.savefig(out / "structure_trajectories.png", dpi=150)
    writer = SummaryWriter(log_dir=str(run.path / "tensorboard"))
    writer.add_figure("structure/metrics_vs_nfe", curves)
    writer.add_figure("structure/trajectories", trajectories)
    writer.close()
    print(text)
    print(f"wrote {out}/structure.{{md,csv}}, structure_metrics.png, structure_trajectories.png")

