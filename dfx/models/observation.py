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
        s, words, text_mask = self.embed(state, tasks)
        return self.contextualize(torch.cat([s, words], dim=1), text_mask)

    def embed(self, state: torch.Tensor, tasks: list[str]):
        """State tokens and word tokens, each with its learned position, and the words' validity mask."""
        if len(tasks) != state.shape[0]:
            raise ValueError(f"got {state.shape[0]} states but {len(tasks)} instructions")
        ids, text_mask = self.tokenizer(tasks, state.device)
        s = self.state_proj(state).view(state.shape[0], self.state_tokens, self.dim) + self.pos[:, : self.state_tokens]
        words = self.word_embed(ids) + self.pos[:, self.state_tokens : self.state_tokens + ids.shape[1]]
        return s, words, text_mask

    def contextualize(self, h: torch.Tensor, text_mask: torch.Tensor) -> LayerwiseContext:
        """The encoder's layers over a token sequence that ends with the words: one feature level per layer,
        DiT layer ``i`` reading level ``⌊i · layers / dit_depth⌋``."""
        b, words = h.shape[0], text_mask.shape[1]
        seen = torch.ones(b, h.shape[1] - words, dtype=torch.bool, device=h.device)
        mask = torch.cat([seen, text_mask], 1)
        levels = []
        for layer in self.layers:
            h = layer(h, src_key_padding_mask=~mask)
            levels.append(self.out_norm(h))
        n = len(levels)
        return LayerwiseContext([levels[i * n // self.dit_depth] for i in range(self.dit_depth)], mask)


class ConvImageTokens(nn.Module):
    """A small convolutional stem from random init: ``(B, 3, H, W)`` in [0, 1] → ``(B, (H/8)·(W/8), dim)`` tokens
    (three stride-2 convolutions, a learned position per cell): camera frames as context tokens, the way a
    VLM's vision tower gives them at paper scale."""

    def __init__(self, dim: int, image_size: int, width: int = 32):
        super().__init__()
        if image_size % 8:
            raise ValueError(f"task.image_size={image_size} must be a multiple of 8 (three stride-2 convolutions)")
        self.net = nn.Sequential(
            nn.Conv2d(3, width, 5, stride=2, padding=2), nn.GELU(),
            nn.Conv2d(width, 2 * width, 3, stride=2, padding=1), nn.GELU(),
            nn.Conv2d(2 * width, dim, 3, stride=2, padding=1),
        )
        self.pos = nn.Parameter(torch.zeros(1, (image_size // 8) ** 2, dim))
        nn.init.normal_(self.pos, std=0.02)

    def forward(self, image: torch.Tensor) -> torch.Tensor:
        return self.net(image.float() * 2 - 1).flatten(2).transpose(1, 2) + self.pos


class StateImageInstructionEncoder(StateInstructionEncoder):
    """:class:`StateInstructionEncoder` whose token sequence also holds each camera's frame as
    :class:`ConvImageTokens` (state tokens, image tokens, words), ``encoder.type=state_image``."""

    def __init__(self, *, image_keys: list[str], image_size: int, **kwargs):
        super().__init__(**kwargs)
        self.image_keys = list(image_keys)
        self.cameras = nn.ModuleDict({k.replace(".", "_"): ConvImageTokens(self.dim, image_size) for k in image_keys})

    def forward(self, state: torch.Tensor, tasks: list[str], images: dict | None = None) -> LayerwiseContext:
        missing = [k for k in self.image_keys if not images or k not in images]
        if missing:
            raise ValueError(f"the encoder reads camera frames {missing}, which the batch does not hold")
        s, words, text_mask = self.embed(state, tasks)
        frames = [self.cameras[k.replace(".", "_")](images[k]) for k in self.image_keys]
        return self.contextualize(torch.cat([s, *frames, words], dim=1), text_mask)


class StateSubset(nn.Module):
    """An observation encoder that reads only some entries of the (normalized) state, e.g. a camera suite's
    proprioception (``task.policy_state``): what the robot knows about itself, never the goal or the objects,
    so the camera has to show them. Every other attribute is the wrapped encoder's."""

    def __init__(self, encoder: nn.Module, indices: list[int]):
        super().__init__()
        self.encoder = encoder
        self.register_buffer("indices", torch.tensor(list(indices), dtype=torch.long), persistent=False)
        self.image_keys = list(getattr(encoder, "image_keys", []))

    @property
    def context_dim(self) -> int:
        return self.encoder.context_dim

    def forward(self, state: torch.Tensor, tasks: list[str], images: dict | None = None) -> LayerwiseContext:
        state = state.index_select(-1, self.indices)
        return self.encoder(state, tasks, images) if self.image_keys else self.encoder(state, tasks)
