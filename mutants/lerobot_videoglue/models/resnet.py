"""ResNet-18/34 image encoders with GroupNorm, SiLU and optional FiLM conditioning after every residual block.

This is the Bridge/SuSIE `resnetv1-{18,34}-bridge(-film)` design in PyTorch: basic blocks, GroupNorm(4), swish,
7x7/2 stem and 3x3/2 max-pool, optional 2 coordinate channels appended to the input, global average pooling.
FiLM maps a conditioning vector (e.g. a sentence embedding) to x * (1 + gamma) + beta per channel; its projection
is zero-initialised, so a FiLM network starts identical to the plain one. `in_channels` allows stacking images
on channels (obs || goal = 6).
"""

from __future__ import annotations

from dataclasses import dataclass

import torch
from einops import rearrange, repeat
from torch import Tensor, nn

STAGE_BLOCKS: dict[int, tuple[int, ...]] = {18: (2, 2, 2, 2), 34: (3, 4, 6, 3)}


from mutmut.mutation.trampoline import wrap_in_trampoline as _mutmut_mutated, MutantDict
mutants_xǁResNetConfigǁ__post_init____mutmut: MutantDict = {}  # type: ignore


@dataclass
class ResNetConfig:
    """depth: 18 or 34 (GHIL-Glue and SuSIE: 34).
    in_channels: image channels fed in (3; 6 for obs || goal stacked on channels).
    base_width: channels of the stem and the first stage; stage i has base_width * 2**i (64 -> 512 features).
    norm_groups: GroupNorm groups (Bridge: 4); base_width must be divisible by it.
    film_dim: width of the FiLM conditioning vector, or None for no FiLM.
    coord_channels: append 2 channels of (x, y) pixel coordinates in [-1, 1] to the input.
    """

    depth: int = 34
    in_channels: int = 3
    base_width: int = 64
    norm_groups: int = 4
    film_dim: int | None = None
    coord_channels: bool = True

    @_mutmut_mutated(mutants_xǁResNetConfigǁ__post_init____mutmut)
    def __post_init__(self) -> None:
        if self.depth not in STAGE_BLOCKS:
            raise ValueError(f"depth must be one of {sorted(STAGE_BLOCKS)}, got {self.depth}")
        if self.in_channels < 1:
            raise ValueError(f"in_channels must be >= 1, got {self.in_channels}")
        if self.base_width % self.norm_groups:
            raise ValueError(f"base_width={self.base_width} is not divisible by norm_groups={self.norm_groups}")
        if self.film_dim is not None and self.film_dim < 1:
            raise ValueError(f"film_dim must be >= 1 or None, got {self.film_dim}")

    def xǁResNetConfigǁ__post_init____mutmut_orig(self) -> None:
        if self.depth not in STAGE_BLOCKS:
            raise ValueError(f"depth must be one of {sorted(STAGE_BLOCKS)}, got {self.depth}")
        if self.in_channels < 1:
            raise ValueError(f"in_channels must be >= 1, got {self.in_channels}")
        if self.base_width % self.norm_groups:
            raise ValueError(f"base_width={self.base_width} is not divisible by norm_groups={self.norm_groups}")
        if self.film_dim is not None and self.film_dim < 1:
            raise ValueError(f"film_dim must be >= 1 or None, got {self.film_dim}")

    def xǁResNetConfigǁ__post_init____mutmut_1(self) -> None:
        if self.depth in STAGE_BLOCKS:
            raise ValueError(f"depth must be one of {sorted(STAGE_BLOCKS)}, got {self.depth}")
        if self.in_channels < 1:
            raise ValueError(f"in_channels must be >= 1, got {self.in_channels}")
        if self.base_width % self.norm_groups:
            raise ValueError(f"base_width={self.base_width} is not divisible by norm_groups={self.norm_groups}")
        if self.film_dim is not None and self.film_dim < 1:
            raise ValueError(f"film_dim must be >= 1 or None, got {self.film_dim}")

    def xǁResNetConfigǁ__post_init____mutmut_2(self) -> None:
        if self.depth not in STAGE_BLOCKS:
            raise ValueError(None)
        if self.in_channels < 1:
            raise ValueError(f"in_channels must be >= 1, got {self.in_channels}")
        if self.base_width % self.norm_groups:
            raise ValueError(f"base_width={self.base_width} is not divisible by norm_groups={self.norm_groups}")
        if self.film_dim is not None and self.film_dim < 1:
            raise ValueError(f"film_dim must be >= 1 or None, got {self.film_dim}")

    def xǁResNetConfigǁ__post_init____mutmut_3(self) -> None:
        if self.depth not in STAGE_BLOCKS:
            raise ValueError(f"depth must be one of {sorted(None)}, got {self.depth}")
        if self.in_channels < 1:
            raise ValueError(f"in_channels must be >= 1, got {self.in_channels}")
        if self.base_width % self.norm_groups:
            raise ValueError(f"base_width={self.base_width} is not divisible by norm_groups={self.norm_groups}")
        if self.film_dim is not None and self.film_dim < 1:
            raise ValueError(f"film_dim must be >= 1 or None, got {self.film_dim}")

    def xǁResNetConfigǁ__post_init____mutmut_4(self) -> None:
        if self.depth not in STAGE_BLOCKS:
            raise ValueError(f"depth must be one of {sorted(STAGE_BLOCKS)}, got {self.depth}")
        if self.in_channels <= 1:
            raise ValueError(f"in_channels must be >= 1, got {self.in_channels}")
        if self.base_width % self.norm_groups:
            raise ValueError(f"base_width={self.base_width} is not divisible by norm_groups={self.norm_groups}")
        if self.film_dim is not None and self.film_dim < 1:
            raise ValueError(f"film_dim must be >= 1 or None, got {self.film_dim}")

    def xǁResNetConfigǁ__post_init____mutmut_5(self) -> None:
        if self.depth not in STAGE_BLOCKS:
            raise ValueError(f"depth must be one of {sorted(STAGE_BLOCKS)}, got {self.depth}")
        if self.in_channels < 2:
            raise ValueError(f"in_channels must be >= 1, got {self.in_channels}")
        if self.base_width % self.norm_groups:
            raise ValueError(f"base_width={self.base_width} is not divisible by norm_groups={self.norm_groups}")
        if self.film_dim is not None and self.film_dim < 1:
            raise ValueError(f"film_dim must be >= 1 or None, got {self.film_dim}")

    def xǁResNetConfigǁ__post_init____mutmut_6(self) -> None:
        if self.depth not in STAGE_BLOCKS:
            raise ValueError(f"depth must be one of {sorted(STAGE_BLOCKS)}, got {self.depth}")
        if self.in_channels < 1:
            raise ValueError(None)
        if self.base_width % self.norm_groups:
            raise ValueError(f"base_width={self.base_width} is not divisible by norm_groups={self.norm_groups}")
        if self.film_dim is not None and self.film_dim < 1:
            raise ValueError(f"film_dim must be >= 1 or None, got {self.film_dim}")

    def xǁResNetConfigǁ__post_init____mutmut_7(self) -> None:
        if self.depth not in STAGE_BLOCKS:
            raise ValueError(f"depth must be one of {sorted(STAGE_BLOCKS)}, got {self.depth}")
        if self.in_channels < 1:
            raise ValueError(f"in_channels must be >= 1, got {self.in_channels}")
        if self.base_width / self.norm_groups:
            raise ValueError(f"base_width={self.base_width} is not divisible by norm_groups={self.norm_groups}")
        if self.film_dim is not None and self.film_dim < 1:
            raise ValueError(f"film_dim must be >= 1 or None, got {self.film_dim}")

    def xǁResNetConfigǁ__post_init____mutmut_8(self) -> None:
        if self.depth not in STAGE_BLOCKS:
            raise ValueError(f"depth must be one of {sorted(STAGE_BLOCKS)}, got {self.depth}")
        if self.in_channels < 1:
            raise ValueError(f"in_channels must be >= 1, got {self.in_channels}")
        if self.base_width % self.norm_groups:
            raise ValueError(None)
        if self.film_dim is not None and self.film_dim < 1:
            raise ValueError(f"film_dim must be >= 1 or None, got {self.film_dim}")

    def xǁResNetConfigǁ__post_init____mutmut_9(self) -> None:
        if self.depth not in STAGE_BLOCKS:
            raise ValueError(f"depth must be one of {sorted(STAGE_BLOCKS)}, got {self.depth}")
        if self.in_channels < 1:
            raise ValueError(f"in_channels must be >= 1, got {self.in_channels}")
        if self.base_width % self.norm_groups:
            raise ValueError(f"base_width={self.base_width} is not divisible by norm_groups={self.norm_groups}")
        if self.film_dim is not None or self.film_dim < 1:
            raise ValueError(f"film_dim must be >= 1 or None, got {self.film_dim}")

    def xǁResNetConfigǁ__post_init____mutmut_10(self) -> None:
        if self.depth not in STAGE_BLOCKS:
            raise ValueError(f"depth must be one of {sorted(STAGE_BLOCKS)}, got {self.depth}")
        if self.in_channels < 1:
            raise ValueError(f"in_channels must be >= 1, got {self.in_channels}")
        if self.base_width % self.norm_groups:
            raise ValueError(f"base_width={self.base_width} is not divisible by norm_groups={self.norm_groups}")
        if self.film_dim is None and self.film_dim < 1:
            raise ValueError(f"film_dim must be >= 1 or None, got {self.film_dim}")

    def xǁResNetConfigǁ__post_init____mutmut_11(self) -> None:
        if self.depth not in STAGE_BLOCKS:
            raise ValueError(f"depth must be one of {sorted(STAGE_BLOCKS)}, got {self.depth}")
        if self.in_channels < 1:
            raise ValueError(f"in_channels must be >= 1, got {self.in_channels}")
        if self.base_width % self.norm_groups:
            raise ValueError(f"base_width={self.base_width} is not divisible by norm_groups={self.norm_groups}")
        if self.film_dim is not None and self.film_dim <= 1:
            raise ValueError(f"film_dim must be >= 1 or None, got {self.film_dim}")

    def xǁResNetConfigǁ__post_init____mutmut_12(self) -> None:
        if self.depth not in STAGE_BLOCKS:
            raise ValueError(f"depth must be one of {sorted(STAGE_BLOCKS)}, got {self.depth}")
        if self.in_channels < 1:
            raise ValueError(f"in_channels must be >= 1, got {self.in_channels}")
        if self.base_width % self.norm_groups:
            raise ValueError(f"base_width={self.base_width} is not divisible by norm_groups={self.norm_groups}")
        if self.film_dim is not None and self.film_dim < 2:
            raise ValueError(f"film_dim must be >= 1 or None, got {self.film_dim}")

    def xǁResNetConfigǁ__post_init____mutmut_13(self) -> None:
        if self.depth not in STAGE_BLOCKS:
            raise ValueError(f"depth must be one of {sorted(STAGE_BLOCKS)}, got {self.depth}")
        if self.in_channels < 1:
            raise ValueError(f"in_channels must be >= 1, got {self.in_channels}")
        if self.base_width % self.norm_groups:
            raise ValueError(f"base_width={self.base_width} is not divisible by norm_groups={self.norm_groups}")
        if self.film_dim is not None and self.film_dim < 1:
            raise ValueError(None)

    @property
    def out_dim(self) -> int:
        return self.base_width * 2 ** (len(STAGE_BLOCKS[self.depth]) - 1)

mutants_xǁResNetConfigǁ__post_init____mutmut['_mutmut_orig'] = ResNetConfig.xǁResNetConfigǁ__post_init____mutmut_orig # type: ignore # mutmut generated
mutants_xǁResNetConfigǁ__post_init____mutmut['xǁResNetConfigǁ__post_init____mutmut_1'] = ResNetConfig.xǁResNetConfigǁ__post_init____mutmut_1 # type: ignore # mutmut generated
mutants_xǁResNetConfigǁ__post_init____mutmut['xǁResNetConfigǁ__post_init____mutmut_2'] = ResNetConfig.xǁResNetConfigǁ__post_init____mutmut_2 # type: ignore # mutmut generated
mutants_xǁResNetConfigǁ__post_init____mutmut['xǁResNetConfigǁ__post_init____mutmut_3'] = ResNetConfig.xǁResNetConfigǁ__post_init____mutmut_3 # type: ignore # mutmut generated
mutants_xǁResNetConfigǁ__post_init____mutmut['xǁResNetConfigǁ__post_init____mutmut_4'] = ResNetConfig.xǁResNetConfigǁ__post_init____mutmut_4 # type: ignore # mutmut generated
mutants_xǁResNetConfigǁ__post_init____mutmut['xǁResNetConfigǁ__post_init____mutmut_5'] = ResNetConfig.xǁResNetConfigǁ__post_init____mutmut_5 # type: ignore # mutmut generated
mutants_xǁResNetConfigǁ__post_init____mutmut['xǁResNetConfigǁ__post_init____mutmut_6'] = ResNetConfig.xǁResNetConfigǁ__post_init____mutmut_6 # type: ignore # mutmut generated
mutants_xǁResNetConfigǁ__post_init____mutmut['xǁResNetConfigǁ__post_init____mutmut_7'] = ResNetConfig.xǁResNetConfigǁ__post_init____mutmut_7 # type: ignore # mutmut generated
mutants_xǁResNetConfigǁ__post_init____mutmut['xǁResNetConfigǁ__post_init____mutmut_8'] = ResNetConfig.xǁResNetConfigǁ__post_init____mutmut_8 # type: ignore # mutmut generated
mutants_xǁResNetConfigǁ__post_init____mutmut['xǁResNetConfigǁ__post_init____mutmut_9'] = ResNetConfig.xǁResNetConfigǁ__post_init____mutmut_9 # type: ignore # mutmut generated
mutants_xǁResNetConfigǁ__post_init____mutmut['xǁResNetConfigǁ__post_init____mutmut_10'] = ResNetConfig.xǁResNetConfigǁ__post_init____mutmut_10 # type: ignore # mutmut generated
mutants_xǁResNetConfigǁ__post_init____mutmut['xǁResNetConfigǁ__post_init____mutmut_11'] = ResNetConfig.xǁResNetConfigǁ__post_init____mutmut_11 # type: ignore # mutmut generated
mutants_xǁResNetConfigǁ__post_init____mutmut['xǁResNetConfigǁ__post_init____mutmut_12'] = ResNetConfig.xǁResNetConfigǁ__post_init____mutmut_12 # type: ignore # mutmut generated
mutants_xǁResNetConfigǁ__post_init____mutmut['xǁResNetConfigǁ__post_init____mutmut_13'] = ResNetConfig.xǁResNetConfigǁ__post_init____mutmut_13 # type: ignore # mutmut generated
mutants_xǁFiLMǁ__init____mutmut: MutantDict = {}  # type: ignore
mutants_xǁFiLMǁforward__mutmut: MutantDict = {}  # type: ignore


class FiLM(nn.Module):
    """(B, C, H, W), cond (B, D) -> x * (1 + gamma(cond)) + beta(cond); identity at init (zero projection)."""

    @_mutmut_mutated(mutants_xǁFiLMǁ__init____mutmut)
    def __init__(self, cond_dim: int, channels: int):
        super().__init__()
        self.proj = nn.Linear(cond_dim, 2 * channels)
        nn.init.zeros_(self.proj.weight)
        nn.init.zeros_(self.proj.bias)

    def xǁFiLMǁ__init____mutmut_orig(self, cond_dim: int, channels: int):
        super().__init__()
        self.proj = nn.Linear(cond_dim, 2 * channels)
        nn.init.zeros_(self.proj.weight)
        nn.init.zeros_(self.proj.bias)

    def xǁFiLMǁ__init____mutmut_1(self, cond_dim: int, channels: int):
        super().__init__()
        self.proj = None
        nn.init.zeros_(self.proj.weight)
        nn.init.zeros_(self.proj.bias)

    def xǁFiLMǁ__init____mutmut_2(self, cond_dim: int, channels: int):
        super().__init__()
        self.proj = nn.Linear(None, 2 * channels)
        nn.init.zeros_(self.proj.weight)
        nn.init.zeros_(self.proj.bias)

    def xǁFiLMǁ__init____mutmut_3(self, cond_dim: int, channels: int):
        super().__init__()
        self.proj = nn.Linear(cond_dim, None)
        nn.init.zeros_(self.proj.weight)
        nn.init.zeros_(self.proj.bias)

    def xǁFiLMǁ__init____mutmut_4(self, cond_dim: int, channels: int):
        super().__init__()
        self.proj = nn.Linear(2 * channels)
        nn.init.zeros_(self.proj.weight)
        nn.init.zeros_(self.proj.bias)

    def xǁFiLMǁ__init____mutmut_5(self, cond_dim: int, channels: int):
        super().__init__()
        self.proj = nn.Linear(cond_dim, )
        nn.init.zeros_(self.proj.weight)
        nn.init.zeros_(self.proj.bias)

    def xǁFiLMǁ__init____mutmut_6(self, cond_dim: int, channels: int):
        super().__init__()
        self.proj = nn.Linear(cond_dim, 2 / channels)
        nn.init.zeros_(self.proj.weight)
        nn.init.zeros_(self.proj.bias)

    def xǁFiLMǁ__init____mutmut_7(self, cond_dim: int, channels: int):
        super().__init__()
        self.proj = nn.Linear(cond_dim, 3 * channels)
        nn.init.zeros_(self.proj.weight)
        nn.init.zeros_(self.proj.bias)

    def xǁFiLMǁ__init____mutmut_8(self, cond_dim: int, channels: int):
        super().__init__()
        self.proj = nn.Linear(cond_dim, 2 * channels)
        nn.init.zeros_(None)
        nn.init.zeros_(self.proj.bias)

    def xǁFiLMǁ__init____mutmut_9(self, cond_dim: int, channels: int):
        super().__init__()
        self.proj = nn.Linear(cond_dim, 2 * channels)
        nn.init.zeros_(self.proj.weight)
        nn.init.zeros_(None)

    @_mutmut_mutated(mutants_xǁFiLMǁforward__mutmut)
    def forward(self, x: Tensor, cond: Tensor) -> Tensor:
        gamma, beta = rearrange(self.proj(cond), "b (two c) -> two b c 1 1", two=2)
        return x * (1 + gamma) + beta

    def xǁFiLMǁforward__mutmut_orig(self, x: Tensor, cond: Tensor) -> Tensor:
        gamma, beta = rearrange(self.proj(cond), "b (two c) -> two b c 1 1", two=2)
        return x * (1 + gamma) + beta

    def xǁFiLMǁforward__mutmut_1(self, x: Tensor, cond: Tensor) -> Tensor:
        gamma, beta = None
        return x * (1 + gamma) + beta

    def xǁFiLMǁforward__mutmut_2(self, x: Tensor, cond: Tensor) -> Tensor:
        gamma, beta = rearrange(None, "b (two c) -> two b c 1 1", two=2)
        return x * (1 + gamma) + beta

    def xǁFiLMǁforward__mutmut_3(self, x: Tensor, cond: Tensor) -> Tensor:
        gamma, beta = rearrange(self.proj(cond), None, two=2)
        return x * (1 + gamma) + beta

    def xǁFiLMǁforward__mutmut_4(self, x: Tensor, cond: Tensor) -> Tensor:
        gamma, beta = rearrange(self.proj(cond), "b (two c) -> two b c 1 1", two=None)
        return x * (1 + gamma) + beta

    def xǁFiLMǁforward__mutmut_5(self, x: Tensor, cond: Tensor) -> Tensor:
        gamma, beta = rearrange("b (two c) -> two b c 1 1", two=2)
        return x * (1 + gamma) + beta

    def xǁFiLMǁforward__mutmut_6(self, x: Tensor, cond: Tensor) -> Tensor:
        gamma, beta = rearrange(self.proj(cond), two=2)
        return x * (1 + gamma) + beta

    def xǁFiLMǁforward__mutmut_7(self, x: Tensor, cond: Tensor) -> Tensor:
        gamma, beta = rearrange(self.proj(cond), "b (two c) -> two b c 1 1", )
        return x * (1 + gamma) + beta

    def xǁFiLMǁforward__mutmut_8(self, x: Tensor, cond: Tensor) -> Tensor:
        gamma, beta = rearrange(self.proj(None), "b (two c) -> two b c 1 1", two=2)
        return x * (1 + gamma) + beta

    def xǁFiLMǁforward__mutmut_9(self, x: Tensor, cond: Tensor) -> Tensor:
        gamma, beta = rearrange(self.proj(cond), "XXb (two c) -> two b c 1 1XX", two=2)
        return x * (1 + gamma) + beta

    def xǁFiLMǁforward__mutmut_10(self, x: Tensor, cond: Tensor) -> Tensor:
        gamma, beta = rearrange(self.proj(cond), "B (TWO C) -> TWO B C 1 1", two=2)
        return x * (1 + gamma) + beta

    def xǁFiLMǁforward__mutmut_11(self, x: Tensor, cond: Tensor) -> Tensor:
        gamma, beta = rearrange(self.proj(cond), "b (two c) -> two b c 1 1", two=3)
        return x * (1 + gamma) + beta

    def xǁFiLMǁforward__mutmut_12(self, x: Tensor, cond: Tensor) -> Tensor:
        gamma, beta = rearrange(self.proj(cond), "b (two c) -> two b c 1 1", two=2)
        return x * (1 + gamma) - beta

    def xǁFiLMǁforward__mutmut_13(self, x: Tensor, cond: Tensor) -> Tensor:
        gamma, beta = rearrange(self.proj(cond), "b (two c) -> two b c 1 1", two=2)
        return x / (1 + gamma) + beta

    def xǁFiLMǁforward__mutmut_14(self, x: Tensor, cond: Tensor) -> Tensor:
        gamma, beta = rearrange(self.proj(cond), "b (two c) -> two b c 1 1", two=2)
        return x * (1 - gamma) + beta

    def xǁFiLMǁforward__mutmut_15(self, x: Tensor, cond: Tensor) -> Tensor:
        gamma, beta = rearrange(self.proj(cond), "b (two c) -> two b c 1 1", two=2)
        return x * (2 + gamma) + beta

