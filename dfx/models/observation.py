"""Observation encoder: state vector + task instruction → layer-wise context (SPEC §1).

A small stand-in for the paper's VLM. It returns a :class:`LayerwiseContext`, the only thing the
DiT sees, so a real vision-language model can replace it without touching the DiT.
"""

from __future__ import annotations

import re
import zlib

import torch
from torch import nn

from dfx.models.context import LayerwiseContext


class HashWordTokenizer:
    """Lower-cased words hashed (CRC32, stable across processes) into ``vocab_size − 1`` ids.

    Needs no vocabulary file; id 0 is padding. Collisions are possible but rare for the few
    hundred words of a benchmark's instructions.
    """

    def __init__(self, vocab_size: int = 4096, max_len: int = 24):
        self.vocab_size, self.max_len = vocab_size, max_len
        self._cache: dict[str, list[int]] = {}

    def ids(self, text: str) -> list[int]:
        if text not in self._cache:
            words = re.findall(r"[a-z0-9]+", text.lower())[: self.max_len]
            self._cache[text] = [1 + zlib.crc32(w.encode()) % (self.vocab_size - 1) for w in words] or [1]
        return self._cache[text]

    def __call__(self, texts: list[str], device: torch.device | None = None) -> tuple[torch.Tensor, torch.Tensor]:
        """Token ids ``(B, T)`` and validity mask ``(B, T)``, padded to the longest text."""
        rows = [self.ids(t) for t in texts]
        width = max(len(r) for r in rows)
        ids = torch.zeros(len(rows), width, dtype=torch.long)
        for i, r in enumerate(rows):
            ids[i, : len(r)] = torch.tensor(r)
        ids = ids.to(device)
        return ids, ids != 0


class StateInstructionEncoder(nn.Module):
    """A transformer over ``state_tokens`` state tokens and the instruction's word tokens.

    The hidden state after each of its ``layers`` layers is a feature level; DiT layer ``i`` of
    ``dit_depth`` reads level ``⌊i · layers / dit_depth⌋`` (low levels feed early DiT layers, as
    layer-wise VLM features do).
    """

    def __init__(
        self,
        *,
        state_dim: int,
        dim: int,
        layers: int,
        heads: int,
        dit_depth: int,
        state_tokens: int = 2,
        vocab_size: int = 4096,
        max_text_len: int = 24,
    ):
        super().__init__()
        self.dim, self.dit_depth, self.state_tokens = dim, dit_depth, state_tokens
        self.tokenizer = HashWordTokenizer(vocab_size, max_text_len)
        self.state_proj = nn.Sequential(nn.Linear(state_dim, dim), nn.GELU(), nn.Linear(dim, state_tokens * dim))
        self.word_embed = nn.Embedding(vocab_size, dim)
        self.pos = nn.Parameter(torch.zeros(1, state_tokens + max_text_len, dim))
        nn.init.normal_(self.pos, std=0.02)
        self.layers = nn.ModuleList(
            nn.TransformerEncoderLayer(dim, heads, 4 * dim, dropout=0.0, batch_first=True, norm_first=True)
            for _ in range(layers)
        )
        self.out_norm = nn.LayerNorm(dim)

    @property
    def context_dim(self) -> int:
        return self.dim

    def forward(self, state: torch.Tensor, tasks: list[str]) -> LayerwiseContext:
        """state: ``(B, S)`` normalized; tasks: B instruction strings."""
        if len(tasks) != state.shape[0]:
            raise ValueError(f"got {state.shape[0]} states but {len(tasks)} instructions")
        b = state.shape[0]
        ids, text_mask = self.tokenizer(tasks, state.device)
        s = self.state_proj(state).view(b, self.state_tokens, self.dim)
        h = torch.cat([s, self.word_embed(ids)], dim=1)
        h = h + self.pos[:, : h.shape[1]]
        mask = torch.cat([torch.ones(b, self.state_tokens, dtype=torch.bool, device=state.device), text_mask], 1)
        levels = []
        for layer in self.layers:
            h = layer(h, src_key_padding_mask=~mask)
            levels.append(self.out_norm(h))
        n = len(levels)
        return LayerwiseContext([levels[i * n // self.dit_depth] for i in range(self.dit_depth)], mask)
