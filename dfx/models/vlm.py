"""A Hugging Face vision-language model as the observation encoder (paper: a Qwen VLM, SPEC §1).

The VLM reads the camera images and the instruction; its last ``L`` hidden states, projected to
the DiT's context width (LayerNorm + Linear where the widths differ), are the layer-wise context.
The state vector enters as one extra context token [dfx]. The DiT is untouched: it only sees a
:class:`LayerwiseContext`, exactly as with :class:`StateInstructionEncoder`.

``path`` loads a local checkpoint (offline, ``local_files_only``) with its own processor. Without
a path the VLM is built from a config with random weights (tests, parameter counts, latency) and
an in-memory tokenizer over dfx's instruction words, so nothing is ever downloaded.
"""

from __future__ import annotations

import re
from pathlib import Path

import torch
from torch import nn

from dfx.models.context import LayerwiseContext
from dfx.models.vlm_config import VLMConfigError, check_vlm_config  # noqa: F401 - re-exported

IMAGE_SLOT = "<|vision_start|><|image_pad|><|vision_end|>"
SPECIAL = ["[PAD]", "[UNK]", "<|vision_start|>", "<|image_pad|>", "<|vision_end|>", "<|video_pad|>"]


def offline_processor(vocab_words: list[str], min_pixels: int, max_pixels: int):
    """A Qwen2.5-VL processor whose tokenizer is a word-level vocabulary built in memory."""
    from tokenizers import Tokenizer, models, pre_tokenizers
    from transformers import PreTrainedTokenizerFast, Qwen2_5_VLProcessor, Qwen2VLImageProcessor, Qwen2VLVideoProcessor

    vocab = {t: i for i, t in enumerate(SPECIAL + sorted(set(vocab_words) - set(SPECIAL)))}
    tk = Tokenizer(models.WordLevel(vocab=vocab, unk_token="[UNK]"))
    tk.pre_tokenizer = pre_tokenizers.Whitespace()
    tokenizer = PreTrainedTokenizerFast(
        tokenizer_object=tk, unk_token="[UNK]", pad_token="[PAD]", additional_special_tokens=SPECIAL[2:]
    )
    images = Qwen2VLImageProcessor(min_pixels=min_pixels, max_pixels=max_pixels)
    return Qwen2_5_VLProcessor(image_processor=images, tokenizer=tokenizer, video_processor=Qwen2VLVideoProcessor())


def instruction_words(instructions) -> list[str]:
    """The word-level vocabulary of an offline processor: every word of ``instructions``, sorted."""
    return sorted({w for text in instructions for w in re.findall(r"\w+", text.lower())})


def build_vlm(path: str | None, config: dict | None, min_pixels: int, max_pixels: int, instructions=()):
    """(model, processor): a local checkpoint, or a randomly initialised Qwen2.5-VL from ``config`` whose
    word vocabulary holds ``instructions``' words (the factory passes every instruction dfx knows)."""
    from transformers import AutoModelForImageTextToText, AutoProcessor, Qwen2_5_VLConfig

    if path:
        root = Path(path)
        if not (root / "config.json").is_file():
            raise VLMConfigError(
                f"model.encoder.vlm.path={root} is not a Hugging Face model folder (no config.json there). "
                "Download the VLM once on a machine with network access (e.g. `huggingface-cli download "
                "Qwen/Qwen2.5-VL-3B-Instruct --local-dir <dir>`) and point the path at that folder."
            )
        model = AutoModelForImageTextToText.from_pretrained(root, local_files_only=True)
        return model, AutoProcessor.from_pretrained(root, local_files_only=True)
    processor = offline_processor(instruction_words(instructions), min_pixels, max_pixels)
    tok = processor.tokenizer
    ids = {name: tok.convert_tokens_to_ids(name) for name in SPECIAL}
    cfg = Qwen2_5_VLConfig(
        **config,
        image_token_id=ids["<|image_pad|>"],
        video_token_id=ids["<|video_pad|>"],
        vision_start_token_id=ids["<|vision_start|>"],
        vision_end_token_id=ids["<|vision_end|>"],
    )
    cfg.text_config.vocab_size = max(cfg.text_config.vocab_size, len(tok))
    return AutoModelForImageTextToText.from_config(cfg), processor


class VLMEncoder(nn.Module):
    """Images + instruction (+ state) → the VLM's last ``dit_depth`` hidden states, one per DiT layer."""

    def __init__(
        self,
        *,
        vlm: nn.Module,
        processor,
        state_dim: int,
        dit_depth: int,
        context_dim: int,
        image_keys: list[str],
        freeze: bool = False,
    ):
        super().__init__()
        text = vlm.config.get_text_config()
        self.hidden, self.vlm_layers = text.hidden_size, text.num_hidden_layers
        self.vlm, self.processor = vlm, processor
        self.dit_depth, self.context_dim, self.image_keys = dit_depth, context_dim, list(image_keys)
        if not self.image_keys:
            raise VLMConfigError("the VLM encoder needs at least one camera: set model.encoder.image_keys")
        self.project = nn.ModuleList(
            nn.Sequential(nn.LayerNorm(self.hidden), nn.Linear(self.hidden, context_dim))
            if self.hidden != context_dim
            else nn.Identity()
            for _ in range(dit_depth)
        )
        self.state_token = nn.Linear(state_dim, context_dim)
        if freeze:
            self.vlm.requires_grad_(False)

    def forward(self, state: torch.Tensor, tasks: list[str], images: dict[str, torch.Tensor] | None = None):
        if not images or any(k not in images for k in self.image_keys):
            raise ValueError(f"the VLM encoder needs images {self.image_keys}; got {sorted(images or {})}")
        b = state.shape[0]
        pictures = []
        for i in range(b):
            for key in self.image_keys:
                img = images[key][i]
                pictures.append((img * 255).round().clamp(0, 255).to(torch.uint8) if img.is_floating_point() else img)
        texts = [IMAGE_SLOT * len(self.image_keys) + " " + t for t in tasks]
        inputs = self.processor(text=texts, images=[p.cpu() for p in pictures], return_tensors="pt", padding=True)
        inputs = {k: v.to(state.device) for k, v in inputs.items()}
        backbone = getattr(self.vlm, "model", self.vlm)
        hidden = backbone(**inputs, output_hidden_states=True).hidden_states[1:]  # one per VLM layer
        n = len(hidden)
        picked = [
            hidden[n - self.dit_depth + i] if n >= self.dit_depth else hidden[i * n // self.dit_depth]
            for i in range(self.dit_depth)
        ]
        s = self.state_token(state)[:, None, :]
        layers = [torch.cat([proj(h.to(s.dtype)), s], dim=1) for proj, h in zip(self.project, picked)]
        mask = torch.cat([inputs["attention_mask"].bool(), torch.ones(b, 1, dtype=torch.bool, device=s.device)], 1)
        return LayerwiseContext(layers, mask)
