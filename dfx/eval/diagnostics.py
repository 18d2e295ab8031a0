"""How a run fails, not only how often (``python -m dfx.diagnose``).

Two kinds of figure, per NFE setting of a checkpoint:

- ``rollouts``: the run's own closed-loop evaluation again (its suite, episodes, batch size and noise:
  :func:`dfx.eval.rollout.rollout_batch` with the evaluator's per-episode generators), each step's
  observation watched. On the same machine and packages it reproduces the record's successes episode by
  episode; ``differs_from_record`` counts the episodes that ended otherwise. On ``twin`` it also says how
  soon the hand picks a goal (the first step with |f| > 0.5, f of :func:`dfx.envs.twin_goal.position_between`)
  and where failures end (|f| < 0.5: between the goals, where the demonstrations' mean heads). On a
  simulator whose reward counts stages (``reward_stages``: ALOHA's 4, cube transfer: the right gripper
  touches the cube, lifts it, the left touches it, holds it off the table) it counts the episodes that reach
  each stage, and the physics faults. On a moving goal (``reach-moving-v3``) it follows the hand-goal
  distance (the hand's state[:3] to the goal's state[-3:]): how close each episode gets and when, and how far
  off failures end (success is reach-v3's gripper centre within 5 cm, so the two differ by its offset).
- ``chunks``: offline, on the run's validation chunks (the episodes its training held out), against the
  demonstrated chunk in normalized units: the MSE, and the within-chunk jitter (mean squared second
  difference of consecutive actions) as a multiple of the demonstrations'. For DF (d2c) also pass 1's token
  accuracy (exact bin, within ±4 of 255) and the MSE of DF@2's continuous step from the demonstration's own
  tokens (oracle tokens: what the step makes of a perfect discrete pass).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch

from dfx.data.root import dataset_root
from dfx.envs.adapter import adapter
from dfx.envs.moving_goal import MOVING_TASKS
from dfx.envs.twin_goal import TWIN_TASKS, position_between
from dfx.eval.rollout import RolloutSpec, rollout_batch
from dfx.eval.spec import camera_of
from dfx.methods import method as entry
from dfx.policies.discrete_forcing import DiscreteForcingPolicy

PICKED = 0.5  # |f| beyond which the hand has committed to one goal


class WatchedEnv:
    """An env whose steps are seen: the first step with |f| > PICKED and f after the last step (twin); the
    hand-goal distance, its minimum and when (a moving goal)."""

    def __init__(self, env, twin: bool, moving: bool = False):
        self.env, self.twin, self.moving = env, twin, moving
        self.steps, self.picked, self.end, self.stage = 0, None, None, 0
        self.distance, self.closest, self.closest_step = None, None, None

    def __getattr__(self, name):  # seed, reset, close, _did_see_sim_exception, ... are the env's
        return getattr(self.env, name)

    def step(self, action):
        out = self.env.step(action)
        self.steps += 1
        self.stage = max(self.stage, int(out[1]))  # a staged reward's highest stage (reward_stages)
        if self.twin:
            self.end = position_between(out[0])
            if self.picked is None and abs(self.end) > PICKED:
                self.picked = self.steps
        if self.moving:
            self.distance = float(np.linalg.norm(out[0][:3] - out[0][-3:]))
            if self.closest is None or self.distance < self.closest:
                self.closest, self.closest_step = self.distance, self.steps
        return out


def rollouts(policy, cfg, nfe: int, episodes_per_task: int, batch_size: int, record: dict | None) -> dict:
    """The run's evaluation at ``nfe`` again, watched (module docstring); ``record``: the results file's
    ``by_nfe[nfe]`` to compare successes with, or None."""
    image = camera_of(cfg.task) if policy.image_keys else None  # a pixel policy sees the frames it was evaluated on
    sim, options = adapter(cfg.task.env), cfg.task.get("env_options")
    options = dict(options) if options else None
    successes, differs, picks, ends, total, stages, faults = 0, 0, [], [], 0, [], 0
    closest, closest_steps, missed_by = [], [], []
    policy.eval()
    for task in sim.check_tasks(list(cfg.task.tasks)):
        twin, moving = task in TWIN_TASKS, task in MOVING_TASKS
        seeds = [sim.episode_seed(task, "eval", i) for i in range(episodes_per_task)]
        recorded = {int(e["seed"]): bool(e["success"]) for e in
                    ((record or {}).get("tasks", {}).get(task, {}).get("episodes_detail") or [])}
        for b in range(0, len(seeds), batch_size):
            batch = seeds[b: b + batch_size]
            envs = [WatchedEnv(sim.make(task, options), twin, moving) for _ in batch]
            keys = [(task, j) for j in range(b, b + len(batch))]
            how = RolloutSpec(sim.instruction(task), cfg.task.max_episode_steps, nfe, sim=sim, image=image)
            results = rollout_batch(policy, envs, batch, how, keys)
            for env, result in zip(envs, results):
                total += 1
                successes += result.success
                faults += bool(result.fault)
                stages.append(env.stage)
                if result.seed in recorded and recorded[result.seed] != result.success:
                    differs += 1
                if twin:
                    picks.append(env.picked)
                    if not result.success:
                        ends.append(env.end)
                if moving and env.closest is not None:
                    closest.append(env.closest)
                    closest_steps.append(env.closest_step)
                    if not result.success:
                        missed_by.append(env.distance)
                sim.close(env.env)
    out = {"episodes": total, "successes": successes,
           "differs_from_record": differs if record is not None else None, "faults": faults}
    if sim.reward_stages:
        out["reached_stage"] = {str(s): sum(best >= s for best in stages) for s in range(1, sim.reward_stages + 1)}
    if picks:
        picked = [p for p in picks if p is not None]
        out |= {"picks_a_goal": len(picked), "median_pick_step": float(np.median(picked)) if picked else None,
                "failures": len(ends), "failures_between_goals": sum(abs(f) < PICKED for f in ends),
                "failure_ends": sorted(round(f, 3) for f in ends)}
    if closest:
        out |= {"median_closest_cm": 100 * float(np.median(closest)),
                "median_closest_step": float(np.median(closest_steps)), "failures": len(missed_by),
                "failure_end_cm": sorted(round(100 * d, 1) for d in missed_by)}
    return out


def jitter(chunk: torch.Tensor, valid: torch.Tensor) -> float:
    """Squared second difference of consecutive actions (mean over dims), summed over valid centres."""
    bend = (chunk[:, 2:] - 2 * chunk[:, 1:-1] + chunk[:, :-2]) ** 2 * valid[:, 2:]
    return float(bend.mean(-1).sum())


class ChunkErrors:
    """Running squared error and jitter of named outputs against the demonstrated chunks."""

    def __init__(self):
        self.sq, self.rough, self.count, self.demo_rough = {}, {}, 0.0, 0.0

    def batch(self, target: torch.Tensor, valid: torch.Tensor) -> None:
        self.count += float(valid.sum()) * target.shape[-1]
        self.demo_rough += jitter(target, valid)

    def add(self, name: str, pred: torch.Tensor, target: torch.Tensor, valid: torch.Tensor) -> None:
        self.sq[name] = self.sq.get(name, 0.0) + float((((pred - target) ** 2) * valid).sum())
        self.rough[name] = self.rough.get(name, 0.0) + jitter(pred, valid)

    def figures(self, name: str) -> dict:
        return {"mse": self.sq[name] / self.count,
                "jitter_vs_demos": self.rough[name] / self.demo_rough if self.demo_rough else None}


def normalized(policy, batch) -> tuple:
    """(context, demonstrated chunk in [-1, 1], valid steps (B, H, 1))."""
    images = {k: batch[k] for k in policy.image_keys if k in batch}
    context = policy.encode(batch["observation.state"], batch["task"], images)
    target = policy.action_normalizer(batch["action"].float()).clamp(-1.0, 1.0)
    return context, target, (~batch["action_is_pad"])[..., None].float()


@torch.inference_mode()
def chunk_figures(policy, batches: list[dict], nfes: list[int]) -> dict[int, dict]:
    """Per NFE: ``chunks`` figures of the module docstring, on ``batches`` (noise fixed per batch)."""
    errors, tokens = ChunkErrors(), {}

    d2c = isinstance(policy, DiscreteForcingPolicy) and policy.config.order == "d2c"
    for i, batch in enumerate(batches):
        context, target, valid = normalized(policy, batch)
        errors.batch(target, valid)
        for nfe in nfes:
            out = policy.sample(context, nfe=nfe, generator=torch.Generator().manual_seed(i))
            errors.add(str(nfe), out["actions"].clamp(-1, 1), target, valid)
        if d2c:
            coarse = policy.sample(context, nfe=1, generator=torch.Generator().manual_seed(i))["coarse"]
            predicted, truth = policy.tokens(coarse), policy.tokens(target)  # bin centres encode to their bin
            on = valid.expand_as(target).flatten(1)
            tokens["exact"] = tokens.get("exact", 0.0) + float(((predicted == truth).float() * on).sum())
            tokens["near"] = tokens.get("near", 0.0) + float((((predicted - truth).abs() <= 4).float() * on).sum())
            tokens["all"] = tokens.get("all", 0.0) + float(on.sum())
            eps = policy.noise(len(target), target.device, torch.Generator().manual_seed(i))
            src = (1 - policy.config.alpha) * eps + policy.config.alpha * policy._decode(truth)
            oracle = policy._continuous_step(context, src, truth).clamp(-1, 1)
            errors.add("oracle", oracle, target, valid)
    figures = {nfe: errors.figures(str(nfe)) for nfe in nfes}
    if d2c:
        extra = {"token_exact": tokens["exact"] / tokens["all"], "token_within_4": tokens["near"] / tokens["all"],
                 "oracle_tokens_mse": errors.figures("oracle")["mse"]}
        figures = {nfe: f | extra for nfe, f in figures.items()}
    return figures


def validation_batches(cfg, root: Path | None, limit: int) -> list[dict]:
    """The first ``limit`` validation batches of the run's data split (``root``: a copy of its dataset)."""
    from dfx.data.datamodule import make_datamodule

    if root is not None:
        cfg.data.root = str(root)
    data = make_datamodule(cfg, dataset_root(cfg))
    return [batch for _, batch in zip(range(limit), data.val_dataloader())]


