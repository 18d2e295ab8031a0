"""Where a Discrete Forcing policy loses accuracy: its discrete pass or its continuous step, offline on the
run's validation chunks (the episodes its training held out), with noise fixed per batch.

    PYTHONPATH=. python scripts/df_passes.py DF_RUN [--fm FM_RUN] [--root DATASET] [--batches 8]

Printed per policy, in normalized action units ([-1, 1] per dimension, SPEC §1), against the demonstrated
chunk: the MSE, and the dimension holding most of it, of DF@1 (pass 1's argmax tokens decoded), DF@2 (the
executed chunk) and DF@2 with the demonstration's own tokens in place of pass 1's (oracle tokens: what the
continuous step makes of a perfect discrete pass); pass 1's token accuracy (exact bin and within ±4 bins of
255); and, with --fm, a flow-matching run's at 10 / 4 / 2 / 1 steps on the same chunks. Jitter is the mean
squared second difference of consecutive actions within a chunk, as a multiple of the demonstrations'
(1.0: as smooth as they are). MSE against one demonstration only reads as accuracy where the demonstrations
have one mode per state (ALOHA's scripted expert, say); on `twin` the mean of two modes scores well here and
fails in closed loop.

RUN is a run directory (its checkpoints/last.ckpt is loaded). --root reads the dataset from another folder
(a copy, so that no second process opens a root a training run is using); by default the run's own.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import torch
from omegaconf import OmegaConf

from dfx.data.root import dataset_root
from dfx.policies.checkpoint import load_policy
from dfx.training.run import make_datamodule


def validation_batches(cfg, root: Path | None, limit: int) -> list[dict]:
    """The first ``limit`` validation batches of the run's data split, read once for every policy compared."""
    if root is not None:
        cfg.data.root = str(root)
    data = make_datamodule(cfg, dataset_root(cfg))
    return [batch for _, batch in zip(range(limit), data.val_dataloader())]


def normalized(policy, batch) -> tuple:
    """(context, demonstrated chunk in [-1, 1], valid steps (B, H, 1))."""
    images = {k: batch[k] for k in policy.image_keys if k in batch}
    context = policy.encode(batch["observation.state"], batch["task"], images)
    target = policy.action_normalizer(batch["action"].float()).clamp(-1.0, 1.0)
    return context, target, (~batch["action_is_pad"])[..., None].float()


class Errors:
    """Running sums of squared error per dimension (over valid steps) for each named output."""

    def __init__(self):
        self.sums: dict[str, torch.Tensor] = {}
        self.rough: dict[str, float] = {}
        self.count = 0.0

    def batch(self, target: torch.Tensor, valid: torch.Tensor) -> None:
        """Once per batch: its valid steps and the demonstrations' own jitter."""
        self.count += float(valid.sum())
        self.rough["demonstrated"] = self.rough.get("demonstrated", 0.0) + self.jitter(target, valid)

    def add(self, name: str, pred: torch.Tensor, target: torch.Tensor, valid: torch.Tensor) -> None:
        self.sums[name] = self.sums.get(name, 0) + (((pred - target) ** 2) * valid).sum((0, 1))
        self.rough[name] = self.rough.get(name, 0.0) + self.jitter(pred, valid)

    @staticmethod
    def jitter(chunk: torch.Tensor, valid: torch.Tensor) -> float:
        """Squared second difference of consecutive actions (mean over dims), summed over valid centres."""
        bend = (chunk[:, 2:] - 2 * chunk[:, 1:-1] + chunk[:, :-2]) ** 2 * valid[:, 2:]
        return float(bend.mean(-1).sum())

    def mse(self, name: str) -> float:
        return float(self.sums[name].sum() / (self.count * self.sums[name].numel()))

    def line(self, name: str) -> str:
        """``name  MSE m (dimension d: its share of the squared error)`` for the dimension with the most."""
        worst = int(self.sums[name].argmax())
        share = float(self.sums[name][worst] / self.sums[name].sum())
        rough = self.rough[name] / self.rough["demonstrated"]
        return (f"  {name:<22} MSE {self.mse(name):.5f} (dimension {worst}: {share:.0%}); "
                f"jitter {rough:.1f}× the demonstrations'")