mutants_xǁFiLMǁ__init____mutmut['_mutmut_orig'] = FiLM.xǁFiLMǁ__init____mutmut_orig # type: ignore # mutmut generated
mutants_xǁFiLMǁ__init____mutmut['xǁFiLMǁ__init____mutmut_1'] = FiLM.xǁFiLMǁ__init____mutmut_1 # type: ignore # mutmut generated
mutants_xǁFiLMǁ__init____mutmut['xǁFiLMǁ__init____mutmut_2'] = FiLM.xǁFiLMǁ__init____mutmut_2 # type: ignore # mutmut generated
mutants_xǁFiLMǁ__init____mutmut['xǁFiLMǁ__init____mutmut_3'] = FiLM.xǁFiLMǁ__init____mutmut_3 # type: ignore # mutmut generated
mutants_xǁFiLMǁ__init____mutmut['xǁFiLMǁ__init____mutmut_4'] = FiLM.xǁFiLMǁ__init____mutmut_4 # type: ignore # mutmut generated
mutants_xǁFiLMǁ__init____mutmut['xǁFiLMǁ__init____mutmut_5'] = FiLM.xǁFiLMǁ__init____mutmut_5 # type: ignore # mutmut generated
mutants_xǁFiLMǁ__init____mutmut['xǁFiLMǁ__init____mutmut_6'] = FiLM.xǁFiLMǁ__init____mutmut_6 # type: ignore # mutmut generated
mutants_xǁFiLMǁ__init____mutmut['xǁFiLMǁ__init____mutmut_7'] = FiLM.xǁFiLMǁ__init____mutmut_7 # type: ignore # mutmut generated
mutants_xǁFiLMǁ__init____mutmut['xǁFiLMǁ__init____mutmut_8'] = FiLM.xǁFiLMǁ__init____mutmut_8 # type: ignore # mutmut generated
mutants_xǁFiLMǁ__init____mutmut['xǁFiLMǁ__init____mutmut_9'] = FiLM.xǁFiLMǁ__init____mutmut_9 # type: ignore # mutmut generated

mutants_xǁFiLMǁforward__mutmut['_mutmut_orig'] = FiLM.xǁFiLMǁforward__mutmut_orig # type: ignore # mutmut generated
mutants_xǁFiLMǁforward__mutmut['xǁFiLMǁforward__mutmut_1'] = FiLM.xǁFiLMǁforward__mutmut_1 # type: ignore # mutmut generated
mutants_xǁFiLMǁforward__mutmut['xǁFiLMǁforward__mutmut_2'] = FiLM.xǁFiLMǁforward__mutmut_2 # type: ignore # mutmut generated
mutants_xǁFiLMǁforward__mutmut['xǁFiLMǁforward__mutmut_3'] = FiLM.xǁFiLMǁforward__mutmut_3 # type: ignore # mutmut generated
mutants_xǁFiLMǁforward__mutmut['xǁFiLMǁforward__mutmut_4'] = FiLM.xǁFiLMǁforward__mutmut_4 # type: ignore # mutmut generated
mutants_xǁFiLMǁforward__mutmut['xǁFiLMǁforward__mutmut_5'] = FiLM.xǁFiLMǁforward__mutmut_5 # type: ignore # mutmut generated
mutants_xǁFiLMǁforward__mutmut['xǁFiLMǁforward__mutmut_6'] = FiLM.xǁFiLMǁforward__mutmut_6 # type: ignore # mutmut generated
mutants_xǁFiLMǁforward__mutmut['xǁFiLMǁforward__mutmut_7'] = FiLM.xǁFiLMǁforward__mutmut_7 # type: ignore # mutmut generated
mutants_xǁFiLMǁforward__mutmut['xǁFiLMǁforward__mutmut_8'] = FiLM.xǁFiLMǁforward__mutmut_8 # type: ignore # mutmut generated
mutants_xǁFiLMǁforward__mutmut['xǁFiLMǁforward__mutmut_9'] = FiLM.xǁFiLMǁforward__mutmut_9 # type: ignore # mutmut generated
mutants_xǁFiLMǁforward__mutmut['xǁFiLMǁforward__mutmut_10'] = FiLM.xǁFiLMǁforward__mutmut_10 # type: ignore # mutmut generated
mutants_xǁFiLMǁforward__mutmut['xǁFiLMǁforward__mutmut_11'] = FiLM.xǁFiLMǁforward__mutmut_11 # type: ignore # mutmut generated
mutants_xǁFiLMǁforward__mutmut['xǁFiLMǁforward__mutmut_12'] = FiLM.xǁFiLMǁforward__mutmut_12 # type: ignore # mutmut generated
mutants_xǁFiLMǁforward__mutmut['xǁFiLMǁforward__mutmut_13'] = FiLM.xǁFiLMǁforward__mutmut_13 # type: ignore # mutmut generated
mutants_xǁFiLMǁforward__mutmut['xǁFiLMǁforward__mutmut_14'] = FiLM.xǁFiLMǁforward__mutmut_14 # type: ignore # mutmut generated
mutants_xǁFiLMǁforward__mutmut['xǁFiLMǁforward__mutmut_15'] = FiLM.xǁFiLMǁforward__mutmut_15 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut: MutantDict = {}  # type: ignore
mutants_xǁBasicBlockǁforward__mutmut: MutantDict = {}  # type: ignore


