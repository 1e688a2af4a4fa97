"""Batched image augmentation for (obs, goal) pairs, synchronized or de-synchronized.

The SuSIE / GHIL-Glue low-level recipe, applied in this order: random resized crop (area scale 0.8-1.0, aspect
ratio 0.9-1.1, resized back to the input size), brightness (additive delta in [-0.2, 0.2]), contrast (factor
0.8-1.2 around each channel's mean), saturation (factor 0.8-1.2 on HSV saturation), hue (shift in [-0.1, 0.1]
turns of the colour wheel), clipping to [0, 1] after each step as TF's ops do. Saturation and hue act on
independent HSV components, so they share one HSV round trip.

`desync=False` applies one parameter draw to every image of a sample (SuSIE); `desync=True` draws independent
parameters for each image (GHIL-Glue's `augment_next_obs_goal_differently`). Parameters are drawn per sample from
a `torch.Generator`, so results are reproducible under a seed.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import torch
import torch.nn.functional as F
from torch import Tensor


from mutmut.mutation.trampoline import wrap_in_trampoline as _mutmut_mutated, MutantDict
mutants_xǁAugmentConfigǁ__post_init____mutmut: MutantDict = {}  # type: ignore


@dataclass
class AugmentConfig:
    """crop_scale: range of the crop's area as a fraction of the image. crop_ratio: range of its width/height in
    pixels (sampled log-uniformly). brightness: max additive delta on [0, 1] images. contrast, saturation: factor
    ranges. hue: max shift in turns (0.1 = 36 degrees). Values are the SuSIE / GHIL-Glue ones."""

    crop_scale: tuple[float, float] = (0.8, 1.0)
    crop_ratio: tuple[float, float] = (0.9, 1.1)
    brightness: float = 0.2
    contrast: tuple[float, float] = (0.8, 1.2)
    saturation: tuple[float, float] = (0.8, 1.2)
    hue: float = 0.1

    @_mutmut_mutated(mutants_xǁAugmentConfigǁ__post_init____mutmut)
    def __post_init__(self) -> None:
        self.crop_scale = tuple(self.crop_scale)
        self.crop_ratio = tuple(self.crop_ratio)
        self.contrast = tuple(self.contrast)
        self.saturation = tuple(self.saturation)
        for name in ("crop_scale", "crop_ratio", "contrast", "saturation"):
            low, high = getattr(self, name)
            if not 0 < low <= high:
                raise ValueError(f"{name} must be a range 0 < low <= high, got {getattr(self, name)}")
        if self.crop_scale[1] > 1:
            raise ValueError(f"crop_scale must not exceed 1 (the whole image), got {self.crop_scale}")
        if not 0 <= self.brightness <= 1:
            raise ValueError(f"brightness must be in [0, 1], got {self.brightness}")
        if not 0 <= self.hue <= 0.5:
            raise ValueError(f"hue must be in [0, 0.5] turns, got {self.hue}")

    def xǁAugmentConfigǁ__post_init____mutmut_orig(self) -> None:
        self.crop_scale = tuple(self.crop_scale)
        self.crop_ratio = tuple(self.crop_ratio)
        self.contrast = tuple(self.contrast)
        self.saturation = tuple(self.saturation)
        for name in ("crop_scale", "crop_ratio", "contrast", "saturation"):
            low, high = getattr(self, name)
            if not 0 < low <= high:
                raise ValueError(f"{name} must be a range 0 < low <= high, got {getattr(self, name)}")
        if self.crop_scale[1] > 1:
            raise ValueError(f"crop_scale must not exceed 1 (the whole image), got {self.crop_scale}")
        if not 0 <= self.brightness <= 1:
            raise ValueError(f"brightness must be in [0, 1], got {self.brightness}")
        if not 0 <= self.hue <= 0.5:
            raise ValueError(f"hue must be in [0, 0.5] turns, got {self.hue}")

    def xǁAugmentConfigǁ__post_init____mutmut_1(self) -> None:
        self.crop_scale = None
        self.crop_ratio = tuple(self.crop_ratio)
        self.contrast = tuple(self.contrast)
        self.saturation = tuple(self.saturation)
        for name in ("crop_scale", "crop_ratio", "contrast", "saturation"):
            low, high = getattr(self, name)
            if not 0 < low <= high:
                raise ValueError(f"{name} must be a range 0 < low <= high, got {getattr(self, name)}")
        if self.crop_scale[1] > 1:
            raise ValueError(f"crop_scale must not exceed 1 (the whole image), got {self.crop_scale}")
        if not 0 <= self.brightness <= 1:
            raise ValueError(f"brightness must be in [0, 1], got {self.brightness}")
        if not 0 <= self.hue <= 0.5:
            raise ValueError(f"hue must be in [0, 0.5] turns, got {self.hue}")

    def xǁAugmentConfigǁ__post_init____mutmut_2(self) -> None:
        self.crop_scale = tuple(None)
        self.crop_ratio = tuple(self.crop_ratio)
        self.contrast = tuple(self.contrast)
        self.saturation = tuple(self.saturation)
        for name in ("crop_scale", "crop_ratio", "contrast", "saturation"):
            low, high = getattr(self, name)
            if not 0 < low <= high:
                raise ValueError(f"{name} must be a range 0 < low <= high, got {getattr(self, name)}")
        if self.crop_scale[1] > 1:
            raise ValueError(f"crop_scale must not exceed 1 (the whole image), got {self.crop_scale}")
        if not 0 <= self.brightness <= 1:
            raise ValueError(f"brightness must be in [0, 1], got {self.brightness}")
        if not 0 <= self.hue <= 0.5:
            raise ValueError(f"hue must be in [0, 0.5] turns, got {self.hue}")

    def xǁAugmentConfigǁ__post_init____mutmut_3(self) -> None:
        self.crop_scale = tuple(self.crop_scale)
        self.crop_ratio = None
        self.contrast = tuple(self.contrast)
        self.saturation = tuple(self.saturation)
        for name in ("crop_scale", "crop_ratio", "contrast", "saturation"):
            low, high = getattr(self, name)
            if not 0 < low <= high:
                raise ValueError(f"{name} must be a range 0 < low <= high, got {getattr(self, name)}")
        if self.crop_scale[1] > 1:
            raise ValueError(f"crop_scale must not exceed 1 (the whole image), got {self.crop_scale}")
        if not 0 <= self.brightness <= 1:
            raise ValueError(f"brightness must be in [0, 1], got {self.brightness}")
        if not 0 <= self.hue <= 0.5:
            raise ValueError(f"hue must be in [0, 0.5] turns, got {self.hue}")

    def xǁAugmentConfigǁ__post_init____mutmut_4(self) -> None:
        self.crop_scale = tuple(self.crop_scale)
        self.crop_ratio = tuple(None)
        self.contrast = tuple(self.contrast)
        self.saturation = tuple(self.saturation)
        for name in ("crop_scale", "crop_ratio", "contrast", "saturation"):
            low, high = getattr(self, name)
            if not 0 < low <= high:
                raise ValueError(f"{name} must be a range 0 < low <= high, got {getattr(self, name)}")
        if self.crop_scale[1] > 1:
            raise ValueError(f"crop_scale must not exceed 1 (the whole image), got {self.crop_scale}")
        if not 0 <= self.brightness <= 1:
            raise ValueError(f"brightness must be in [0, 1], got {self.brightness}")
        if not 0 <= self.hue <= 0.5:
            raise ValueError(f"hue must be in [0, 0.5] turns, got {self.hue}")

    def xǁAugmentConfigǁ__post_init____mutmut_5(self) -> None:
        self.crop_scale = tuple(self.crop_scale)
        self.crop_ratio = tuple(self.crop_ratio)
        self.contrast = None
        self.saturation = tuple(self.saturation)
        for name in ("crop_scale", "crop_ratio", "contrast", "saturation"):
            low, high = getattr(self, name)
            if not 0 < low <= high:
                raise ValueError(f"{name} must be a range 0 < low <= high, got {getattr(self, name)}")
        if self.crop_scale[1] > 1:
            raise ValueError(f"crop_scale must not exceed 1 (the whole image), got {self.crop_scale}")
        if not 0 <= self.brightness <= 1:
            raise ValueError(f"brightness must be in [0, 1], got {self.brightness}")
        if not 0 <= self.hue <= 0.5:
            raise ValueError(f"hue must be in [0, 0.5] turns, got {self.hue}")

    def xǁAugmentConfigǁ__post_init____mutmut_6(self) -> None:
        self.crop_scale = tuple(self.crop_scale)
        self.crop_ratio = tuple(self.crop_ratio)
        self.contrast = tuple(None)
        self.saturation = tuple(self.saturation)
        for name in ("crop_scale", "crop_ratio", "contrast", "saturation"):
            low, high = getattr(self, name)
            if not 0 < low <= high:
                raise ValueError(f"{name} must be a range 0 < low <= high, got {getattr(self, name)}")
        if self.crop_scale[1] > 1:
            raise ValueError(f"crop_scale must not exceed 1 (the whole image), got {self.crop_scale}")
        if not 0 <= self.brightness <= 1:
            raise ValueError(f"brightness must be in [0, 1], got {self.brightness}")
        if not 0 <= self.hue <= 0.5:
            raise ValueError(f"hue must be in [0, 0.5] turns, got {self.hue}")

    def xǁAugmentConfigǁ__post_init____mutmut_7(self) -> None:
        self.crop_scale = tuple(self.crop_scale)
        self.crop_ratio = tuple(self.crop_ratio)
        self.contrast = tuple(self.contrast)
        self.saturation = None
        for name in ("crop_scale", "crop_ratio", "contrast", "saturation"):
            low, high = getattr(self, name)
            if not 0 < low <= high:
                raise ValueError(f"{name} must be a range 0 < low <= high, got {getattr(self, name)}")
        if self.crop_scale[1] > 1:
            raise ValueError(f"crop_scale must not exceed 1 (the whole image), got {self.crop_scale}")
        if not 0 <= self.brightness <= 1:
            raise ValueError(f"brightness must be in [0, 1], got {self.brightness}")
        if not 0 <= self.hue <= 0.5:
            raise ValueError(f"hue must be in [0, 0.5] turns, got {self.hue}")

    def xǁAugmentConfigǁ__post_init____mutmut_8(self) -> None:
        self.crop_scale = tuple(self.crop_scale)
        self.crop_ratio = tuple(self.crop_ratio)
        self.contrast = tuple(self.contrast)
        self.saturation = tuple(None)
        for name in ("crop_scale", "crop_ratio", "contrast", "saturation"):
            low, high = getattr(self, name)
            if not 0 < low <= high:
                raise ValueError(f"{name} must be a range 0 < low <= high, got {getattr(self, name)}")
        if self.crop_scale[1] > 1:
            raise ValueError(f"crop_scale must not exceed 1 (the whole image), got {self.crop_scale}")
        if not 0 <= self.brightness <= 1:
            raise ValueError(f"brightness must be in [0, 1], got {self.brightness}")
        if not 0 <= self.hue <= 0.5:
            raise ValueError(f"hue must be in [0, 0.5] turns, got {self.hue}")

    def xǁAugmentConfigǁ__post_init____mutmut_9(self) -> None:
        self.crop_scale = tuple(self.crop_scale)
        self.crop_ratio = tuple(self.crop_ratio)
        self.contrast = tuple(self.contrast)
        self.saturation = tuple(self.saturation)
        for name in ("XXcrop_scaleXX", "crop_ratio", "contrast", "saturation"):
            low, high = getattr(self, name)
            if not 0 < low <= high:
                raise ValueError(f"{name} must be a range 0 < low <= high, got {getattr(self, name)}")
        if self.crop_scale[1] > 1:
            raise ValueError(f"crop_scale must not exceed 1 (the whole image), got {self.crop_scale}")
        if not 0 <= self.brightness <= 1:
            raise ValueError(f"brightness must be in [0, 1], got {self.brightness}")
        if not 0 <= self.hue <= 0.5:
            raise ValueError(f"hue must be in [0, 0.5] turns, got {self.hue}")

    def xǁAugmentConfigǁ__post_init____mutmut_10(self) -> None:
        self.crop_scale = tuple(self.crop_scale)
        self.crop_ratio = tuple(self.crop_ratio)
        self.contrast = tuple(self.contrast)
        self.saturation = tuple(self.saturation)
        for name in ("CROP_SCALE", "crop_ratio", "contrast", "saturation"):
            low, high = getattr(self, name)
            if not 0 < low <= high:
                raise ValueError(f"{name} must be a range 0 < low <= high, got {getattr(self, name)}")
        if self.crop_scale[1] > 1:
            raise ValueError(f"crop_scale must not exceed 1 (the whole image), got {self.crop_scale}")
        if not 0 <= self.brightness <= 1:
            raise ValueError(f"brightness must be in [0, 1], got {self.brightness}")
        if not 0 <= self.hue <= 0.5:
            raise ValueError(f"hue must be in [0, 0.5] turns, got {self.hue}")

    def xǁAugmentConfigǁ__post_init____mutmut_11(self) -> None:
        self.crop_scale = tuple(self.crop_scale)
        self.crop_ratio = tuple(self.crop_ratio)
        self.contrast = tuple(self.contrast)
        self.saturation = tuple(self.saturation)
        for name in ("crop_scale", "XXcrop_ratioXX", "contrast", "saturation"):
            low, high = getattr(self, name)
            if not 0 < low <= high:
                raise ValueError(f"{name} must be a range 0 < low <= high, got {getattr(self, name)}")
        if self.crop_scale[1] > 1:
            raise ValueError(f"crop_scale must not exceed 1 (the whole image), got {self.crop_scale}")
        if not 0 <= self.brightness <= 1:
            raise ValueError(f"brightness must be in [0, 1], got {self.brightness}")
        if not 0 <= self.hue <= 0.5:
            raise ValueError(f"hue must be in [0, 0.5] turns, got {self.hue}")

    def xǁAugmentConfigǁ__post_init____mutmut_12(self) -> None:
        self.crop_scale = tuple(self.crop_scale)
        self.crop_ratio = tuple(self.crop_ratio)
        self.contrast = tuple(self.contrast)
        self.saturation = tuple(self.saturation)
        for name in ("crop_scale", "CROP_RATIO", "contrast", "saturation"):
            low, high = getattr(self, name)
            if not 0 < low <= high:
                raise ValueError(f"{name} must be a range 0 < low <= high, got {getattr(self, name)}")
        if self.crop_scale[1] > 1:
            raise ValueError(f"crop_scale must not exceed 1 (the whole image), got {self.crop_scale}")
        if not 0 <= self.brightness <= 1:
            raise ValueError(f"brightness must be in [0, 1], got {self.brightness}")
        if not 0 <= self.hue <= 0.5:
            raise ValueError(f"hue must be in [0, 0.5] turns, got {self.hue}")

    def xǁAugmentConfigǁ__post_init____mutmut_13(self) -> None:
        self.crop_scale = tuple(self.crop_scale)
        self.crop_ratio = tuple(self.crop_ratio)
        self.contrast = tuple(self.contrast)
        self.saturation = tuple(self.saturation)
        for name in ("crop_scale", "crop_ratio", "XXcontrastXX", "saturation"):
            low, high = getattr(self, name)
            if not 0 < low <= high:
                raise ValueError(f"{name} must be a range 0 < low <= high, got {getattr(self, name)}")
        if self.crop_scale[1] > 1:
            raise ValueError(f"crop_scale must not exceed 1 (the whole image), got {self.crop_scale}")
        if not 0 <= self.brightness <= 1:
            raise ValueError(f"brightness must be in [0, 1], got {self.brightness}")
        if not 0 <= self.hue <= 0.5:
            raise ValueError(f"hue must be in [0, 0.5] turns, got {self.hue}")

    def xǁAugmentConfigǁ__post_init____mutmut_14(self) -> None:
        self.crop_scale = tuple(self.crop_scale)
        self.crop_ratio = tuple(self.crop_ratio)
        self.contrast = tuple(self.contrast)
        self.saturation = tuple(self.saturation)
        for name in ("crop_scale", "crop_ratio", "CONTRAST", "saturation"):
            low, high = getattr(self, name)
            if not 0 < low <= high:
                raise ValueError(f"{name} must be a range 0 < low <= high, got {getattr(self, name)}")
        if self.crop_scale[1] > 1:
            raise ValueError(f"crop_scale must not exceed 1 (the whole image), got {self.crop_scale}")
        if not 0 <= self.brightness <= 1:
            raise ValueError(f"brightness must be in [0, 1], got {self.brightness}")
        if not 0 <= self.hue <= 0.5:
            raise ValueError(f"hue must be in [0, 0.5] turns, got {self.hue}")

    def xǁAugmentConfigǁ__post_init____mutmut_15(self) -> None:
        self.crop_scale = tuple(self.crop_scale)
        self.crop_ratio = tuple(self.crop_ratio)
        self.contrast = tuple(self.contrast)
        self.saturation = tuple(self.saturation)
        for name in ("crop_scale", "crop_ratio", "contrast", "XXsaturationXX"):
            low, high = getattr(self, name)
            if not 0 < low <= high:
                raise ValueError(f"{name} must be a range 0 < low <= high, got {getattr(self, name)}")
        if self.crop_scale[1] > 1:
            raise ValueError(f"crop_scale must not exceed 1 (the whole image), got {self.crop_scale}")
        if not 0 <= self.brightness <= 1:
            raise ValueError(f"brightness must be in [0, 1], got {self.brightness}")
        if not 0 <= self.hue <= 0.5:
            raise ValueError(f"hue must be in [0, 0.5] turns, got {self.hue}")

    def xǁAugmentConfigǁ__post_init____mutmut_16(self) -> None:
        self.crop_scale = tuple(self.crop_scale)
        self.crop_ratio = tuple(self.crop_ratio)
        self.contrast = tuple(self.contrast)
        self.saturation = tuple(self.saturation)
        for name in ("crop_scale", "crop_ratio", "contrast", "SATURATION"):
            low, high = getattr(self, name)
            if not 0 < low <= high:
                raise ValueError(f"{name} must be a range 0 < low <= high, got {getattr(self, name)}")
        if self.crop_scale[1] > 1:
            raise ValueError(f"crop_scale must not exceed 1 (the whole image), got {self.crop_scale}")
        if not 0 <= self.brightness <= 1:
            raise ValueError(f"brightness must be in [0, 1], got {self.brightness}")
        if not 0 <= self.hue <= 0.5:
            raise ValueError(f"hue must be in [0, 0.5] turns, got {self.hue}")

    def xǁAugmentConfigǁ__post_init____mutmut_17(self) -> None:
        self.crop_scale = tuple(self.crop_scale)
        self.crop_ratio = tuple(self.crop_ratio)
        self.contrast = tuple(self.contrast)
        self.saturation = tuple(self.saturation)
        for name in ("crop_scale", "crop_ratio", "contrast", "saturation"):
            low, high = None
            if not 0 < low <= high:
                raise ValueError(f"{name} must be a range 0 < low <= high, got {getattr(self, name)}")
        if self.crop_scale[1] > 1:
            raise ValueError(f"crop_scale must not exceed 1 (the whole image), got {self.crop_scale}")
        if not 0 <= self.brightness <= 1:
            raise ValueError(f"brightness must be in [0, 1], got {self.brightness}")
        if not 0 <= self.hue <= 0.5:
            raise ValueError(f"hue must be in [0, 0.5] turns, got {self.hue}")

    def xǁAugmentConfigǁ__post_init____mutmut_18(self) -> None:
        self.crop_scale = tuple(self.crop_scale)
        self.crop_ratio = tuple(self.crop_ratio)
        self.contrast = tuple(self.contrast)
        self.saturation = tuple(self.saturation)
        for name in ("crop_scale", "crop_ratio", "contrast", "saturation"):
            low, high = getattr(None, name)
            if not 0 < low <= high:
                raise ValueError(f"{name} must be a range 0 < low <= high, got {getattr(self, name)}")
        if self.crop_scale[1] > 1:
            raise ValueError(f"crop_scale must not exceed 1 (the whole image), got {self.crop_scale}")
        if not 0 <= self.brightness <= 1:
            raise ValueError(f"brightness must be in [0, 1], got {self.brightness}")
        if not 0 <= self.hue <= 0.5:
            raise ValueError(f"hue must be in [0, 0.5] turns, got {self.hue}")

    def xǁAugmentConfigǁ__post_init____mutmut_19(self) -> None:
        self.crop_scale = tuple(self.crop_scale)
        self.crop_ratio = tuple(self.crop_ratio)
        self.contrast = tuple(self.contrast)
        self.saturation = tuple(self.saturation)
        for name in ("crop_scale", "crop_ratio", "contrast", "saturation"):
            low, high = getattr(self, None)
            if not 0 < low <= high:
                raise ValueError(f"{name} must be a range 0 < low <= high, got {getattr(self, name)}")
        if self.crop_scale[1] > 1:
            raise ValueError(f"crop_scale must not exceed 1 (the whole image), got {self.crop_scale}")
        if not 0 <= self.brightness <= 1:
            raise ValueError(f"brightness must be in [0, 1], got {self.brightness}")
        if not 0 <= self.hue <= 0.5:
            raise ValueError(f"hue must be in [0, 0.5] turns, got {self.hue}")

    def xǁAugmentConfigǁ__post_init____mutmut_20(self) -> None:
        self.crop_scale = tuple(self.crop_scale)
        self.crop_ratio = tuple(self.crop_ratio)
        self.contrast = tuple(self.contrast)
        self.saturation = tuple(self.saturation)
        for name in ("crop_scale", "crop_ratio", "contrast", "saturation"):
            low, high = getattr(name)
            if not 0 < low <= high:
                raise ValueError(f"{name} must be a range 0 < low <= high, got {getattr(self, name)}")
        if self.crop_scale[1] > 1:
            raise ValueError(f"crop_scale must not exceed 1 (the whole image), got {self.crop_scale}")
        if not 0 <= self.brightness <= 1:
            raise ValueError(f"brightness must be in [0, 1], got {self.brightness}")
        if not 0 <= self.hue <= 0.5:
            raise ValueError(f"hue must be in [0, 0.5] turns, got {self.hue}")

    def xǁAugmentConfigǁ__post_init____mutmut_21(self) -> None:
        self.crop_scale = tuple(self.crop_scale)
        self.crop_ratio = tuple(self.crop_ratio)
        self.contrast = tuple(self.contrast)
        self.saturation = tuple(self.saturation)
        for name in ("crop_scale", "crop_ratio", "contrast", "saturation"):
            low, high = getattr(self, )
            if not 0 < low <= high:
                raise ValueError(f"{name} must be a range 0 < low <= high, got {getattr(self, name)}")
        if self.crop_scale[1] > 1:
            raise ValueError(f"crop_scale must not exceed 1 (the whole image), got {self.crop_scale}")
        if not 0 <= self.brightness <= 1:
            raise ValueError(f"brightness must be in [0, 1], got {self.brightness}")
        if not 0 <= self.hue <= 0.5:
            raise ValueError(f"hue must be in [0, 0.5] turns, got {self.hue}")

    def xǁAugmentConfigǁ__post_init____mutmut_22(self) -> None:
        self.crop_scale = tuple(self.crop_scale)
        self.crop_ratio = tuple(self.crop_ratio)
        self.contrast = tuple(self.contrast)
        self.saturation = tuple(self.saturation)
        for name in ("crop_scale", "crop_ratio", "contrast", "saturation"):
            low, high = getattr(self, name)
            if 0 < low <= high:
                raise ValueError(f"{name} must be a range 0 < low <= high, got {getattr(self, name)}")
        if self.crop_scale[1] > 1:
            raise ValueError(f"crop_scale must not exceed 1 (the whole image), got {self.crop_scale}")
        if not 0 <= self.brightness <= 1:
            raise ValueError(f"brightness must be in [0, 1], got {self.brightness}")
        if not 0 <= self.hue <= 0.5:
            raise ValueError(f"hue must be in [0, 0.5] turns, got {self.hue}")

    def xǁAugmentConfigǁ__post_init____mutmut_23(self) -> None:
        self.crop_scale = tuple(self.crop_scale)
        self.crop_ratio = tuple(self.crop_ratio)
        self.contrast = tuple(self.contrast)
        self.saturation = tuple(self.saturation)
        for name in ("crop_scale", "crop_ratio", "contrast", "saturation"):
            low, high = getattr(self, name)
            if not 1 < low <= high:
                raise ValueError(f"{name} must be a range 0 < low <= high, got {getattr(self, name)}")
        if self.crop_scale[1] > 1:
            raise ValueError(f"crop_scale must not exceed 1 (the whole image), got {self.crop_scale}")
        if not 0 <= self.brightness <= 1:
            raise ValueError(f"brightness must be in [0, 1], got {self.brightness}")
        if not 0 <= self.hue <= 0.5:
            raise ValueError(f"hue must be in [0, 0.5] turns, got {self.hue}")

    def xǁAugmentConfigǁ__post_init____mutmut_24(self) -> None:
        self.crop_scale = tuple(self.crop_scale)
        self.crop_ratio = tuple(self.crop_ratio)
        self.contrast = tuple(self.contrast)
        self.saturation = tuple(self.saturation)
        for name in ("crop_scale", "crop_ratio", "contrast", "saturation"):
            low, high = getattr(self, name)
            if not 0 <= low <= high:
                raise ValueError(f"{name} must be a range 0 < low <= high, got {getattr(self, name)}")
        if self.crop_scale[1] > 1:
            raise ValueError(f"crop_scale must not exceed 1 (the whole image), got {self.crop_scale}")
        if not 0 <= self.brightness <= 1:
            raise ValueError(f"brightness must be in [0, 1], got {self.brightness}")
        if not 0 <= self.hue <= 0.5:
            raise ValueError(f"hue must be in [0, 0.5] turns, got {self.hue}")

    def xǁAugmentConfigǁ__post_init____mutmut_25(self) -> None:
        self.crop_scale = tuple(self.crop_scale)
        self.crop_ratio = tuple(self.crop_ratio)
        self.contrast = tuple(self.contrast)
        self.saturation = tuple(self.saturation)
        for name in ("crop_scale", "crop_ratio", "contrast", "saturation"):
            low, high = getattr(self, name)
            if not 0 < low < high:
                raise ValueError(f"{name} must be a range 0 < low <= high, got {getattr(self, name)}")
        if self.crop_scale[1] > 1:
            raise ValueError(f"crop_scale must not exceed 1 (the whole image), got {self.crop_scale}")
        if not 0 <= self.brightness <= 1:
            raise ValueError(f"brightness must be in [0, 1], got {self.brightness}")
        if not 0 <= self.hue <= 0.5:
            raise ValueError(f"hue must be in [0, 0.5] turns, got {self.hue}")

    def xǁAugmentConfigǁ__post_init____mutmut_26(self) -> None:
        self.crop_scale = tuple(self.crop_scale)
        self.crop_ratio = tuple(self.crop_ratio)
        self.contrast = tuple(self.contrast)
        self.saturation = tuple(self.saturation)
        for name in ("crop_scale", "crop_ratio", "contrast", "saturation"):
            low, high = getattr(self, name)
            if not 0 < low <= high:
                raise ValueError(None)
        if self.crop_scale[1] > 1:
            raise ValueError(f"crop_scale must not exceed 1 (the whole image), got {self.crop_scale}")
        if not 0 <= self.brightness <= 1:
            raise ValueError(f"brightness must be in [0, 1], got {self.brightness}")
        if not 0 <= self.hue <= 0.5:
            raise ValueError(f"hue must be in [0, 0.5] turns, got {self.hue}")

    def xǁAugmentConfigǁ__post_init____mutmut_27(self) -> None:
        self.crop_scale = tuple(self.crop_scale)
        self.crop_ratio = tuple(self.crop_ratio)
        self.contrast = tuple(self.contrast)
        self.saturation = tuple(self.saturation)
        for name in ("crop_scale", "crop_ratio", "contrast", "saturation"):
            low, high = getattr(self, name)
            if not 0 < low <= high:
                raise ValueError(f"{name} must be a range 0 < low <= high, got {getattr(None, name)}")
        if self.crop_scale[1] > 1:
            raise ValueError(f"crop_scale must not exceed 1 (the whole image), got {self.crop_scale}")
        if not 0 <= self.brightness <= 1:
            raise ValueError(f"brightness must be in [0, 1], got {self.brightness}")
        if not 0 <= self.hue <= 0.5:
            raise ValueError(f"hue must be in [0, 0.5] turns, got {self.hue}")

    def xǁAugmentConfigǁ__post_init____mutmut_28(self) -> None:
        self.crop_scale = tuple(self.crop_scale)
        self.crop_ratio = tuple(self.crop_ratio)
        self.contrast = tuple(self.contrast)
        self.saturation = tuple(self.saturation)
        for name in ("crop_scale", "crop_ratio", "contrast", "saturation"):
            low, high = getattr(self, name)
            if not 0 < low <= high:
                raise ValueError(f"{name} must be a range 0 < low <= high, got {getattr(self, None)}")
        if self.crop_scale[1] > 1:
            raise ValueError(f"crop_scale must not exceed 1 (the whole image), got {self.crop_scale}")
        if not 0 <= self.brightness <= 1:
            raise ValueError(f"brightness must be in [0, 1], got {self.brightness}")
        if not 0 <= self.hue <= 0.5:
            raise ValueError(f"hue must be in [0, 0.5] turns, got {self.hue}")

    def xǁAugmentConfigǁ__post_init____mutmut_29(self) -> None:
        self.crop_scale = tuple(self.crop_scale)
        self.crop_ratio = tuple(self.crop_ratio)
        self.contrast = tuple(self.contrast)
        self.saturation = tuple(self.saturation)
        for name in ("crop_scale", "crop_ratio", "contrast", "saturation"):
            low, high = getattr(self, name)
            if not 0 < low <= high:
                raise ValueError(f"{name} must be a range 0 < low <= high, got {getattr(name)}")
        if self.crop_scale[1] > 1:
            raise ValueError(f"crop_scale must not exceed 1 (the whole image), got {self.crop_scale}")
        if not 0 <= self.brightness <= 1:
            raise ValueError(f"brightness must be in [0, 1], got {self.brightness}")
        if not 0 <= self.hue <= 0.5:
            raise ValueError(f"hue must be in [0, 0.5] turns, got {self.hue}")

    def xǁAugmentConfigǁ__post_init____mutmut_30(self) -> None:
        self.crop_scale = tuple(self.crop_scale)
        self.crop_ratio = tuple(self.crop_ratio)
        self.contrast = tuple(self.contrast)
        self.saturation = tuple(self.saturation)
        for name in ("crop_scale", "crop_ratio", "contrast", "saturation"):
            low, high = getattr(self, name)
            if not 0 < low <= high:
                raise ValueError(f"{name} must be a range 0 < low <= high, got {getattr(self, )}")
        if self.crop_scale[1] > 1:
            raise ValueError(f"crop_scale must not exceed 1 (the whole image), got {self.crop_scale}")
        if not 0 <= self.brightness <= 1:
            raise ValueError(f"brightness must be in [0, 1], got {self.brightness}")
        if not 0 <= self.hue <= 0.5:
            raise ValueError(f"hue must be in [0, 0.5] turns, got {self.hue}")

    def xǁAugmentConfigǁ__post_init____mutmut_31(self) -> None:
        self.crop_scale = tuple(self.crop_scale)
        self.crop_ratio = tuple(self.crop_ratio)
        self.contrast = tuple(self.contrast)
        self.saturation = tuple(self.saturation)
        for name in ("crop_scale", "crop_ratio", "contrast", "saturation"):
            low, high = getattr(self, name)
            if not 0 < low <= high:
                raise ValueError(f"{name} must be a range 0 < low <= high, got {getattr(self, name)}")
        if self.crop_scale[2] > 1:
            raise ValueError(f"crop_scale must not exceed 1 (the whole image), got {self.crop_scale}")
        if not 0 <= self.brightness <= 1:
            raise ValueError(f"brightness must be in [0, 1], got {self.brightness}")
        if not 0 <= self.hue <= 0.5:
            raise ValueError(f"hue must be in [0, 0.5] turns, got {self.hue}")

    def xǁAugmentConfigǁ__post_init____mutmut_32(self) -> None:
        self.crop_scale = tuple(self.crop_scale)
        self.crop_ratio = tuple(self.crop_ratio)
        self.contrast = tuple(self.contrast)
        self.saturation = tuple(self.saturation)
        for name in ("crop_scale", "crop_ratio", "contrast", "saturation"):
            low, high = getattr(self, name)
            if not 0 < low <= high:
                raise ValueError(f"{name} must be a range 0 < low <= high, got {getattr(self, name)}")
        if self.crop_scale[1] >= 1:
            raise ValueError(f"crop_scale must not exceed 1 (the whole image), got {self.crop_scale}")
        if not 0 <= self.brightness <= 1:
            raise ValueError(f"brightness must be in [0, 1], got {self.brightness}")
        if not 0 <= self.hue <= 0.5:
            raise ValueError(f"hue must be in [0, 0.5] turns, got {self.hue}")

    def xǁAugmentConfigǁ__post_init____mutmut_33(self) -> None:
        self.crop_scale = tuple(self.crop_scale)
        self.crop_ratio = tuple(self.crop_ratio)
        self.contrast = tuple(self.contrast)
        self.saturation = tuple(self.saturation)
        for name in ("crop_scale", "crop_ratio", "contrast", "saturation"):
            low, high = getattr(self, name)
            if not 0 < low <= high:
                raise ValueError(f"{name} must be a range 0 < low <= high, got {getattr(self, name)}")
        if self.crop_scale[1] > 2:
            raise ValueError(f"crop_scale must not exceed 1 (the whole image), got {self.crop_scale}")
        if not 0 <= self.brightness <= 1:
            raise ValueError(f"brightness must be in [0, 1], got {self.brightness}")
        if not 0 <= self.hue <= 0.5:
            raise ValueError(f"hue must be in [0, 0.5] turns, got {self.hue}")

    def xǁAugmentConfigǁ__post_init____mutmut_34(self) -> None:
        self.crop_scale = tuple(self.crop_scale)
        self.crop_ratio = tuple(self.crop_ratio)
        self.contrast = tuple(self.contrast)
        self.saturation = tuple(self.saturation)
        for name in ("crop_scale", "crop_ratio", "contrast", "saturation"):
            low, high = getattr(self, name)
            if not 0 < low <= high:
                raise ValueError(f"{name} must be a range 0 < low <= high, got {getattr(self, name)}")
        if self.crop_scale[1] > 1:
            raise ValueError(None)
        if not 0 <= self.brightness <= 1:
            raise ValueError(f"brightness must be in [0, 1], got {self.brightness}")
        if not 0 <= self.hue <= 0.5:
            raise ValueError(f"hue must be in [0, 0.5] turns, got {self.hue}")

    def xǁAugmentConfigǁ__post_init____mutmut_35(self) -> None:
        self.crop_scale = tuple(self.crop_scale)
        self.crop_ratio = tuple(self.crop_ratio)
        self.contrast = tuple(self.contrast)
        self.saturation = tuple(self.saturation)
        for name in ("crop_scale", "crop_ratio", "contrast", "saturation"):
            low, high = getattr(self, name)
            if not 0 < low <= high:
                raise ValueError(f"{name} must be a range 0 < low <= high, got {getattr(self, name)}")
        if self.crop_scale[1] > 1:
            raise ValueError(f"crop_scale must not exceed 1 (the whole image), got {self.crop_scale}")
        if 0 <= self.brightness <= 1:
            raise ValueError(f"brightness must be in [0, 1], got {self.brightness}")
        if not 0 <= self.hue <= 0.5:
            raise ValueError(f"hue must be in [0, 0.5] turns, got {self.hue}")

    def xǁAugmentConfigǁ__post_init____mutmut_36(self) -> None:
        self.crop_scale = tuple(self.crop_scale)
        self.crop_ratio = tuple(self.crop_ratio)
        self.contrast = tuple(self.contrast)
        self.saturation = tuple(self.saturation)
        for name in ("crop_scale", "crop_ratio", "contrast", "saturation"):
            low, high = getattr(self, name)
            if not 0 < low <= high:
                raise ValueError(f"{name} must be a range 0 < low <= high, got {getattr(self, name)}")
        if self.crop_scale[1] > 1:
            raise ValueError(f"crop_scale must not exceed 1 (the whole image), got {self.crop_scale}")
        if not 1 <= self.brightness <= 1:
            raise ValueError(f"brightness must be in [0, 1], got {self.brightness}")
        if not 0 <= self.hue <= 0.5:
            raise ValueError(f"hue must be in [0, 0.5] turns, got {self.hue}")

    def xǁAugmentConfigǁ__post_init____mutmut_37(self) -> None:
        self.crop_scale = tuple(self.crop_scale)
        self.crop_ratio = tuple(self.crop_ratio)
        self.contrast = tuple(self.contrast)
        self.saturation = tuple(self.saturation)
        for name in ("crop_scale", "crop_ratio", "contrast", "saturation"):
            low, high = getattr(self, name)
            if not 0 < low <= high:
                raise ValueError(f"{name} must be a range 0 < low <= high, got {getattr(self, name)}")
        if self.crop_scale[1] > 1:
            raise ValueError(f"crop_scale must not exceed 1 (the whole image), got {self.crop_scale}")
        if not 0 < self.brightness <= 1:
            raise ValueError(f"brightness must be in [0, 1], got {self.brightness}")
        if not 0 <= self.hue <= 0.5:
            raise ValueError(f"hue must be in [0, 0.5] turns, got {self.hue}")

    def xǁAugmentConfigǁ__post_init____mutmut_38(self) -> None:
        self.crop_scale = tuple(self.crop_scale)
        self.crop_ratio = tuple(self.crop_ratio)
        self.contrast = tuple(self.contrast)
        self.saturation = tuple(self.saturation)
        for name in ("crop_scale", "crop_ratio", "contrast", "saturation"):
            low, high = getattr(self, name)
            if not 0 < low <= high:
                raise ValueError(f"{name} must be a range 0 < low <= high, got {getattr(self, name)}")
        if self.crop_scale[1] > 1:
            raise ValueError(f"crop_scale must not exceed 1 (the whole image), got {self.crop_scale}")
        if not 0 <= self.brightness < 1:
            raise ValueError(f"brightness must be in [0, 1], got {self.brightness}")
        if not 0 <= self.hue <= 0.5:
            raise ValueError(f"hue must be in [0, 0.5] turns, got {self.hue}")

    def xǁAugmentConfigǁ__post_init____mutmut_39(self) -> None:
        self.crop_scale = tuple(self.crop_scale)
        self.crop_ratio = tuple(self.crop_ratio)
        self.contrast = tuple(self.contrast)
        self.saturation = tuple(self.saturation)
        for name in ("crop_scale", "crop_ratio", "contrast", "saturation"):
            low, high = getattr(self, name)
            if not 0 < low <= high:
                raise ValueError(f"{name} must be a range 0 < low <= high, got {getattr(self, name)}")
        if self.crop_scale[1] > 1:
            raise ValueError(f"crop_scale must not exceed 1 (the whole image), got {self.crop_scale}")
        if not 0 <= self.brightness <= 2:
            raise ValueError(f"brightness must be in [0, 1], got {self.brightness}")
        if not 0 <= self.hue <= 0.5:
            raise ValueError(f"hue must be in [0, 0.5] turns, got {self.hue}")

    def xǁAugmentConfigǁ__post_init____mutmut_40(self) -> None:
        self.crop_scale = tuple(self.crop_scale)
        self.crop_ratio = tuple(self.crop_ratio)
        self.contrast = tuple(self.contrast)
        self.saturation = tuple(self.saturation)
        for name in ("crop_scale", "crop_ratio", "contrast", "saturation"):
            low, high = getattr(self, name)
            if not 0 < low <= high:
                raise ValueError(f"{name} must be a range 0 < low <= high, got {getattr(self, name)}")
        if self.crop_scale[1] > 1:
            raise ValueError(f"crop_scale must not exceed 1 (the whole image), got {self.crop_scale}")
        if not 0 <= self.brightness <= 1:
            raise ValueError(None)
        if not 0 <= self.hue <= 0.5:
            raise ValueError(f"hue must be in [0, 0.5] turns, got {self.hue}")

    def xǁAugmentConfigǁ__post_init____mutmut_41(self) -> None:
        self.crop_scale = tuple(self.crop_scale)
        self.crop_ratio = tuple(self.crop_ratio)
        self.contrast = tuple(self.contrast)
        self.saturation = tuple(self.saturation)
        for name in ("crop_scale", "crop_ratio", "contrast", "saturation"):
            low, high = getattr(self, name)
            if not 0 < low <= high:
                raise ValueError(f"{name} must be a range 0 < low <= high, got {getattr(self, name)}")
        if self.crop_scale[1] > 1:
            raise ValueError(f"crop_scale must not exceed 1 (the whole image), got {self.crop_scale}")
        if not 0 <= self.brightness <= 1:
            raise ValueError(f"brightness must be in [0, 1], got {self.brightness}")
        if 0 <= self.hue <= 0.5:
            raise ValueError(f"hue must be in [0, 0.5] turns, got {self.hue}")

    def xǁAugmentConfigǁ__post_init____mutmut_42(self) -> None:
        self.crop_scale = tuple(self.crop_scale)
        self.crop_ratio = tuple(self.crop_ratio)
        self.contrast = tuple(self.contrast)
        self.saturation = tuple(self.saturation)
        for name in ("crop_scale", "crop_ratio", "contrast", "saturation"):
            low, high = getattr(self, name)
            if not 0 < low <= high:
                raise ValueError(f"{name} must be a range 0 < low <= high, got {getattr(self, name)}")
        if self.crop_scale[1] > 1:
            raise ValueError(f"crop_scale must not exceed 1 (the whole image), got {self.crop_scale}")
        if not 0 <= self.brightness <= 1:
            raise ValueError(f"brightness must be in [0, 1], got {self.brightness}")
        if not 1 <= self.hue <= 0.5:
            raise ValueError(f"hue must be in [0, 0.5] turns, got {self.hue}")

    def xǁAugmentConfigǁ__post_init____mutmut_43(self) -> None:
        self.crop_scale = tuple(self.crop_scale)
        self.crop_ratio = tuple(self.crop_ratio)
        self.contrast = tuple(self.contrast)
        self.saturation = tuple(self.saturation)
        for name in ("crop_scale", "crop_ratio", "contrast", "saturation"):
            low, high = getattr(self, name)
            if not 0 < low <= high:
                raise ValueError(f"{name} must be a range 0 < low <= high, got {getattr(self, name)}")
        if self.crop_scale[1] > 1:
            raise ValueError(f"crop_scale must not exceed 1 (the whole image), got {self.crop_scale}")
        if not 0 <= self.brightness <= 1:
            raise ValueError(f"brightness must be in [0, 1], got {self.brightness}")
        if not 0 < self.hue <= 0.5:
            raise ValueError(f"hue must be in [0, 0.5] turns, got {self.hue}")

    def xǁAugmentConfigǁ__post_init____mutmut_44(self) -> None:
        self.crop_scale = tuple(self.crop_scale)
        self.crop_ratio = tuple(self.crop_ratio)
        self.contrast = tuple(self.contrast)
        self.saturation = tuple(self.saturation)
        for name in ("crop_scale", "crop_ratio", "contrast", "saturation"):
            low, high = getattr(self, name)
            if not 0 < low <= high:
                raise ValueError(f"{name} must be a range 0 < low <= high, got {getattr(self, name)}")
        if self.crop_scale[1] > 1:
            raise ValueError(f"crop_scale must not exceed 1 (the whole image), got {self.crop_scale}")
        if not 0 <= self.brightness <= 1:
            raise ValueError(f"brightness must be in [0, 1], got {self.brightness}")
        if not 0 <= self.hue < 0.5:
            raise ValueError(f"hue must be in [0, 0.5] turns, got {self.hue}")

    def xǁAugmentConfigǁ__post_init____mutmut_45(self) -> None:
        self.crop_scale = tuple(self.crop_scale)
        self.crop_ratio = tuple(self.crop_ratio)
        self.contrast = tuple(self.contrast)
        self.saturation = tuple(self.saturation)
        for name in ("crop_scale", "crop_ratio", "contrast", "saturation"):
            low, high = getattr(self, name)
            if not 0 < low <= high:
                raise ValueError(f"{name} must be a range 0 < low <= high, got {getattr(self, name)}")
        if self.crop_scale[1] > 1:
            raise ValueError(f"crop_scale must not exceed 1 (the whole image), got {self.crop_scale}")
        if not 0 <= self.brightness <= 1:
            raise ValueError(f"brightness must be in [0, 1], got {self.brightness}")
        if not 0 <= self.hue <= 1.5:
            raise ValueError(f"hue must be in [0, 0.5] turns, got {self.hue}")

    def xǁAugmentConfigǁ__post_init____mutmut_46(self) -> None:
        self.crop_scale = tuple(self.crop_scale)
        self.crop_ratio = tuple(self.crop_ratio)
        self.contrast = tuple(self.contrast)
        self.saturation = tuple(self.saturation)
        for name in ("crop_scale", "crop_ratio", "contrast", "saturation"):
            low, high = getattr(self, name)
            if not 0 < low <= high:
                raise ValueError(f"{name} must be a range 0 < low <= high, got {getattr(self, name)}")
        if self.crop_scale[1] > 1:
            raise ValueError(f"crop_scale must not exceed 1 (the whole image), got {self.crop_scale}")
        if not 0 <= self.brightness <= 1:
            raise ValueError(f"brightness must be in [0, 1], got {self.brightness}")
        if not 0 <= self.hue <= 0.5:
            raise ValueError(None)

mutants_xǁAugmentConfigǁ__post_init____mutmut['_mutmut_orig'] = AugmentConfig.xǁAugmentConfigǁ__post_init____mutmut_orig # type: ignore # mutmut generated
mutants_xǁAugmentConfigǁ__post_init____mutmut['xǁAugmentConfigǁ__post_init____mutmut_1'] = AugmentConfig.xǁAugmentConfigǁ__post_init____mutmut_1 # type: ignore # mutmut generated
mutants_xǁAugmentConfigǁ__post_init____mutmut['xǁAugmentConfigǁ__post_init____mutmut_2'] = AugmentConfig.xǁAugmentConfigǁ__post_init____mutmut_2 # type: ignore # mutmut generated
mutants_xǁAugmentConfigǁ__post_init____mutmut['xǁAugmentConfigǁ__post_init____mutmut_3'] = AugmentConfig.xǁAugmentConfigǁ__post_init____mutmut_3 # type: ignore # mutmut generated
mutants_xǁAugmentConfigǁ__post_init____mutmut['xǁAugmentConfigǁ__post_init____mutmut_4'] = AugmentConfig.xǁAugmentConfigǁ__post_init____mutmut_4 # type: ignore # mutmut generated
mutants_xǁAugmentConfigǁ__post_init____mutmut['xǁAugmentConfigǁ__post_init____mutmut_5'] = AugmentConfig.xǁAugmentConfigǁ__post_init____mutmut_5 # type: ignore # mutmut generated
mutants_xǁAugmentConfigǁ__post_init____mutmut['xǁAugmentConfigǁ__post_init____mutmut_6'] = AugmentConfig.xǁAugmentConfigǁ__post_init____mutmut_6 # type: ignore # mutmut generated
mutants_xǁAugmentConfigǁ__post_init____mutmut['xǁAugmentConfigǁ__post_init____mutmut_7'] = AugmentConfig.xǁAugmentConfigǁ__post_init____mutmut_7 # type: ignore # mutmut generated
mutants_xǁAugmentConfigǁ__post_init____mutmut['xǁAugmentConfigǁ__post_init____mutmut_8'] = AugmentConfig.xǁAugmentConfigǁ__post_init____mutmut_8 # type: ignore # mutmut generated
mutants_xǁAugmentConfigǁ__post_init____mutmut['xǁAugmentConfigǁ__post_init____mutmut_9'] = AugmentConfig.xǁAugmentConfigǁ__post_init____mutmut_9 # type: ignore # mutmut generated
mutants_xǁAugmentConfigǁ__post_init____mutmut['xǁAugmentConfigǁ__post_init____mutmut_10'] = AugmentConfig.xǁAugmentConfigǁ__post_init____mutmut_10 # type: ignore # mutmut generated
mutants_xǁAugmentConfigǁ__post_init____mutmut['xǁAugmentConfigǁ__post_init____mutmut_11'] = AugmentConfig.xǁAugmentConfigǁ__post_init____mutmut_11 # type: ignore # mutmut generated
mutants_xǁAugmentConfigǁ__post_init____mutmut['xǁAugmentConfigǁ__post_init____mutmut_12'] = AugmentConfig.xǁAugmentConfigǁ__post_init____mutmut_12 # type: ignore # mutmut generated
mutants_xǁAugmentConfigǁ__post_init____mutmut['xǁAugmentConfigǁ__post_init____mutmut_13'] = AugmentConfig.xǁAugmentConfigǁ__post_init____mutmut_13 # type: ignore # mutmut generated
mutants_xǁAugmentConfigǁ__post_init____mutmut['xǁAugmentConfigǁ__post_init____mutmut_14'] = AugmentConfig.xǁAugmentConfigǁ__post_init____mutmut_14 # type: ignore # mutmut generated
mutants_xǁAugmentConfigǁ__post_init____mutmut['xǁAugmentConfigǁ__post_init____mutmut_15'] = AugmentConfig.xǁAugmentConfigǁ__post_init____mutmut_15 # type: ignore # mutmut generated
mutants_xǁAugmentConfigǁ__post_init____mutmut['xǁAugmentConfigǁ__post_init____mutmut_16'] = AugmentConfig.xǁAugmentConfigǁ__post_init____mutmut_16 # type: ignore # mutmut generated
mutants_xǁAugmentConfigǁ__post_init____mutmut['xǁAugmentConfigǁ__post_init____mutmut_17'] = AugmentConfig.xǁAugmentConfigǁ__post_init____mutmut_17 # type: ignore # mutmut generated
mutants_xǁAugmentConfigǁ__post_init____mutmut['xǁAugmentConfigǁ__post_init____mutmut_18'] = AugmentConfig.xǁAugmentConfigǁ__post_init____mutmut_18 # type: ignore # mutmut generated
mutants_xǁAugmentConfigǁ__post_init____mutmut['xǁAugmentConfigǁ__post_init____mutmut_19'] = AugmentConfig.xǁAugmentConfigǁ__post_init____mutmut_19 # type: ignore # mutmut generated
mutants_xǁAugmentConfigǁ__post_init____mutmut['xǁAugmentConfigǁ__post_init____mutmut_20'] = AugmentConfig.xǁAugmentConfigǁ__post_init____mutmut_20 # type: ignore # mutmut generated
mutants_xǁAugmentConfigǁ__post_init____mutmut['xǁAugmentConfigǁ__post_init____mutmut_21'] = AugmentConfig.xǁAugmentConfigǁ__post_init____mutmut_21 # type: ignore # mutmut generated
mutants_xǁAugmentConfigǁ__post_init____mutmut['xǁAugmentConfigǁ__post_init____mutmut_22'] = AugmentConfig.xǁAugmentConfigǁ__post_init____mutmut_22 # type: ignore # mutmut generated
mutants_xǁAugmentConfigǁ__post_init____mutmut['xǁAugmentConfigǁ__post_init____mutmut_23'] = AugmentConfig.xǁAugmentConfigǁ__post_init____mutmut_23 # type: ignore # mutmut generated
mutants_xǁAugmentConfigǁ__post_init____mutmut['xǁAugmentConfigǁ__post_init____mutmut_24'] = AugmentConfig.xǁAugmentConfigǁ__post_init____mutmut_24 # type: ignore # mutmut generated
mutants_xǁAugmentConfigǁ__post_init____mutmut['xǁAugmentConfigǁ__post_init____mutmut_25'] = AugmentConfig.xǁAugmentConfigǁ__post_init____mutmut_25 # type: ignore # mutmut generated
mutants_xǁAugmentConfigǁ__post_init____mutmut['xǁAugmentConfigǁ__post_init____mutmut_26'] = AugmentConfig.xǁAugmentConfigǁ__post_init____mutmut_26 # type: ignore # mutmut generated
mutants_xǁAugmentConfigǁ__post_init____mutmut['xǁAugmentConfigǁ__post_init____mutmut_27'] = AugmentConfig.xǁAugmentConfigǁ__post_init____mutmut_27 # type: ignore # mutmut generated
mutants_xǁAugmentConfigǁ__post_init____mutmut['xǁAugmentConfigǁ__post_init____mutmut_28'] = AugmentConfig.xǁAugmentConfigǁ__post_init____mutmut_28 # type: ignore # mutmut generated
mutants_xǁAugmentConfigǁ__post_init____mutmut['xǁAugmentConfigǁ__post_init____mutmut_29'] = AugmentConfig.xǁAugmentConfigǁ__post_init____mutmut_29 # type: ignore # mutmut generated
mutants_xǁAugmentConfigǁ__post_init____mutmut['xǁAugmentConfigǁ__post_init____mutmut_30'] = AugmentConfig.xǁAugmentConfigǁ__post_init____mutmut_30 # type: ignore # mutmut generated
mutants_xǁAugmentConfigǁ__post_init____mutmut['xǁAugmentConfigǁ__post_init____mutmut_31'] = AugmentConfig.xǁAugmentConfigǁ__post_init____mutmut_31 # type: ignore # mutmut generated
mutants_xǁAugmentConfigǁ__post_init____mutmut['xǁAugmentConfigǁ__post_init____mutmut_32'] = AugmentConfig.xǁAugmentConfigǁ__post_init____mutmut_32 # type: ignore # mutmut generated
mutants_xǁAugmentConfigǁ__post_init____mutmut['xǁAugmentConfigǁ__post_init____mutmut_33'] = AugmentConfig.xǁAugmentConfigǁ__post_init____mutmut_33 # type: ignore # mutmut generated
mutants_xǁAugmentConfigǁ__post_init____mutmut['xǁAugmentConfigǁ__post_init____mutmut_34'] = AugmentConfig.xǁAugmentConfigǁ__post_init____mutmut_34 # type: ignore # mutmut generated
mutants_xǁAugmentConfigǁ__post_init____mutmut['xǁAugmentConfigǁ__post_init____mutmut_35'] = AugmentConfig.xǁAugmentConfigǁ__post_init____mutmut_35 # type: ignore # mutmut generated
mutants_xǁAugmentConfigǁ__post_init____mutmut['xǁAugmentConfigǁ__post_init____mutmut_36'] = AugmentConfig.xǁAugmentConfigǁ__post_init____mutmut_36 # type: ignore # mutmut generated
mutants_xǁAugmentConfigǁ__post_init____mutmut['xǁAugmentConfigǁ__post_init____mutmut_37'] = AugmentConfig.xǁAugmentConfigǁ__post_init____mutmut_37 # type: ignore # mutmut generated
mutants_xǁAugmentConfigǁ__post_init____mutmut['xǁAugmentConfigǁ__post_init____mutmut_38'] = AugmentConfig.xǁAugmentConfigǁ__post_init____mutmut_38 # type: ignore # mutmut generated
mutants_xǁAugmentConfigǁ__post_init____mutmut['xǁAugmentConfigǁ__post_init____mutmut_39'] = AugmentConfig.xǁAugmentConfigǁ__post_init____mutmut_39 # type: ignore # mutmut generated
mutants_xǁAugmentConfigǁ__post_init____mutmut['xǁAugmentConfigǁ__post_init____mutmut_40'] = AugmentConfig.xǁAugmentConfigǁ__post_init____mutmut_40 # type: ignore # mutmut generated
mutants_xǁAugmentConfigǁ__post_init____mutmut['xǁAugmentConfigǁ__post_init____mutmut_41'] = AugmentConfig.xǁAugmentConfigǁ__post_init____mutmut_41 # type: ignore # mutmut generated
mutants_xǁAugmentConfigǁ__post_init____mutmut['xǁAugmentConfigǁ__post_init____mutmut_42'] = AugmentConfig.xǁAugmentConfigǁ__post_init____mutmut_42 # type: ignore # mutmut generated
mutants_xǁAugmentConfigǁ__post_init____mutmut['xǁAugmentConfigǁ__post_init____mutmut_43'] = AugmentConfig.xǁAugmentConfigǁ__post_init____mutmut_43 # type: ignore # mutmut generated
mutants_xǁAugmentConfigǁ__post_init____mutmut['xǁAugmentConfigǁ__post_init____mutmut_44'] = AugmentConfig.xǁAugmentConfigǁ__post_init____mutmut_44 # type: ignore # mutmut generated
mutants_xǁAugmentConfigǁ__post_init____mutmut['xǁAugmentConfigǁ__post_init____mutmut_45'] = AugmentConfig.xǁAugmentConfigǁ__post_init____mutmut_45 # type: ignore # mutmut generated
mutants_xǁAugmentConfigǁ__post_init____mutmut['xǁAugmentConfigǁ__post_init____mutmut_46'] = AugmentConfig.xǁAugmentConfigǁ__post_init____mutmut_46 # type: ignore # mutmut generated


@dataclass
class AugmentParams:
    """One draw per sample, each (B,) float32: crop centre (cx, cy) and size (w, h) as fractions of the image,
    brightness delta, contrast / saturation factors, hue shift in turns."""

    cx: Tensor
    cy: Tensor
    w: Tensor
    h: Tensor
    brightness: Tensor
    contrast: Tensor
    saturation: Tensor
    hue: Tensor
mutants_x__uniform__mutmut: MutantDict = {}  # type: ignore


@_mutmut_mutated(mutants_x__uniform__mutmut)
def _uniform(n: int, low: float, high: float, generator: torch.Generator | None) -> Tensor:
    return low + (high - low) * torch.rand(n, generator=generator)


def x__uniform__mutmut_orig(n: int, low: float, high: float, generator: torch.Generator | None) -> Tensor:
    return low + (high - low) * torch.rand(n, generator=generator)


def x__uniform__mutmut_1(n: int, low: float, high: float, generator: torch.Generator | None) -> Tensor:
    return low - (high - low) * torch.rand(n, generator=generator)


def x__uniform__mutmut_2(n: int, low: float, high: float, generator: torch.Generator | None) -> Tensor:
    return low + (high - low) / torch.rand(n, generator=generator)


def x__uniform__mutmut_3(n: int, low: float, high: float, generator: torch.Generator | None) -> Tensor:
    return low + (high + low) * torch.rand(n, generator=generator)


def x__uniform__mutmut_4(n: int, low: float, high: float, generator: torch.Generator | None) -> Tensor:
    return low + (high - low) * torch.rand(None, generator=generator)


def x__uniform__mutmut_5(n: int, low: float, high: float, generator: torch.Generator | None) -> Tensor:
    return low + (high - low) * torch.rand(n, generator=None)


def x__uniform__mutmut_6(n: int, low: float, high: float, generator: torch.Generator | None) -> Tensor:
    return low + (high - low) * torch.rand(generator=generator)


def x__uniform__mutmut_7(n: int, low: float, high: float, generator: torch.Generator | None) -> Tensor:
    return low + (high - low) * torch.rand(n, )

mutants_x__uniform__mutmut['_mutmut_orig'] = x__uniform__mutmut_orig # type: ignore # mutmut generated
mutants_x__uniform__mutmut['x__uniform__mutmut_1'] = x__uniform__mutmut_1 # type: ignore # mutmut generated
mutants_x__uniform__mutmut['x__uniform__mutmut_2'] = x__uniform__mutmut_2 # type: ignore # mutmut generated
mutants_x__uniform__mutmut['x__uniform__mutmut_3'] = x__uniform__mutmut_3 # type: ignore # mutmut generated
mutants_x__uniform__mutmut['x__uniform__mutmut_4'] = x__uniform__mutmut_4 # type: ignore # mutmut generated
mutants_x__uniform__mutmut['x__uniform__mutmut_5'] = x__uniform__mutmut_5 # type: ignore # mutmut generated
mutants_x__uniform__mutmut['x__uniform__mutmut_6'] = x__uniform__mutmut_6 # type: ignore # mutmut generated
mutants_x__uniform__mutmut['x__uniform__mutmut_7'] = x__uniform__mutmut_7 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut: MutantDict = {}  # type: ignore


@_mutmut_mutated(mutants_x_sample_params__mutmut)
def sample_params(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_orig(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_1(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = None
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_2(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(None, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_3(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, None)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_4(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(*config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_5(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_6(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, )
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_7(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = None
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_8(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(None, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_9(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, None, math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_10(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), None, generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_11(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), None)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_12(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_13(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_14(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_15(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), )
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_16(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(None), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_17(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[1]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_18(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(None), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_19(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[2]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_20(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = None
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_21(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = None
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_22(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=None)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_23(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height * width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_24(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio / height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_25(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale / ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_26(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=2.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_27(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = None
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_28(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=None)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_29(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width * height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_30(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio / width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_31(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale * ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_32(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=2.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_33(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = None
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_34(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 - (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_35(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w * 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_36(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 3 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_37(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) / torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_38(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 + w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_39(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (2 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_40(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(None, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_41(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=None)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_42(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_43(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, )
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_44(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = None
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_45(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 - (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_46(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h * 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_47(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 3 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_48(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) / torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_49(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 + h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_50(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (2 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_51(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(None, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_52(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=None)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_53(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_54(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, )
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_55(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=None,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_56(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=None,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_57(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=None,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_58(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=None,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_59(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=None,
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_60(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=None,
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_61(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=None,
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_62(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=None,
    )


def x_sample_params__mutmut_63(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_64(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_65(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_66(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_67(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_68(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_69(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_70(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        )


def x_sample_params__mutmut_71(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(None, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_72(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, None, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_73(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, None, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_74(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, None),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_75(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(-config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_76(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_77(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_78(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, ),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_79(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, +config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_80(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(None, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_81(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, None),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_82(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(*config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_83(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_84(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, ),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_85(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(None, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_86(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, None),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_87(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(*config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_88(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_89(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, ),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_90(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(None, -config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_91(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, None, config.hue, generator),
    )


def x_sample_params__mutmut_92(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, None, generator),
    )


def x_sample_params__mutmut_93(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, None),
    )


def x_sample_params__mutmut_94(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(-config.hue, config.hue, generator),
    )


def x_sample_params__mutmut_95(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, config.hue, generator),
    )


def x_sample_params__mutmut_96(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, generator),
    )


def x_sample_params__mutmut_97(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, ),
    )


def x_sample_params__mutmut_98(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, +config.hue, config.hue, generator),
    )

mutants_x_sample_params__mutmut['_mutmut_orig'] = x_sample_params__mutmut_orig # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_1'] = x_sample_params__mutmut_1 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_2'] = x_sample_params__mutmut_2 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_3'] = x_sample_params__mutmut_3 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_4'] = x_sample_params__mutmut_4 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_5'] = x_sample_params__mutmut_5 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_6'] = x_sample_params__mutmut_6 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_7'] = x_sample_params__mutmut_7 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_8'] = x_sample_params__mutmut_8 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_9'] = x_sample_params__mutmut_9 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_10'] = x_sample_params__mutmut_10 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_11'] = x_sample_params__mutmut_11 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_12'] = x_sample_params__mutmut_12 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_13'] = x_sample_params__mutmut_13 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_14'] = x_sample_params__mutmut_14 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_15'] = x_sample_params__mutmut_15 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_16'] = x_sample_params__mutmut_16 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_17'] = x_sample_params__mutmut_17 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_18'] = x_sample_params__mutmut_18 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_19'] = x_sample_params__mutmut_19 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_20'] = x_sample_params__mutmut_20 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_21'] = x_sample_params__mutmut_21 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_22'] = x_sample_params__mutmut_22 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_23'] = x_sample_params__mutmut_23 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_24'] = x_sample_params__mutmut_24 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_25'] = x_sample_params__mutmut_25 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_26'] = x_sample_params__mutmut_26 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_27'] = x_sample_params__mutmut_27 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_28'] = x_sample_params__mutmut_28 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_29'] = x_sample_params__mutmut_29 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_30'] = x_sample_params__mutmut_30 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_31'] = x_sample_params__mutmut_31 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_32'] = x_sample_params__mutmut_32 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_33'] = x_sample_params__mutmut_33 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_34'] = x_sample_params__mutmut_34 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_35'] = x_sample_params__mutmut_35 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_36'] = x_sample_params__mutmut_36 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_37'] = x_sample_params__mutmut_37 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_38'] = x_sample_params__mutmut_38 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_39'] = x_sample_params__mutmut_39 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_40'] = x_sample_params__mutmut_40 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_41'] = x_sample_params__mutmut_41 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_42'] = x_sample_params__mutmut_42 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_43'] = x_sample_params__mutmut_43 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_44'] = x_sample_params__mutmut_44 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_45'] = x_sample_params__mutmut_45 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_46'] = x_sample_params__mutmut_46 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_47'] = x_sample_params__mutmut_47 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_48'] = x_sample_params__mutmut_48 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_49'] = x_sample_params__mutmut_49 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_50'] = x_sample_params__mutmut_50 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_51'] = x_sample_params__mutmut_51 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_52'] = x_sample_params__mutmut_52 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_53'] = x_sample_params__mutmut_53 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_54'] = x_sample_params__mutmut_54 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_55'] = x_sample_params__mutmut_55 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_56'] = x_sample_params__mutmut_56 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_57'] = x_sample_params__mutmut_57 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_58'] = x_sample_params__mutmut_58 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_59'] = x_sample_params__mutmut_59 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_60'] = x_sample_params__mutmut_60 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_61'] = x_sample_params__mutmut_61 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_62'] = x_sample_params__mutmut_62 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_63'] = x_sample_params__mutmut_63 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_64'] = x_sample_params__mutmut_64 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_65'] = x_sample_params__mutmut_65 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_66'] = x_sample_params__mutmut_66 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_67'] = x_sample_params__mutmut_67 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_68'] = x_sample_params__mutmut_68 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_69'] = x_sample_params__mutmut_69 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_70'] = x_sample_params__mutmut_70 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_71'] = x_sample_params__mutmut_71 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_72'] = x_sample_params__mutmut_72 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_73'] = x_sample_params__mutmut_73 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_74'] = x_sample_params__mutmut_74 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_75'] = x_sample_params__mutmut_75 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_76'] = x_sample_params__mutmut_76 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_77'] = x_sample_params__mutmut_77 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_78'] = x_sample_params__mutmut_78 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_79'] = x_sample_params__mutmut_79 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_80'] = x_sample_params__mutmut_80 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_81'] = x_sample_params__mutmut_81 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_82'] = x_sample_params__mutmut_82 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_83'] = x_sample_params__mutmut_83 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_84'] = x_sample_params__mutmut_84 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_85'] = x_sample_params__mutmut_85 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_86'] = x_sample_params__mutmut_86 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_87'] = x_sample_params__mutmut_87 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_88'] = x_sample_params__mutmut_88 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_89'] = x_sample_params__mutmut_89 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_90'] = x_sample_params__mutmut_90 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_91'] = x_sample_params__mutmut_91 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_92'] = x_sample_params__mutmut_92 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_93'] = x_sample_params__mutmut_93 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_94'] = x_sample_params__mutmut_94 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_95'] = x_sample_params__mutmut_95 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_96'] = x_sample_params__mutmut_96 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_97'] = x_sample_params__mutmut_97 # type: ignore # mutmut generated
mutants_x_sample_params__mutmut['x_sample_params__mutmut_98'] = x_sample_params__mutmut_98 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut: MutantDict = {}  # type: ignore


@_mutmut_mutated(mutants_x_rgb_to_hsv__mutmut)
def rgb_to_hsv(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_orig(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_1(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = None
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_2(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=None)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_3(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=2)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_4(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = None
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_5(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=None)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_6(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=2)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_7(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = None
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_8(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=None)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_9(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=2)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_10(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = None
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_11(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc + minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_12(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = None
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_13(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(None, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_14(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, None, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_15(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, None)
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_16(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_17(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_18(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, )
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_19(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta >= 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_20(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 1, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_21(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(None))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_22(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = None
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_23(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(None, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_24(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, None, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_25(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, None)
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_26(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_27(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_28(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, )
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_29(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc != r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_30(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) / 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_31(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) * safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_32(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g + b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_33(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 7, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_34(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(None, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_35(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, None, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_36(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, None))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_37(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where((b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_38(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_39(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, ))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_40(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc != g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_41(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe - 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_42(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) * safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_43(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b + r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_44(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 3, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_45(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe - 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_46(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) * safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_47(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r + g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_48(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 5))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_49(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = None
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_50(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(None, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_51(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, None, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_52(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, None)
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_53(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_54(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_55(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, )
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_56(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta >= 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_57(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 1, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_58(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue * 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_59(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 7, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_60(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(None))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_61(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = None
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_62(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(None, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_63(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, None, torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_64(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), None)
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_65(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_66(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_67(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), )
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_68(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc >= 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_69(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 1, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_70(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta * torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_71(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(None, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_72(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, None, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_73(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, None), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_74(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_75(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_76(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, ), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_77(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc >= 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_78(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 1, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_79(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(None)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_80(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(None))
    return torch.stack([hue, sat, maxc], dim=1)


def x_rgb_to_hsv__mutmut_81(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack(None, dim=1)


def x_rgb_to_hsv__mutmut_82(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=None)


def x_rgb_to_hsv__mutmut_83(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack(dim=1)


def x_rgb_to_hsv__mutmut_84(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], )


def x_rgb_to_hsv__mutmut_85(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=2)

mutants_x_rgb_to_hsv__mutmut['_mutmut_orig'] = x_rgb_to_hsv__mutmut_orig # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_1'] = x_rgb_to_hsv__mutmut_1 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_2'] = x_rgb_to_hsv__mutmut_2 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_3'] = x_rgb_to_hsv__mutmut_3 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_4'] = x_rgb_to_hsv__mutmut_4 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_5'] = x_rgb_to_hsv__mutmut_5 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_6'] = x_rgb_to_hsv__mutmut_6 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_7'] = x_rgb_to_hsv__mutmut_7 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_8'] = x_rgb_to_hsv__mutmut_8 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_9'] = x_rgb_to_hsv__mutmut_9 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_10'] = x_rgb_to_hsv__mutmut_10 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_11'] = x_rgb_to_hsv__mutmut_11 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_12'] = x_rgb_to_hsv__mutmut_12 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_13'] = x_rgb_to_hsv__mutmut_13 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_14'] = x_rgb_to_hsv__mutmut_14 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_15'] = x_rgb_to_hsv__mutmut_15 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_16'] = x_rgb_to_hsv__mutmut_16 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_17'] = x_rgb_to_hsv__mutmut_17 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_18'] = x_rgb_to_hsv__mutmut_18 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_19'] = x_rgb_to_hsv__mutmut_19 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_20'] = x_rgb_to_hsv__mutmut_20 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_21'] = x_rgb_to_hsv__mutmut_21 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_22'] = x_rgb_to_hsv__mutmut_22 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_23'] = x_rgb_to_hsv__mutmut_23 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_24'] = x_rgb_to_hsv__mutmut_24 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_25'] = x_rgb_to_hsv__mutmut_25 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_26'] = x_rgb_to_hsv__mutmut_26 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_27'] = x_rgb_to_hsv__mutmut_27 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_28'] = x_rgb_to_hsv__mutmut_28 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_29'] = x_rgb_to_hsv__mutmut_29 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_30'] = x_rgb_to_hsv__mutmut_30 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_31'] = x_rgb_to_hsv__mutmut_31 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_32'] = x_rgb_to_hsv__mutmut_32 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_33'] = x_rgb_to_hsv__mutmut_33 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_34'] = x_rgb_to_hsv__mutmut_34 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_35'] = x_rgb_to_hsv__mutmut_35 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_36'] = x_rgb_to_hsv__mutmut_36 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_37'] = x_rgb_to_hsv__mutmut_37 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_38'] = x_rgb_to_hsv__mutmut_38 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_39'] = x_rgb_to_hsv__mutmut_39 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_40'] = x_rgb_to_hsv__mutmut_40 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_41'] = x_rgb_to_hsv__mutmut_41 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_42'] = x_rgb_to_hsv__mutmut_42 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_43'] = x_rgb_to_hsv__mutmut_43 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_44'] = x_rgb_to_hsv__mutmut_44 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_45'] = x_rgb_to_hsv__mutmut_45 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_46'] = x_rgb_to_hsv__mutmut_46 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_47'] = x_rgb_to_hsv__mutmut_47 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_48'] = x_rgb_to_hsv__mutmut_48 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_49'] = x_rgb_to_hsv__mutmut_49 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_50'] = x_rgb_to_hsv__mutmut_50 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_51'] = x_rgb_to_hsv__mutmut_51 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_52'] = x_rgb_to_hsv__mutmut_52 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_53'] = x_rgb_to_hsv__mutmut_53 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_54'] = x_rgb_to_hsv__mutmut_54 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_55'] = x_rgb_to_hsv__mutmut_55 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_56'] = x_rgb_to_hsv__mutmut_56 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_57'] = x_rgb_to_hsv__mutmut_57 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_58'] = x_rgb_to_hsv__mutmut_58 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_59'] = x_rgb_to_hsv__mutmut_59 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_60'] = x_rgb_to_hsv__mutmut_60 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_61'] = x_rgb_to_hsv__mutmut_61 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_62'] = x_rgb_to_hsv__mutmut_62 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_63'] = x_rgb_to_hsv__mutmut_63 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_64'] = x_rgb_to_hsv__mutmut_64 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_65'] = x_rgb_to_hsv__mutmut_65 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_66'] = x_rgb_to_hsv__mutmut_66 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_67'] = x_rgb_to_hsv__mutmut_67 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_68'] = x_rgb_to_hsv__mutmut_68 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_69'] = x_rgb_to_hsv__mutmut_69 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_70'] = x_rgb_to_hsv__mutmut_70 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_71'] = x_rgb_to_hsv__mutmut_71 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_72'] = x_rgb_to_hsv__mutmut_72 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_73'] = x_rgb_to_hsv__mutmut_73 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_74'] = x_rgb_to_hsv__mutmut_74 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_75'] = x_rgb_to_hsv__mutmut_75 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_76'] = x_rgb_to_hsv__mutmut_76 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_77'] = x_rgb_to_hsv__mutmut_77 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_78'] = x_rgb_to_hsv__mutmut_78 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_79'] = x_rgb_to_hsv__mutmut_79 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_80'] = x_rgb_to_hsv__mutmut_80 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_81'] = x_rgb_to_hsv__mutmut_81 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_82'] = x_rgb_to_hsv__mutmut_82 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_83'] = x_rgb_to_hsv__mutmut_83 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_84'] = x_rgb_to_hsv__mutmut_84 # type: ignore # mutmut generated
mutants_x_rgb_to_hsv__mutmut['x_rgb_to_hsv__mutmut_85'] = x_rgb_to_hsv__mutmut_85 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut: MutantDict = {}  # type: ignore


@_mutmut_mutated(mutants_x_hsv_to_rgb__mutmut)
def hsv_to_rgb(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_orig(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_1(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = None
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_2(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=None)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_3(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=2)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_4(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = None
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_5(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h / 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_6(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 7
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_7(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = None
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_8(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = None
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_9(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 + sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_10(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = None
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_11(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v / (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_12(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 + s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_13(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (2 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_14(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v / (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_15(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 + s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_16(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (2 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_17(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s / f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_18(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v / (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_19(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 + s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_20(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (2 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_21(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s / (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_22(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 + f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_23(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (2 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_24(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = None  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_25(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() / 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_26(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 7  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_27(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = None
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_28(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        None
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_29(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack(None, dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_30(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=None),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_31(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack(dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_32(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], ),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_33(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=2),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_34(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack(None, dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_35(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=None),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_36(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack(dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_37(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], ),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_38(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=2),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_39(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack(None, dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_40(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=None),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_41(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack(dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_42(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], ),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_43(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=2),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_44(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack(None, dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_45(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=None),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_46(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack(dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_47(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], ),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_48(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=2),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_49(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack(None, dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_50(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=None),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_51(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack(dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_52(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], ),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_53(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=2),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_54(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack(None, dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_55(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=None),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_56(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack(dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_57(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], ),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_58(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=2),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_59(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = None
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_60(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(None, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_61(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, None, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_62(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, None, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_63(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, None, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_64(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, None)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_65(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(-1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_66(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_67(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_68(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_69(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, )
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_70(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(2, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_71(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, +1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_72(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -2, 3, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_73(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 4, -1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_74(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, +1, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_75(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -2, -1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_76(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, +1)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_77(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -2)
    return candidates.gather(0, index)[0]


def x_hsv_to_rgb__mutmut_78(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(None, index)[0]


def x_hsv_to_rgb__mutmut_79(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, None)[0]


def x_hsv_to_rgb__mutmut_80(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(index)[0]


def x_hsv_to_rgb__mutmut_81(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, )[0]


def x_hsv_to_rgb__mutmut_82(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(1, index)[0]


def x_hsv_to_rgb__mutmut_83(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[1]

mutants_x_hsv_to_rgb__mutmut['_mutmut_orig'] = x_hsv_to_rgb__mutmut_orig # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_1'] = x_hsv_to_rgb__mutmut_1 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_2'] = x_hsv_to_rgb__mutmut_2 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_3'] = x_hsv_to_rgb__mutmut_3 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_4'] = x_hsv_to_rgb__mutmut_4 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_5'] = x_hsv_to_rgb__mutmut_5 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_6'] = x_hsv_to_rgb__mutmut_6 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_7'] = x_hsv_to_rgb__mutmut_7 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_8'] = x_hsv_to_rgb__mutmut_8 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_9'] = x_hsv_to_rgb__mutmut_9 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_10'] = x_hsv_to_rgb__mutmut_10 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_11'] = x_hsv_to_rgb__mutmut_11 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_12'] = x_hsv_to_rgb__mutmut_12 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_13'] = x_hsv_to_rgb__mutmut_13 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_14'] = x_hsv_to_rgb__mutmut_14 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_15'] = x_hsv_to_rgb__mutmut_15 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_16'] = x_hsv_to_rgb__mutmut_16 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_17'] = x_hsv_to_rgb__mutmut_17 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_18'] = x_hsv_to_rgb__mutmut_18 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_19'] = x_hsv_to_rgb__mutmut_19 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_20'] = x_hsv_to_rgb__mutmut_20 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_21'] = x_hsv_to_rgb__mutmut_21 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_22'] = x_hsv_to_rgb__mutmut_22 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_23'] = x_hsv_to_rgb__mutmut_23 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_24'] = x_hsv_to_rgb__mutmut_24 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_25'] = x_hsv_to_rgb__mutmut_25 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_26'] = x_hsv_to_rgb__mutmut_26 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_27'] = x_hsv_to_rgb__mutmut_27 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_28'] = x_hsv_to_rgb__mutmut_28 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_29'] = x_hsv_to_rgb__mutmut_29 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_30'] = x_hsv_to_rgb__mutmut_30 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_31'] = x_hsv_to_rgb__mutmut_31 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_32'] = x_hsv_to_rgb__mutmut_32 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_33'] = x_hsv_to_rgb__mutmut_33 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_34'] = x_hsv_to_rgb__mutmut_34 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_35'] = x_hsv_to_rgb__mutmut_35 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_36'] = x_hsv_to_rgb__mutmut_36 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_37'] = x_hsv_to_rgb__mutmut_37 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_38'] = x_hsv_to_rgb__mutmut_38 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_39'] = x_hsv_to_rgb__mutmut_39 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_40'] = x_hsv_to_rgb__mutmut_40 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_41'] = x_hsv_to_rgb__mutmut_41 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_42'] = x_hsv_to_rgb__mutmut_42 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_43'] = x_hsv_to_rgb__mutmut_43 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_44'] = x_hsv_to_rgb__mutmut_44 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_45'] = x_hsv_to_rgb__mutmut_45 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_46'] = x_hsv_to_rgb__mutmut_46 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_47'] = x_hsv_to_rgb__mutmut_47 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_48'] = x_hsv_to_rgb__mutmut_48 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_49'] = x_hsv_to_rgb__mutmut_49 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_50'] = x_hsv_to_rgb__mutmut_50 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_51'] = x_hsv_to_rgb__mutmut_51 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_52'] = x_hsv_to_rgb__mutmut_52 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_53'] = x_hsv_to_rgb__mutmut_53 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_54'] = x_hsv_to_rgb__mutmut_54 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_55'] = x_hsv_to_rgb__mutmut_55 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_56'] = x_hsv_to_rgb__mutmut_56 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_57'] = x_hsv_to_rgb__mutmut_57 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_58'] = x_hsv_to_rgb__mutmut_58 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_59'] = x_hsv_to_rgb__mutmut_59 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_60'] = x_hsv_to_rgb__mutmut_60 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_61'] = x_hsv_to_rgb__mutmut_61 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_62'] = x_hsv_to_rgb__mutmut_62 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_63'] = x_hsv_to_rgb__mutmut_63 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_64'] = x_hsv_to_rgb__mutmut_64 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_65'] = x_hsv_to_rgb__mutmut_65 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_66'] = x_hsv_to_rgb__mutmut_66 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_67'] = x_hsv_to_rgb__mutmut_67 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_68'] = x_hsv_to_rgb__mutmut_68 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_69'] = x_hsv_to_rgb__mutmut_69 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_70'] = x_hsv_to_rgb__mutmut_70 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_71'] = x_hsv_to_rgb__mutmut_71 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_72'] = x_hsv_to_rgb__mutmut_72 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_73'] = x_hsv_to_rgb__mutmut_73 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_74'] = x_hsv_to_rgb__mutmut_74 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_75'] = x_hsv_to_rgb__mutmut_75 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_76'] = x_hsv_to_rgb__mutmut_76 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_77'] = x_hsv_to_rgb__mutmut_77 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_78'] = x_hsv_to_rgb__mutmut_78 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_79'] = x_hsv_to_rgb__mutmut_79 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_80'] = x_hsv_to_rgb__mutmut_80 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_81'] = x_hsv_to_rgb__mutmut_81 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_82'] = x_hsv_to_rgb__mutmut_82 # type: ignore # mutmut generated
mutants_x_hsv_to_rgb__mutmut['x_hsv_to_rgb__mutmut_83'] = x_hsv_to_rgb__mutmut_83 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut: MutantDict = {}  # type: ignore


@_mutmut_mutated(mutants_x_apply_augment__mutmut)
def apply_augment(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_orig(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_1(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 and images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_2(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim == 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_3(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 5 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_4(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[2] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_5(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] == 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_6(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 4:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_7(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(None)
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_8(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(None)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_9(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = None
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_10(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[1]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_11(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = None
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_12(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(None, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_13(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, None) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_14(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_15(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, ) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_16(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(None).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_17(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape == (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_18(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(None)
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_19(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[1]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_20(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = None
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_21(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(None)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_22(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = None
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_23(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        None, dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_24(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=None
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_25(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_26(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_27(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack(None, dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_28(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=None), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_29(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack(dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_30(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], ), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_31(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx + 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_32(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 / p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_33(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 3 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_34(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 2], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_35(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=2), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_36(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack(None, dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_37(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=None)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_38(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack(dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_39(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], )], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_40(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy + 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_41(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 / p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_42(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 3 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_43(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 2], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_44(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=2)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_45(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=2
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_46(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = None
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_47(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(None, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_48(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, None, align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_49(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=None)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_50(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_51(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_52(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), )
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_53(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(None), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_54(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=True)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_55(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = None
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_56(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(None, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_57(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, None, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_58(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode=None, padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_59(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode=None, align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_60(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=None)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_61(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_62(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_63(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_64(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_65(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", )
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_66(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="XXbilinearXX", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_67(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="BILINEAR", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_68(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="XXborderXX", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_69(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="BORDER", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_70(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=True)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_71(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = None
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_72(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(None, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_73(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, None)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_74(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_75(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, )
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_76(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x - p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_77(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(None, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_78(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, None, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_79(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, None, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_80(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, None)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_81(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_82(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_83(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_84(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, )).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_85(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 2, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_86(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 2, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_87(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 2)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_88(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(1, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_89(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 2)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_90(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = None
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_91(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=None, keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_92(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=None)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_93(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_94(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), )
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_95(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(3, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_96(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 4), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_97(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=False)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_98(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = None
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_99(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(None, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_100(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, None)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_101(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_102(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, )
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_103(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) - mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_104(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) / p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_105(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x + mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_106(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(None, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_107(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, None, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_108(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, None, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_109(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, None) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_110(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_111(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_112(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_113(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, ) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_114(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 2, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_115(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 2, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_116(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 2) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_117(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(1, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_118(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 2)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_119(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = None
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_120(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(None)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_121(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = None  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_122(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] - p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_123(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 1] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_124(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(None, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_125(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, None, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_126(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, None)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_127(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_128(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_129(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, )  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_130(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 2, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_131(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 2)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_132(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = None
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_133(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(None, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_134(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, None)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_135(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_136(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, )
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_137(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] / p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_138(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 2] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_139(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(None, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_140(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, None, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_141(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, None)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_142(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_143(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_144(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, )).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_145(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 2, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_146(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 2)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_147(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(1, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_148(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 2)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def x_apply_augment__mutmut_149(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(None)


def x_apply_augment__mutmut_150(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack(None, dim=1))


def x_apply_augment__mutmut_151(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=None))


def x_apply_augment__mutmut_152(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack(dim=1))


def x_apply_augment__mutmut_153(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], ))


def x_apply_augment__mutmut_154(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 3]], dim=1))


def x_apply_augment__mutmut_155(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=2))

mutants_x_apply_augment__mutmut['_mutmut_orig'] = x_apply_augment__mutmut_orig # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_1'] = x_apply_augment__mutmut_1 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_2'] = x_apply_augment__mutmut_2 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_3'] = x_apply_augment__mutmut_3 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_4'] = x_apply_augment__mutmut_4 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_5'] = x_apply_augment__mutmut_5 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_6'] = x_apply_augment__mutmut_6 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_7'] = x_apply_augment__mutmut_7 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_8'] = x_apply_augment__mutmut_8 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_9'] = x_apply_augment__mutmut_9 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_10'] = x_apply_augment__mutmut_10 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_11'] = x_apply_augment__mutmut_11 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_12'] = x_apply_augment__mutmut_12 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_13'] = x_apply_augment__mutmut_13 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_14'] = x_apply_augment__mutmut_14 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_15'] = x_apply_augment__mutmut_15 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_16'] = x_apply_augment__mutmut_16 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_17'] = x_apply_augment__mutmut_17 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_18'] = x_apply_augment__mutmut_18 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_19'] = x_apply_augment__mutmut_19 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_20'] = x_apply_augment__mutmut_20 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_21'] = x_apply_augment__mutmut_21 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_22'] = x_apply_augment__mutmut_22 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_23'] = x_apply_augment__mutmut_23 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_24'] = x_apply_augment__mutmut_24 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_25'] = x_apply_augment__mutmut_25 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_26'] = x_apply_augment__mutmut_26 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_27'] = x_apply_augment__mutmut_27 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_28'] = x_apply_augment__mutmut_28 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_29'] = x_apply_augment__mutmut_29 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_30'] = x_apply_augment__mutmut_30 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_31'] = x_apply_augment__mutmut_31 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_32'] = x_apply_augment__mutmut_32 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_33'] = x_apply_augment__mutmut_33 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_34'] = x_apply_augment__mutmut_34 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_35'] = x_apply_augment__mutmut_35 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_36'] = x_apply_augment__mutmut_36 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_37'] = x_apply_augment__mutmut_37 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_38'] = x_apply_augment__mutmut_38 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_39'] = x_apply_augment__mutmut_39 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_40'] = x_apply_augment__mutmut_40 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_41'] = x_apply_augment__mutmut_41 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_42'] = x_apply_augment__mutmut_42 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_43'] = x_apply_augment__mutmut_43 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_44'] = x_apply_augment__mutmut_44 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_45'] = x_apply_augment__mutmut_45 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_46'] = x_apply_augment__mutmut_46 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_47'] = x_apply_augment__mutmut_47 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_48'] = x_apply_augment__mutmut_48 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_49'] = x_apply_augment__mutmut_49 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_50'] = x_apply_augment__mutmut_50 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_51'] = x_apply_augment__mutmut_51 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_52'] = x_apply_augment__mutmut_52 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_53'] = x_apply_augment__mutmut_53 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_54'] = x_apply_augment__mutmut_54 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_55'] = x_apply_augment__mutmut_55 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_56'] = x_apply_augment__mutmut_56 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_57'] = x_apply_augment__mutmut_57 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_58'] = x_apply_augment__mutmut_58 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_59'] = x_apply_augment__mutmut_59 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_60'] = x_apply_augment__mutmut_60 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_61'] = x_apply_augment__mutmut_61 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_62'] = x_apply_augment__mutmut_62 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_63'] = x_apply_augment__mutmut_63 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_64'] = x_apply_augment__mutmut_64 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_65'] = x_apply_augment__mutmut_65 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_66'] = x_apply_augment__mutmut_66 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_67'] = x_apply_augment__mutmut_67 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_68'] = x_apply_augment__mutmut_68 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_69'] = x_apply_augment__mutmut_69 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_70'] = x_apply_augment__mutmut_70 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_71'] = x_apply_augment__mutmut_71 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_72'] = x_apply_augment__mutmut_72 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_73'] = x_apply_augment__mutmut_73 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_74'] = x_apply_augment__mutmut_74 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_75'] = x_apply_augment__mutmut_75 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_76'] = x_apply_augment__mutmut_76 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_77'] = x_apply_augment__mutmut_77 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_78'] = x_apply_augment__mutmut_78 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_79'] = x_apply_augment__mutmut_79 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_80'] = x_apply_augment__mutmut_80 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_81'] = x_apply_augment__mutmut_81 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_82'] = x_apply_augment__mutmut_82 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_83'] = x_apply_augment__mutmut_83 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_84'] = x_apply_augment__mutmut_84 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_85'] = x_apply_augment__mutmut_85 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_86'] = x_apply_augment__mutmut_86 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_87'] = x_apply_augment__mutmut_87 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_88'] = x_apply_augment__mutmut_88 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_89'] = x_apply_augment__mutmut_89 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_90'] = x_apply_augment__mutmut_90 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_91'] = x_apply_augment__mutmut_91 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_92'] = x_apply_augment__mutmut_92 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_93'] = x_apply_augment__mutmut_93 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_94'] = x_apply_augment__mutmut_94 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_95'] = x_apply_augment__mutmut_95 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_96'] = x_apply_augment__mutmut_96 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_97'] = x_apply_augment__mutmut_97 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_98'] = x_apply_augment__mutmut_98 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_99'] = x_apply_augment__mutmut_99 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_100'] = x_apply_augment__mutmut_100 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_101'] = x_apply_augment__mutmut_101 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_102'] = x_apply_augment__mutmut_102 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_103'] = x_apply_augment__mutmut_103 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_104'] = x_apply_augment__mutmut_104 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_105'] = x_apply_augment__mutmut_105 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_106'] = x_apply_augment__mutmut_106 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_107'] = x_apply_augment__mutmut_107 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_108'] = x_apply_augment__mutmut_108 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_109'] = x_apply_augment__mutmut_109 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_110'] = x_apply_augment__mutmut_110 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_111'] = x_apply_augment__mutmut_111 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_112'] = x_apply_augment__mutmut_112 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_113'] = x_apply_augment__mutmut_113 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_114'] = x_apply_augment__mutmut_114 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_115'] = x_apply_augment__mutmut_115 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_116'] = x_apply_augment__mutmut_116 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_117'] = x_apply_augment__mutmut_117 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_118'] = x_apply_augment__mutmut_118 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_119'] = x_apply_augment__mutmut_119 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_120'] = x_apply_augment__mutmut_120 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_121'] = x_apply_augment__mutmut_121 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_122'] = x_apply_augment__mutmut_122 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_123'] = x_apply_augment__mutmut_123 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_124'] = x_apply_augment__mutmut_124 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_125'] = x_apply_augment__mutmut_125 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_126'] = x_apply_augment__mutmut_126 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_127'] = x_apply_augment__mutmut_127 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_128'] = x_apply_augment__mutmut_128 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_129'] = x_apply_augment__mutmut_129 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_130'] = x_apply_augment__mutmut_130 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_131'] = x_apply_augment__mutmut_131 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_132'] = x_apply_augment__mutmut_132 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_133'] = x_apply_augment__mutmut_133 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_134'] = x_apply_augment__mutmut_134 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_135'] = x_apply_augment__mutmut_135 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_136'] = x_apply_augment__mutmut_136 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_137'] = x_apply_augment__mutmut_137 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_138'] = x_apply_augment__mutmut_138 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_139'] = x_apply_augment__mutmut_139 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_140'] = x_apply_augment__mutmut_140 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_141'] = x_apply_augment__mutmut_141 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_142'] = x_apply_augment__mutmut_142 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_143'] = x_apply_augment__mutmut_143 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_144'] = x_apply_augment__mutmut_144 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_145'] = x_apply_augment__mutmut_145 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_146'] = x_apply_augment__mutmut_146 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_147'] = x_apply_augment__mutmut_147 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_148'] = x_apply_augment__mutmut_148 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_149'] = x_apply_augment__mutmut_149 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_150'] = x_apply_augment__mutmut_150 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_151'] = x_apply_augment__mutmut_151 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_152'] = x_apply_augment__mutmut_152 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_153'] = x_apply_augment__mutmut_153 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_154'] = x_apply_augment__mutmut_154 # type: ignore # mutmut generated
mutants_x_apply_augment__mutmut['x_apply_augment__mutmut_155'] = x_apply_augment__mutmut_155 # type: ignore # mutmut generated
mutants_x_augment_images__mutmut: MutantDict = {}  # type: ignore


@_mutmut_mutated(mutants_x_augment_images__mutmut)
def augment_images(
    images: Sequence[Tensor],
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> list[Tensor]:
    """Augment several aligned batches (e.g. obs, goal), each (B, 3, H, W) in [0, 1].

    desync=False: one draw per sample shared by every image; desync=True: an independent draw per image.
    """
    config = config or AugmentConfig()
    if not images:
        raise ValueError("augment_images got no images")
    b, _, height, width = images[0].shape
    for img in images[1:]:
        if img.shape[0] != b or img.shape[2:] != (height, width):
            raise ValueError(f"all images must share batch and size {(b, height, width)}, got {tuple(img.shape)}")
    if not desync:
        params = sample_params(b, height, width, config, generator)
        return [apply_augment(img, params) for img in images]
    return [apply_augment(img, sample_params(b, height, width, config, generator)) for img in images]


def x_augment_images__mutmut_orig(
    images: Sequence[Tensor],
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> list[Tensor]:
    """Augment several aligned batches (e.g. obs, goal), each (B, 3, H, W) in [0, 1].

    desync=False: one draw per sample shared by every image; desync=True: an independent draw per image.
    """
    config = config or AugmentConfig()
    if not images:
        raise ValueError("augment_images got no images")
    b, _, height, width = images[0].shape
    for img in images[1:]:
        if img.shape[0] != b or img.shape[2:] != (height, width):
            raise ValueError(f"all images must share batch and size {(b, height, width)}, got {tuple(img.shape)}")
    if not desync:
        params = sample_params(b, height, width, config, generator)
        return [apply_augment(img, params) for img in images]
    return [apply_augment(img, sample_params(b, height, width, config, generator)) for img in images]


def x_augment_images__mutmut_1(
    images: Sequence[Tensor],
    config: AugmentConfig | None = None,
    desync: bool = True,
    generator: torch.Generator | None = None,
) -> list[Tensor]:
    """Augment several aligned batches (e.g. obs, goal), each (B, 3, H, W) in [0, 1].

    desync=False: one draw per sample shared by every image; desync=True: an independent draw per image.
    """
    config = config or AugmentConfig()
    if not images:
        raise ValueError("augment_images got no images")
    b, _, height, width = images[0].shape
    for img in images[1:]:
        if img.shape[0] != b or img.shape[2:] != (height, width):
            raise ValueError(f"all images must share batch and size {(b, height, width)}, got {tuple(img.shape)}")
    if not desync:
        params = sample_params(b, height, width, config, generator)
        return [apply_augment(img, params) for img in images]
    return [apply_augment(img, sample_params(b, height, width, config, generator)) for img in images]


def x_augment_images__mutmut_2(
    images: Sequence[Tensor],
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> list[Tensor]:
    """Augment several aligned batches (e.g. obs, goal), each (B, 3, H, W) in [0, 1].

    desync=False: one draw per sample shared by every image; desync=True: an independent draw per image.
    """
    config = None
    if not images:
        raise ValueError("augment_images got no images")
    b, _, height, width = images[0].shape
    for img in images[1:]:
        if img.shape[0] != b or img.shape[2:] != (height, width):
            raise ValueError(f"all images must share batch and size {(b, height, width)}, got {tuple(img.shape)}")
    if not desync:
        params = sample_params(b, height, width, config, generator)
        return [apply_augment(img, params) for img in images]
    return [apply_augment(img, sample_params(b, height, width, config, generator)) for img in images]


def x_augment_images__mutmut_3(
    images: Sequence[Tensor],
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> list[Tensor]:
    """Augment several aligned batches (e.g. obs, goal), each (B, 3, H, W) in [0, 1].

    desync=False: one draw per sample shared by every image; desync=True: an independent draw per image.
    """
    config = config and AugmentConfig()
    if not images:
        raise ValueError("augment_images got no images")
    b, _, height, width = images[0].shape
    for img in images[1:]:
        if img.shape[0] != b or img.shape[2:] != (height, width):
            raise ValueError(f"all images must share batch and size {(b, height, width)}, got {tuple(img.shape)}")
    if not desync:
        params = sample_params(b, height, width, config, generator)
        return [apply_augment(img, params) for img in images]
    return [apply_augment(img, sample_params(b, height, width, config, generator)) for img in images]


def x_augment_images__mutmut_4(
    images: Sequence[Tensor],
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> list[Tensor]:
    """Augment several aligned batches (e.g. obs, goal), each (B, 3, H, W) in [0, 1].

    desync=False: one draw per sample shared by every image; desync=True: an independent draw per image.
    """
    config = config or AugmentConfig()
    if images:
        raise ValueError("augment_images got no images")
    b, _, height, width = images[0].shape
    for img in images[1:]:
        if img.shape[0] != b or img.shape[2:] != (height, width):
            raise ValueError(f"all images must share batch and size {(b, height, width)}, got {tuple(img.shape)}")
    if not desync:
        params = sample_params(b, height, width, config, generator)
        return [apply_augment(img, params) for img in images]
    return [apply_augment(img, sample_params(b, height, width, config, generator)) for img in images]


def x_augment_images__mutmut_5(
    images: Sequence[Tensor],
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> list[Tensor]:
    """Augment several aligned batches (e.g. obs, goal), each (B, 3, H, W) in [0, 1].

    desync=False: one draw per sample shared by every image; desync=True: an independent draw per image.
    """
    config = config or AugmentConfig()
    if not images:
        raise ValueError(None)
    b, _, height, width = images[0].shape
    for img in images[1:]:
        if img.shape[0] != b or img.shape[2:] != (height, width):
            raise ValueError(f"all images must share batch and size {(b, height, width)}, got {tuple(img.shape)}")
    if not desync:
        params = sample_params(b, height, width, config, generator)
        return [apply_augment(img, params) for img in images]
    return [apply_augment(img, sample_params(b, height, width, config, generator)) for img in images]


def x_augment_images__mutmut_6(
    images: Sequence[Tensor],
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> list[Tensor]:
    """Augment several aligned batches (e.g. obs, goal), each (B, 3, H, W) in [0, 1].

    desync=False: one draw per sample shared by every image; desync=True: an independent draw per image.
    """
    config = config or AugmentConfig()
    if not images:
        raise ValueError("XXaugment_images got no imagesXX")
    b, _, height, width = images[0].shape
    for img in images[1:]:
        if img.shape[0] != b or img.shape[2:] != (height, width):
            raise ValueError(f"all images must share batch and size {(b, height, width)}, got {tuple(img.shape)}")
    if not desync:
        params = sample_params(b, height, width, config, generator)
        return [apply_augment(img, params) for img in images]
    return [apply_augment(img, sample_params(b, height, width, config, generator)) for img in images]


def x_augment_images__mutmut_7(
    images: Sequence[Tensor],
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> list[Tensor]:
    """Augment several aligned batches (e.g. obs, goal), each (B, 3, H, W) in [0, 1].

    desync=False: one draw per sample shared by every image; desync=True: an independent draw per image.
    """
    config = config or AugmentConfig()
    if not images:
        raise ValueError("AUGMENT_IMAGES GOT NO IMAGES")
    b, _, height, width = images[0].shape
    for img in images[1:]:
        if img.shape[0] != b or img.shape[2:] != (height, width):
            raise ValueError(f"all images must share batch and size {(b, height, width)}, got {tuple(img.shape)}")
    if not desync:
        params = sample_params(b, height, width, config, generator)
        return [apply_augment(img, params) for img in images]
    return [apply_augment(img, sample_params(b, height, width, config, generator)) for img in images]


def x_augment_images__mutmut_8(
    images: Sequence[Tensor],
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> list[Tensor]:
    """Augment several aligned batches (e.g. obs, goal), each (B, 3, H, W) in [0, 1].

    desync=False: one draw per sample shared by every image; desync=True: an independent draw per image.
    """
    config = config or AugmentConfig()
    if not images:
        raise ValueError("augment_images got no images")
    b, _, height, width = None
    for img in images[1:]:
        if img.shape[0] != b or img.shape[2:] != (height, width):
            raise ValueError(f"all images must share batch and size {(b, height, width)}, got {tuple(img.shape)}")
    if not desync:
        params = sample_params(b, height, width, config, generator)
        return [apply_augment(img, params) for img in images]
    return [apply_augment(img, sample_params(b, height, width, config, generator)) for img in images]


def x_augment_images__mutmut_9(
    images: Sequence[Tensor],
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> list[Tensor]:
    """Augment several aligned batches (e.g. obs, goal), each (B, 3, H, W) in [0, 1].

    desync=False: one draw per sample shared by every image; desync=True: an independent draw per image.
    """
    config = config or AugmentConfig()
    if not images:
        raise ValueError("augment_images got no images")
    b, _, height, width = images[1].shape
    for img in images[1:]:
        if img.shape[0] != b or img.shape[2:] != (height, width):
            raise ValueError(f"all images must share batch and size {(b, height, width)}, got {tuple(img.shape)}")
    if not desync:
        params = sample_params(b, height, width, config, generator)
        return [apply_augment(img, params) for img in images]
    return [apply_augment(img, sample_params(b, height, width, config, generator)) for img in images]


def x_augment_images__mutmut_10(
    images: Sequence[Tensor],
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> list[Tensor]:
    """Augment several aligned batches (e.g. obs, goal), each (B, 3, H, W) in [0, 1].

    desync=False: one draw per sample shared by every image; desync=True: an independent draw per image.
    """
    config = config or AugmentConfig()
    if not images:
        raise ValueError("augment_images got no images")
    b, _, height, width = images[0].shape
    for img in images[2:]:
        if img.shape[0] != b or img.shape[2:] != (height, width):
            raise ValueError(f"all images must share batch and size {(b, height, width)}, got {tuple(img.shape)}")
    if not desync:
        params = sample_params(b, height, width, config, generator)
        return [apply_augment(img, params) for img in images]
    return [apply_augment(img, sample_params(b, height, width, config, generator)) for img in images]


def x_augment_images__mutmut_11(
    images: Sequence[Tensor],
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> list[Tensor]:
    """Augment several aligned batches (e.g. obs, goal), each (B, 3, H, W) in [0, 1].

    desync=False: one draw per sample shared by every image; desync=True: an independent draw per image.
    """
    config = config or AugmentConfig()
    if not images:
        raise ValueError("augment_images got no images")
    b, _, height, width = images[0].shape
    for img in images[1:]:
        if img.shape[0] != b and img.shape[2:] != (height, width):
            raise ValueError(f"all images must share batch and size {(b, height, width)}, got {tuple(img.shape)}")
    if not desync:
        params = sample_params(b, height, width, config, generator)
        return [apply_augment(img, params) for img in images]
    return [apply_augment(img, sample_params(b, height, width, config, generator)) for img in images]


def x_augment_images__mutmut_12(
    images: Sequence[Tensor],
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> list[Tensor]:
    """Augment several aligned batches (e.g. obs, goal), each (B, 3, H, W) in [0, 1].

    desync=False: one draw per sample shared by every image; desync=True: an independent draw per image.
    """
    config = config or AugmentConfig()
    if not images:
        raise ValueError("augment_images got no images")
    b, _, height, width = images[0].shape
    for img in images[1:]:
        if img.shape[1] != b or img.shape[2:] != (height, width):
            raise ValueError(f"all images must share batch and size {(b, height, width)}, got {tuple(img.shape)}")
    if not desync:
        params = sample_params(b, height, width, config, generator)
        return [apply_augment(img, params) for img in images]
    return [apply_augment(img, sample_params(b, height, width, config, generator)) for img in images]


def x_augment_images__mutmut_13(
    images: Sequence[Tensor],
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> list[Tensor]:
    """Augment several aligned batches (e.g. obs, goal), each (B, 3, H, W) in [0, 1].

    desync=False: one draw per sample shared by every image; desync=True: an independent draw per image.
    """
    config = config or AugmentConfig()
    if not images:
        raise ValueError("augment_images got no images")
    b, _, height, width = images[0].shape
    for img in images[1:]:
        if img.shape[0] == b or img.shape[2:] != (height, width):
            raise ValueError(f"all images must share batch and size {(b, height, width)}, got {tuple(img.shape)}")
    if not desync:
        params = sample_params(b, height, width, config, generator)
        return [apply_augment(img, params) for img in images]
    return [apply_augment(img, sample_params(b, height, width, config, generator)) for img in images]


def x_augment_images__mutmut_14(
    images: Sequence[Tensor],
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> list[Tensor]:
    """Augment several aligned batches (e.g. obs, goal), each (B, 3, H, W) in [0, 1].

    desync=False: one draw per sample shared by every image; desync=True: an independent draw per image.
    """
    config = config or AugmentConfig()
    if not images:
        raise ValueError("augment_images got no images")
    b, _, height, width = images[0].shape
    for img in images[1:]:
        if img.shape[0] != b or img.shape[3:] != (height, width):
            raise ValueError(f"all images must share batch and size {(b, height, width)}, got {tuple(img.shape)}")
    if not desync:
        params = sample_params(b, height, width, config, generator)
        return [apply_augment(img, params) for img in images]
    return [apply_augment(img, sample_params(b, height, width, config, generator)) for img in images]


def x_augment_images__mutmut_15(
    images: Sequence[Tensor],
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> list[Tensor]:
    """Augment several aligned batches (e.g. obs, goal), each (B, 3, H, W) in [0, 1].

    desync=False: one draw per sample shared by every image; desync=True: an independent draw per image.
    """
    config = config or AugmentConfig()
    if not images:
        raise ValueError("augment_images got no images")
    b, _, height, width = images[0].shape
    for img in images[1:]:
        if img.shape[0] != b or img.shape[2:] == (height, width):
            raise ValueError(f"all images must share batch and size {(b, height, width)}, got {tuple(img.shape)}")
    if not desync:
        params = sample_params(b, height, width, config, generator)
        return [apply_augment(img, params) for img in images]
    return [apply_augment(img, sample_params(b, height, width, config, generator)) for img in images]


def x_augment_images__mutmut_16(
    images: Sequence[Tensor],
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> list[Tensor]:
    """Augment several aligned batches (e.g. obs, goal), each (B, 3, H, W) in [0, 1].

    desync=False: one draw per sample shared by every image; desync=True: an independent draw per image.
    """
    config = config or AugmentConfig()
    if not images:
        raise ValueError("augment_images got no images")
    b, _, height, width = images[0].shape
    for img in images[1:]:
        if img.shape[0] != b or img.shape[2:] != (height, width):
            raise ValueError(None)
    if not desync:
        params = sample_params(b, height, width, config, generator)
        return [apply_augment(img, params) for img in images]
    return [apply_augment(img, sample_params(b, height, width, config, generator)) for img in images]


def x_augment_images__mutmut_17(
    images: Sequence[Tensor],
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> list[Tensor]:
    """Augment several aligned batches (e.g. obs, goal), each (B, 3, H, W) in [0, 1].

    desync=False: one draw per sample shared by every image; desync=True: an independent draw per image.
    """
    config = config or AugmentConfig()
    if not images:
        raise ValueError("augment_images got no images")
    b, _, height, width = images[0].shape
    for img in images[1:]:
        if img.shape[0] != b or img.shape[2:] != (height, width):
            raise ValueError(f"all images must share batch and size {(b, height, width)}, got {tuple(None)}")
    if not desync:
        params = sample_params(b, height, width, config, generator)
        return [apply_augment(img, params) for img in images]
    return [apply_augment(img, sample_params(b, height, width, config, generator)) for img in images]


def x_augment_images__mutmut_18(
    images: Sequence[Tensor],
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> list[Tensor]:
    """Augment several aligned batches (e.g. obs, goal), each (B, 3, H, W) in [0, 1].

    desync=False: one draw per sample shared by every image; desync=True: an independent draw per image.
    """
    config = config or AugmentConfig()
    if not images:
        raise ValueError("augment_images got no images")
    b, _, height, width = images[0].shape
    for img in images[1:]:
        if img.shape[0] != b or img.shape[2:] != (height, width):
            raise ValueError(f"all images must share batch and size {(b, height, width)}, got {tuple(img.shape)}")
    if desync:
        params = sample_params(b, height, width, config, generator)
        return [apply_augment(img, params) for img in images]
    return [apply_augment(img, sample_params(b, height, width, config, generator)) for img in images]


def x_augment_images__mutmut_19(
    images: Sequence[Tensor],
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> list[Tensor]:
    """Augment several aligned batches (e.g. obs, goal), each (B, 3, H, W) in [0, 1].

    desync=False: one draw per sample shared by every image; desync=True: an independent draw per image.
    """
    config = config or AugmentConfig()
    if not images:
        raise ValueError("augment_images got no images")
    b, _, height, width = images[0].shape
    for img in images[1:]:
        if img.shape[0] != b or img.shape[2:] != (height, width):
            raise ValueError(f"all images must share batch and size {(b, height, width)}, got {tuple(img.shape)}")
    if not desync:
        params = None
        return [apply_augment(img, params) for img in images]
    return [apply_augment(img, sample_params(b, height, width, config, generator)) for img in images]


def x_augment_images__mutmut_20(
    images: Sequence[Tensor],
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> list[Tensor]:
    """Augment several aligned batches (e.g. obs, goal), each (B, 3, H, W) in [0, 1].

    desync=False: one draw per sample shared by every image; desync=True: an independent draw per image.
    """
    config = config or AugmentConfig()
    if not images:
        raise ValueError("augment_images got no images")
    b, _, height, width = images[0].shape
    for img in images[1:]:
        if img.shape[0] != b or img.shape[2:] != (height, width):
            raise ValueError(f"all images must share batch and size {(b, height, width)}, got {tuple(img.shape)}")
    if not desync:
        params = sample_params(None, height, width, config, generator)
        return [apply_augment(img, params) for img in images]
    return [apply_augment(img, sample_params(b, height, width, config, generator)) for img in images]


def x_augment_images__mutmut_21(
    images: Sequence[Tensor],
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> list[Tensor]:
    """Augment several aligned batches (e.g. obs, goal), each (B, 3, H, W) in [0, 1].

    desync=False: one draw per sample shared by every image; desync=True: an independent draw per image.
    """
    config = config or AugmentConfig()
    if not images:
        raise ValueError("augment_images got no images")
    b, _, height, width = images[0].shape
    for img in images[1:]:
        if img.shape[0] != b or img.shape[2:] != (height, width):
            raise ValueError(f"all images must share batch and size {(b, height, width)}, got {tuple(img.shape)}")
    if not desync:
        params = sample_params(b, None, width, config, generator)
        return [apply_augment(img, params) for img in images]
    return [apply_augment(img, sample_params(b, height, width, config, generator)) for img in images]


def x_augment_images__mutmut_22(
    images: Sequence[Tensor],
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> list[Tensor]:
    """Augment several aligned batches (e.g. obs, goal), each (B, 3, H, W) in [0, 1].

    desync=False: one draw per sample shared by every image; desync=True: an independent draw per image.
    """
    config = config or AugmentConfig()
    if not images:
        raise ValueError("augment_images got no images")
    b, _, height, width = images[0].shape
    for img in images[1:]:
        if img.shape[0] != b or img.shape[2:] != (height, width):
            raise ValueError(f"all images must share batch and size {(b, height, width)}, got {tuple(img.shape)}")
    if not desync:
        params = sample_params(b, height, None, config, generator)
        return [apply_augment(img, params) for img in images]
    return [apply_augment(img, sample_params(b, height, width, config, generator)) for img in images]


def x_augment_images__mutmut_23(
    images: Sequence[Tensor],
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> list[Tensor]:
    """Augment several aligned batches (e.g. obs, goal), each (B, 3, H, W) in [0, 1].

    desync=False: one draw per sample shared by every image; desync=True: an independent draw per image.
    """
    config = config or AugmentConfig()
    if not images:
        raise ValueError("augment_images got no images")
    b, _, height, width = images[0].shape
    for img in images[1:]:
        if img.shape[0] != b or img.shape[2:] != (height, width):
            raise ValueError(f"all images must share batch and size {(b, height, width)}, got {tuple(img.shape)}")
    if not desync:
        params = sample_params(b, height, width, None, generator)
        return [apply_augment(img, params) for img in images]
    return [apply_augment(img, sample_params(b, height, width, config, generator)) for img in images]


def x_augment_images__mutmut_24(
    images: Sequence[Tensor],
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> list[Tensor]:
    """Augment several aligned batches (e.g. obs, goal), each (B, 3, H, W) in [0, 1].

    desync=False: one draw per sample shared by every image; desync=True: an independent draw per image.
    """
    config = config or AugmentConfig()
    if not images:
        raise ValueError("augment_images got no images")
    b, _, height, width = images[0].shape
    for img in images[1:]:
        if img.shape[0] != b or img.shape[2:] != (height, width):
            raise ValueError(f"all images must share batch and size {(b, height, width)}, got {tuple(img.shape)}")
    if not desync:
        params = sample_params(b, height, width, config, None)
        return [apply_augment(img, params) for img in images]
    return [apply_augment(img, sample_params(b, height, width, config, generator)) for img in images]


def x_augment_images__mutmut_25(
    images: Sequence[Tensor],
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> list[Tensor]:
    """Augment several aligned batches (e.g. obs, goal), each (B, 3, H, W) in [0, 1].

    desync=False: one draw per sample shared by every image; desync=True: an independent draw per image.
    """
    config = config or AugmentConfig()
    if not images:
        raise ValueError("augment_images got no images")
    b, _, height, width = images[0].shape
    for img in images[1:]:
        if img.shape[0] != b or img.shape[2:] != (height, width):
            raise ValueError(f"all images must share batch and size {(b, height, width)}, got {tuple(img.shape)}")
    if not desync:
        params = sample_params(height, width, config, generator)
        return [apply_augment(img, params) for img in images]
    return [apply_augment(img, sample_params(b, height, width, config, generator)) for img in images]


def x_augment_images__mutmut_26(
    images: Sequence[Tensor],
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> list[Tensor]:
    """Augment several aligned batches (e.g. obs, goal), each (B, 3, H, W) in [0, 1].

    desync=False: one draw per sample shared by every image; desync=True: an independent draw per image.
    """
    config = config or AugmentConfig()
    if not images:
        raise ValueError("augment_images got no images")
    b, _, height, width = images[0].shape
    for img in images[1:]:
        if img.shape[0] != b or img.shape[2:] != (height, width):
            raise ValueError(f"all images must share batch and size {(b, height, width)}, got {tuple(img.shape)}")
    if not desync:
        params = sample_params(b, width, config, generator)
        return [apply_augment(img, params) for img in images]
    return [apply_augment(img, sample_params(b, height, width, config, generator)) for img in images]


def x_augment_images__mutmut_27(
    images: Sequence[Tensor],
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> list[Tensor]:
    """Augment several aligned batches (e.g. obs, goal), each (B, 3, H, W) in [0, 1].

    desync=False: one draw per sample shared by every image; desync=True: an independent draw per image.
    """
    config = config or AugmentConfig()
    if not images:
        raise ValueError("augment_images got no images")
    b, _, height, width = images[0].shape
    for img in images[1:]:
        if img.shape[0] != b or img.shape[2:] != (height, width):
            raise ValueError(f"all images must share batch and size {(b, height, width)}, got {tuple(img.shape)}")
    if not desync:
        params = sample_params(b, height, config, generator)
        return [apply_augment(img, params) for img in images]
    return [apply_augment(img, sample_params(b, height, width, config, generator)) for img in images]


def x_augment_images__mutmut_28(
    images: Sequence[Tensor],
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> list[Tensor]:
    """Augment several aligned batches (e.g. obs, goal), each (B, 3, H, W) in [0, 1].

    desync=False: one draw per sample shared by every image; desync=True: an independent draw per image.
    """
    config = config or AugmentConfig()
    if not images:
        raise ValueError("augment_images got no images")
    b, _, height, width = images[0].shape
    for img in images[1:]:
        if img.shape[0] != b or img.shape[2:] != (height, width):
            raise ValueError(f"all images must share batch and size {(b, height, width)}, got {tuple(img.shape)}")
    if not desync:
        params = sample_params(b, height, width, generator)
        return [apply_augment(img, params) for img in images]
    return [apply_augment(img, sample_params(b, height, width, config, generator)) for img in images]


def x_augment_images__mutmut_29(
    images: Sequence[Tensor],
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> list[Tensor]:
    """Augment several aligned batches (e.g. obs, goal), each (B, 3, H, W) in [0, 1].

    desync=False: one draw per sample shared by every image; desync=True: an independent draw per image.
    """
    config = config or AugmentConfig()
    if not images:
        raise ValueError("augment_images got no images")
    b, _, height, width = images[0].shape
    for img in images[1:]:
        if img.shape[0] != b or img.shape[2:] != (height, width):
            raise ValueError(f"all images must share batch and size {(b, height, width)}, got {tuple(img.shape)}")
    if not desync:
        params = sample_params(b, height, width, config, )
        return [apply_augment(img, params) for img in images]
    return [apply_augment(img, sample_params(b, height, width, config, generator)) for img in images]


def x_augment_images__mutmut_30(
    images: Sequence[Tensor],
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> list[Tensor]:
    """Augment several aligned batches (e.g. obs, goal), each (B, 3, H, W) in [0, 1].

    desync=False: one draw per sample shared by every image; desync=True: an independent draw per image.
    """
    config = config or AugmentConfig()
    if not images:
        raise ValueError("augment_images got no images")
    b, _, height, width = images[0].shape
    for img in images[1:]:
        if img.shape[0] != b or img.shape[2:] != (height, width):
            raise ValueError(f"all images must share batch and size {(b, height, width)}, got {tuple(img.shape)}")
    if not desync:
        params = sample_params(b, height, width, config, generator)
        return [apply_augment(None, params) for img in images]
    return [apply_augment(img, sample_params(b, height, width, config, generator)) for img in images]


def x_augment_images__mutmut_31(
    images: Sequence[Tensor],
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> list[Tensor]:
    """Augment several aligned batches (e.g. obs, goal), each (B, 3, H, W) in [0, 1].

    desync=False: one draw per sample shared by every image; desync=True: an independent draw per image.
    """
    config = config or AugmentConfig()
    if not images:
        raise ValueError("augment_images got no images")
    b, _, height, width = images[0].shape
    for img in images[1:]:
        if img.shape[0] != b or img.shape[2:] != (height, width):
            raise ValueError(f"all images must share batch and size {(b, height, width)}, got {tuple(img.shape)}")
    if not desync:
        params = sample_params(b, height, width, config, generator)
        return [apply_augment(img, None) for img in images]
    return [apply_augment(img, sample_params(b, height, width, config, generator)) for img in images]


def x_augment_images__mutmut_32(
    images: Sequence[Tensor],
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> list[Tensor]:
    """Augment several aligned batches (e.g. obs, goal), each (B, 3, H, W) in [0, 1].

    desync=False: one draw per sample shared by every image; desync=True: an independent draw per image.
    """
    config = config or AugmentConfig()
    if not images:
        raise ValueError("augment_images got no images")
    b, _, height, width = images[0].shape
    for img in images[1:]:
        if img.shape[0] != b or img.shape[2:] != (height, width):
            raise ValueError(f"all images must share batch and size {(b, height, width)}, got {tuple(img.shape)}")
    if not desync:
        params = sample_params(b, height, width, config, generator)
        return [apply_augment(params) for img in images]
    return [apply_augment(img, sample_params(b, height, width, config, generator)) for img in images]


def x_augment_images__mutmut_33(
    images: Sequence[Tensor],
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> list[Tensor]:
    """Augment several aligned batches (e.g. obs, goal), each (B, 3, H, W) in [0, 1].

    desync=False: one draw per sample shared by every image; desync=True: an independent draw per image.
    """
    config = config or AugmentConfig()
    if not images:
        raise ValueError("augment_images got no images")
    b, _, height, width = images[0].shape
    for img in images[1:]:
        if img.shape[0] != b or img.shape[2:] != (height, width):
            raise ValueError(f"all images must share batch and size {(b, height, width)}, got {tuple(img.shape)}")
    if not desync:
        params = sample_params(b, height, width, config, generator)
        return [apply_augment(img, ) for img in images]
    return [apply_augment(img, sample_params(b, height, width, config, generator)) for img in images]


def x_augment_images__mutmut_34(
    images: Sequence[Tensor],
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> list[Tensor]:
    """Augment several aligned batches (e.g. obs, goal), each (B, 3, H, W) in [0, 1].

    desync=False: one draw per sample shared by every image; desync=True: an independent draw per image.
    """
    config = config or AugmentConfig()
    if not images:
        raise ValueError("augment_images got no images")
    b, _, height, width = images[0].shape
    for img in images[1:]:
        if img.shape[0] != b or img.shape[2:] != (height, width):
            raise ValueError(f"all images must share batch and size {(b, height, width)}, got {tuple(img.shape)}")
    if not desync:
        params = sample_params(b, height, width, config, generator)
        return [apply_augment(img, params) for img in images]
    return [apply_augment(None, sample_params(b, height, width, config, generator)) for img in images]


def x_augment_images__mutmut_35(
    images: Sequence[Tensor],
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> list[Tensor]:
    """Augment several aligned batches (e.g. obs, goal), each (B, 3, H, W) in [0, 1].

    desync=False: one draw per sample shared by every image; desync=True: an independent draw per image.
    """
    config = config or AugmentConfig()
    if not images:
        raise ValueError("augment_images got no images")
    b, _, height, width = images[0].shape
    for img in images[1:]:
        if img.shape[0] != b or img.shape[2:] != (height, width):
            raise ValueError(f"all images must share batch and size {(b, height, width)}, got {tuple(img.shape)}")
    if not desync:
        params = sample_params(b, height, width, config, generator)
        return [apply_augment(img, params) for img in images]
    return [apply_augment(img, None) for img in images]


def x_augment_images__mutmut_36(
    images: Sequence[Tensor],
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> list[Tensor]:
    """Augment several aligned batches (e.g. obs, goal), each (B, 3, H, W) in [0, 1].

    desync=False: one draw per sample shared by every image; desync=True: an independent draw per image.
    """
    config = config or AugmentConfig()
    if not images:
        raise ValueError("augment_images got no images")
    b, _, height, width = images[0].shape
    for img in images[1:]:
        if img.shape[0] != b or img.shape[2:] != (height, width):
            raise ValueError(f"all images must share batch and size {(b, height, width)}, got {tuple(img.shape)}")
    if not desync:
        params = sample_params(b, height, width, config, generator)
        return [apply_augment(img, params) for img in images]
    return [apply_augment(sample_params(b, height, width, config, generator)) for img in images]


def x_augment_images__mutmut_37(
    images: Sequence[Tensor],
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> list[Tensor]:
    """Augment several aligned batches (e.g. obs, goal), each (B, 3, H, W) in [0, 1].

    desync=False: one draw per sample shared by every image; desync=True: an independent draw per image.
    """
    config = config or AugmentConfig()
    if not images:
        raise ValueError("augment_images got no images")
    b, _, height, width = images[0].shape
    for img in images[1:]:
        if img.shape[0] != b or img.shape[2:] != (height, width):
            raise ValueError(f"all images must share batch and size {(b, height, width)}, got {tuple(img.shape)}")
    if not desync:
        params = sample_params(b, height, width, config, generator)
        return [apply_augment(img, params) for img in images]
    return [apply_augment(img, ) for img in images]


def x_augment_images__mutmut_38(
    images: Sequence[Tensor],
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> list[Tensor]:
    """Augment several aligned batches (e.g. obs, goal), each (B, 3, H, W) in [0, 1].

    desync=False: one draw per sample shared by every image; desync=True: an independent draw per image.
    """
    config = config or AugmentConfig()
    if not images:
        raise ValueError("augment_images got no images")
    b, _, height, width = images[0].shape
    for img in images[1:]:
        if img.shape[0] != b or img.shape[2:] != (height, width):
            raise ValueError(f"all images must share batch and size {(b, height, width)}, got {tuple(img.shape)}")
    if not desync:
        params = sample_params(b, height, width, config, generator)
        return [apply_augment(img, params) for img in images]
    return [apply_augment(img, sample_params(None, height, width, config, generator)) for img in images]


def x_augment_images__mutmut_39(
    images: Sequence[Tensor],
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> list[Tensor]:
    """Augment several aligned batches (e.g. obs, goal), each (B, 3, H, W) in [0, 1].

    desync=False: one draw per sample shared by every image; desync=True: an independent draw per image.
    """
    config = config or AugmentConfig()
    if not images:
        raise ValueError("augment_images got no images")
    b, _, height, width = images[0].shape
    for img in images[1:]:
        if img.shape[0] != b or img.shape[2:] != (height, width):
            raise ValueError(f"all images must share batch and size {(b, height, width)}, got {tuple(img.shape)}")
    if not desync:
        params = sample_params(b, height, width, config, generator)
        return [apply_augment(img, params) for img in images]
    return [apply_augment(img, sample_params(b, None, width, config, generator)) for img in images]


def x_augment_images__mutmut_40(
    images: Sequence[Tensor],
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> list[Tensor]:
    """Augment several aligned batches (e.g. obs, goal), each (B, 3, H, W) in [0, 1].

    desync=False: one draw per sample shared by every image; desync=True: an independent draw per image.
    """
    config = config or AugmentConfig()
    if not images:
        raise ValueError("augment_images got no images")
    b, _, height, width = images[0].shape
    for img in images[1:]:
        if img.shape[0] != b or img.shape[2:] != (height, width):
            raise ValueError(f"all images must share batch and size {(b, height, width)}, got {tuple(img.shape)}")
    if not desync:
        params = sample_params(b, height, width, config, generator)
        return [apply_augment(img, params) for img in images]
    return [apply_augment(img, sample_params(b, height, None, config, generator)) for img in images]


def x_augment_images__mutmut_41(
    images: Sequence[Tensor],
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> list[Tensor]:
    """Augment several aligned batches (e.g. obs, goal), each (B, 3, H, W) in [0, 1].

    desync=False: one draw per sample shared by every image; desync=True: an independent draw per image.
    """
    config = config or AugmentConfig()
    if not images:
        raise ValueError("augment_images got no images")
    b, _, height, width = images[0].shape
    for img in images[1:]:
        if img.shape[0] != b or img.shape[2:] != (height, width):
            raise ValueError(f"all images must share batch and size {(b, height, width)}, got {tuple(img.shape)}")
    if not desync:
        params = sample_params(b, height, width, config, generator)
        return [apply_augment(img, params) for img in images]
    return [apply_augment(img, sample_params(b, height, width, None, generator)) for img in images]


def x_augment_images__mutmut_42(
    images: Sequence[Tensor],
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> list[Tensor]:
    """Augment several aligned batches (e.g. obs, goal), each (B, 3, H, W) in [0, 1].

    desync=False: one draw per sample shared by every image; desync=True: an independent draw per image.
    """
    config = config or AugmentConfig()
    if not images:
        raise ValueError("augment_images got no images")
    b, _, height, width = images[0].shape
    for img in images[1:]:
        if img.shape[0] != b or img.shape[2:] != (height, width):
            raise ValueError(f"all images must share batch and size {(b, height, width)}, got {tuple(img.shape)}")
    if not desync:
        params = sample_params(b, height, width, config, generator)
        return [apply_augment(img, params) for img in images]
    return [apply_augment(img, sample_params(b, height, width, config, None)) for img in images]


def x_augment_images__mutmut_43(
    images: Sequence[Tensor],
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> list[Tensor]:
    """Augment several aligned batches (e.g. obs, goal), each (B, 3, H, W) in [0, 1].

    desync=False: one draw per sample shared by every image; desync=True: an independent draw per image.
    """
    config = config or AugmentConfig()
    if not images:
        raise ValueError("augment_images got no images")
    b, _, height, width = images[0].shape
    for img in images[1:]:
        if img.shape[0] != b or img.shape[2:] != (height, width):
            raise ValueError(f"all images must share batch and size {(b, height, width)}, got {tuple(img.shape)}")
    if not desync:
        params = sample_params(b, height, width, config, generator)
        return [apply_augment(img, params) for img in images]
    return [apply_augment(img, sample_params(height, width, config, generator)) for img in images]


def x_augment_images__mutmut_44(
    images: Sequence[Tensor],
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> list[Tensor]:
    """Augment several aligned batches (e.g. obs, goal), each (B, 3, H, W) in [0, 1].

    desync=False: one draw per sample shared by every image; desync=True: an independent draw per image.
    """
    config = config or AugmentConfig()
    if not images:
        raise ValueError("augment_images got no images")
    b, _, height, width = images[0].shape
    for img in images[1:]:
        if img.shape[0] != b or img.shape[2:] != (height, width):
            raise ValueError(f"all images must share batch and size {(b, height, width)}, got {tuple(img.shape)}")
    if not desync:
        params = sample_params(b, height, width, config, generator)
        return [apply_augment(img, params) for img in images]
    return [apply_augment(img, sample_params(b, width, config, generator)) for img in images]


def x_augment_images__mutmut_45(
    images: Sequence[Tensor],
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> list[Tensor]:
    """Augment several aligned batches (e.g. obs, goal), each (B, 3, H, W) in [0, 1].

    desync=False: one draw per sample shared by every image; desync=True: an independent draw per image.
    """
    config = config or AugmentConfig()
    if not images:
        raise ValueError("augment_images got no images")
    b, _, height, width = images[0].shape
    for img in images[1:]:
        if img.shape[0] != b or img.shape[2:] != (height, width):
            raise ValueError(f"all images must share batch and size {(b, height, width)}, got {tuple(img.shape)}")
    if not desync:
        params = sample_params(b, height, width, config, generator)
        return [apply_augment(img, params) for img in images]
    return [apply_augment(img, sample_params(b, height, config, generator)) for img in images]


def x_augment_images__mutmut_46(
    images: Sequence[Tensor],
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> list[Tensor]:
    """Augment several aligned batches (e.g. obs, goal), each (B, 3, H, W) in [0, 1].

    desync=False: one draw per sample shared by every image; desync=True: an independent draw per image.
    """
    config = config or AugmentConfig()
    if not images:
        raise ValueError("augment_images got no images")
    b, _, height, width = images[0].shape
    for img in images[1:]:
        if img.shape[0] != b or img.shape[2:] != (height, width):
            raise ValueError(f"all images must share batch and size {(b, height, width)}, got {tuple(img.shape)}")
    if not desync:
        params = sample_params(b, height, width, config, generator)
        return [apply_augment(img, params) for img in images]
    return [apply_augment(img, sample_params(b, height, width, generator)) for img in images]


def x_augment_images__mutmut_47(
    images: Sequence[Tensor],
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> list[Tensor]:
    """Augment several aligned batches (e.g. obs, goal), each (B, 3, H, W) in [0, 1].

    desync=False: one draw per sample shared by every image; desync=True: an independent draw per image.
    """
    config = config or AugmentConfig()
    if not images:
        raise ValueError("augment_images got no images")
    b, _, height, width = images[0].shape
    for img in images[1:]:
        if img.shape[0] != b or img.shape[2:] != (height, width):
            raise ValueError(f"all images must share batch and size {(b, height, width)}, got {tuple(img.shape)}")
    if not desync:
        params = sample_params(b, height, width, config, generator)
        return [apply_augment(img, params) for img in images]
    return [apply_augment(img, sample_params(b, height, width, config, )) for img in images]

mutants_x_augment_images__mutmut['_mutmut_orig'] = x_augment_images__mutmut_orig # type: ignore # mutmut generated
mutants_x_augment_images__mutmut['x_augment_images__mutmut_1'] = x_augment_images__mutmut_1 # type: ignore # mutmut generated
mutants_x_augment_images__mutmut['x_augment_images__mutmut_2'] = x_augment_images__mutmut_2 # type: ignore # mutmut generated
mutants_x_augment_images__mutmut['x_augment_images__mutmut_3'] = x_augment_images__mutmut_3 # type: ignore # mutmut generated
mutants_x_augment_images__mutmut['x_augment_images__mutmut_4'] = x_augment_images__mutmut_4 # type: ignore # mutmut generated
mutants_x_augment_images__mutmut['x_augment_images__mutmut_5'] = x_augment_images__mutmut_5 # type: ignore # mutmut generated
mutants_x_augment_images__mutmut['x_augment_images__mutmut_6'] = x_augment_images__mutmut_6 # type: ignore # mutmut generated
mutants_x_augment_images__mutmut['x_augment_images__mutmut_7'] = x_augment_images__mutmut_7 # type: ignore # mutmut generated
mutants_x_augment_images__mutmut['x_augment_images__mutmut_8'] = x_augment_images__mutmut_8 # type: ignore # mutmut generated
mutants_x_augment_images__mutmut['x_augment_images__mutmut_9'] = x_augment_images__mutmut_9 # type: ignore # mutmut generated
mutants_x_augment_images__mutmut['x_augment_images__mutmut_10'] = x_augment_images__mutmut_10 # type: ignore # mutmut generated
mutants_x_augment_images__mutmut['x_augment_images__mutmut_11'] = x_augment_images__mutmut_11 # type: ignore # mutmut generated
mutants_x_augment_images__mutmut['x_augment_images__mutmut_12'] = x_augment_images__mutmut_12 # type: ignore # mutmut generated
mutants_x_augment_images__mutmut['x_augment_images__mutmut_13'] = x_augment_images__mutmut_13 # type: ignore # mutmut generated
mutants_x_augment_images__mutmut['x_augment_images__mutmut_14'] = x_augment_images__mutmut_14 # type: ignore # mutmut generated
mutants_x_augment_images__mutmut['x_augment_images__mutmut_15'] = x_augment_images__mutmut_15 # type: ignore # mutmut generated
mutants_x_augment_images__mutmut['x_augment_images__mutmut_16'] = x_augment_images__mutmut_16 # type: ignore # mutmut generated
mutants_x_augment_images__mutmut['x_augment_images__mutmut_17'] = x_augment_images__mutmut_17 # type: ignore # mutmut generated
mutants_x_augment_images__mutmut['x_augment_images__mutmut_18'] = x_augment_images__mutmut_18 # type: ignore # mutmut generated
mutants_x_augment_images__mutmut['x_augment_images__mutmut_19'] = x_augment_images__mutmut_19 # type: ignore # mutmut generated
mutants_x_augment_images__mutmut['x_augment_images__mutmut_20'] = x_augment_images__mutmut_20 # type: ignore # mutmut generated
mutants_x_augment_images__mutmut['x_augment_images__mutmut_21'] = x_augment_images__mutmut_21 # type: ignore # mutmut generated
mutants_x_augment_images__mutmut['x_augment_images__mutmut_22'] = x_augment_images__mutmut_22 # type: ignore # mutmut generated
mutants_x_augment_images__mutmut['x_augment_images__mutmut_23'] = x_augment_images__mutmut_23 # type: ignore # mutmut generated
mutants_x_augment_images__mutmut['x_augment_images__mutmut_24'] = x_augment_images__mutmut_24 # type: ignore # mutmut generated
mutants_x_augment_images__mutmut['x_augment_images__mutmut_25'] = x_augment_images__mutmut_25 # type: ignore # mutmut generated
mutants_x_augment_images__mutmut['x_augment_images__mutmut_26'] = x_augment_images__mutmut_26 # type: ignore # mutmut generated
mutants_x_augment_images__mutmut['x_augment_images__mutmut_27'] = x_augment_images__mutmut_27 # type: ignore # mutmut generated
mutants_x_augment_images__mutmut['x_augment_images__mutmut_28'] = x_augment_images__mutmut_28 # type: ignore # mutmut generated
mutants_x_augment_images__mutmut['x_augment_images__mutmut_29'] = x_augment_images__mutmut_29 # type: ignore # mutmut generated
mutants_x_augment_images__mutmut['x_augment_images__mutmut_30'] = x_augment_images__mutmut_30 # type: ignore # mutmut generated
mutants_x_augment_images__mutmut['x_augment_images__mutmut_31'] = x_augment_images__mutmut_31 # type: ignore # mutmut generated
mutants_x_augment_images__mutmut['x_augment_images__mutmut_32'] = x_augment_images__mutmut_32 # type: ignore # mutmut generated
mutants_x_augment_images__mutmut['x_augment_images__mutmut_33'] = x_augment_images__mutmut_33 # type: ignore # mutmut generated
mutants_x_augment_images__mutmut['x_augment_images__mutmut_34'] = x_augment_images__mutmut_34 # type: ignore # mutmut generated
mutants_x_augment_images__mutmut['x_augment_images__mutmut_35'] = x_augment_images__mutmut_35 # type: ignore # mutmut generated
mutants_x_augment_images__mutmut['x_augment_images__mutmut_36'] = x_augment_images__mutmut_36 # type: ignore # mutmut generated
mutants_x_augment_images__mutmut['x_augment_images__mutmut_37'] = x_augment_images__mutmut_37 # type: ignore # mutmut generated
mutants_x_augment_images__mutmut['x_augment_images__mutmut_38'] = x_augment_images__mutmut_38 # type: ignore # mutmut generated
mutants_x_augment_images__mutmut['x_augment_images__mutmut_39'] = x_augment_images__mutmut_39 # type: ignore # mutmut generated
mutants_x_augment_images__mutmut['x_augment_images__mutmut_40'] = x_augment_images__mutmut_40 # type: ignore # mutmut generated
mutants_x_augment_images__mutmut['x_augment_images__mutmut_41'] = x_augment_images__mutmut_41 # type: ignore # mutmut generated
mutants_x_augment_images__mutmut['x_augment_images__mutmut_42'] = x_augment_images__mutmut_42 # type: ignore # mutmut generated
mutants_x_augment_images__mutmut['x_augment_images__mutmut_43'] = x_augment_images__mutmut_43 # type: ignore # mutmut generated
mutants_x_augment_images__mutmut['x_augment_images__mutmut_44'] = x_augment_images__mutmut_44 # type: ignore # mutmut generated
mutants_x_augment_images__mutmut['x_augment_images__mutmut_45'] = x_augment_images__mutmut_45 # type: ignore # mutmut generated
mutants_x_augment_images__mutmut['x_augment_images__mutmut_46'] = x_augment_images__mutmut_46 # type: ignore # mutmut generated
mutants_x_augment_images__mutmut['x_augment_images__mutmut_47'] = x_augment_images__mutmut_47 # type: ignore # mutmut generated
mutants_x_augment_pair__mutmut: MutantDict = {}  # type: ignore


@_mutmut_mutated(mutants_x_augment_pair__mutmut)
def augment_pair(
    obs: Tensor,
    goal: Tensor,
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> tuple[Tensor, Tensor]:
    """(obs, goal), each (B, 3, H, W) in [0, 1] -> augmented (obs, goal); see `augment_images`."""
    out_obs, out_goal = augment_images([obs, goal], config, desync, generator)
    return out_obs, out_goal


def x_augment_pair__mutmut_orig(
    obs: Tensor,
    goal: Tensor,
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> tuple[Tensor, Tensor]:
    """(obs, goal), each (B, 3, H, W) in [0, 1] -> augmented (obs, goal); see `augment_images`."""
    out_obs, out_goal = augment_images([obs, goal], config, desync, generator)
    return out_obs, out_goal


def x_augment_pair__mutmut_1(
    obs: Tensor,
    goal: Tensor,
    config: AugmentConfig | None = None,
    desync: bool = True,
    generator: torch.Generator | None = None,
) -> tuple[Tensor, Tensor]:
    """(obs, goal), each (B, 3, H, W) in [0, 1] -> augmented (obs, goal); see `augment_images`."""
    out_obs, out_goal = augment_images([obs, goal], config, desync, generator)
    return out_obs, out_goal


def x_augment_pair__mutmut_2(
    obs: Tensor,
    goal: Tensor,
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> tuple[Tensor, Tensor]:
    """(obs, goal), each (B, 3, H, W) in [0, 1] -> augmented (obs, goal); see `augment_images`."""
    out_obs, out_goal = None
    return out_obs, out_goal


def x_augment_pair__mutmut_3(
    obs: Tensor,
    goal: Tensor,
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> tuple[Tensor, Tensor]:
    """(obs, goal), each (B, 3, H, W) in [0, 1] -> augmented (obs, goal); see `augment_images`."""
    out_obs, out_goal = augment_images(None, config, desync, generator)
    return out_obs, out_goal


def x_augment_pair__mutmut_4(
    obs: Tensor,
    goal: Tensor,
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> tuple[Tensor, Tensor]:
    """(obs, goal), each (B, 3, H, W) in [0, 1] -> augmented (obs, goal); see `augment_images`."""
    out_obs, out_goal = augment_images([obs, goal], None, desync, generator)
    return out_obs, out_goal


def x_augment_pair__mutmut_5(
    obs: Tensor,
    goal: Tensor,
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> tuple[Tensor, Tensor]:
    """(obs, goal), each (B, 3, H, W) in [0, 1] -> augmented (obs, goal); see `augment_images`."""
    out_obs, out_goal = augment_images([obs, goal], config, None, generator)
    return out_obs, out_goal


def x_augment_pair__mutmut_6(
    obs: Tensor,
    goal: Tensor,
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> tuple[Tensor, Tensor]:
    """(obs, goal), each (B, 3, H, W) in [0, 1] -> augmented (obs, goal); see `augment_images`."""
    out_obs, out_goal = augment_images([obs, goal], config, desync, None)
    return out_obs, out_goal


def x_augment_pair__mutmut_7(
    obs: Tensor,
    goal: Tensor,
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> tuple[Tensor, Tensor]:
    """(obs, goal), each (B, 3, H, W) in [0, 1] -> augmented (obs, goal); see `augment_images`."""
    out_obs, out_goal = augment_images(config, desync, generator)
    return out_obs, out_goal


def x_augment_pair__mutmut_8(
    obs: Tensor,
    goal: Tensor,
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> tuple[Tensor, Tensor]:
    """(obs, goal), each (B, 3, H, W) in [0, 1] -> augmented (obs, goal); see `augment_images`."""
    out_obs, out_goal = augment_images([obs, goal], desync, generator)
    return out_obs, out_goal


def x_augment_pair__mutmut_9(
    obs: Tensor,
    goal: Tensor,
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> tuple[Tensor, Tensor]:
    """(obs, goal), each (B, 3, H, W) in [0, 1] -> augmented (obs, goal); see `augment_images`."""
    out_obs, out_goal = augment_images([obs, goal], config, generator)
    return out_obs, out_goal


def x_augment_pair__mutmut_10(
    obs: Tensor,
    goal: Tensor,
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> tuple[Tensor, Tensor]:
    """(obs, goal), each (B, 3, H, W) in [0, 1] -> augmented (obs, goal); see `augment_images`."""
    out_obs, out_goal = augment_images([obs, goal], config, desync, )
    return out_obs, out_goal

mutants_x_augment_pair__mutmut['_mutmut_orig'] = x_augment_pair__mutmut_orig # type: ignore # mutmut generated
mutants_x_augment_pair__mutmut['x_augment_pair__mutmut_1'] = x_augment_pair__mutmut_1 # type: ignore # mutmut generated
mutants_x_augment_pair__mutmut['x_augment_pair__mutmut_2'] = x_augment_pair__mutmut_2 # type: ignore # mutmut generated
mutants_x_augment_pair__mutmut['x_augment_pair__mutmut_3'] = x_augment_pair__mutmut_3 # type: ignore # mutmut generated
mutants_x_augment_pair__mutmut['x_augment_pair__mutmut_4'] = x_augment_pair__mutmut_4 # type: ignore # mutmut generated
mutants_x_augment_pair__mutmut['x_augment_pair__mutmut_5'] = x_augment_pair__mutmut_5 # type: ignore # mutmut generated
mutants_x_augment_pair__mutmut['x_augment_pair__mutmut_6'] = x_augment_pair__mutmut_6 # type: ignore # mutmut generated
mutants_x_augment_pair__mutmut['x_augment_pair__mutmut_7'] = x_augment_pair__mutmut_7 # type: ignore # mutmut generated
mutants_x_augment_pair__mutmut['x_augment_pair__mutmut_8'] = x_augment_pair__mutmut_8 # type: ignore # mutmut generated
mutants_x_augment_pair__mutmut['x_augment_pair__mutmut_9'] = x_augment_pair__mutmut_9 # type: ignore # mutmut generated
mutants_x_augment_pair__mutmut['x_augment_pair__mutmut_10'] = x_augment_pair__mutmut_10 # type: ignore # mutmut generated
