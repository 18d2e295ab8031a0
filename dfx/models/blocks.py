"""adaLN DiT block with one attention (self or cross) and a GELU feed-forward (SPEC §3)."""

from __future__ import annotations

import torch
import torch.nn.functional as F
from torch import nn

from dfx.models.context import LayerwiseContext
from dfx.models.embeddings import mlp

# Cross-attention keys/values per block, computed once per observation and reused by every pass.
KVCache = dict[nn.Module, tuple[torch.Tensor, torch.Tensor]]


class AdaLayerNorm(nn.Module):
    """``LN(x)·(1 + scale) + shift`` with scale/shift from the (per-token) time embedding.

    The modulation starts at zero, so an untrained block is a plain pre-norm block.
    """

    def __init__(self, dim: int):
        super().__init__()
        self.norm = nn.LayerNorm(dim, elementwise_affine=False)
        self.modulation = nn.Sequential(nn.SiLU(), nn.Linear(dim, 2 * dim))
        nn.init.zeros_(self.modulation[1].weight)
        nn.init.zeros_(self.modulation[1].bias)

    def forward(self, x: torch.Tensor, cond: torch.Tensor) -> torch.Tensor:
        scale, shift = self.modulation(cond).chunk(2, dim=-1)
        return self.norm(x) * (1 + scale) + shift


class Attention(nn.Module):
    """Multi-head attention whose keys/values may come from another width (the context)."""

    def __init__(self, dim: int, heads: int, kv_dim: int | None = None):
        super().__init__()
        if dim % heads:
            raise ValueError(f"hidden dim {dim} is not divisible by heads={heads}")
        self.heads = heads
        self.q = nn.Linear(dim, dim)
        self.kv = nn.Linear(kv_dim or dim, 2 * dim)
        self.out = nn.Linear(dim, dim)

    def _split(self, x: torch.Tensor) -> torch.Tensor:
        b, n, d = x.shape
        return x.view(b, n, self.heads, d // self.heads).transpose(1, 2)

    def project_q(self, x: torch.Tensor) -> torch.Tensor:
        return self._split(self.q(x))

    def project_kv(self, src: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        k, v = self.kv(src).chunk(2, dim=-1)
        return self._split(k), self._split(v)

    def attend(self, q: torch.Tensor, k: torch.Tensor, v: torch.Tensor, mask: torch.Tensor | None) -> torch.Tensor:
        attn_mask = None if mask is None else mask[:, None, None, :]
        out = F.scaled_dot_product_attention(q, k, v, attn_mask=attn_mask)
        b, h, n, dh = out.shape
        return self.out(out.transpose(1, 2).reshape(b, n, h * dh))


class DiTBlock(nn.Module):
    """Pre-norm block: adaLN → attention → residual, adaLN → FF → residual.

    ``cross=True`` attends to the block's context layer, otherwise to the path's own tokens.
    """

    def __init__(self, dim: int, heads: int, mlp_ratio: float, cross: bool, context_dim: int):
        super().__init__()
        self.cross = cross
        self.norm1 = AdaLayerNorm(dim)
        self.attn = Attention(dim, heads, kv_dim=context_dim if cross else dim)
        self.norm2 = AdaLayerNorm(dim)
        self.ff = mlp(dim, int(dim * mlp_ratio), dim)

    def feed_forward(self, x: torch.Tensor, cond: torch.Tensor) -> torch.Tensor:
        return x + self.ff(self.norm2(x, cond))

    def forward(
        self,
        x: torch.Tensor,
        cond: torch.Tensor,
        context: torch.Tensor | None = None,
        context_mask: torch.Tensor | None = None,
        kv: tuple[torch.Tensor, torch.Tensor] | None = None,
    ) -> torch.Tensor:
        h = self.norm1(x, cond)
        if self.cross:
            k, v = kv if kv is not None else self.attn.project_kv(context)
            mask = context_mask
        else:
            k, v = self.attn.project_kv(h)
            mask = None
        x = x + self.attn.attend(self.attn.project_q(h), k, v, mask)
        return self.feed_forward(x, cond)


def make_blocks(
    layer_indices: range, dim: int, heads: int, mlp_ratio: float, context_dim: int, interleave: bool
) -> nn.ModuleList:
    """Blocks for global layer indices: even = cross-attention, odd = self-attention (if interleave)."""
    return nn.ModuleList(
        DiTBlock(dim, heads, mlp_ratio, cross=(not interleave) or i % 2 == 0, context_dim=context_dim)
        for i in layer_indices
    )


def context_kv(blocks: list[DiTBlock], start: int, context: LayerwiseContext) -> KVCache:
    """Keys/values of every cross-attention block (global index ``start + j``) for ``context``."""
    return {b: b.attn.project_kv(context.layers[start + j]) for j, b in enumerate(blocks) if b.cross}


def run_path(
    blocks: list[DiTBlock],
    h: torch.Tensor,
    cond: torch.Tensor,
    context: LayerwiseContext,
    kv_cache: KVCache | None = None,
) -> torch.Tensor:
    """Run one execution path (its tokens only): block ``i`` reads context layer ``i``."""
    for i, block in enumerate(blocks):
        kv = kv_cache.get(block) if kv_cache else None
        h = block(h, cond, context.layers[i], context.mask, kv)
    return h


def run_joint_self_attention(
    blocks: list[DiTBlock], hs: list[torch.Tensor], conds: list[torch.Tensor]
) -> list[torch.Tensor]:
    """Self-attention over the union of both paths' tokens (the ``branch_comm`` ablation, SPEC §6).

    Each path projects with its own block; every query sees the keys/values of both paths.
    """
    normed = [b.norm1(h, c) for b, h, c in zip(blocks, hs, conds)]
    kvs = [b.attn.project_kv(n) for b, n in zip(blocks, normed)]
    k = torch.cat([kv[0] for kv in kvs], dim=2)
    v = torch.cat([kv[1] for kv in kvs], dim=2)
    out = []
    for b, h, n, c in zip(blocks, hs, normed, conds):
        h = h + b.attn.attend(b.attn.project_q(n), k, v, None)
        out.append(b.feed_forward(h, c))
    return out
