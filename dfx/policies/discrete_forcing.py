"""Discrete Forcing: discrete tokens first, then one continuous refinement (SPEC §4-6)."""

from __future__ import annotations

import torch
import torch.nn.functional as F

from dfx.methods import Method, register
from dfx.models.context import LayerwiseContext
from dfx.models.dit import DualBranchDiT
from dfx.models.quantizer import Quantizer
from dfx.policies.base import ActionPolicy, masked_mean
from dfx.policies.configuration import DiscreteForcingConfig
from dfx.policies.factory import expert_parts
from dfx.policies.schedules import sample_flow_time, sample_mask


class DiscreteForcingPolicy(ActionPolicy):
    """Trains both branches of a :class:`DualBranchDiT` and samples with 2 function evaluations.

    Every setting (source mix α, order, source, train_source, R, loss weights, ...) is a field of
    :class:`DiscreteForcingConfig`, with its default and its check.
    """

    method = "df"
    default_nfe = 2

    def __init__(
        self,
        encoder,
        model: DualBranchDiT,
        *,
        state_dim: int,
        action_dim: int,
        horizon: int,
        config: DiscreteForcingConfig,
    ):
        super().__init__(encoder, state_dim=state_dim, action_dim=action_dim, horizon=horizon)
        if model.branch_comm != config.branch_comm:
            raise ValueError(f"the network has branch_comm={model.branch_comm}, the config {config.branch_comm}")
        self.config = config
        self.model = model
        self.quantizer = Quantizer(config.num_bins)
        self.num_tokens = horizon * action_dim

    # ---------------------------------------------------------------- training (SPEC §4)
    def phase_copies(self) -> tuple[int, int]:
        """(discrete, continuous) copies per sample: d2c splits R, d2d and c2c train one branch."""
        r = self.config.repeats
        return {"d2c": (r // 2, r // 2), "d2d": (r, 0), "c2c": (0, r)}[self.config.order]

    def compute_loss(self, context: LayerwiseContext, actions: torch.Tensor, valid: torch.Tensor):
        n_disc, n_cont = self.phase_copies()
        rows = torch.arange(actions.shape[0], device=actions.device)
        loss = actions.new_zeros(())
        logs: dict[str, torch.Tensor] = {}
        if n_disc:
            idx = rows.repeat_interleave(n_disc)
            l_disc, d_logs = self.discrete_loss(context.index_select(idx), actions[idx], valid[idx])
            loss = loss + self.config.lambda_disc * l_disc
            logs |= d_logs
        if n_cont:
            idx = rows.repeat_interleave(n_cont)
            l_cont, c_logs = self.continuous_loss(context.index_select(idx), actions[idx], valid[idx])
            loss = loss + l_cont
            logs |= c_logs
        logs["loss"] = loss.detach()
        return loss, logs

    def tokens(self, actions: torch.Tensor) -> torch.Tensor:
        """``(B, H, D)`` normalized actions → ``(B, H·D)`` bin ids, step-major."""
        return self.quantizer.encode(actions).flatten(1)

    def discrete_loss(self, context: LayerwiseContext, actions: torch.Tensor, valid: torch.Tensor):
        """SPEC §4.2: CE on masked tokens (+ ``w_vis`` · CE on visible ones), one mean per sample."""
        b = actions.shape[0]
        z = self.tokens(actions)
        masked = sample_mask(b, self.num_tokens, actions.device)
        rho = masked.float().mean(1)
        z_in = torch.where(masked, torch.full_like(z, self.quantizer.mask_id), z)
        companion = self._noise_companion(b, actions.device) if self.model.branch_comm else {}
        logits, _ = self.model(context, z=z_in, rho=rho, **companion)
        ce = F.cross_entropy(logits.transpose(1, 2), z, reduction="none")  # (B, H·D)
        tok_valid = valid.repeat_interleave(self.action_dim, dim=1)
        ce_masked = self._per_sample_mean(ce, masked & tok_valid)
        ce_visible = self._per_sample_mean(ce, ~masked & tok_valid)
        loss = ce_masked + self.config.w_vis * ce_visible
        hit = (logits.argmax(-1) == z).float()
        return loss, {
            "loss_disc": loss.detach(),
            "ce_masked": ce_masked.detach(),
            "acc_masked": masked_mean(hit, masked & tok_valid).detach(),
        }

    @staticmethod
    def _per_sample_mean(values: torch.Tensor, weights: torch.Tensor) -> torch.Tensor:
        w = weights.float()
        count = w.sum(1)
        per_sample = (values * w).sum(1) / count.clamp_min(1.0)
        return masked_mean(per_sample, count > 0)

    def build_source(self, actions: torch.Tensor, eps: torch.Tensor, context: LayerwiseContext) -> torch.Tensor:
        """Training source S of the continuous branch (SPEC §4.3, §6)."""
        if self.config.order == "c2c":
            # Half pure noise (its pass 1), half guided by the ground-truth chunk itself (its pass 2).
            guided = (1 - self.config.alpha) * eps + self.config.alpha * actions
            half = torch.arange(actions.shape[0], device=actions.device) % 2 == 1
            return torch.where(half[:, None, None], guided, eps)
        if self.config.source == "gaussian":
            return eps
        alpha = self.config.alpha
        return (1 - alpha) * eps + alpha * self._training_coarse(actions, eps, context)

    def _training_coarse(self, actions: torch.Tensor, eps: torch.Tensor, context: LayerwiseContext) -> torch.Tensor:
        """Q⁻¹(Z) of S: the ground truth's tokens (gt), or pass 1's argmax (predicted, one extra forward)."""
        if self.config.train_source == "predicted":
            with torch.no_grad():
                return self.quantizer.decode(self._predict_tokens(context, eps), check=False).view_as(actions)
        return self.quantizer.decode(self.quantizer.encode(actions), check=False)

    def continuous_loss(self, context: LayerwiseContext, actions: torch.Tensor, valid: torch.Tensor):
        """SPEC §4.3-4.4: L_FM on ``A^γ`` plus λ_1step · L_1step, in one forward.

        L_1step is L_FM at γ = 1 (then ``A^γ = S``), so the one-step rows are appended to the batch.
        """
        b = actions.shape[0]
        eps = torch.randn_like(actions)
        src = self.build_source(actions, eps, context)
        gamma = sample_flow_time(b, self.config.time_s, actions.device)
        x = gamma[:, None, None] * src + (1 - gamma[:, None, None]) * actions
        n_one = round(self.config.p_1step * b) if self.config.lambda_1step > 0 else 0
        one = torch.randperm(b, device=actions.device)[:n_one]
        rows = torch.cat([torch.arange(b, device=actions.device), one])
        x_in = torch.cat([x, src[one]])
        g_in = torch.cat([gamma, torch.ones(n_one, device=actions.device)])
        companion = {}
        if self.model.branch_comm:  # the continuous pass sees the (teacher-forced) tokens at ρ = 0
            companion = {"z": self.tokens(actions[rows]), "rho": torch.zeros(len(rows), device=actions.device)}
        _, velocity = self.model(context.index_select(rows), x=x_in, gamma=g_in, **companion)
        err = (velocity - (src - actions)[rows]) ** 2
        w = valid[rows][..., None]
        l_fm = masked_mean(err[:b], w[:b])
        l_one = masked_mean(err[b:], w[b:]) if n_one else torch.zeros((), device=actions.device)
        loss = l_fm + self.config.lambda_1step * l_one
        return loss, {"loss_cont": loss.detach(), "loss_fm": l_fm.detach(), "loss_1step": l_one.detach()}

    def _noise_companion(self, b: int, device) -> dict:
        """With branch_comm, a discrete pass sees continuous tokens built from pure noise at γ = 1."""
        return {
            "x": torch.randn(b, self.horizon, self.action_dim, device=device),
            "gamma": torch.ones(b, device=device),
        }

    # ---------------------------------------------------------------- inference (SPEC §5-6)
    def _predict_tokens(self, context, eps, kv_cache=None, return_logits: bool = False):
        """Pass 1 from all-[MASK] (corruption level 1): argmax per token."""
        b = eps.shape[0]
        z = torch.full((b, self.num_tokens), self.quantizer.mask_id, dtype=torch.long, device=eps.device)
        companion = {"x": eps, "gamma": torch.ones(b, device=eps.device)} if self.model.branch_comm else {}
        logits, _ = self.model(context, z=z, rho=torch.ones(b, device=eps.device), kv_cache=kv_cache, **companion)
        return (logits.argmax(-1), logits) if return_logits else logits.argmax(-1)

    def _continuous_step(self, context, src, tokens, kv_cache=None) -> torch.Tensor:
        """One continuous pass at γ = 1 from the source ``S``: ``Â = S − f_c(S, 1)``."""
        b = src.shape[0]
        companion = {"z": tokens, "rho": torch.zeros(b, device=src.device)} if self.model.branch_comm else {}
        _, v = self.model(context, x=src, gamma=torch.ones(b, device=src.device), kv_cache=kv_cache, **companion)
        return src - v

    def _decode(self, tokens: torch.Tensor) -> torch.Tensor:
        """``(B, H·D)`` bin ids → ``(B, H, D)`` normalized actions ``Q⁻¹(Z)``."""
        return self.quantizer.decode(tokens, check=False).view(tokens.shape[0], self.horizon, self.action_dim)

    def sample(self, context: LayerwiseContext, nfe: int | None = None, generator=None, use_cache: bool = True):
        """2 function evaluations in the configured ``order``; ``nfe=1`` stops after the first pass, and
        d2c's ``nfe=k > 2`` (DF@k [dfx]) integrates the continuous branch from S in k − 1 Euler steps.

        Returns ``actions`` (executed), ``coarse`` (pass-1 output: ``Q⁻¹(Ẑ)`` for d2c = DF@1) and ``nfe``.
        """
        nfe = self.default_nfe if nfe is None else nfe
        if isinstance(nfe, bool) or not isinstance(nfe, int) or nfe < 1 or (nfe > 2 and self.config.order != "d2c"):
            raise ValueError(f"Discrete Forcing runs 1 or 2 function evaluations (d2c: any k >= 1), got nfe={nfe} "
                             f"for order {self.config.order}")
        eps = self.noise(context.batch_size, context.layers[0].device, generator)
        # Only the paths this order runs (d2d never runs the continuous branch, c2c never the discrete).
        paths = {"discrete": self.config.order != "c2c", "continuous": self.config.order != "d2d"}
        kv = self.model.precompute_context(context, **paths) if use_cache else None
        by_order = {"d2c": self._sample_d2c, "d2d": self._sample_d2d, "c2c": self._sample_c2c}
        return by_order[self.config.order](context, eps, kv, nfe, generator)

    def _sample_d2c(self, context, eps, kv, nfe: int, generator) -> dict:
        """DF (SPEC §5): tokens Ẑ from all-[MASK], then one continuous step from S = (1 − α)·ε + α·Q⁻¹(Ẑ)."""
        tokens = self._predict_tokens(context, eps, kv)
        coarse = self._decode(tokens)
        if nfe == 1:
            return {"actions": coarse, "coarse": coarse, "nfe": 1}
        alpha = self.config.alpha
        src = eps if self.config.source == "gaussian" else (1 - alpha) * eps + alpha * coarse
        if nfe == 2:
            return {"actions": self._continuous_step(context, src, tokens, kv), "coarse": coarse, "nfe": 2}
        return {"actions": self._euler_from_source(context, src, tokens, kv, nfe - 1), "coarse": coarse, "nfe": nfe}

    def _euler_from_source(self, context, src, tokens, kv_cache, steps: int) -> torch.Tensor:
        """DF@k [dfx]: ``steps`` uniform Euler steps of the continuous branch from ``S`` along γ = 1 → 0,
        ``x ← x − Δγ · f_c(x, γ)``. L_FM trains f_c at every γ of the path from S to A, so the finer path is
        defined; one step of Δγ = 1 is DF@2's ``S − f_c(S, 1)``."""
        b = src.shape[0]
        companion = {"z": tokens, "rho": torch.zeros(b, device=src.device)} if self.model.branch_comm else {}
        x, dt = src, 1.0 / steps
        for i in range(steps):
            gamma = torch.full((b,), 1.0 - i * dt, device=src.device)
            _, v = self.model(context, x=x, gamma=gamma, kv_cache=kv_cache, **companion)
            x = x - dt * v
        return x

    def _sample_d2d(self, context, eps, kv, nfe: int, generator) -> dict:
        """Discrete → discrete (SPEC §6): pass 2 keeps pass 1's most confident half and re-predicts the rest."""
        tokens, logits = self._predict_tokens(context, eps, kv, return_logits=True)
        coarse = self._decode(tokens)
        if nfe == 1:
            return {"actions": coarse, "coarse": coarse, "nfe": 1}
        return {"actions": self._decode(self._remask_and_predict(context, tokens, logits, kv)), "coarse": coarse,
                "nfe": 2}

    def _sample_c2c(self, context, eps, kv, nfe: int, generator) -> dict:
        """Continuous → continuous (SPEC §6): a step from noise, then one from S = (1 − α)·ε' + α·(first step)."""
        first = self._continuous_step(context, eps, None, kv)
        if nfe == 1:
            return {"actions": first, "coarse": first, "nfe": 1}
        alpha = self.config.alpha
        src = (1 - alpha) * self.noise(eps.shape[0], eps.device, generator) + alpha * first
        return {"actions": self._continuous_step(context, src, None, kv), "coarse": first, "nfe": 2}

    def _remask_and_predict(self, context, tokens, logits, kv) -> torch.Tensor:
        """d2d pass 2: keep the 50% most confident tokens of pass 1, re-mask and predict the rest."""
        confidence = logits.softmax(-1).amax(-1)
        keep = confidence.argsort(1, descending=True).argsort(1) < self.num_tokens // 2
        z_in = torch.where(keep, tokens, torch.full_like(tokens, self.quantizer.mask_id))
        logits2, _ = self.model(context, z=z_in, rho=(~keep).float().mean(1), kv_cache=kv)
        return torch.where(keep, tokens, logits2.argmax(-1))


def unreachable_nfes(cfg, nfes: list[int]) -> str | None:
    """d2d and c2c run 1 or 2 passes: DF@k beyond 2 refines the continuous branch's step, which only d2c takes."""
    order = cfg.get("order", {}).get("name", "d2c") if cfg.get("order") else "d2c"
    beyond = [k for k in nfes if k > 2]
    if not beyond or order == "d2c":
        return None
    return f"{beyond}: order {order} runs 1 or 2 passes (DF@k beyond 2 is d2c's)"


def build(cfg) -> DiscreteForcingPolicy:
    config, encoder, dims, arch = expert_parts(cfg)
    model = DualBranchDiT(
        **arch, shared_layers=config.shared_layers, num_bins=config.num_bins, branch_comm=config.branch_comm
    )
    return DiscreteForcingPolicy(encoder, model, **dims, config=config)


register(Method("df", "Discrete Forcing", build,
                "integers >= 1 (DF: 2 = discrete pass + one continuous step, 1 = the discrete pass alone, "
                "k = discrete pass + k - 1 Euler steps of the continuous branch; d2d and c2c: 1 or 2)",
                own_nfes=(1, 2), nfe_rule=unreachable_nfes, df_knobs=True, paths=2, config=DiscreteForcingConfig,
                short="DF", paper_ms={"action": {2: 24.91}, "e2e": {2: 78.95}}))