class BasicBlock(nn.Module):
    """Two 3x3 convs with GroupNorm and SiLU plus a (projected when the shape changes) shortcut."""

    @_mutmut_mutated(mutants_xǁBasicBlockǁ__init____mutmut)
    def __init__(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, stride=stride, bias=False), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_orig(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, stride=stride, bias=False), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_1(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = None
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, stride=stride, bias=False), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_2(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(None, out_channels, 3, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, stride=stride, bias=False), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_3(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, None, 3, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, stride=stride, bias=False), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_4(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, None, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, stride=stride, bias=False), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_5(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=None, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, stride=stride, bias=False), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_6(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, padding=None, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, stride=stride, bias=False), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_7(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, padding=1, bias=None)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, stride=stride, bias=False), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_8(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(out_channels, 3, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, stride=stride, bias=False), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_9(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, 3, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, stride=stride, bias=False), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_10(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, stride=stride, bias=False), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_11(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, stride=stride, bias=False), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_12(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, stride=stride, bias=False), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_13(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, padding=1, )
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, stride=stride, bias=False), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_14(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 4, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, stride=stride, bias=False), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_15(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, padding=2, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, stride=stride, bias=False), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_16(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, padding=1, bias=True)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, stride=stride, bias=False), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_17(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, padding=1, bias=False)
        self.norm1 = None
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, stride=stride, bias=False), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_18(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(None, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, stride=stride, bias=False), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_19(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, None)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, stride=stride, bias=False), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_20(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, stride=stride, bias=False), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_21(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, )
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, stride=stride, bias=False), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_22(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = None
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, stride=stride, bias=False), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_23(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(None, out_channels, 3, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, stride=stride, bias=False), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_24(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, None, 3, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, stride=stride, bias=False), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_25(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, None, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, stride=stride, bias=False), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_26(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=None, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, stride=stride, bias=False), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_27(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=1, bias=None)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, stride=stride, bias=False), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_28(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, 3, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, stride=stride, bias=False), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_29(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, 3, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, stride=stride, bias=False), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_30(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, stride=stride, bias=False), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_31(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, stride=stride, bias=False), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_32(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=1, )
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, stride=stride, bias=False), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_33(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 4, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, stride=stride, bias=False), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_34(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=2, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, stride=stride, bias=False), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_35(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=1, bias=True)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, stride=stride, bias=False), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_36(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=1, bias=False)
        self.norm2 = None
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, stride=stride, bias=False), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_37(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(None, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, stride=stride, bias=False), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_38(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, None)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, stride=stride, bias=False), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_39(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, stride=stride, bias=False), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_40(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, )
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, stride=stride, bias=False), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_41(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = None
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, stride=stride, bias=False), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_42(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = None
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, stride=stride, bias=False), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_43(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 and in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, stride=stride, bias=False), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_44(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride == 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, stride=stride, bias=False), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_45(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 2 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, stride=stride, bias=False), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_46(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels == out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, stride=stride, bias=False), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_47(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = None

    def xǁBasicBlockǁ__init____mutmut_48(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                None, nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_49(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, stride=stride, bias=False), None
            )

    def xǁBasicBlockǁ__init____mutmut_50(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_51(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, stride=stride, bias=False), )

    def xǁBasicBlockǁ__init____mutmut_52(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(None, out_channels, 1, stride=stride, bias=False), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_53(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, None, 1, stride=stride, bias=False), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_54(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, None, stride=stride, bias=False), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_55(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, stride=None, bias=False), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_56(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, stride=stride, bias=None), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_57(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(out_channels, 1, stride=stride, bias=False), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_58(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, 1, stride=stride, bias=False), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_59(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, stride=stride, bias=False), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_60(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, bias=False), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_61(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, stride=stride, ), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_62(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 2, stride=stride, bias=False), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_63(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, stride=stride, bias=True), nn.GroupNorm(groups, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_64(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, stride=stride, bias=False), nn.GroupNorm(None, out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_65(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, stride=stride, bias=False), nn.GroupNorm(groups, None)
            )

    def xǁBasicBlockǁ__init____mutmut_66(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, stride=stride, bias=False), nn.GroupNorm(out_channels)
            )

    def xǁBasicBlockǁ__init____mutmut_67(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, stride=stride, bias=False), nn.GroupNorm(groups, )
            )

    @_mutmut_mutated(mutants_xǁBasicBlockǁforward__mutmut)
    def forward(self, x: Tensor) -> Tensor:
        h = self.act(self.norm1(self.conv1(x)))
        h = self.norm2(self.conv2(h))
        return self.act(h + self.shortcut(x))

    def xǁBasicBlockǁforward__mutmut_orig(self, x: Tensor) -> Tensor:
        h = self.act(self.norm1(self.conv1(x)))
        h = self.norm2(self.conv2(h))
        return self.act(h + self.shortcut(x))

    def xǁBasicBlockǁforward__mutmut_1(self, x: Tensor) -> Tensor:
        h = None
        h = self.norm2(self.conv2(h))
        return self.act(h + self.shortcut(x))

    def xǁBasicBlockǁforward__mutmut_2(self, x: Tensor) -> Tensor:
        h = self.act(None)
        h = self.norm2(self.conv2(h))
        return self.act(h + self.shortcut(x))

    def xǁBasicBlockǁforward__mutmut_3(self, x: Tensor) -> Tensor:
        h = self.act(self.norm1(None))
        h = self.norm2(self.conv2(h))
        return self.act(h + self.shortcut(x))

    def xǁBasicBlockǁforward__mutmut_4(self, x: Tensor) -> Tensor:
        h = self.act(self.norm1(self.conv1(None)))
        h = self.norm2(self.conv2(h))
        return self.act(h + self.shortcut(x))

    def xǁBasicBlockǁforward__mutmut_5(self, x: Tensor) -> Tensor:
        h = self.act(self.norm1(self.conv1(x)))
        h = None
        return self.act(h + self.shortcut(x))

    def xǁBasicBlockǁforward__mutmut_6(self, x: Tensor) -> Tensor:
        h = self.act(self.norm1(self.conv1(x)))
        h = self.norm2(None)
        return self.act(h + self.shortcut(x))

    def xǁBasicBlockǁforward__mutmut_7(self, x: Tensor) -> Tensor:
        h = self.act(self.norm1(self.conv1(x)))
        h = self.norm2(self.conv2(None))
        return self.act(h + self.shortcut(x))

    def xǁBasicBlockǁforward__mutmut_8(self, x: Tensor) -> Tensor:
        h = self.act(self.norm1(self.conv1(x)))
        h = self.norm2(self.conv2(h))
        return self.act(None)

    def xǁBasicBlockǁforward__mutmut_9(self, x: Tensor) -> Tensor:
        h = self.act(self.norm1(self.conv1(x)))
        h = self.norm2(self.conv2(h))
        return self.act(h - self.shortcut(x))

    def xǁBasicBlockǁforward__mutmut_10(self, x: Tensor) -> Tensor:
        h = self.act(self.norm1(self.conv1(x)))
        h = self.norm2(self.conv2(h))
        return self.act(h + self.shortcut(None))

mutants_xǁBasicBlockǁ__init____mutmut['_mutmut_orig'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_orig # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_1'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_1 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_2'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_2 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_3'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_3 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_4'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_4 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_5'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_5 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_6'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_6 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_7'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_7 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_8'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_8 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_9'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_9 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_10'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_10 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_11'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_11 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_12'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_12 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_13'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_13 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_14'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_14 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_15'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_15 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_16'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_16 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_17'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_17 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_18'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_18 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_19'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_19 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_20'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_20 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_21'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_21 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_22'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_22 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_23'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_23 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_24'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_24 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_25'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_25 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_26'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_26 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_27'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_27 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_28'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_28 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_29'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_29 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_30'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_30 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_31'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_31 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_32'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_32 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_33'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_33 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_34'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_34 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_35'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_35 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_36'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_36 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_37'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_37 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_38'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_38 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_39'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_39 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_40'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_40 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_41'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_41 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_42'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_42 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_43'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_43 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_44'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_44 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_45'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_45 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_46'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_46 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_47'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_47 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_48'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_48 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_49'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_49 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_50'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_50 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_51'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_51 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_52'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_52 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_53'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_53 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_54'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_54 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_55'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_55 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_56'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_56 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_57'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_57 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_58'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_58 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_59'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_59 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_60'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_60 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_61'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_61 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_62'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_62 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_63'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_63 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_64'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_64 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_65'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_65 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_66'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_66 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁ__init____mutmut['xǁBasicBlockǁ__init____mutmut_67'] = BasicBlock.xǁBasicBlockǁ__init____mutmut_67 # type: ignore # mutmut generated

mutants_xǁBasicBlockǁforward__mutmut['_mutmut_orig'] = BasicBlock.xǁBasicBlockǁforward__mutmut_orig # type: ignore # mutmut generated
mutants_xǁBasicBlockǁforward__mutmut['xǁBasicBlockǁforward__mutmut_1'] = BasicBlock.xǁBasicBlockǁforward__mutmut_1 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁforward__mutmut['xǁBasicBlockǁforward__mutmut_2'] = BasicBlock.xǁBasicBlockǁforward__mutmut_2 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁforward__mutmut['xǁBasicBlockǁforward__mutmut_3'] = BasicBlock.xǁBasicBlockǁforward__mutmut_3 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁforward__mutmut['xǁBasicBlockǁforward__mutmut_4'] = BasicBlock.xǁBasicBlockǁforward__mutmut_4 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁforward__mutmut['xǁBasicBlockǁforward__mutmut_5'] = BasicBlock.xǁBasicBlockǁforward__mutmut_5 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁforward__mutmut['xǁBasicBlockǁforward__mutmut_6'] = BasicBlock.xǁBasicBlockǁforward__mutmut_6 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁforward__mutmut['xǁBasicBlockǁforward__mutmut_7'] = BasicBlock.xǁBasicBlockǁforward__mutmut_7 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁforward__mutmut['xǁBasicBlockǁforward__mutmut_8'] = BasicBlock.xǁBasicBlockǁforward__mutmut_8 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁforward__mutmut['xǁBasicBlockǁforward__mutmut_9'] = BasicBlock.xǁBasicBlockǁforward__mutmut_9 # type: ignore # mutmut generated
mutants_xǁBasicBlockǁforward__mutmut['xǁBasicBlockǁforward__mutmut_10'] = BasicBlock.xǁBasicBlockǁforward__mutmut_10 # type: ignore # mutmut generated
mutants_x_coordinate_channels__mutmut: MutantDict = {}  # type: ignore


@_mutmut_mutated(mutants_x_coordinate_channels__mutmut)
def coordinate_channels(x: Tensor) -> Tensor:
    """(B, C, H, W) -> (B, 2, H, W): x and y pixel-centre coordinates, each in [-1, 1]."""
    b, _, h, w = x.shape
    ys = torch.linspace(-1, 1, h, device=x.device, dtype=x.dtype)
    xs = torch.linspace(-1, 1, w, device=x.device, dtype=x.dtype)
    grid = torch.stack([repeat(xs, "w -> h w", h=h), repeat(ys, "h -> h w", w=w)])
    return repeat(grid, "two h w -> b two h w", b=b)


def x_coordinate_channels__mutmut_orig(x: Tensor) -> Tensor:
    """(B, C, H, W) -> (B, 2, H, W): x and y pixel-centre coordinates, each in [-1, 1]."""
    b, _, h, w = x.shape
    ys = torch.linspace(-1, 1, h, device=x.device, dtype=x.dtype)
    xs = torch.linspace(-1, 1, w, device=x.device, dtype=x.dtype)
    grid = torch.stack([repeat(xs, "w -> h w", h=h), repeat(ys, "h -> h w", w=w)])
    return repeat(grid, "two h w -> b two h w", b=b)


def x_coordinate_channels__mutmut_1(x: Tensor) -> Tensor:
    """(B, C, H, W) -> (B, 2, H, W): x and y pixel-centre coordinates, each in [-1, 1]."""
    b, _, h, w = None
    ys = torch.linspace(-1, 1, h, device=x.device, dtype=x.dtype)
    xs = torch.linspace(-1, 1, w, device=x.device, dtype=x.dtype)
    grid = torch.stack([repeat(xs, "w -> h w", h=h), repeat(ys, "h -> h w", w=w)])
    return repeat(grid, "two h w -> b two h w", b=b)


def x_coordinate_channels__mutmut_2(x: Tensor) -> Tensor:
    """(B, C, H, W) -> (B, 2, H, W): x and y pixel-centre coordinates, each in [-1, 1]."""
    b, _, h, w = x.shape
    ys = None
    xs = torch.linspace(-1, 1, w, device=x.device, dtype=x.dtype)
    grid = torch.stack([repeat(xs, "w -> h w", h=h), repeat(ys, "h -> h w", w=w)])
    return repeat(grid, "two h w -> b two h w", b=b)


def x_coordinate_channels__mutmut_3(x: Tensor) -> Tensor:
    """(B, C, H, W) -> (B, 2, H, W): x and y pixel-centre coordinates, each in [-1, 1]."""
    b, _, h, w = x.shape
    ys = torch.linspace(None, 1, h, device=x.device, dtype=x.dtype)
    xs = torch.linspace(-1, 1, w, device=x.device, dtype=x.dtype)
    grid = torch.stack([repeat(xs, "w -> h w", h=h), repeat(ys, "h -> h w", w=w)])
    return repeat(grid, "two h w -> b two h w", b=b)


def x_coordinate_channels__mutmut_4(x: Tensor) -> Tensor:
    """(B, C, H, W) -> (B, 2, H, W): x and y pixel-centre coordinates, each in [-1, 1]."""
    b, _, h, w = x.shape
    ys = torch.linspace(-1, None, h, device=x.device, dtype=x.dtype)
    xs = torch.linspace(-1, 1, w, device=x.device, dtype=x.dtype)
    grid = torch.stack([repeat(xs, "w -> h w", h=h), repeat(ys, "h -> h w", w=w)])
    return repeat(grid, "two h w -> b two h w", b=b)


def x_coordinate_channels__mutmut_5(x: Tensor) -> Tensor:
    """(B, C, H, W) -> (B, 2, H, W): x and y pixel-centre coordinates, each in [-1, 1]."""
    b, _, h, w = x.shape
    ys = torch.linspace(-1, 1, None, device=x.device, dtype=x.dtype)
    xs = torch.linspace(-1, 1, w, device=x.device, dtype=x.dtype)
    grid = torch.stack([repeat(xs, "w -> h w", h=h), repeat(ys, "h -> h w", w=w)])
    return repeat(grid, "two h w -> b two h w", b=b)


def x_coordinate_channels__mutmut_6(x: Tensor) -> Tensor:
    """(B, C, H, W) -> (B, 2, H, W): x and y pixel-centre coordinates, each in [-1, 1]."""
    b, _, h, w = x.shape
    ys = torch.linspace(-1, 1, h, device=None, dtype=x.dtype)
    xs = torch.linspace(-1, 1, w, device=x.device, dtype=x.dtype)
    grid = torch.stack([repeat(xs, "w -> h w", h=h), repeat(ys, "h -> h w", w=w)])
    return repeat(grid, "two h w -> b two h w", b=b)


def x_coordinate_channels__mutmut_7(x: Tensor) -> Tensor:
    """(B, C, H, W) -> (B, 2, H, W): x and y pixel-centre coordinates, each in [-1, 1]."""
    b, _, h, w = x.shape
    ys = torch.linspace(-1, 1, h, device=x.device, dtype=None)
    xs = torch.linspace(-1, 1, w, device=x.device, dtype=x.dtype)
    grid = torch.stack([repeat(xs, "w -> h w", h=h), repeat(ys, "h -> h w", w=w)])
    return repeat(grid, "two h w -> b two h w", b=b)


def x_coordinate_channels__mutmut_8(x: Tensor) -> Tensor:
    """(B, C, H, W) -> (B, 2, H, W): x and y pixel-centre coordinates, each in [-1, 1]."""
    b, _, h, w = x.shape
    ys = torch.linspace(1, h, device=x.device, dtype=x.dtype)
    xs = torch.linspace(-1, 1, w, device=x.device, dtype=x.dtype)
    grid = torch.stack([repeat(xs, "w -> h w", h=h), repeat(ys, "h -> h w", w=w)])
    return repeat(grid, "two h w -> b two h w", b=b)


def x_coordinate_channels__mutmut_9(x: Tensor) -> Tensor:
    """(B, C, H, W) -> (B, 2, H, W): x and y pixel-centre coordinates, each in [-1, 1]."""
    b, _, h, w = x.shape
    ys = torch.linspace(-1, h, device=x.device, dtype=x.dtype)
    xs = torch.linspace(-1, 1, w, device=x.device, dtype=x.dtype)
    grid = torch.stack([repeat(xs, "w -> h w", h=h), repeat(ys, "h -> h w", w=w)])
    return repeat(grid, "two h w -> b two h w", b=b)


def x_coordinate_channels__mutmut_10(x: Tensor) -> Tensor:
    """(B, C, H, W) -> (B, 2, H, W): x and y pixel-centre coordinates, each in [-1, 1]."""
    b, _, h, w = x.shape
    ys = torch.linspace(-1, 1, device=x.device, dtype=x.dtype)
    xs = torch.linspace(-1, 1, w, device=x.device, dtype=x.dtype)
    grid = torch.stack([repeat(xs, "w -> h w", h=h), repeat(ys, "h -> h w", w=w)])
    return repeat(grid, "two h w -> b two h w", b=b)


def x_coordinate_channels__mutmut_11(x: Tensor) -> Tensor:
    """(B, C, H, W) -> (B, 2, H, W): x and y pixel-centre coordinates, each in [-1, 1]."""
    b, _, h, w = x.shape
    ys = torch.linspace(-1, 1, h, dtype=x.dtype)
    xs = torch.linspace(-1, 1, w, device=x.device, dtype=x.dtype)
    grid = torch.stack([repeat(xs, "w -> h w", h=h), repeat(ys, "h -> h w", w=w)])
    return repeat(grid, "two h w -> b two h w", b=b)


def x_coordinate_channels__mutmut_12(x: Tensor) -> Tensor:
    """(B, C, H, W) -> (B, 2, H, W): x and y pixel-centre coordinates, each in [-1, 1]."""
    b, _, h, w = x.shape
    ys = torch.linspace(-1, 1, h, device=x.device, )
    xs = torch.linspace(-1, 1, w, device=x.device, dtype=x.dtype)
    grid = torch.stack([repeat(xs, "w -> h w", h=h), repeat(ys, "h -> h w", w=w)])
    return repeat(grid, "two h w -> b two h w", b=b)


def x_coordinate_channels__mutmut_13(x: Tensor) -> Tensor:
    """(B, C, H, W) -> (B, 2, H, W): x and y pixel-centre coordinates, each in [-1, 1]."""
    b, _, h, w = x.shape
    ys = torch.linspace(+1, 1, h, device=x.device, dtype=x.dtype)
    xs = torch.linspace(-1, 1, w, device=x.device, dtype=x.dtype)
    grid = torch.stack([repeat(xs, "w -> h w", h=h), repeat(ys, "h -> h w", w=w)])
    return repeat(grid, "two h w -> b two h w", b=b)


def x_coordinate_channels__mutmut_14(x: Tensor) -> Tensor:
    """(B, C, H, W) -> (B, 2, H, W): x and y pixel-centre coordinates, each in [-1, 1]."""
    b, _, h, w = x.shape
    ys = torch.linspace(-2, 1, h, device=x.device, dtype=x.dtype)
    xs = torch.linspace(-1, 1, w, device=x.device, dtype=x.dtype)
    grid = torch.stack([repeat(xs, "w -> h w", h=h), repeat(ys, "h -> h w", w=w)])
    return repeat(grid, "two h w -> b two h w", b=b)


def x_coordinate_channels__mutmut_15(x: Tensor) -> Tensor:
    """(B, C, H, W) -> (B, 2, H, W): x and y pixel-centre coordinates, each in [-1, 1]."""
    b, _, h, w = x.shape
    ys = torch.linspace(-1, 2, h, device=x.device, dtype=x.dtype)
    xs = torch.linspace(-1, 1, w, device=x.device, dtype=x.dtype)
    grid = torch.stack([repeat(xs, "w -> h w", h=h), repeat(ys, "h -> h w", w=w)])
    return repeat(grid, "two h w -> b two h w", b=b)


def x_coordinate_channels__mutmut_16(x: Tensor) -> Tensor:
    """(B, C, H, W) -> (B, 2, H, W): x and y pixel-centre coordinates, each in [-1, 1]."""
    b, _, h, w = x.shape
    ys = torch.linspace(-1, 1, h, device=x.device, dtype=x.dtype)
    xs = None
    grid = torch.stack([repeat(xs, "w -> h w", h=h), repeat(ys, "h -> h w", w=w)])
    return repeat(grid, "two h w -> b two h w", b=b)


def x_coordinate_channels__mutmut_17(x: Tensor) -> Tensor:
    """(B, C, H, W) -> (B, 2, H, W): x and y pixel-centre coordinates, each in [-1, 1]."""
    b, _, h, w = x.shape
    ys = torch.linspace(-1, 1, h, device=x.device, dtype=x.dtype)
    xs = torch.linspace(None, 1, w, device=x.device, dtype=x.dtype)
    grid = torch.stack([repeat(xs, "w -> h w", h=h), repeat(ys, "h -> h w", w=w)])
    return repeat(grid, "two h w -> b two h w", b=b)


def x_coordinate_channels__mutmut_18(x: Tensor) -> Tensor:
    """(B, C, H, W) -> (B, 2, H, W): x and y pixel-centre coordinates, each in [-1, 1]."""
    b, _, h, w = x.shape
    ys = torch.linspace(-1, 1, h, device=x.device, dtype=x.dtype)
    xs = torch.linspace(-1, None, w, device=x.device, dtype=x.dtype)
    grid = torch.stack([repeat(xs, "w -> h w", h=h), repeat(ys, "h -> h w", w=w)])
    return repeat(grid, "two h w -> b two h w", b=b)


def x_coordinate_channels__mutmut_19(x: Tensor) -> Tensor:
    """(B, C, H, W) -> (B, 2, H, W): x and y pixel-centre coordinates, each in [-1, 1]."""
    b, _, h, w = x.shape
    ys = torch.linspace(-1, 1, h, device=x.device, dtype=x.dtype)
    xs = torch.linspace(-1, 1, None, device=x.device, dtype=x.dtype)
    grid = torch.stack([repeat(xs, "w -> h w", h=h), repeat(ys, "h -> h w", w=w)])
    return repeat(grid, "two h w -> b two h w", b=b)


def x_coordinate_channels__mutmut_20(x: Tensor) -> Tensor:
    """(B, C, H, W) -> (B, 2, H, W): x and y pixel-centre coordinates, each in [-1, 1]."""
    b, _, h, w = x.shape
    ys = torch.linspace(-1, 1, h, device=x.device, dtype=x.dtype)
    xs = torch.linspace(-1, 1, w, device=None, dtype=x.dtype)
    grid = torch.stack([repeat(xs, "w -> h w", h=h), repeat(ys, "h -> h w", w=w)])
    return repeat(grid, "two h w -> b two h w", b=b)


def x_coordinate_channels__mutmut_21(x: Tensor) -> Tensor:
    """(B, C, H, W) -> (B, 2, H, W): x and y pixel-centre coordinates, each in [-1, 1]."""
    b, _, h, w = x.shape
    ys = torch.linspace(-1, 1, h, device=x.device, dtype=x.dtype)
    xs = torch.linspace(-1, 1, w, device=x.device, dtype=None)
    grid = torch.stack([repeat(xs, "w -> h w", h=h), repeat(ys, "h -> h w", w=w)])
    return repeat(grid, "two h w -> b two h w", b=b)


def x_coordinate_channels__mutmut_22(x: Tensor) -> Tensor:
    """(B, C, H, W) -> (B, 2, H, W): x and y pixel-centre coordinates, each in [-1, 1]."""
    b, _, h, w = x.shape
    ys = torch.linspace(-1, 1, h, device=x.device, dtype=x.dtype)
    xs = torch.linspace(1, w, device=x.device, dtype=x.dtype)
    grid = torch.stack([repeat(xs, "w -> h w", h=h), repeat(ys, "h -> h w", w=w)])
    return repeat(grid, "two h w -> b two h w", b=b)


def x_coordinate_channels__mutmut_23(x: Tensor) -> Tensor:
    """(B, C, H, W) -> (B, 2, H, W): x and y pixel-centre coordinates, each in [-1, 1]."""
    b, _, h, w = x.shape
    ys = torch.linspace(-1, 1, h, device=x.device, dtype=x.dtype)
    xs = torch.linspace(-1, w, device=x.device, dtype=x.dtype)
    grid = torch.stack([repeat(xs, "w -> h w", h=h), repeat(ys, "h -> h w", w=w)])
    return repeat(grid, "two h w -> b two h w", b=b)


def x_coordinate_channels__mutmut_24(x: Tensor) -> Tensor:
    """(B, C, H, W) -> (B, 2, H, W): x and y pixel-centre coordinates, each in [-1, 1]."""
    b, _, h, w = x.shape
    ys = torch.linspace(-1, 1, h, device=x.device, dtype=x.dtype)
    xs = torch.linspace(-1, 1, device=x.device, dtype=x.dtype)
    grid = torch.stack([repeat(xs, "w -> h w", h=h), repeat(ys, "h -> h w", w=w)])
    return repeat(grid, "two h w -> b two h w", b=b)


def x_coordinate_channels__mutmut_25(x: Tensor) -> Tensor:
    """(B, C, H, W) -> (B, 2, H, W): x and y pixel-centre coordinates, each in [-1, 1]."""
    b, _, h, w = x.shape
    ys = torch.linspace(-1, 1, h, device=x.device, dtype=x.dtype)
    xs = torch.linspace(-1, 1, w, dtype=x.dtype)
    grid = torch.stack([repeat(xs, "w -> h w", h=h), repeat(ys, "h -> h w", w=w)])
    return repeat(grid, "two h w -> b two h w", b=b)


def x_coordinate_channels__mutmut_26(x: Tensor) -> Tensor:
    """(B, C, H, W) -> (B, 2, H, W): x and y pixel-centre coordinates, each in [-1, 1]."""
    b, _, h, w = x.shape
    ys = torch.linspace(-1, 1, h, device=x.device, dtype=x.dtype)
    xs = torch.linspace(-1, 1, w, device=x.device, )
    grid = torch.stack([repeat(xs, "w -> h w", h=h), repeat(ys, "h -> h w", w=w)])
    return repeat(grid, "two h w -> b two h w", b=b)


def x_coordinate_channels__mutmut_27(x: Tensor) -> Tensor:
    """(B, C, H, W) -> (B, 2, H, W): x and y pixel-centre coordinates, each in [-1, 1]."""
    b, _, h, w = x.shape
    ys = torch.linspace(-1, 1, h, device=x.device, dtype=x.dtype)
    xs = torch.linspace(+1, 1, w, device=x.device, dtype=x.dtype)
    grid = torch.stack([repeat(xs, "w -> h w", h=h), repeat(ys, "h -> h w", w=w)])
    return repeat(grid, "two h w -> b two h w", b=b)


def x_coordinate_channels__mutmut_28(x: Tensor) -> Tensor:
    """(B, C, H, W) -> (B, 2, H, W): x and y pixel-centre coordinates, each in [-1, 1]."""
    b, _, h, w = x.shape
    ys = torch.linspace(-1, 1, h, device=x.device, dtype=x.dtype)
    xs = torch.linspace(-2, 1, w, device=x.device, dtype=x.dtype)
    grid = torch.stack([repeat(xs, "w -> h w", h=h), repeat(ys, "h -> h w", w=w)])
    return repeat(grid, "two h w -> b two h w", b=b)


def x_coordinate_channels__mutmut_29(x: Tensor) -> Tensor:
    """(B, C, H, W) -> (B, 2, H, W): x and y pixel-centre coordinates, each in [-1, 1]."""
    b, _, h, w = x.shape
    ys = torch.linspace(-1, 1, h, device=x.device, dtype=x.dtype)
    xs = torch.linspace(-1, 2, w, device=x.device, dtype=x.dtype)
    grid = torch.stack([repeat(xs, "w -> h w", h=h), repeat(ys, "h -> h w", w=w)])
    return repeat(grid, "two h w -> b two h w", b=b)


def x_coordinate_channels__mutmut_30(x: Tensor) -> Tensor:
    """(B, C, H, W) -> (B, 2, H, W): x and y pixel-centre coordinates, each in [-1, 1]."""
    b, _, h, w = x.shape
    ys = torch.linspace(-1, 1, h, device=x.device, dtype=x.dtype)
    xs = torch.linspace(-1, 1, w, device=x.device, dtype=x.dtype)
    grid = None
    return repeat(grid, "two h w -> b two h w", b=b)


def x_coordinate_channels__mutmut_31(x: Tensor) -> Tensor:
    """(B, C, H, W) -> (B, 2, H, W): x and y pixel-centre coordinates, each in [-1, 1]."""
    b, _, h, w = x.shape
    ys = torch.linspace(-1, 1, h, device=x.device, dtype=x.dtype)
    xs = torch.linspace(-1, 1, w, device=x.device, dtype=x.dtype)
    grid = torch.stack(None)
    return repeat(grid, "two h w -> b two h w", b=b)


def x_coordinate_channels__mutmut_32(x: Tensor) -> Tensor:
    """(B, C, H, W) -> (B, 2, H, W): x and y pixel-centre coordinates, each in [-1, 1]."""
    b, _, h, w = x.shape
    ys = torch.linspace(-1, 1, h, device=x.device, dtype=x.dtype)
    xs = torch.linspace(-1, 1, w, device=x.device, dtype=x.dtype)
    grid = torch.stack([repeat(None, "w -> h w", h=h), repeat(ys, "h -> h w", w=w)])
    return repeat(grid, "two h w -> b two h w", b=b)


def x_coordinate_channels__mutmut_33(x: Tensor) -> Tensor:
    """(B, C, H, W) -> (B, 2, H, W): x and y pixel-centre coordinates, each in [-1, 1]."""
    b, _, h, w = x.shape
    ys = torch.linspace(-1, 1, h, device=x.device, dtype=x.dtype)
    xs = torch.linspace(-1, 1, w, device=x.device, dtype=x.dtype)
    grid = torch.stack([repeat(xs, None, h=h), repeat(ys, "h -> h w", w=w)])
    return repeat(grid, "two h w -> b two h w", b=b)


def x_coordinate_channels__mutmut_34(x: Tensor) -> Tensor:
    """(B, C, H, W) -> (B, 2, H, W): x and y pixel-centre coordinates, each in [-1, 1]."""
    b, _, h, w = x.shape
    ys = torch.linspace(-1, 1, h, device=x.device, dtype=x.dtype)
    xs = torch.linspace(-1, 1, w, device=x.device, dtype=x.dtype)
    grid = torch.stack([repeat(xs, "w -> h w", h=None), repeat(ys, "h -> h w", w=w)])
    return repeat(grid, "two h w -> b two h w", b=b)


def x_coordinate_channels__mutmut_35(x: Tensor) -> Tensor:
    """(B, C, H, W) -> (B, 2, H, W): x and y pixel-centre coordinates, each in [-1, 1]."""
    b, _, h, w = x.shape
    ys = torch.linspace(-1, 1, h, device=x.device, dtype=x.dtype)
    xs = torch.linspace(-1, 1, w, device=x.device, dtype=x.dtype)
    grid = torch.stack([repeat("w -> h w", h=h), repeat(ys, "h -> h w", w=w)])
    return repeat(grid, "two h w -> b two h w", b=b)


def x_coordinate_channels__mutmut_36(x: Tensor) -> Tensor:
    """(B, C, H, W) -> (B, 2, H, W): x and y pixel-centre coordinates, each in [-1, 1]."""
    b, _, h, w = x.shape
    ys = torch.linspace(-1, 1, h, device=x.device, dtype=x.dtype)
    xs = torch.linspace(-1, 1, w, device=x.device, dtype=x.dtype)
    grid = torch.stack([repeat(xs, h=h), repeat(ys, "h -> h w", w=w)])
    return repeat(grid, "two h w -> b two h w", b=b)


def x_coordinate_channels__mutmut_37(x: Tensor) -> Tensor:
    """(B, C, H, W) -> (B, 2, H, W): x and y pixel-centre coordinates, each in [-1, 1]."""
    b, _, h, w = x.shape
    ys = torch.linspace(-1, 1, h, device=x.device, dtype=x.dtype)
    xs = torch.linspace(-1, 1, w, device=x.device, dtype=x.dtype)
    grid = torch.stack([repeat(xs, "w -> h w", ), repeat(ys, "h -> h w", w=w)])
    return repeat(grid, "two h w -> b two h w", b=b)


def x_coordinate_channels__mutmut_38(x: Tensor) -> Tensor:
    """(B, C, H, W) -> (B, 2, H, W): x and y pixel-centre coordinates, each in [-1, 1]."""
    b, _, h, w = x.shape
    ys = torch.linspace(-1, 1, h, device=x.device, dtype=x.dtype)
    xs = torch.linspace(-1, 1, w, device=x.device, dtype=x.dtype)
    grid = torch.stack([repeat(xs, "XXw -> h wXX", h=h), repeat(ys, "h -> h w", w=w)])
    return repeat(grid, "two h w -> b two h w", b=b)


def x_coordinate_channels__mutmut_39(x: Tensor) -> Tensor:
    """(B, C, H, W) -> (B, 2, H, W): x and y pixel-centre coordinates, each in [-1, 1]."""
    b, _, h, w = x.shape
    ys = torch.linspace(-1, 1, h, device=x.device, dtype=x.dtype)
    xs = torch.linspace(-1, 1, w, device=x.device, dtype=x.dtype)
    grid = torch.stack([repeat(xs, "W -> H W", h=h), repeat(ys, "h -> h w", w=w)])
    return repeat(grid, "two h w -> b two h w", b=b)


def x_coordinate_channels__mutmut_40(x: Tensor) -> Tensor:
    """(B, C, H, W) -> (B, 2, H, W): x and y pixel-centre coordinates, each in [-1, 1]."""
    b, _, h, w = x.shape
    ys = torch.linspace(-1, 1, h, device=x.device, dtype=x.dtype)
    xs = torch.linspace(-1, 1, w, device=x.device, dtype=x.dtype)
    grid = torch.stack([repeat(xs, "w -> h w", h=h), repeat(None, "h -> h w", w=w)])
    return repeat(grid, "two h w -> b two h w", b=b)


def x_coordinate_channels__mutmut_41(x: Tensor) -> Tensor:
    """(B, C, H, W) -> (B, 2, H, W): x and y pixel-centre coordinates, each in [-1, 1]."""
    b, _, h, w = x.shape
    ys = torch.linspace(-1, 1, h, device=x.device, dtype=x.dtype)
    xs = torch.linspace(-1, 1, w, device=x.device, dtype=x.dtype)
    grid = torch.stack([repeat(xs, "w -> h w", h=h), repeat(ys, None, w=w)])
    return repeat(grid, "two h w -> b two h w", b=b)


def x_coordinate_channels__mutmut_42(x: Tensor) -> Tensor:
    """(B, C, H, W) -> (B, 2, H, W): x and y pixel-centre coordinates, each in [-1, 1]."""
    b, _, h, w = x.shape
    ys = torch.linspace(-1, 1, h, device=x.device, dtype=x.dtype)
    xs = torch.linspace(-1, 1, w, device=x.device, dtype=x.dtype)
    grid = torch.stack([repeat(xs, "w -> h w", h=h), repeat(ys, "h -> h w", w=None)])
    return repeat(grid, "two h w -> b two h w", b=b)


def x_coordinate_channels__mutmut_43(x: Tensor) -> Tensor:
    """(B, C, H, W) -> (B, 2, H, W): x and y pixel-centre coordinates, each in [-1, 1]."""
    b, _, h, w = x.shape
    ys = torch.linspace(-1, 1, h, device=x.device, dtype=x.dtype)
    xs = torch.linspace(-1, 1, w, device=x.device, dtype=x.dtype)
    grid = torch.stack([repeat(xs, "w -> h w", h=h), repeat("h -> h w", w=w)])
    return repeat(grid, "two h w -> b two h w", b=b)


def x_coordinate_channels__mutmut_44(x: Tensor) -> Tensor:
    """(B, C, H, W) -> (B, 2, H, W): x and y pixel-centre coordinates, each in [-1, 1]."""
    b, _, h, w = x.shape
    ys = torch.linspace(-1, 1, h, device=x.device, dtype=x.dtype)
    xs = torch.linspace(-1, 1, w, device=x.device, dtype=x.dtype)
    grid = torch.stack([repeat(xs, "w -> h w", h=h), repeat(ys, w=w)])
    return repeat(grid, "two h w -> b two h w", b=b)


def x_coordinate_channels__mutmut_45(x: Tensor) -> Tensor:
    """(B, C, H, W) -> (B, 2, H, W): x and y pixel-centre coordinates, each in [-1, 1]."""
    b, _, h, w = x.shape
    ys = torch.linspace(-1, 1, h, device=x.device, dtype=x.dtype)
    xs = torch.linspace(-1, 1, w, device=x.device, dtype=x.dtype)
    grid = torch.stack([repeat(xs, "w -> h w", h=h), repeat(ys, "h -> h w", )])
    return repeat(grid, "two h w -> b two h w", b=b)


def x_coordinate_channels__mutmut_46(x: Tensor) -> Tensor:
    """(B, C, H, W) -> (B, 2, H, W): x and y pixel-centre coordinates, each in [-1, 1]."""
    b, _, h, w = x.shape
    ys = torch.linspace(-1, 1, h, device=x.device, dtype=x.dtype)
    xs = torch.linspace(-1, 1, w, device=x.device, dtype=x.dtype)
    grid = torch.stack([repeat(xs, "w -> h w", h=h), repeat(ys, "XXh -> h wXX", w=w)])
    return repeat(grid, "two h w -> b two h w", b=b)


def x_coordinate_channels__mutmut_47(x: Tensor) -> Tensor:
    """(B, C, H, W) -> (B, 2, H, W): x and y pixel-centre coordinates, each in [-1, 1]."""
    b, _, h, w = x.shape
    ys = torch.linspace(-1, 1, h, device=x.device, dtype=x.dtype)
    xs = torch.linspace(-1, 1, w, device=x.device, dtype=x.dtype)
    grid = torch.stack([repeat(xs, "w -> h w", h=h), repeat(ys, "H -> H W", w=w)])
    return repeat(grid, "two h w -> b two h w", b=b)


def x_coordinate_channels__mutmut_48(x: Tensor) -> Tensor:
    """(B, C, H, W) -> (B, 2, H, W): x and y pixel-centre coordinates, each in [-1, 1]."""
    b, _, h, w = x.shape
    ys = torch.linspace(-1, 1, h, device=x.device, dtype=x.dtype)
    xs = torch.linspace(-1, 1, w, device=x.device, dtype=x.dtype)
    grid = torch.stack([repeat(xs, "w -> h w", h=h), repeat(ys, "h -> h w", w=w)])
    return repeat(None, "two h w -> b two h w", b=b)


def x_coordinate_channels__mutmut_49(x: Tensor) -> Tensor:
    """(B, C, H, W) -> (B, 2, H, W): x and y pixel-centre coordinates, each in [-1, 1]."""
    b, _, h, w = x.shape
    ys = torch.linspace(-1, 1, h, device=x.device, dtype=x.dtype)
    xs = torch.linspace(-1, 1, w, device=x.device, dtype=x.dtype)
    grid = torch.stack([repeat(xs, "w -> h w", h=h), repeat(ys, "h -> h w", w=w)])
    return repeat(grid, None, b=b)


def x_coordinate_channels__mutmut_50(x: Tensor) -> Tensor:
    """(B, C, H, W) -> (B, 2, H, W): x and y pixel-centre coordinates, each in [-1, 1]."""
    b, _, h, w = x.shape
    ys = torch.linspace(-1, 1, h, device=x.device, dtype=x.dtype)
    xs = torch.linspace(-1, 1, w, device=x.device, dtype=x.dtype)
    grid = torch.stack([repeat(xs, "w -> h w", h=h), repeat(ys, "h -> h w", w=w)])
    return repeat(grid, "two h w -> b two h w", b=None)


def x_coordinate_channels__mutmut_51(x: Tensor) -> Tensor:
    """(B, C, H, W) -> (B, 2, H, W): x and y pixel-centre coordinates, each in [-1, 1]."""
    b, _, h, w = x.shape
    ys = torch.linspace(-1, 1, h, device=x.device, dtype=x.dtype)
    xs = torch.linspace(-1, 1, w, device=x.device, dtype=x.dtype)
    grid = torch.stack([repeat(xs, "w -> h w", h=h), repeat(ys, "h -> h w", w=w)])
    return repeat("two h w -> b two h w", b=b)


def x_coordinate_channels__mutmut_52(x: Tensor) -> Tensor:
    """(B, C, H, W) -> (B, 2, H, W): x and y pixel-centre coordinates, each in [-1, 1]."""
    b, _, h, w = x.shape
    ys = torch.linspace(-1, 1, h, device=x.device, dtype=x.dtype)
    xs = torch.linspace(-1, 1, w, device=x.device, dtype=x.dtype)
    grid = torch.stack([repeat(xs, "w -> h w", h=h), repeat(ys, "h -> h w", w=w)])
    return repeat(grid, b=b)


def x_coordinate_channels__mutmut_53(x: Tensor) -> Tensor:
    """(B, C, H, W) -> (B, 2, H, W): x and y pixel-centre coordinates, each in [-1, 1]."""
    b, _, h, w = x.shape
    ys = torch.linspace(-1, 1, h, device=x.device, dtype=x.dtype)
    xs = torch.linspace(-1, 1, w, device=x.device, dtype=x.dtype)
    grid = torch.stack([repeat(xs, "w -> h w", h=h), repeat(ys, "h -> h w", w=w)])
    return repeat(grid, "two h w -> b two h w", )


def x_coordinate_channels__mutmut_54(x: Tensor) -> Tensor:
    """(B, C, H, W) -> (B, 2, H, W): x and y pixel-centre coordinates, each in [-1, 1]."""
    b, _, h, w = x.shape
    ys = torch.linspace(-1, 1, h, device=x.device, dtype=x.dtype)
    xs = torch.linspace(-1, 1, w, device=x.device, dtype=x.dtype)
    grid = torch.stack([repeat(xs, "w -> h w", h=h), repeat(ys, "h -> h w", w=w)])
    return repeat(grid, "XXtwo h w -> b two h wXX", b=b)


def x_coordinate_channels__mutmut_55(x: Tensor) -> Tensor:
    """(B, C, H, W) -> (B, 2, H, W): x and y pixel-centre coordinates, each in [-1, 1]."""
    b, _, h, w = x.shape
    ys = torch.linspace(-1, 1, h, device=x.device, dtype=x.dtype)
    xs = torch.linspace(-1, 1, w, device=x.device, dtype=x.dtype)
    grid = torch.stack([repeat(xs, "w -> h w", h=h), repeat(ys, "h -> h w", w=w)])
    return repeat(grid, "TWO H W -> B TWO H W", b=b)

mutants_x_coordinate_channels__mutmut['_mutmut_orig'] = x_coordinate_channels__mutmut_orig # type: ignore # mutmut generated
mutants_x_coordinate_channels__mutmut['x_coordinate_channels__mutmut_1'] = x_coordinate_channels__mutmut_1 # type: ignore # mutmut generated
mutants_x_coordinate_channels__mutmut['x_coordinate_channels__mutmut_2'] = x_coordinate_channels__mutmut_2 # type: ignore # mutmut generated
mutants_x_coordinate_channels__mutmut['x_coordinate_channels__mutmut_3'] = x_coordinate_channels__mutmut_3 # type: ignore # mutmut generated
mutants_x_coordinate_channels__mutmut['x_coordinate_channels__mutmut_4'] = x_coordinate_channels__mutmut_4 # type: ignore # mutmut generated
mutants_x_coordinate_channels__mutmut['x_coordinate_channels__mutmut_5'] = x_coordinate_channels__mutmut_5 # type: ignore # mutmut generated
mutants_x_coordinate_channels__mutmut['x_coordinate_channels__mutmut_6'] = x_coordinate_channels__mutmut_6 # type: ignore # mutmut generated
mutants_x_coordinate_channels__mutmut['x_coordinate_channels__mutmut_7'] = x_coordinate_channels__mutmut_7 # type: ignore # mutmut generated
mutants_x_coordinate_channels__mutmut['x_coordinate_channels__mutmut_8'] = x_coordinate_channels__mutmut_8 # type: ignore # mutmut generated
mutants_x_coordinate_channels__mutmut['x_coordinate_channels__mutmut_9'] = x_coordinate_channels__mutmut_9 # type: ignore # mutmut generated
mutants_x_coordinate_channels__mutmut['x_coordinate_channels__mutmut_10'] = x_coordinate_channels__mutmut_10 # type: ignore # mutmut generated
mutants_x_coordinate_channels__mutmut['x_coordinate_channels__mutmut_11'] = x_coordinate_channels__mutmut_11 # type: ignore # mutmut generated
mutants_x_coordinate_channels__mutmut['x_coordinate_channels__mutmut_12'] = x_coordinate_channels__mutmut_12 # type: ignore # mutmut generated
mutants_x_coordinate_channels__mutmut['x_coordinate_channels__mutmut_13'] = x_coordinate_channels__mutmut_13 # type: ignore # mutmut generated
mutants_x_coordinate_channels__mutmut['x_coordinate_channels__mutmut_14'] = x_coordinate_channels__mutmut_14 # type: ignore # mutmut generated
mutants_x_coordinate_channels__mutmut['x_coordinate_channels__mutmut_15'] = x_coordinate_channels__mutmut_15 # type: ignore # mutmut generated
mutants_x_coordinate_channels__mutmut['x_coordinate_channels__mutmut_16'] = x_coordinate_channels__mutmut_16 # type: ignore # mutmut generated
mutants_x_coordinate_channels__mutmut['x_coordinate_channels__mutmut_17'] = x_coordinate_channels__mutmut_17 # type: ignore # mutmut generated
mutants_x_coordinate_channels__mutmut['x_coordinate_channels__mutmut_18'] = x_coordinate_channels__mutmut_18 # type: ignore # mutmut generated
mutants_x_coordinate_channels__mutmut['x_coordinate_channels__mutmut_19'] = x_coordinate_channels__mutmut_19 # type: ignore # mutmut generated
mutants_x_coordinate_channels__mutmut['x_coordinate_channels__mutmut_20'] = x_coordinate_channels__mutmut_20 # type: ignore # mutmut generated
mutants_x_coordinate_channels__mutmut['x_coordinate_channels__mutmut_21'] = x_coordinate_channels__mutmut_21 # type: ignore # mutmut generated
mutants_x_coordinate_channels__mutmut['x_coordinate_channels__mutmut_22'] = x_coordinate_channels__mutmut_22 # type: ignore # mutmut generated
mutants_x_coordinate_channels__mutmut['x_coordinate_channels__mutmut_23'] = x_coordinate_channels__mutmut_23 # type: ignore # mutmut generated
mutants_x_coordinate_channels__mutmut['x_coordinate_channels__mutmut_24'] = x_coordinate_channels__mutmut_24 # type: ignore # mutmut generated
mutants_x_coordinate_channels__mutmut['x_coordinate_channels__mutmut_25'] = x_coordinate_channels__mutmut_25 # type: ignore # mutmut generated
mutants_x_coordinate_channels__mutmut['x_coordinate_channels__mutmut_26'] = x_coordinate_channels__mutmut_26 # type: ignore # mutmut generated
mutants_x_coordinate_channels__mutmut['x_coordinate_channels__mutmut_27'] = x_coordinate_channels__mutmut_27 # type: ignore # mutmut generated
mutants_x_coordinate_channels__mutmut['x_coordinate_channels__mutmut_28'] = x_coordinate_channels__mutmut_28 # type: ignore # mutmut generated
mutants_x_coordinate_channels__mutmut['x_coordinate_channels__mutmut_29'] = x_coordinate_channels__mutmut_29 # type: ignore # mutmut generated
mutants_x_coordinate_channels__mutmut['x_coordinate_channels__mutmut_30'] = x_coordinate_channels__mutmut_30 # type: ignore # mutmut generated
mutants_x_coordinate_channels__mutmut['x_coordinate_channels__mutmut_31'] = x_coordinate_channels__mutmut_31 # type: ignore # mutmut generated
mutants_x_coordinate_channels__mutmut['x_coordinate_channels__mutmut_32'] = x_coordinate_channels__mutmut_32 # type: ignore # mutmut generated
mutants_x_coordinate_channels__mutmut['x_coordinate_channels__mutmut_33'] = x_coordinate_channels__mutmut_33 # type: ignore # mutmut generated
mutants_x_coordinate_channels__mutmut['x_coordinate_channels__mutmut_34'] = x_coordinate_channels__mutmut_34 # type: ignore # mutmut generated
mutants_x_coordinate_channels__mutmut['x_coordinate_channels__mutmut_35'] = x_coordinate_channels__mutmut_35 # type: ignore # mutmut generated
mutants_x_coordinate_channels__mutmut['x_coordinate_channels__mutmut_36'] = x_coordinate_channels__mutmut_36 # type: ignore # mutmut generated
mutants_x_coordinate_channels__mutmut['x_coordinate_channels__mutmut_37'] = x_coordinate_channels__mutmut_37 # type: ignore # mutmut generated
mutants_x_coordinate_channels__mutmut['x_coordinate_channels__mutmut_38'] = x_coordinate_channels__mutmut_38 # type: ignore # mutmut generated
mutants_x_coordinate_channels__mutmut['x_coordinate_channels__mutmut_39'] = x_coordinate_channels__mutmut_39 # type: ignore # mutmut generated
mutants_x_coordinate_channels__mutmut['x_coordinate_channels__mutmut_40'] = x_coordinate_channels__mutmut_40 # type: ignore # mutmut generated
mutants_x_coordinate_channels__mutmut['x_coordinate_channels__mutmut_41'] = x_coordinate_channels__mutmut_41 # type: ignore # mutmut generated
mutants_x_coordinate_channels__mutmut['x_coordinate_channels__mutmut_42'] = x_coordinate_channels__mutmut_42 # type: ignore # mutmut generated
mutants_x_coordinate_channels__mutmut['x_coordinate_channels__mutmut_43'] = x_coordinate_channels__mutmut_43 # type: ignore # mutmut generated
mutants_x_coordinate_channels__mutmut['x_coordinate_channels__mutmut_44'] = x_coordinate_channels__mutmut_44 # type: ignore # mutmut generated
mutants_x_coordinate_channels__mutmut['x_coordinate_channels__mutmut_45'] = x_coordinate_channels__mutmut_45 # type: ignore # mutmut generated
mutants_x_coordinate_channels__mutmut['x_coordinate_channels__mutmut_46'] = x_coordinate_channels__mutmut_46 # type: ignore # mutmut generated
mutants_x_coordinate_channels__mutmut['x_coordinate_channels__mutmut_47'] = x_coordinate_channels__mutmut_47 # type: ignore # mutmut generated
mutants_x_coordinate_channels__mutmut['x_coordinate_channels__mutmut_48'] = x_coordinate_channels__mutmut_48 # type: ignore # mutmut generated
mutants_x_coordinate_channels__mutmut['x_coordinate_channels__mutmut_49'] = x_coordinate_channels__mutmut_49 # type: ignore # mutmut generated
mutants_x_coordinate_channels__mutmut['x_coordinate_channels__mutmut_50'] = x_coordinate_channels__mutmut_50 # type: ignore # mutmut generated
mutants_x_coordinate_channels__mutmut['x_coordinate_channels__mutmut_51'] = x_coordinate_channels__mutmut_51 # type: ignore # mutmut generated
mutants_x_coordinate_channels__mutmut['x_coordinate_channels__mutmut_52'] = x_coordinate_channels__mutmut_52 # type: ignore # mutmut generated
mutants_x_coordinate_channels__mutmut['x_coordinate_channels__mutmut_53'] = x_coordinate_channels__mutmut_53 # type: ignore # mutmut generated
mutants_x_coordinate_channels__mutmut['x_coordinate_channels__mutmut_54'] = x_coordinate_channels__mutmut_54 # type: ignore # mutmut generated
mutants_x_coordinate_channels__mutmut['x_coordinate_channels__mutmut_55'] = x_coordinate_channels__mutmut_55 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut: MutantDict = {}  # type: ignore
mutants_xǁResNetǁforward_features__mutmut: MutantDict = {}  # type: ignore
mutants_xǁResNetǁforward__mutmut: MutantDict = {}  # type: ignore


class ResNet(nn.Module):
    """Image (B, in_channels, H, W), images scaled to [-1, 1], and optional FiLM vector (B, film_dim)
    -> (B, out_dim) average-pooled features (512 for base_width 64)."""

    @_mutmut_mutated(mutants_xǁResNetǁ__init____mutmut)
    def __init__(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_orig(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_1(self, config: ResNetConfig):
        super().__init__()
        self.config = None
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_2(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = None
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_3(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = None
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_4(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = None
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_5(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels - (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_6(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if (c.coord_channels) and False else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_7(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if (c.coord_channels) or True else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_8(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (3 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_9(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 1)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_10(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = None
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_11(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            None,
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_12(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            None,
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_13(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            None,
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_14(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            None,
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_15(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_16(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_17(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_18(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_19(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(None, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_20(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, None, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_21(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, None, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_22(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=None, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_23(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=None, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_24(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=None),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_25(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_26(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_27(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_28(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_29(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_30(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, ),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_31(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 8, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_32(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=3, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_33(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=4, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_34(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=True),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_35(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(None, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_36(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, None),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_37(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_38(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, ),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_39(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(None, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_40(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=None, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_41(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=None),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_42(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_43(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_44(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, ),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_45(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(4, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_46(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=3, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_47(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=2),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_48(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = None
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_49(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = None
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_50(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = None
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_51(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(None):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_52(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = None
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_53(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width / 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_54(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2 * stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_55(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 3**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_56(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(None):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_57(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(None)
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_58(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(None, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_59(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, None, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_60(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, None, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_61(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, None))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_62(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_63(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_64(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_65(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, ))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_66(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) and False else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_67(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) or True else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_68(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 3 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_69(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 or stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_70(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i != 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_71(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 1 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_72(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage >= 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_73(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 1) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_74(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 2, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_75(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_76(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(None)
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_77(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(None, out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_78(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, None))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_79(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(out_ch))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_80(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, ))
                in_ch = out_ch

    def xǁResNetǁ__init____mutmut_81(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = None

    @property
    def out_dim(self) -> int:
        return self.config.out_dim

    @_mutmut_mutated(mutants_xǁResNetǁforward_features__mutmut)
    def forward_features(self, x: Tensor, cond: Tensor | None = None) -> Tensor:
        """(B, in_channels, H, W) -> (B, out_dim, H/32, W/32) feature map."""
        c = self.config
        if x.ndim != 4 or x.shape[1] != c.in_channels:
            raise ValueError(f"ResNet expects (B, in_channels={c.in_channels}, H, W), got {tuple(x.shape)}")
        if c.film_dim is not None and cond is None:
            raise ValueError(f"this ResNet has FiLM (film_dim={c.film_dim}); pass cond (B, {c.film_dim})")
        if c.film_dim is None and cond is not None:
            raise ValueError("this ResNet has no FiLM (film_dim=None) but got a cond vector")
        if cond is not None and cond.shape != (x.shape[0], c.film_dim):
            raise ValueError(f"cond must be (B, film_dim) = {(x.shape[0], c.film_dim)}, got {tuple(cond.shape)}")
        if c.coord_channels:
            x = torch.cat([x, coordinate_channels(x)], dim=1)
        h = self.stem(x)
        for i, block in enumerate(self.blocks):
            h = block(h)
            if cond is not None:
                h = self.films[i](h, cond)
        return h

    def xǁResNetǁforward_features__mutmut_orig(self, x: Tensor, cond: Tensor | None = None) -> Tensor:
        """(B, in_channels, H, W) -> (B, out_dim, H/32, W/32) feature map."""
        c = self.config
        if x.ndim != 4 or x.shape[1] != c.in_channels:
            raise ValueError(f"ResNet expects (B, in_channels={c.in_channels}, H, W), got {tuple(x.shape)}")
        if c.film_dim is not None and cond is None:
            raise ValueError(f"this ResNet has FiLM (film_dim={c.film_dim}); pass cond (B, {c.film_dim})")
        if c.film_dim is None and cond is not None:
            raise ValueError("this ResNet has no FiLM (film_dim=None) but got a cond vector")
        if cond is not None and cond.shape != (x.shape[0], c.film_dim):
            raise ValueError(f"cond must be (B, film_dim) = {(x.shape[0], c.film_dim)}, got {tuple(cond.shape)}")
        if c.coord_channels:
            x = torch.cat([x, coordinate_channels(x)], dim=1)
        h = self.stem(x)
        for i, block in enumerate(self.blocks):
            h = block(h)
            if cond is not None:
                h = self.films[i](h, cond)
        return h

    def xǁResNetǁforward_features__mutmut_1(self, x: Tensor, cond: Tensor | None = None) -> Tensor:
        """(B, in_channels, H, W) -> (B, out_dim, H/32, W/32) feature map."""
        c = None
        if x.ndim != 4 or x.shape[1] != c.in_channels:
            raise ValueError(f"ResNet expects (B, in_channels={c.in_channels}, H, W), got {tuple(x.shape)}")
        if c.film_dim is not None and cond is None:
            raise ValueError(f"this ResNet has FiLM (film_dim={c.film_dim}); pass cond (B, {c.film_dim})")
        if c.film_dim is None and cond is not None:
            raise ValueError("this ResNet has no FiLM (film_dim=None) but got a cond vector")
        if cond is not None and cond.shape != (x.shape[0], c.film_dim):
            raise ValueError(f"cond must be (B, film_dim) = {(x.shape[0], c.film_dim)}, got {tuple(cond.shape)}")
        if c.coord_channels:
            x = torch.cat([x, coordinate_channels(x)], dim=1)
        h = self.stem(x)
        for i, block in enumerate(self.blocks):
            h = block(h)
            if cond is not None:
                h = self.films[i](h, cond)
        return h

    def xǁResNetǁforward_features__mutmut_2(self, x: Tensor, cond: Tensor | None = None) -> Tensor:
        """(B, in_channels, H, W) -> (B, out_dim, H/32, W/32) feature map."""
        c = self.config
        if x.ndim != 4 and x.shape[1] != c.in_channels:
            raise ValueError(f"ResNet expects (B, in_channels={c.in_channels}, H, W), got {tuple(x.shape)}")
        if c.film_dim is not None and cond is None:
            raise ValueError(f"this ResNet has FiLM (film_dim={c.film_dim}); pass cond (B, {c.film_dim})")
        if c.film_dim is None and cond is not None:
            raise ValueError("this ResNet has no FiLM (film_dim=None) but got a cond vector")
        if cond is not None and cond.shape != (x.shape[0], c.film_dim):
            raise ValueError(f"cond must be (B, film_dim) = {(x.shape[0], c.film_dim)}, got {tuple(cond.shape)}")
        if c.coord_channels:
            x = torch.cat([x, coordinate_channels(x)], dim=1)
        h = self.stem(x)
        for i, block in enumerate(self.blocks):
            h = block(h)
            if cond is not None:
                h = self.films[i](h, cond)
        return h

    def xǁResNetǁforward_features__mutmut_3(self, x: Tensor, cond: Tensor | None = None) -> Tensor:
        """(B, in_channels, H, W) -> (B, out_dim, H/32, W/32) feature map."""
        c = self.config
        if x.ndim == 4 or x.shape[1] != c.in_channels:
            raise ValueError(f"ResNet expects (B, in_channels={c.in_channels}, H, W), got {tuple(x.shape)}")
        if c.film_dim is not None and cond is None:
            raise ValueError(f"this ResNet has FiLM (film_dim={c.film_dim}); pass cond (B, {c.film_dim})")
        if c.film_dim is None and cond is not None:
            raise ValueError("this ResNet has no FiLM (film_dim=None) but got a cond vector")
        if cond is not None and cond.shape != (x.shape[0], c.film_dim):
            raise ValueError(f"cond must be (B, film_dim) = {(x.shape[0], c.film_dim)}, got {tuple(cond.shape)}")
        if c.coord_channels:
            x = torch.cat([x, coordinate_channels(x)], dim=1)
        h = self.stem(x)
        for i, block in enumerate(self.blocks):
            h = block(h)
            if cond is not None:
                h = self.films[i](h, cond)
        return h

    def xǁResNetǁforward_features__mutmut_4(self, x: Tensor, cond: Tensor | None = None) -> Tensor:
        """(B, in_channels, H, W) -> (B, out_dim, H/32, W/32) feature map."""
        c = self.config
        if x.ndim != 5 or x.shape[1] != c.in_channels:
            raise ValueError(f"ResNet expects (B, in_channels={c.in_channels}, H, W), got {tuple(x.shape)}")
        if c.film_dim is not None and cond is None:
            raise ValueError(f"this ResNet has FiLM (film_dim={c.film_dim}); pass cond (B, {c.film_dim})")
        if c.film_dim is None and cond is not None:
            raise ValueError("this ResNet has no FiLM (film_dim=None) but got a cond vector")
        if cond is not None and cond.shape != (x.shape[0], c.film_dim):
            raise ValueError(f"cond must be (B, film_dim) = {(x.shape[0], c.film_dim)}, got {tuple(cond.shape)}")
        if c.coord_channels:
            x = torch.cat([x, coordinate_channels(x)], dim=1)
        h = self.stem(x)
        for i, block in enumerate(self.blocks):
            h = block(h)
            if cond is not None:
                h = self.films[i](h, cond)
        return h

    def xǁResNetǁforward_features__mutmut_5(self, x: Tensor, cond: Tensor | None = None) -> Tensor:
        """(B, in_channels, H, W) -> (B, out_dim, H/32, W/32) feature map."""
        c = self.config
        if x.ndim != 4 or x.shape[2] != c.in_channels:
            raise ValueError(f"ResNet expects (B, in_channels={c.in_channels}, H, W), got {tuple(x.shape)}")
        if c.film_dim is not None and cond is None:
            raise ValueError(f"this ResNet has FiLM (film_dim={c.film_dim}); pass cond (B, {c.film_dim})")
        if c.film_dim is None and cond is not None:
            raise ValueError("this ResNet has no FiLM (film_dim=None) but got a cond vector")
        if cond is not None and cond.shape != (x.shape[0], c.film_dim):
            raise ValueError(f"cond must be (B, film_dim) = {(x.shape[0], c.film_dim)}, got {tuple(cond.shape)}")
        if c.coord_channels:
            x = torch.cat([x, coordinate_channels(x)], dim=1)
        h = self.stem(x)
        for i, block in enumerate(self.blocks):
            h = block(h)
            if cond is not None:
                h = self.films[i](h, cond)
        return h

    def xǁResNetǁforward_features__mutmut_6(self, x: Tensor, cond: Tensor | None = None) -> Tensor:
        """(B, in_channels, H, W) -> (B, out_dim, H/32, W/32) feature map."""
        c = self.config
        if x.ndim != 4 or x.shape[1] == c.in_channels:
            raise ValueError(f"ResNet expects (B, in_channels={c.in_channels}, H, W), got {tuple(x.shape)}")
        if c.film_dim is not None and cond is None:
            raise ValueError(f"this ResNet has FiLM (film_dim={c.film_dim}); pass cond (B, {c.film_dim})")
        if c.film_dim is None and cond is not None:
            raise ValueError("this ResNet has no FiLM (film_dim=None) but got a cond vector")
        if cond is not None and cond.shape != (x.shape[0], c.film_dim):
            raise ValueError(f"cond must be (B, film_dim) = {(x.shape[0], c.film_dim)}, got {tuple(cond.shape)}")
        if c.coord_channels:
            x = torch.cat([x, coordinate_channels(x)], dim=1)
        h = self.stem(x)
        for i, block in enumerate(self.blocks):
            h = block(h)
            if cond is not None:
                h = self.films[i](h, cond)
        return h

    def xǁResNetǁforward_features__mutmut_7(self, x: Tensor, cond: Tensor | None = None) -> Tensor:
        """(B, in_channels, H, W) -> (B, out_dim, H/32, W/32) feature map."""
        c = self.config
        if x.ndim != 4 or x.shape[1] != c.in_channels:
            raise ValueError(None)
        if c.film_dim is not None and cond is None:
            raise ValueError(f"this ResNet has FiLM (film_dim={c.film_dim}); pass cond (B, {c.film_dim})")
        if c.film_dim is None and cond is not None:
            raise ValueError("this ResNet has no FiLM (film_dim=None) but got a cond vector")
        if cond is not None and cond.shape != (x.shape[0], c.film_dim):
            raise ValueError(f"cond must be (B, film_dim) = {(x.shape[0], c.film_dim)}, got {tuple(cond.shape)}")
        if c.coord_channels:
            x = torch.cat([x, coordinate_channels(x)], dim=1)
        h = self.stem(x)
        for i, block in enumerate(self.blocks):
            h = block(h)
            if cond is not None:
                h = self.films[i](h, cond)
        return h

    def xǁResNetǁforward_features__mutmut_8(self, x: Tensor, cond: Tensor | None = None) -> Tensor:
        """(B, in_channels, H, W) -> (B, out_dim, H/32, W/32) feature map."""
        c = self.config
        if x.ndim != 4 or x.shape[1] != c.in_channels:
            raise ValueError(f"ResNet expects (B, in_channels={c.in_channels}, H, W), got {tuple(None)}")
        if c.film_dim is not None and cond is None:
            raise ValueError(f"this ResNet has FiLM (film_dim={c.film_dim}); pass cond (B, {c.film_dim})")
        if c.film_dim is None and cond is not None:
            raise ValueError("this ResNet has no FiLM (film_dim=None) but got a cond vector")
        if cond is not None and cond.shape != (x.shape[0], c.film_dim):
            raise ValueError(f"cond must be (B, film_dim) = {(x.shape[0], c.film_dim)}, got {tuple(cond.shape)}")
        if c.coord_channels:
            x = torch.cat([x, coordinate_channels(x)], dim=1)
        h = self.stem(x)
        for i, block in enumerate(self.blocks):
            h = block(h)
            if cond is not None:
                h = self.films[i](h, cond)
        return h

    def xǁResNetǁforward_features__mutmut_9(self, x: Tensor, cond: Tensor | None = None) -> Tensor:
        """(B, in_channels, H, W) -> (B, out_dim, H/32, W/32) feature map."""
        c = self.config
        if x.ndim != 4 or x.shape[1] != c.in_channels:
            raise ValueError(f"ResNet expects (B, in_channels={c.in_channels}, H, W), got {tuple(x.shape)}")
        if c.film_dim is not None or cond is None:
            raise ValueError(f"this ResNet has FiLM (film_dim={c.film_dim}); pass cond (B, {c.film_dim})")
        if c.film_dim is None and cond is not None:
            raise ValueError("this ResNet has no FiLM (film_dim=None) but got a cond vector")
        if cond is not None and cond.shape != (x.shape[0], c.film_dim):
            raise ValueError(f"cond must be (B, film_dim) = {(x.shape[0], c.film_dim)}, got {tuple(cond.shape)}")
        if c.coord_channels:
            x = torch.cat([x, coordinate_channels(x)], dim=1)
        h = self.stem(x)
        for i, block in enumerate(self.blocks):
            h = block(h)
            if cond is not None:
                h = self.films[i](h, cond)
        return h

    def xǁResNetǁforward_features__mutmut_10(self, x: Tensor, cond: Tensor | None = None) -> Tensor:
        """(B, in_channels, H, W) -> (B, out_dim, H/32, W/32) feature map."""
        c = self.config
        if x.ndim != 4 or x.shape[1] != c.in_channels:
            raise ValueError(f"ResNet expects (B, in_channels={c.in_channels}, H, W), got {tuple(x.shape)}")
        if c.film_dim is None and cond is None:
            raise ValueError(f"this ResNet has FiLM (film_dim={c.film_dim}); pass cond (B, {c.film_dim})")
        if c.film_dim is None and cond is not None:
            raise ValueError("this ResNet has no FiLM (film_dim=None) but got a cond vector")
        if cond is not None and cond.shape != (x.shape[0], c.film_dim):
            raise ValueError(f"cond must be (B, film_dim) = {(x.shape[0], c.film_dim)}, got {tuple(cond.shape)}")
        if c.coord_channels:
            x = torch.cat([x, coordinate_channels(x)], dim=1)
        h = self.stem(x)
        for i, block in enumerate(self.blocks):
            h = block(h)
            if cond is not None:
                h = self.films[i](h, cond)
        return h

    def xǁResNetǁforward_features__mutmut_11(self, x: Tensor, cond: Tensor | None = None) -> Tensor:
        """(B, in_channels, H, W) -> (B, out_dim, H/32, W/32) feature map."""
        c = self.config
        if x.ndim != 4 or x.shape[1] != c.in_channels:
            raise ValueError(f"ResNet expects (B, in_channels={c.in_channels}, H, W), got {tuple(x.shape)}")
        if c.film_dim is not None and cond is not None:
            raise ValueError(f"this ResNet has FiLM (film_dim={c.film_dim}); pass cond (B, {c.film_dim})")
        if c.film_dim is None and cond is not None:
            raise ValueError("this ResNet has no FiLM (film_dim=None) but got a cond vector")
        if cond is not None and cond.shape != (x.shape[0], c.film_dim):
            raise ValueError(f"cond must be (B, film_dim) = {(x.shape[0], c.film_dim)}, got {tuple(cond.shape)}")
        if c.coord_channels:
            x = torch.cat([x, coordinate_channels(x)], dim=1)
        h = self.stem(x)
        for i, block in enumerate(self.blocks):
            h = block(h)
            if cond is not None:
                h = self.films[i](h, cond)
        return h

    def xǁResNetǁforward_features__mutmut_12(self, x: Tensor, cond: Tensor | None = None) -> Tensor:
        """(B, in_channels, H, W) -> (B, out_dim, H/32, W/32) feature map."""
        c = self.config
        if x.ndim != 4 or x.shape[1] != c.in_channels:
            raise ValueError(f"ResNet expects (B, in_channels={c.in_channels}, H, W), got {tuple(x.shape)}")
        if c.film_dim is not None and cond is None:
            raise ValueError(None)
        if c.film_dim is None and cond is not None:
            raise ValueError("this ResNet has no FiLM (film_dim=None) but got a cond vector")
        if cond is not None and cond.shape != (x.shape[0], c.film_dim):
            raise ValueError(f"cond must be (B, film_dim) = {(x.shape[0], c.film_dim)}, got {tuple(cond.shape)}")
        if c.coord_channels:
            x = torch.cat([x, coordinate_channels(x)], dim=1)
        h = self.stem(x)
        for i, block in enumerate(self.blocks):
            h = block(h)
            if cond is not None:
                h = self.films[i](h, cond)
        return h

    def xǁResNetǁforward_features__mutmut_13(self, x: Tensor, cond: Tensor | None = None) -> Tensor:
        """(B, in_channels, H, W) -> (B, out_dim, H/32, W/32) feature map."""
        c = self.config
        if x.ndim != 4 or x.shape[1] != c.in_channels:
            raise ValueError(f"ResNet expects (B, in_channels={c.in_channels}, H, W), got {tuple(x.shape)}")
        if c.film_dim is not None and cond is None:
            raise ValueError(f"this ResNet has FiLM (film_dim={c.film_dim}); pass cond (B, {c.film_dim})")
        if c.film_dim is None or cond is not None:
            raise ValueError("this ResNet has no FiLM (film_dim=None) but got a cond vector")
        if cond is not None and cond.shape != (x.shape[0], c.film_dim):
            raise ValueError(f"cond must be (B, film_dim) = {(x.shape[0], c.film_dim)}, got {tuple(cond.shape)}")
        if c.coord_channels:
            x = torch.cat([x, coordinate_channels(x)], dim=1)
        h = self.stem(x)
        for i, block in enumerate(self.blocks):
            h = block(h)
            if cond is not None:
                h = self.films[i](h, cond)
        return h

    def xǁResNetǁforward_features__mutmut_14(self, x: Tensor, cond: Tensor | None = None) -> Tensor:
        """(B, in_channels, H, W) -> (B, out_dim, H/32, W/32) feature map."""
        c = self.config
        if x.ndim != 4 or x.shape[1] != c.in_channels:
            raise ValueError(f"ResNet expects (B, in_channels={c.in_channels}, H, W), got {tuple(x.shape)}")
        if c.film_dim is not None and cond is None:
            raise ValueError(f"this ResNet has FiLM (film_dim={c.film_dim}); pass cond (B, {c.film_dim})")
        if c.film_dim is not None and cond is not None:
            raise ValueError("this ResNet has no FiLM (film_dim=None) but got a cond vector")
        if cond is not None and cond.shape != (x.shape[0], c.film_dim):
            raise ValueError(f"cond must be (B, film_dim) = {(x.shape[0], c.film_dim)}, got {tuple(cond.shape)}")
        if c.coord_channels:
            x = torch.cat([x, coordinate_channels(x)], dim=1)
        h = self.stem(x)
        for i, block in enumerate(self.blocks):
            h = block(h)
            if cond is not None:
                h = self.films[i](h, cond)
        return h

    def xǁResNetǁforward_features__mutmut_15(self, x: Tensor, cond: Tensor | None = None) -> Tensor:
        """(B, in_channels, H, W) -> (B, out_dim, H/32, W/32) feature map."""
        c = self.config
        if x.ndim != 4 or x.shape[1] != c.in_channels:
            raise ValueError(f"ResNet expects (B, in_channels={c.in_channels}, H, W), got {tuple(x.shape)}")
        if c.film_dim is not None and cond is None:
            raise ValueError(f"this ResNet has FiLM (film_dim={c.film_dim}); pass cond (B, {c.film_dim})")
        if c.film_dim is None and cond is None:
            raise ValueError("this ResNet has no FiLM (film_dim=None) but got a cond vector")
        if cond is not None and cond.shape != (x.shape[0], c.film_dim):
            raise ValueError(f"cond must be (B, film_dim) = {(x.shape[0], c.film_dim)}, got {tuple(cond.shape)}")
        if c.coord_channels:
            x = torch.cat([x, coordinate_channels(x)], dim=1)
        h = self.stem(x)
        for i, block in enumerate(self.blocks):
            h = block(h)
            if cond is not None:
                h = self.films[i](h, cond)
        return h

    def xǁResNetǁforward_features__mutmut_16(self, x: Tensor, cond: Tensor | None = None) -> Tensor:
        """(B, in_channels, H, W) -> (B, out_dim, H/32, W/32) feature map."""
        c = self.config
        if x.ndim != 4 or x.shape[1] != c.in_channels:
            raise ValueError(f"ResNet expects (B, in_channels={c.in_channels}, H, W), got {tuple(x.shape)}")
        if c.film_dim is not None and cond is None:
            raise ValueError(f"this ResNet has FiLM (film_dim={c.film_dim}); pass cond (B, {c.film_dim})")
        if c.film_dim is None and cond is not None:
            raise ValueError(None)
        if cond is not None and cond.shape != (x.shape[0], c.film_dim):
            raise ValueError(f"cond must be (B, film_dim) = {(x.shape[0], c.film_dim)}, got {tuple(cond.shape)}")
        if c.coord_channels:
            x = torch.cat([x, coordinate_channels(x)], dim=1)
        h = self.stem(x)
        for i, block in enumerate(self.blocks):
            h = block(h)
            if cond is not None:
                h = self.films[i](h, cond)
        return h

    def xǁResNetǁforward_features__mutmut_17(self, x: Tensor, cond: Tensor | None = None) -> Tensor:
        """(B, in_channels, H, W) -> (B, out_dim, H/32, W/32) feature map."""
        c = self.config
        if x.ndim != 4 or x.shape[1] != c.in_channels:
            raise ValueError(f"ResNet expects (B, in_channels={c.in_channels}, H, W), got {tuple(x.shape)}")
        if c.film_dim is not None and cond is None:
            raise ValueError(f"this ResNet has FiLM (film_dim={c.film_dim}); pass cond (B, {c.film_dim})")
        if c.film_dim is None and cond is not None:
            raise ValueError("XXthis ResNet has no FiLM (film_dim=None) but got a cond vectorXX")
        if cond is not None and cond.shape != (x.shape[0], c.film_dim):
            raise ValueError(f"cond must be (B, film_dim) = {(x.shape[0], c.film_dim)}, got {tuple(cond.shape)}")
        if c.coord_channels:
            x = torch.cat([x, coordinate_channels(x)], dim=1)
        h = self.stem(x)
        for i, block in enumerate(self.blocks):
            h = block(h)
            if cond is not None:
                h = self.films[i](h, cond)
        return h

    def xǁResNetǁforward_features__mutmut_18(self, x: Tensor, cond: Tensor | None = None) -> Tensor:
        """(B, in_channels, H, W) -> (B, out_dim, H/32, W/32) feature map."""
        c = self.config
        if x.ndim != 4 or x.shape[1] != c.in_channels:
            raise ValueError(f"ResNet expects (B, in_channels={c.in_channels}, H, W), got {tuple(x.shape)}")
        if c.film_dim is not None and cond is None:
            raise ValueError(f"this ResNet has FiLM (film_dim={c.film_dim}); pass cond (B, {c.film_dim})")
        if c.film_dim is None and cond is not None:
            raise ValueError("this resnet has no film (film_dim=none) but got a cond vector")
        if cond is not None and cond.shape != (x.shape[0], c.film_dim):
            raise ValueError(f"cond must be (B, film_dim) = {(x.shape[0], c.film_dim)}, got {tuple(cond.shape)}")
        if c.coord_channels:
            x = torch.cat([x, coordinate_channels(x)], dim=1)
        h = self.stem(x)
        for i, block in enumerate(self.blocks):
            h = block(h)
            if cond is not None:
                h = self.films[i](h, cond)
        return h

    def xǁResNetǁforward_features__mutmut_19(self, x: Tensor, cond: Tensor | None = None) -> Tensor:
        """(B, in_channels, H, W) -> (B, out_dim, H/32, W/32) feature map."""
        c = self.config
        if x.ndim != 4 or x.shape[1] != c.in_channels:
            raise ValueError(f"ResNet expects (B, in_channels={c.in_channels}, H, W), got {tuple(x.shape)}")
        if c.film_dim is not None and cond is None:
            raise ValueError(f"this ResNet has FiLM (film_dim={c.film_dim}); pass cond (B, {c.film_dim})")
        if c.film_dim is None and cond is not None:
            raise ValueError("THIS RESNET HAS NO FILM (FILM_DIM=NONE) BUT GOT A COND VECTOR")
        if cond is not None and cond.shape != (x.shape[0], c.film_dim):
            raise ValueError(f"cond must be (B, film_dim) = {(x.shape[0], c.film_dim)}, got {tuple(cond.shape)}")
        if c.coord_channels:
            x = torch.cat([x, coordinate_channels(x)], dim=1)
        h = self.stem(x)
        for i, block in enumerate(self.blocks):
            h = block(h)
            if cond is not None:
                h = self.films[i](h, cond)
        return h

    def xǁResNetǁforward_features__mutmut_20(self, x: Tensor, cond: Tensor | None = None) -> Tensor:
        """(B, in_channels, H, W) -> (B, out_dim, H/32, W/32) feature map."""
        c = self.config
        if x.ndim != 4 or x.shape[1] != c.in_channels:
            raise ValueError(f"ResNet expects (B, in_channels={c.in_channels}, H, W), got {tuple(x.shape)}")
        if c.film_dim is not None and cond is None:
            raise ValueError(f"this ResNet has FiLM (film_dim={c.film_dim}); pass cond (B, {c.film_dim})")
        if c.film_dim is None and cond is not None:
            raise ValueError("this ResNet has no FiLM (film_dim=None) but got a cond vector")
        if cond is not None or cond.shape != (x.shape[0], c.film_dim):
            raise ValueError(f"cond must be (B, film_dim) = {(x.shape[0], c.film_dim)}, got {tuple(cond.shape)}")
        if c.coord_channels:
            x = torch.cat([x, coordinate_channels(x)], dim=1)
        h = self.stem(x)
        for i, block in enumerate(self.blocks):
            h = block(h)
            if cond is not None:
                h = self.films[i](h, cond)
        return h

    def xǁResNetǁforward_features__mutmut_21(self, x: Tensor, cond: Tensor | None = None) -> Tensor:
        """(B, in_channels, H, W) -> (B, out_dim, H/32, W/32) feature map."""
        c = self.config
        if x.ndim != 4 or x.shape[1] != c.in_channels:
            raise ValueError(f"ResNet expects (B, in_channels={c.in_channels}, H, W), got {tuple(x.shape)}")
        if c.film_dim is not None and cond is None:
            raise ValueError(f"this ResNet has FiLM (film_dim={c.film_dim}); pass cond (B, {c.film_dim})")
        if c.film_dim is None and cond is not None:
            raise ValueError("this ResNet has no FiLM (film_dim=None) but got a cond vector")
        if cond is None and cond.shape != (x.shape[0], c.film_dim):
            raise ValueError(f"cond must be (B, film_dim) = {(x.shape[0], c.film_dim)}, got {tuple(cond.shape)}")
        if c.coord_channels:
            x = torch.cat([x, coordinate_channels(x)], dim=1)
        h = self.stem(x)
        for i, block in enumerate(self.blocks):
            h = block(h)
            if cond is not None:
                h = self.films[i](h, cond)
        return h

    def xǁResNetǁforward_features__mutmut_22(self, x: Tensor, cond: Tensor | None = None) -> Tensor:
        """(B, in_channels, H, W) -> (B, out_dim, H/32, W/32) feature map."""
        c = self.config
        if x.ndim != 4 or x.shape[1] != c.in_channels:
            raise ValueError(f"ResNet expects (B, in_channels={c.in_channels}, H, W), got {tuple(x.shape)}")
        if c.film_dim is not None and cond is None:
            raise ValueError(f"this ResNet has FiLM (film_dim={c.film_dim}); pass cond (B, {c.film_dim})")
        if c.film_dim is None and cond is not None:
            raise ValueError("this ResNet has no FiLM (film_dim=None) but got a cond vector")
        if cond is not None and cond.shape == (x.shape[0], c.film_dim):
            raise ValueError(f"cond must be (B, film_dim) = {(x.shape[0], c.film_dim)}, got {tuple(cond.shape)}")
        if c.coord_channels:
            x = torch.cat([x, coordinate_channels(x)], dim=1)
        h = self.stem(x)
        for i, block in enumerate(self.blocks):
            h = block(h)
            if cond is not None:
                h = self.films[i](h, cond)
        return h

    def xǁResNetǁforward_features__mutmut_23(self, x: Tensor, cond: Tensor | None = None) -> Tensor:
        """(B, in_channels, H, W) -> (B, out_dim, H/32, W/32) feature map."""
        c = self.config
        if x.ndim != 4 or x.shape[1] != c.in_channels:
            raise ValueError(f"ResNet expects (B, in_channels={c.in_channels}, H, W), got {tuple(x.shape)}")
        if c.film_dim is not None and cond is None:
            raise ValueError(f"this ResNet has FiLM (film_dim={c.film_dim}); pass cond (B, {c.film_dim})")
        if c.film_dim is None and cond is not None:
            raise ValueError("this ResNet has no FiLM (film_dim=None) but got a cond vector")
        if cond is not None and cond.shape != (x.shape[1], c.film_dim):
            raise ValueError(f"cond must be (B, film_dim) = {(x.shape[0], c.film_dim)}, got {tuple(cond.shape)}")
        if c.coord_channels:
            x = torch.cat([x, coordinate_channels(x)], dim=1)
        h = self.stem(x)
        for i, block in enumerate(self.blocks):
            h = block(h)
            if cond is not None:
                h = self.films[i](h, cond)
        return h

    def xǁResNetǁforward_features__mutmut_24(self, x: Tensor, cond: Tensor | None = None) -> Tensor:
        """(B, in_channels, H, W) -> (B, out_dim, H/32, W/32) feature map."""
        c = self.config
        if x.ndim != 4 or x.shape[1] != c.in_channels:
            raise ValueError(f"ResNet expects (B, in_channels={c.in_channels}, H, W), got {tuple(x.shape)}")
        if c.film_dim is not None and cond is None:
            raise ValueError(f"this ResNet has FiLM (film_dim={c.film_dim}); pass cond (B, {c.film_dim})")
        if c.film_dim is None and cond is not None:
            raise ValueError("this ResNet has no FiLM (film_dim=None) but got a cond vector")
        if cond is not None and cond.shape != (x.shape[0], c.film_dim):
            raise ValueError(None)
        if c.coord_channels:
            x = torch.cat([x, coordinate_channels(x)], dim=1)
        h = self.stem(x)
        for i, block in enumerate(self.blocks):
            h = block(h)
            if cond is not None:
                h = self.films[i](h, cond)
        return h

    def xǁResNetǁforward_features__mutmut_25(self, x: Tensor, cond: Tensor | None = None) -> Tensor:
        """(B, in_channels, H, W) -> (B, out_dim, H/32, W/32) feature map."""
        c = self.config
        if x.ndim != 4 or x.shape[1] != c.in_channels:
            raise ValueError(f"ResNet expects (B, in_channels={c.in_channels}, H, W), got {tuple(x.shape)}")
        if c.film_dim is not None and cond is None:
            raise ValueError(f"this ResNet has FiLM (film_dim={c.film_dim}); pass cond (B, {c.film_dim})")
        if c.film_dim is None and cond is not None:
            raise ValueError("this ResNet has no FiLM (film_dim=None) but got a cond vector")
        if cond is not None and cond.shape != (x.shape[0], c.film_dim):
            raise ValueError(f"cond must be (B, film_dim) = {(x.shape[1], c.film_dim)}, got {tuple(cond.shape)}")
        if c.coord_channels:
            x = torch.cat([x, coordinate_channels(x)], dim=1)
        h = self.stem(x)
        for i, block in enumerate(self.blocks):
            h = block(h)
            if cond is not None:
                h = self.films[i](h, cond)
        return h

    def xǁResNetǁforward_features__mutmut_26(self, x: Tensor, cond: Tensor | None = None) -> Tensor:
        """(B, in_channels, H, W) -> (B, out_dim, H/32, W/32) feature map."""
        c = self.config
        if x.ndim != 4 or x.shape[1] != c.in_channels:
            raise ValueError(f"ResNet expects (B, in_channels={c.in_channels}, H, W), got {tuple(x.shape)}")
        if c.film_dim is not None and cond is None:
            raise ValueError(f"this ResNet has FiLM (film_dim={c.film_dim}); pass cond (B, {c.film_dim})")
        if c.film_dim is None and cond is not None:
            raise ValueError("this ResNet has no FiLM (film_dim=None) but got a cond vector")
        if cond is not None and cond.shape != (x.shape[0], c.film_dim):
            raise ValueError(f"cond must be (B, film_dim) = {(x.shape[0], c.film_dim)}, got {tuple(None)}")
        if c.coord_channels:
            x = torch.cat([x, coordinate_channels(x)], dim=1)
        h = self.stem(x)
        for i, block in enumerate(self.blocks):
            h = block(h)
            if cond is not None:
                h = self.films[i](h, cond)
        return h

    def xǁResNetǁforward_features__mutmut_27(self, x: Tensor, cond: Tensor | None = None) -> Tensor:
        """(B, in_channels, H, W) -> (B, out_dim, H/32, W/32) feature map."""
        c = self.config
        if x.ndim != 4 or x.shape[1] != c.in_channels:
            raise ValueError(f"ResNet expects (B, in_channels={c.in_channels}, H, W), got {tuple(x.shape)}")
        if c.film_dim is not None and cond is None:
            raise ValueError(f"this ResNet has FiLM (film_dim={c.film_dim}); pass cond (B, {c.film_dim})")
        if c.film_dim is None and cond is not None:
            raise ValueError("this ResNet has no FiLM (film_dim=None) but got a cond vector")
        if cond is not None and cond.shape != (x.shape[0], c.film_dim):
            raise ValueError(f"cond must be (B, film_dim) = {(x.shape[0], c.film_dim)}, got {tuple(cond.shape)}")
        if c.coord_channels:
            x = None
        h = self.stem(x)
        for i, block in enumerate(self.blocks):
            h = block(h)
            if cond is not None:
                h = self.films[i](h, cond)
        return h

    def xǁResNetǁforward_features__mutmut_28(self, x: Tensor, cond: Tensor | None = None) -> Tensor:
        """(B, in_channels, H, W) -> (B, out_dim, H/32, W/32) feature map."""
        c = self.config
        if x.ndim != 4 or x.shape[1] != c.in_channels:
            raise ValueError(f"ResNet expects (B, in_channels={c.in_channels}, H, W), got {tuple(x.shape)}")
        if c.film_dim is not None and cond is None:
            raise ValueError(f"this ResNet has FiLM (film_dim={c.film_dim}); pass cond (B, {c.film_dim})")
        if c.film_dim is None and cond is not None:
            raise ValueError("this ResNet has no FiLM (film_dim=None) but got a cond vector")
        if cond is not None and cond.shape != (x.shape[0], c.film_dim):
            raise ValueError(f"cond must be (B, film_dim) = {(x.shape[0], c.film_dim)}, got {tuple(cond.shape)}")
        if c.coord_channels:
            x = torch.cat(None, dim=1)
        h = self.stem(x)
        for i, block in enumerate(self.blocks):
            h = block(h)
            if cond is not None:
                h = self.films[i](h, cond)
        return h

    def xǁResNetǁforward_features__mutmut_29(self, x: Tensor, cond: Tensor | None = None) -> Tensor:
        """(B, in_channels, H, W) -> (B, out_dim, H/32, W/32) feature map."""
        c = self.config
        if x.ndim != 4 or x.shape[1] != c.in_channels:
            raise ValueError(f"ResNet expects (B, in_channels={c.in_channels}, H, W), got {tuple(x.shape)}")
        if c.film_dim is not None and cond is None:
            raise ValueError(f"this ResNet has FiLM (film_dim={c.film_dim}); pass cond (B, {c.film_dim})")
        if c.film_dim is None and cond is not None:
            raise ValueError("this ResNet has no FiLM (film_dim=None) but got a cond vector")
        if cond is not None and cond.shape != (x.shape[0], c.film_dim):
            raise ValueError(f"cond must be (B, film_dim) = {(x.shape[0], c.film_dim)}, got {tuple(cond.shape)}")
        if c.coord_channels:
            x = torch.cat([x, coordinate_channels(x)], dim=None)
        h = self.stem(x)
        for i, block in enumerate(self.blocks):
            h = block(h)
            if cond is not None:
                h = self.films[i](h, cond)
        return h

    def xǁResNetǁforward_features__mutmut_30(self, x: Tensor, cond: Tensor | None = None) -> Tensor:
        """(B, in_channels, H, W) -> (B, out_dim, H/32, W/32) feature map."""
        c = self.config
        if x.ndim != 4 or x.shape[1] != c.in_channels:
            raise ValueError(f"ResNet expects (B, in_channels={c.in_channels}, H, W), got {tuple(x.shape)}")
        if c.film_dim is not None and cond is None:
            raise ValueError(f"this ResNet has FiLM (film_dim={c.film_dim}); pass cond (B, {c.film_dim})")
        if c.film_dim is None and cond is not None:
            raise ValueError("this ResNet has no FiLM (film_dim=None) but got a cond vector")
        if cond is not None and cond.shape != (x.shape[0], c.film_dim):
            raise ValueError(f"cond must be (B, film_dim) = {(x.shape[0], c.film_dim)}, got {tuple(cond.shape)}")
        if c.coord_channels:
            x = torch.cat(dim=1)
        h = self.stem(x)
        for i, block in enumerate(self.blocks):
            h = block(h)
            if cond is not None:
                h = self.films[i](h, cond)
        return h

    def xǁResNetǁforward_features__mutmut_31(self, x: Tensor, cond: Tensor | None = None) -> Tensor:
        """(B, in_channels, H, W) -> (B, out_dim, H/32, W/32) feature map."""
        c = self.config
        if x.ndim != 4 or x.shape[1] != c.in_channels:
            raise ValueError(f"ResNet expects (B, in_channels={c.in_channels}, H, W), got {tuple(x.shape)}")
        if c.film_dim is not None and cond is None:
            raise ValueError(f"this ResNet has FiLM (film_dim={c.film_dim}); pass cond (B, {c.film_dim})")
        if c.film_dim is None and cond is not None:
            raise ValueError("this ResNet has no FiLM (film_dim=None) but got a cond vector")
        if cond is not None and cond.shape != (x.shape[0], c.film_dim):
            raise ValueError(f"cond must be (B, film_dim) = {(x.shape[0], c.film_dim)}, got {tuple(cond.shape)}")
        if c.coord_channels:
            x = torch.cat([x, coordinate_channels(x)], )
        h = self.stem(x)
        for i, block in enumerate(self.blocks):
            h = block(h)
            if cond is not None:
                h = self.films[i](h, cond)
        return h

    def xǁResNetǁforward_features__mutmut_32(self, x: Tensor, cond: Tensor | None = None) -> Tensor:
        """(B, in_channels, H, W) -> (B, out_dim, H/32, W/32) feature map."""
        c = self.config
        if x.ndim != 4 or x.shape[1] != c.in_channels:
            raise ValueError(f"ResNet expects (B, in_channels={c.in_channels}, H, W), got {tuple(x.shape)}")
        if c.film_dim is not None and cond is None:
            raise ValueError(f"this ResNet has FiLM (film_dim={c.film_dim}); pass cond (B, {c.film_dim})")
        if c.film_dim is None and cond is not None:
            raise ValueError("this ResNet has no FiLM (film_dim=None) but got a cond vector")
        if cond is not None and cond.shape != (x.shape[0], c.film_dim):
            raise ValueError(f"cond must be (B, film_dim) = {(x.shape[0], c.film_dim)}, got {tuple(cond.shape)}")
        if c.coord_channels:
            x = torch.cat([x, coordinate_channels(None)], dim=1)
        h = self.stem(x)
        for i, block in enumerate(self.blocks):
            h = block(h)
            if cond is not None:
                h = self.films[i](h, cond)
        return h

    def xǁResNetǁforward_features__mutmut_33(self, x: Tensor, cond: Tensor | None = None) -> Tensor:
        """(B, in_channels, H, W) -> (B, out_dim, H/32, W/32) feature map."""
        c = self.config
        if x.ndim != 4 or x.shape[1] != c.in_channels:
            raise ValueError(f"ResNet expects (B, in_channels={c.in_channels}, H, W), got {tuple(x.shape)}")
        if c.film_dim is not None and cond is None:
            raise ValueError(f"this ResNet has FiLM (film_dim={c.film_dim}); pass cond (B, {c.film_dim})")
        if c.film_dim is None and cond is not None:
            raise ValueError("this ResNet has no FiLM (film_dim=None) but got a cond vector")
        if cond is not None and cond.shape != (x.shape[0], c.film_dim):
            raise ValueError(f"cond must be (B, film_dim) = {(x.shape[0], c.film_dim)}, got {tuple(cond.shape)}")
        if c.coord_channels:
            x = torch.cat([x, coordinate_channels(x)], dim=2)
        h = self.stem(x)
        for i, block in enumerate(self.blocks):
            h = block(h)
            if cond is not None:
                h = self.films[i](h, cond)
        return h

    def xǁResNetǁforward_features__mutmut_34(self, x: Tensor, cond: Tensor | None = None) -> Tensor:
        """(B, in_channels, H, W) -> (B, out_dim, H/32, W/32) feature map."""
        c = self.config
        if x.ndim != 4 or x.shape[1] != c.in_channels:
            raise ValueError(f"ResNet expects (B, in_channels={c.in_channels}, H, W), got {tuple(x.shape)}")
        if c.film_dim is not None and cond is None:
            raise ValueError(f"this ResNet has FiLM (film_dim={c.film_dim}); pass cond (B, {c.film_dim})")
        if c.film_dim is None and cond is not None:
            raise ValueError("this ResNet has no FiLM (film_dim=None) but got a cond vector")
        if cond is not None and cond.shape != (x.shape[0], c.film_dim):
            raise ValueError(f"cond must be (B, film_dim) = {(x.shape[0], c.film_dim)}, got {tuple(cond.shape)}")
        if c.coord_channels:
            x = torch.cat([x, coordinate_channels(x)], dim=1)
        h = None
        for i, block in enumerate(self.blocks):
            h = block(h)
            if cond is not None:
                h = self.films[i](h, cond)
        return h

    def xǁResNetǁforward_features__mutmut_35(self, x: Tensor, cond: Tensor | None = None) -> Tensor:
        """(B, in_channels, H, W) -> (B, out_dim, H/32, W/32) feature map."""
        c = self.config
        if x.ndim != 4 or x.shape[1] != c.in_channels:
            raise ValueError(f"ResNet expects (B, in_channels={c.in_channels}, H, W), got {tuple(x.shape)}")
        if c.film_dim is not None and cond is None:
            raise ValueError(f"this ResNet has FiLM (film_dim={c.film_dim}); pass cond (B, {c.film_dim})")
        if c.film_dim is None and cond is not None:
            raise ValueError("this ResNet has no FiLM (film_dim=None) but got a cond vector")
        if cond is not None and cond.shape != (x.shape[0], c.film_dim):
            raise ValueError(f"cond must be (B, film_dim) = {(x.shape[0], c.film_dim)}, got {tuple(cond.shape)}")
        if c.coord_channels:
            x = torch.cat([x, coordinate_channels(x)], dim=1)
        h = self.stem(None)
        for i, block in enumerate(self.blocks):
            h = block(h)
            if cond is not None:
                h = self.films[i](h, cond)
        return h

    def xǁResNetǁforward_features__mutmut_36(self, x: Tensor, cond: Tensor | None = None) -> Tensor:
        """(B, in_channels, H, W) -> (B, out_dim, H/32, W/32) feature map."""
        c = self.config
        if x.ndim != 4 or x.shape[1] != c.in_channels:
            raise ValueError(f"ResNet expects (B, in_channels={c.in_channels}, H, W), got {tuple(x.shape)}")
        if c.film_dim is not None and cond is None:
            raise ValueError(f"this ResNet has FiLM (film_dim={c.film_dim}); pass cond (B, {c.film_dim})")
        if c.film_dim is None and cond is not None:
            raise ValueError("this ResNet has no FiLM (film_dim=None) but got a cond vector")
        if cond is not None and cond.shape != (x.shape[0], c.film_dim):
            raise ValueError(f"cond must be (B, film_dim) = {(x.shape[0], c.film_dim)}, got {tuple(cond.shape)}")
        if c.coord_channels:
            x = torch.cat([x, coordinate_channels(x)], dim=1)
        h = self.stem(x)
        for i, block in enumerate(None):
            h = block(h)
            if cond is not None:
                h = self.films[i](h, cond)
        return h

    def xǁResNetǁforward_features__mutmut_37(self, x: Tensor, cond: Tensor | None = None) -> Tensor:
        """(B, in_channels, H, W) -> (B, out_dim, H/32, W/32) feature map."""
        c = self.config
        if x.ndim != 4 or x.shape[1] != c.in_channels:
            raise ValueError(f"ResNet expects (B, in_channels={c.in_channels}, H, W), got {tuple(x.shape)}")
        if c.film_dim is not None and cond is None:
            raise ValueError(f"this ResNet has FiLM (film_dim={c.film_dim}); pass cond (B, {c.film_dim})")
        if c.film_dim is None and cond is not None:
            raise ValueError("this ResNet has no FiLM (film_dim=None) but got a cond vector")
        if cond is not None and cond.shape != (x.shape[0], c.film_dim):
            raise ValueError(f"cond must be (B, film_dim) = {(x.shape[0], c.film_dim)}, got {tuple(cond.shape)}")
        if c.coord_channels:
            x = torch.cat([x, coordinate_channels(x)], dim=1)
        h = self.stem(x)
        for i, block in enumerate(self.blocks):
            h = None
            if cond is not None:
                h = self.films[i](h, cond)
        return h

    def xǁResNetǁforward_features__mutmut_38(self, x: Tensor, cond: Tensor | None = None) -> Tensor:
        """(B, in_channels, H, W) -> (B, out_dim, H/32, W/32) feature map."""
        c = self.config
        if x.ndim != 4 or x.shape[1] != c.in_channels:
            raise ValueError(f"ResNet expects (B, in_channels={c.in_channels}, H, W), got {tuple(x.shape)}")
        if c.film_dim is not None and cond is None:
            raise ValueError(f"this ResNet has FiLM (film_dim={c.film_dim}); pass cond (B, {c.film_dim})")
        if c.film_dim is None and cond is not None:
            raise ValueError("this ResNet has no FiLM (film_dim=None) but got a cond vector")
        if cond is not None and cond.shape != (x.shape[0], c.film_dim):
            raise ValueError(f"cond must be (B, film_dim) = {(x.shape[0], c.film_dim)}, got {tuple(cond.shape)}")
        if c.coord_channels:
            x = torch.cat([x, coordinate_channels(x)], dim=1)
        h = self.stem(x)
        for i, block in enumerate(self.blocks):
            h = block(None)
            if cond is not None:
                h = self.films[i](h, cond)
        return h

    def xǁResNetǁforward_features__mutmut_39(self, x: Tensor, cond: Tensor | None = None) -> Tensor:
        """(B, in_channels, H, W) -> (B, out_dim, H/32, W/32) feature map."""
        c = self.config
        if x.ndim != 4 or x.shape[1] != c.in_channels:
            raise ValueError(f"ResNet expects (B, in_channels={c.in_channels}, H, W), got {tuple(x.shape)}")
        if c.film_dim is not None and cond is None:
            raise ValueError(f"this ResNet has FiLM (film_dim={c.film_dim}); pass cond (B, {c.film_dim})")
        if c.film_dim is None and cond is not None:
            raise ValueError("this ResNet has no FiLM (film_dim=None) but got a cond vector")
        if cond is not None and cond.shape != (x.shape[0], c.film_dim):
            raise ValueError(f"cond must be (B, film_dim) = {(x.shape[0], c.film_dim)}, got {tuple(cond.shape)}")
        if c.coord_channels:
            x = torch.cat([x, coordinate_channels(x)], dim=1)
        h = self.stem(x)
        for i, block in enumerate(self.blocks):
            h = block(h)
            if cond is None:
                h = self.films[i](h, cond)
        return h

    def xǁResNetǁforward_features__mutmut_40(self, x: Tensor, cond: Tensor | None = None) -> Tensor:
        """(B, in_channels, H, W) -> (B, out_dim, H/32, W/32) feature map."""
        c = self.config
        if x.ndim != 4 or x.shape[1] != c.in_channels:
            raise ValueError(f"ResNet expects (B, in_channels={c.in_channels}, H, W), got {tuple(x.shape)}")
        if c.film_dim is not None and cond is None:
            raise ValueError(f"this ResNet has FiLM (film_dim={c.film_dim}); pass cond (B, {c.film_dim})")
        if c.film_dim is None and cond is not None:
            raise ValueError("this ResNet has no FiLM (film_dim=None) but got a cond vector")
        if cond is not None and cond.shape != (x.shape[0], c.film_dim):
            raise ValueError(f"cond must be (B, film_dim) = {(x.shape[0], c.film_dim)}, got {tuple(cond.shape)}")
        if c.coord_channels:
            x = torch.cat([x, coordinate_channels(x)], dim=1)
        h = self.stem(x)
        for i, block in enumerate(self.blocks):
            h = block(h)
            if cond is not None:
                h = None
        return h

    def xǁResNetǁforward_features__mutmut_41(self, x: Tensor, cond: Tensor | None = None) -> Tensor:
        """(B, in_channels, H, W) -> (B, out_dim, H/32, W/32) feature map."""
        c = self.config
        if x.ndim != 4 or x.shape[1] != c.in_channels:
            raise ValueError(f"ResNet expects (B, in_channels={c.in_channels}, H, W), got {tuple(x.shape)}")
        if c.film_dim is not None and cond is None:
            raise ValueError(f"this ResNet has FiLM (film_dim={c.film_dim}); pass cond (B, {c.film_dim})")
        if c.film_dim is None and cond is not None:
            raise ValueError("this ResNet has no FiLM (film_dim=None) but got a cond vector")
        if cond is not None and cond.shape != (x.shape[0], c.film_dim):
            raise ValueError(f"cond must be (B, film_dim) = {(x.shape[0], c.film_dim)}, got {tuple(cond.shape)}")
        if c.coord_channels:
            x = torch.cat([x, coordinate_channels(x)], dim=1)
        h = self.stem(x)
        for i, block in enumerate(self.blocks):
            h = block(h)
            if cond is not None:
                h = self.films[i](None, cond)
        return h

    def xǁResNetǁforward_features__mutmut_42(self, x: Tensor, cond: Tensor | None = None) -> Tensor:
        """(B, in_channels, H, W) -> (B, out_dim, H/32, W/32) feature map."""
        c = self.config
        if x.ndim != 4 or x.shape[1] != c.in_channels:
            raise ValueError(f"ResNet expects (B, in_channels={c.in_channels}, H, W), got {tuple(x.shape)}")
        if c.film_dim is not None and cond is None:
            raise ValueError(f"this ResNet has FiLM (film_dim={c.film_dim}); pass cond (B, {c.film_dim})")
        if c.film_dim is None and cond is not None:
            raise ValueError("this ResNet has no FiLM (film_dim=None) but got a cond vector")
        if cond is not None and cond.shape != (x.shape[0], c.film_dim):
            raise ValueError(f"cond must be (B, film_dim) = {(x.shape[0], c.film_dim)}, got {tuple(cond.shape)}")
        if c.coord_channels:
            x = torch.cat([x, coordinate_channels(x)], dim=1)
        h = self.stem(x)
        for i, block in enumerate(self.blocks):
            h = block(h)
            if cond is not None:
                h = self.films[i](h, None)
        return h

    def xǁResNetǁforward_features__mutmut_43(self, x: Tensor, cond: Tensor | None = None) -> Tensor:
        """(B, in_channels, H, W) -> (B, out_dim, H/32, W/32) feature map."""
        c = self.config
        if x.ndim != 4 or x.shape[1] != c.in_channels:
            raise ValueError(f"ResNet expects (B, in_channels={c.in_channels}, H, W), got {tuple(x.shape)}")
        if c.film_dim is not None and cond is None:
            raise ValueError(f"this ResNet has FiLM (film_dim={c.film_dim}); pass cond (B, {c.film_dim})")
        if c.film_dim is None and cond is not None:
            raise ValueError("this ResNet has no FiLM (film_dim=None) but got a cond vector")
        if cond is not None and cond.shape != (x.shape[0], c.film_dim):
            raise ValueError(f"cond must be (B, film_dim) = {(x.shape[0], c.film_dim)}, got {tuple(cond.shape)}")
        if c.coord_channels:
            x = torch.cat([x, coordinate_channels(x)], dim=1)
        h = self.stem(x)
        for i, block in enumerate(self.blocks):
            h = block(h)
            if cond is not None:
                h = self.films[i](cond)
        return h

    def xǁResNetǁforward_features__mutmut_44(self, x: Tensor, cond: Tensor | None = None) -> Tensor:
        """(B, in_channels, H, W) -> (B, out_dim, H/32, W/32) feature map."""
        c = self.config
        if x.ndim != 4 or x.shape[1] != c.in_channels:
            raise ValueError(f"ResNet expects (B, in_channels={c.in_channels}, H, W), got {tuple(x.shape)}")
        if c.film_dim is not None and cond is None:
            raise ValueError(f"this ResNet has FiLM (film_dim={c.film_dim}); pass cond (B, {c.film_dim})")
        if c.film_dim is None and cond is not None:
            raise ValueError("this ResNet has no FiLM (film_dim=None) but got a cond vector")
        if cond is not None and cond.shape != (x.shape[0], c.film_dim):
            raise ValueError(f"cond must be (B, film_dim) = {(x.shape[0], c.film_dim)}, got {tuple(cond.shape)}")
        if c.coord_channels:
            x = torch.cat([x, coordinate_channels(x)], dim=1)
        h = self.stem(x)
        for i, block in enumerate(self.blocks):
            h = block(h)
            if cond is not None:
                h = self.films[i](h, )
        return h

    @_mutmut_mutated(mutants_xǁResNetǁforward__mutmut)
    def forward(self, x: Tensor, cond: Tensor | None = None) -> Tensor:
        return self.forward_features(x, cond).mean(dim=(2, 3))

    def xǁResNetǁforward__mutmut_orig(self, x: Tensor, cond: Tensor | None = None) -> Tensor:
        return self.forward_features(x, cond).mean(dim=(2, 3))

    def xǁResNetǁforward__mutmut_1(self, x: Tensor, cond: Tensor | None = None) -> Tensor:
        return self.forward_features(x, cond).mean(dim=None)

    def xǁResNetǁforward__mutmut_2(self, x: Tensor, cond: Tensor | None = None) -> Tensor:
        return self.forward_features(None, cond).mean(dim=(2, 3))

    def xǁResNetǁforward__mutmut_3(self, x: Tensor, cond: Tensor | None = None) -> Tensor:
        return self.forward_features(x, None).mean(dim=(2, 3))

    def xǁResNetǁforward__mutmut_4(self, x: Tensor, cond: Tensor | None = None) -> Tensor:
        return self.forward_features(cond).mean(dim=(2, 3))

    def xǁResNetǁforward__mutmut_5(self, x: Tensor, cond: Tensor | None = None) -> Tensor:
        return self.forward_features(x, ).mean(dim=(2, 3))

    def xǁResNetǁforward__mutmut_6(self, x: Tensor, cond: Tensor | None = None) -> Tensor:
        return self.forward_features(x, cond).mean(dim=(3, 3))

    def xǁResNetǁforward__mutmut_7(self, x: Tensor, cond: Tensor | None = None) -> Tensor:
        return self.forward_features(x, cond).mean(dim=(2, 4))

mutants_xǁResNetǁ__init____mutmut['_mutmut_orig'] = ResNet.xǁResNetǁ__init____mutmut_orig # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_1'] = ResNet.xǁResNetǁ__init____mutmut_1 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_2'] = ResNet.xǁResNetǁ__init____mutmut_2 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_3'] = ResNet.xǁResNetǁ__init____mutmut_3 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_4'] = ResNet.xǁResNetǁ__init____mutmut_4 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_5'] = ResNet.xǁResNetǁ__init____mutmut_5 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_6'] = ResNet.xǁResNetǁ__init____mutmut_6 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_7'] = ResNet.xǁResNetǁ__init____mutmut_7 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_8'] = ResNet.xǁResNetǁ__init____mutmut_8 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_9'] = ResNet.xǁResNetǁ__init____mutmut_9 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_10'] = ResNet.xǁResNetǁ__init____mutmut_10 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_11'] = ResNet.xǁResNetǁ__init____mutmut_11 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_12'] = ResNet.xǁResNetǁ__init____mutmut_12 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_13'] = ResNet.xǁResNetǁ__init____mutmut_13 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_14'] = ResNet.xǁResNetǁ__init____mutmut_14 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_15'] = ResNet.xǁResNetǁ__init____mutmut_15 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_16'] = ResNet.xǁResNetǁ__init____mutmut_16 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_17'] = ResNet.xǁResNetǁ__init____mutmut_17 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_18'] = ResNet.xǁResNetǁ__init____mutmut_18 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_19'] = ResNet.xǁResNetǁ__init____mutmut_19 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_20'] = ResNet.xǁResNetǁ__init____mutmut_20 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_21'] = ResNet.xǁResNetǁ__init____mutmut_21 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_22'] = ResNet.xǁResNetǁ__init____mutmut_22 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_23'] = ResNet.xǁResNetǁ__init____mutmut_23 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_24'] = ResNet.xǁResNetǁ__init____mutmut_24 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_25'] = ResNet.xǁResNetǁ__init____mutmut_25 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_26'] = ResNet.xǁResNetǁ__init____mutmut_26 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_27'] = ResNet.xǁResNetǁ__init____mutmut_27 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_28'] = ResNet.xǁResNetǁ__init____mutmut_28 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_29'] = ResNet.xǁResNetǁ__init____mutmut_29 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_30'] = ResNet.xǁResNetǁ__init____mutmut_30 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_31'] = ResNet.xǁResNetǁ__init____mutmut_31 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_32'] = ResNet.xǁResNetǁ__init____mutmut_32 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_33'] = ResNet.xǁResNetǁ__init____mutmut_33 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_34'] = ResNet.xǁResNetǁ__init____mutmut_34 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_35'] = ResNet.xǁResNetǁ__init____mutmut_35 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_36'] = ResNet.xǁResNetǁ__init____mutmut_36 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_37'] = ResNet.xǁResNetǁ__init____mutmut_37 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_38'] = ResNet.xǁResNetǁ__init____mutmut_38 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_39'] = ResNet.xǁResNetǁ__init____mutmut_39 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_40'] = ResNet.xǁResNetǁ__init____mutmut_40 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_41'] = ResNet.xǁResNetǁ__init____mutmut_41 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_42'] = ResNet.xǁResNetǁ__init____mutmut_42 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_43'] = ResNet.xǁResNetǁ__init____mutmut_43 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_44'] = ResNet.xǁResNetǁ__init____mutmut_44 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_45'] = ResNet.xǁResNetǁ__init____mutmut_45 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_46'] = ResNet.xǁResNetǁ__init____mutmut_46 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_47'] = ResNet.xǁResNetǁ__init____mutmut_47 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_48'] = ResNet.xǁResNetǁ__init____mutmut_48 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_49'] = ResNet.xǁResNetǁ__init____mutmut_49 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_50'] = ResNet.xǁResNetǁ__init____mutmut_50 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_51'] = ResNet.xǁResNetǁ__init____mutmut_51 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_52'] = ResNet.xǁResNetǁ__init____mutmut_52 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_53'] = ResNet.xǁResNetǁ__init____mutmut_53 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_54'] = ResNet.xǁResNetǁ__init____mutmut_54 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_55'] = ResNet.xǁResNetǁ__init____mutmut_55 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_56'] = ResNet.xǁResNetǁ__init____mutmut_56 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_57'] = ResNet.xǁResNetǁ__init____mutmut_57 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_58'] = ResNet.xǁResNetǁ__init____mutmut_58 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_59'] = ResNet.xǁResNetǁ__init____mutmut_59 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_60'] = ResNet.xǁResNetǁ__init____mutmut_60 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_61'] = ResNet.xǁResNetǁ__init____mutmut_61 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_62'] = ResNet.xǁResNetǁ__init____mutmut_62 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_63'] = ResNet.xǁResNetǁ__init____mutmut_63 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_64'] = ResNet.xǁResNetǁ__init____mutmut_64 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_65'] = ResNet.xǁResNetǁ__init____mutmut_65 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_66'] = ResNet.xǁResNetǁ__init____mutmut_66 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_67'] = ResNet.xǁResNetǁ__init____mutmut_67 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_68'] = ResNet.xǁResNetǁ__init____mutmut_68 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_69'] = ResNet.xǁResNetǁ__init____mutmut_69 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_70'] = ResNet.xǁResNetǁ__init____mutmut_70 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_71'] = ResNet.xǁResNetǁ__init____mutmut_71 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_72'] = ResNet.xǁResNetǁ__init____mutmut_72 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_73'] = ResNet.xǁResNetǁ__init____mutmut_73 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_74'] = ResNet.xǁResNetǁ__init____mutmut_74 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_75'] = ResNet.xǁResNetǁ__init____mutmut_75 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_76'] = ResNet.xǁResNetǁ__init____mutmut_76 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_77'] = ResNet.xǁResNetǁ__init____mutmut_77 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_78'] = ResNet.xǁResNetǁ__init____mutmut_78 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_79'] = ResNet.xǁResNetǁ__init____mutmut_79 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_80'] = ResNet.xǁResNetǁ__init____mutmut_80 # type: ignore # mutmut generated
mutants_xǁResNetǁ__init____mutmut['xǁResNetǁ__init____mutmut_81'] = ResNet.xǁResNetǁ__init____mutmut_81 # type: ignore # mutmut generated

mutants_xǁResNetǁforward_features__mutmut['_mutmut_orig'] = ResNet.xǁResNetǁforward_features__mutmut_orig # type: ignore # mutmut generated
mutants_xǁResNetǁforward_features__mutmut['xǁResNetǁforward_features__mutmut_1'] = ResNet.xǁResNetǁforward_features__mutmut_1 # type: ignore # mutmut generated
mutants_xǁResNetǁforward_features__mutmut['xǁResNetǁforward_features__mutmut_2'] = ResNet.xǁResNetǁforward_features__mutmut_2 # type: ignore # mutmut generated
mutants_xǁResNetǁforward_features__mutmut['xǁResNetǁforward_features__mutmut_3'] = ResNet.xǁResNetǁforward_features__mutmut_3 # type: ignore # mutmut generated
mutants_xǁResNetǁforward_features__mutmut['xǁResNetǁforward_features__mutmut_4'] = ResNet.xǁResNetǁforward_features__mutmut_4 # type: ignore # mutmut generated
mutants_xǁResNetǁforward_features__mutmut['xǁResNetǁforward_features__mutmut_5'] = ResNet.xǁResNetǁforward_features__mutmut_5 # type: ignore # mutmut generated
mutants_xǁResNetǁforward_features__mutmut['xǁResNetǁforward_features__mutmut_6'] = ResNet.xǁResNetǁforward_features__mutmut_6 # type: ignore # mutmut generated
mutants_xǁResNetǁforward_features__mutmut['xǁResNetǁforward_features__mutmut_7'] = ResNet.xǁResNetǁforward_features__mutmut_7 # type: ignore # mutmut generated
mutants_xǁResNetǁforward_features__mutmut['xǁResNetǁforward_features__mutmut_8'] = ResNet.xǁResNetǁforward_features__mutmut_8 # type: ignore # mutmut generated
mutants_xǁResNetǁforward_features__mutmut['xǁResNetǁforward_features__mutmut_9'] = ResNet.xǁResNetǁforward_features__mutmut_9 # type: ignore # mutmut generated
mutants_xǁResNetǁforward_features__mutmut['xǁResNetǁforward_features__mutmut_10'] = ResNet.xǁResNetǁforward_features__mutmut_10 # type: ignore # mutmut generated
mutants_xǁResNetǁforward_features__mutmut['xǁResNetǁforward_features__mutmut_11'] = ResNet.xǁResNetǁforward_features__mutmut_11 # type: ignore # mutmut generated
mutants_xǁResNetǁforward_features__mutmut['xǁResNetǁforward_features__mutmut_12'] = ResNet.xǁResNetǁforward_features__mutmut_12 # type: ignore # mutmut generated
mutants_xǁResNetǁforward_features__mutmut['xǁResNetǁforward_features__mutmut_13'] = ResNet.xǁResNetǁforward_features__mutmut_13 # type: ignore # mutmut generated
mutants_xǁResNetǁforward_features__mutmut['xǁResNetǁforward_features__mutmut_14'] = ResNet.xǁResNetǁforward_features__mutmut_14 # type: ignore # mutmut generated
mutants_xǁResNetǁforward_features__mutmut['xǁResNetǁforward_features__mutmut_15'] = ResNet.xǁResNetǁforward_features__mutmut_15 # type: ignore # mutmut generated
mutants_xǁResNetǁforward_features__mutmut['xǁResNetǁforward_features__mutmut_16'] = ResNet.xǁResNetǁforward_features__mutmut_16 # type: ignore # mutmut generated
mutants_xǁResNetǁforward_features__mutmut['xǁResNetǁforward_features__mutmut_17'] = ResNet.xǁResNetǁforward_features__mutmut_17 # type: ignore # mutmut generated
mutants_xǁResNetǁforward_features__mutmut['xǁResNetǁforward_features__mutmut_18'] = ResNet.xǁResNetǁforward_features__mutmut_18 # type: ignore # mutmut generated
mutants_xǁResNetǁforward_features__mutmut['xǁResNetǁforward_features__mutmut_19'] = ResNet.xǁResNetǁforward_features__mutmut_19 # type: ignore # mutmut generated
mutants_xǁResNetǁforward_features__mutmut['xǁResNetǁforward_features__mutmut_20'] = ResNet.xǁResNetǁforward_features__mutmut_20 # type: ignore # mutmut generated
mutants_xǁResNetǁforward_features__mutmut['xǁResNetǁforward_features__mutmut_21'] = ResNet.xǁResNetǁforward_features__mutmut_21 # type: ignore # mutmut generated
mutants_xǁResNetǁforward_features__mutmut['xǁResNetǁforward_features__mutmut_22'] = ResNet.xǁResNetǁforward_features__mutmut_22 # type: ignore # mutmut generated
mutants_xǁResNetǁforward_features__mutmut['xǁResNetǁforward_features__mutmut_23'] = ResNet.xǁResNetǁforward_features__mutmut_23 # type: ignore # mutmut generated
mutants_xǁResNetǁforward_features__mutmut['xǁResNetǁforward_features__mutmut_24'] = ResNet.xǁResNetǁforward_features__mutmut_24 # type: ignore # mutmut generated
mutants_xǁResNetǁforward_features__mutmut['xǁResNetǁforward_features__mutmut_25'] = ResNet.xǁResNetǁforward_features__mutmut_25 # type: ignore # mutmut generated
mutants_xǁResNetǁforward_features__mutmut['xǁResNetǁforward_features__mutmut_26'] = ResNet.xǁResNetǁforward_features__mutmut_26 # type: ignore # mutmut generated
mutants_xǁResNetǁforward_features__mutmut['xǁResNetǁforward_features__mutmut_27'] = ResNet.xǁResNetǁforward_features__mutmut_27 # type: ignore # mutmut generated
mutants_xǁResNetǁforward_features__mutmut['xǁResNetǁforward_features__mutmut_28'] = ResNet.xǁResNetǁforward_features__mutmut_28 # type: ignore # mutmut generated
mutants_xǁResNetǁforward_features__mutmut['xǁResNetǁforward_features__mutmut_29'] = ResNet.xǁResNetǁforward_features__mutmut_29 # type: ignore # mutmut generated
mutants_xǁResNetǁforward_features__mutmut['xǁResNetǁforward_features__mutmut_30'] = ResNet.xǁResNetǁforward_features__mutmut_30 # type: ignore # mutmut generated
mutants_xǁResNetǁforward_features__mutmut['xǁResNetǁforward_features__mutmut_31'] = ResNet.xǁResNetǁforward_features__mutmut_31 # type: ignore # mutmut generated
mutants_xǁResNetǁforward_features__mutmut['xǁResNetǁforward_features__mutmut_32'] = ResNet.xǁResNetǁforward_features__mutmut_32 # type: ignore # mutmut generated
mutants_xǁResNetǁforward_features__mutmut['xǁResNetǁforward_features__mutmut_33'] = ResNet.xǁResNetǁforward_features__mutmut_33 # type: ignore # mutmut generated
mutants_xǁResNetǁforward_features__mutmut['xǁResNetǁforward_features__mutmut_34'] = ResNet.xǁResNetǁforward_features__mutmut_34 # type: ignore # mutmut generated
mutants_xǁResNetǁforward_features__mutmut['xǁResNetǁforward_features__mutmut_35'] = ResNet.xǁResNetǁforward_features__mutmut_35 # type: ignore # mutmut generated
mutants_xǁResNetǁforward_features__mutmut['xǁResNetǁforward_features__mutmut_36'] = ResNet.xǁResNetǁforward_features__mutmut_36 # type: ignore # mutmut generated
mutants_xǁResNetǁforward_features__mutmut['xǁResNetǁforward_features__mutmut_37'] = ResNet.xǁResNetǁforward_features__mutmut_37 # type: ignore # mutmut generated
mutants_xǁResNetǁforward_features__mutmut['xǁResNetǁforward_features__mutmut_38'] = ResNet.xǁResNetǁforward_features__mutmut_38 # type: ignore # mutmut generated
mutants_xǁResNetǁforward_features__mutmut['xǁResNetǁforward_features__mutmut_39'] = ResNet.xǁResNetǁforward_features__mutmut_39 # type: ignore # mutmut generated
mutants_xǁResNetǁforward_features__mutmut['xǁResNetǁforward_features__mutmut_40'] = ResNet.xǁResNetǁforward_features__mutmut_40 # type: ignore # mutmut generated
mutants_xǁResNetǁforward_features__mutmut['xǁResNetǁforward_features__mutmut_41'] = ResNet.xǁResNetǁforward_features__mutmut_41 # type: ignore # mutmut generated
mutants_xǁResNetǁforward_features__mutmut['xǁResNetǁforward_features__mutmut_42'] = ResNet.xǁResNetǁforward_features__mutmut_42 # type: ignore # mutmut generated
mutants_xǁResNetǁforward_features__mutmut['xǁResNetǁforward_features__mutmut_43'] = ResNet.xǁResNetǁforward_features__mutmut_43 # type: ignore # mutmut generated
mutants_xǁResNetǁforward_features__mutmut['xǁResNetǁforward_features__mutmut_44'] = ResNet.xǁResNetǁforward_features__mutmut_44 # type: ignore # mutmut generated

mutants_xǁResNetǁforward__mutmut['_mutmut_orig'] = ResNet.xǁResNetǁforward__mutmut_orig # type: ignore # mutmut generated
mutants_xǁResNetǁforward__mutmut['xǁResNetǁforward__mutmut_1'] = ResNet.xǁResNetǁforward__mutmut_1 # type: ignore # mutmut generated
mutants_xǁResNetǁforward__mutmut['xǁResNetǁforward__mutmut_2'] = ResNet.xǁResNetǁforward__mutmut_2 # type: ignore # mutmut generated
mutants_xǁResNetǁforward__mutmut['xǁResNetǁforward__mutmut_3'] = ResNet.xǁResNetǁforward__mutmut_3 # type: ignore # mutmut generated
mutants_xǁResNetǁforward__mutmut['xǁResNetǁforward__mutmut_4'] = ResNet.xǁResNetǁforward__mutmut_4 # type: ignore # mutmut generated
mutants_xǁResNetǁforward__mutmut['xǁResNetǁforward__mutmut_5'] = ResNet.xǁResNetǁforward__mutmut_5 # type: ignore # mutmut generated
mutants_xǁResNetǁforward__mutmut['xǁResNetǁforward__mutmut_6'] = ResNet.xǁResNetǁforward__mutmut_6 # type: ignore # mutmut generated
mutants_xǁResNetǁforward__mutmut['xǁResNetǁforward__mutmut_7'] = ResNet.xǁResNetǁforward__mutmut_7 # type: ignore # mutmut generated