def load_run(run: Path, method: str, what: str):
    policy, cfg = load_policy(run / "checkpoints" / "last.ckpt")
    if policy.method != method or (method == "df" and policy.config.order != "d2c"):
        raise SystemExit(f"{run}: {what} is needed, it is a {policy.method} run")
    return policy, cfg


@torch.inference_mode()
def df_passes(policy, batches: list[dict]) -> None:
    errors, exact, near, tokens = Errors(), 0.0, 0.0, 0.0
    for i, batch in enumerate(batches):
        context, target, valid = normalized(policy, batch)
        out = policy.sample(context, nfe=2, generator=torch.Generator().manual_seed(i))  # DF@2, and DF@1 (coarse)
        predicted, truth = policy.tokens(out["coarse"]), policy.tokens(target)  # bin centres encode to their bin
        step_valid = valid.expand_as(target).flatten(1)
        exact += float(((predicted == truth).float() * step_valid).sum())
        near += float((((predicted - truth).abs() <= 4).float() * step_valid).sum())
        tokens += float(step_valid.sum())
        # The same ε (same generator) and step as DF@2, from the demonstration's own tokens.
        eps = policy.noise(len(target), target.device, torch.Generator().manual_seed(i))
        src = (1 - policy.config.alpha) * eps + policy.config.alpha * policy._decode(truth)
        errors.add("DF@2", out["actions"].clamp(-1, 1), target, valid)
        errors.add("DF@2, oracle tokens", policy._continuous_step(context, src, truth).clamp(-1, 1), target, valid)
        errors.add("DF@1", out["coarse"], target, valid)
        errors.batch(target, valid)
    print(f"(step {policy.global_step}, {int(errors.count)} valid steps × {policy.action_dim} dims)")
    for name in ("DF@1", "DF@2", "DF@2, oracle tokens"):
        print(errors.line(name))
    print(f"  pass-1 tokens: {exact / tokens:.3f} exact, {near / tokens:.3f} within ±4 bins")


@torch.inference_mode()
def fm_steps(policy, batches: list[dict]) -> None:
    errors = Errors()
    for i, batch in enumerate(batches):
        context, target, valid = normalized(policy, batch)
        for nfe in (10, 4, 2, 1):
            out = policy.sample(context, nfe=nfe, generator=torch.Generator().manual_seed(i))
            errors.add(f"FM@{nfe}", out["actions"].clamp(-1, 1), target, valid)
        errors.batch(target, valid)
    print(f"(step {policy.global_step})")
    for nfe in (10, 4, 2, 1):
        print(errors.line(f"FM@{nfe}"))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("run", type=Path, help="a Discrete Forcing run directory")
    parser.add_argument("--fm", type=Path, help="a flow-matching run on the same data, for comparison")
    parser.add_argument("--root", type=Path, help="read the dataset from here instead of the run's own")
    parser.add_argument("--batches", type=int, default=8, help="validation batches to read (default 8)")
    args = parser.parse_args()
    torch.manual_seed(0)
    df, cfg = load_run(args.run, "df", "a Discrete Forcing run (order d2c)")
    fm = None
    if args.fm is not None:
        fm, fm_cfg = load_run(args.fm, "fm", "a flow-matching run for --fm")
        for key in ("task.name", "data.horizon", "data.root", "data.repo_id"):
            if OmegaConf.select(fm_cfg, key) != OmegaConf.select(cfg, key):
                raise SystemExit(f"--fm {args.fm} has {key}={OmegaConf.select(fm_cfg, key)}, {args.run} "
                                 f"{OmegaConf.select(cfg, key)}: the two must be compared on the same chunks")
    batches = validation_batches(cfg, args.root, args.batches)
    print(args.run, end=" ")
    df_passes(df, batches)
    if fm is not None:
        print(args.fm, end=" ")
        fm_steps(fm, batches)


if __name__ == "__main__":
    main()