def describe(nfe: int, method: str, figures: dict) -> str:
    """One paragraph of a run's figures at one NFE, as ``dfx.diagnose`` prints them."""
    r, c = figures.get("rollouts"), figures.get("chunks")
    label = f"{entry(method).short or method}@{nfe}"
    lines = []
    if r:
        text = f"{label}: {r['successes']}/{r['episodes']} succeed"
        if r.get("differs_from_record") is not None:
            text += f" ({r['differs_from_record']} episodes end otherwise than the record)"
        if "picks_a_goal" in r:
            median = "-" if r["median_pick_step"] is None else f"{r['median_pick_step']:.0f}"
            text += (f"; picks a goal in {r['picks_a_goal']}/{r['episodes']} (median step {median}); of "
                     f"{r['failures']} failures {r['failures_between_goals']} end between the goals (|f| < 0.5)")
        if "reached_stage" in r:
            reached = " ".join(f"≥{s}: {n}" for s, n in r["reached_stage"].items())
            text += f"; highest reward stage reached {reached}; physics faults {r.get('faults', 0)}"
        if "median_closest_cm" in r:
            ends = ", ".join(f"{d:.1f}" for d in r["failure_end_cm"]) or "-"
            text += (f"; the hand comes within {r['median_closest_cm']:.1f} cm of the moving goal (median, at step "
                     f"{r['median_closest_step']:.0f}); its {r['failures']} failures end {ends} cm from it")
        lines.append(text)
    if c:
        text = (f"{label} on validation chunks: MSE {c['mse']:.5f}, "
                f"jitter {c['jitter_vs_demos']:.2f}× the demonstrations'")
        if "token_exact" in c:
            text += (f"; pass-1 tokens {c['token_exact']:.3f} exact, {c['token_within_4']:.3f} within ±4 bins; "
                     f"DF@2 from oracle tokens MSE {c['oracle_tokens_mse']:.5f}")
        lines.append(text)
    return "\n".join(lines)
