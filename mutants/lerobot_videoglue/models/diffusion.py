"""Gaussian diffusion around any denoiser: schedules, v/eps/x0 objectives, min-SNR loss, DDPM and DDIM sampling
with classifier-free guidance and K candidates per conditioning input, and an EMA of the weights.

Conventions (VDM, discrete time t = 0..N-1 with N = `num_train_timesteps`):
    alpha_t = sqrt(abar_t), sigma_t = sqrt(1 - abar_t), x_t = alpha_t * x0 + sigma_t * eps, SNR_t = alpha_t^2 / sigma_t^2
    v = alpha_t * eps - sigma_t * x0, so x0 = alpha_t * x_t - sigma_t * v and eps = sigma_t * x_t + alpha_t * v.
Data x0 is expected in [-1, 1] (predicted x0 is clipped there by default).

The denoiser protocol: `model(x_t, t, **model_kwargs)` with x_t (B, ...) and t (B,) int64 returns a tensor shaped
like x_t holding the `objective` prediction. For guided sampling it is also called with `drop_cond` (B,) bool,
True on the rows that must ignore their condition (`VideoUNet` follows this protocol). Sample with the model in
eval mode (the EMA copy is), otherwise it drops conditions at random. A denoiser may also define
`encode_condition(model_kwargs) -> model_kwargs` for work that depends on the conditioning alone: `sample` calls it
once on the B input rows, before repeating them K times, and passes its result at every step.
"""

from __future__ import annotations

import copy
import itertools
import math
from dataclasses import dataclass
from typing import Any, Literal

import torch
from torch import Tensor, nn

Schedule = Literal["cosine", "linear", "scaled_linear"]
Objective = Literal["v", "eps", "x0"]
Sampler = Literal["ddpm", "ddim"]


from mutmut.mutation.trampoline import wrap_in_trampoline as _mutmut_mutated, MutantDict
mutants_xǁDiffusionConfigǁ__post_init____mutmut: MutantDict = {}  # type: ignore


@dataclass
class DiffusionConfig:
    """num_train_timesteps: N discrete noise levels (AVDC: 100; the SuSIE low-level action head: 20).
    schedule: 'cosine' (Nichol & Dhariwal, s = 0.008, betas clipped at 0.999; AVDC), 'linear' (DDPM's 1e-4..0.02)
        or 'scaled_linear' (Stable Diffusion's sqrt-linear 0.00085..0.012); both linear ones are defined for 1000
        steps and their betas are multiplied by 1000 / N so that any N ends at nearly pure noise.
    objective: what the network predicts, 'v' (AVDC), 'eps' or 'x0'.
    min_snr_gamma: min-SNR-gamma loss weighting (Hang et al. 2023; AVDC: 5), None for an unweighted MSE.
    clip_sample: clip the predicted x0 to [-clip_sample_range, clip_sample_range] while sampling.
    """

    num_train_timesteps: int = 100
    schedule: Schedule = "cosine"
    objective: Objective = "v"
    min_snr_gamma: float | None = 5.0
    clip_sample: bool = True
    clip_sample_range: float = 1.0

    @_mutmut_mutated(mutants_xǁDiffusionConfigǁ__post_init____mutmut)
    def __post_init__(self) -> None:
        if self.num_train_timesteps < 1:
            raise ValueError(f"num_train_timesteps must be >= 1, got {self.num_train_timesteps}")
        if self.schedule not in ("cosine", "linear", "scaled_linear"):
            raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {self.schedule!r}")
        if self.objective not in ("v", "eps", "x0"):
            raise ValueError(f"objective must be 'v', 'eps' or 'x0', got {self.objective!r}")
        if self.min_snr_gamma is not None and self.min_snr_gamma <= 0:
            raise ValueError(f"min_snr_gamma must be > 0 or None, got {self.min_snr_gamma}")
        if self.clip_sample_range <= 0:
            raise ValueError(f"clip_sample_range must be > 0, got {self.clip_sample_range}")

    def xǁDiffusionConfigǁ__post_init____mutmut_orig(self) -> None:
        if self.num_train_timesteps < 1:
            raise ValueError(f"num_train_timesteps must be >= 1, got {self.num_train_timesteps}")
        if self.schedule not in ("cosine", "linear", "scaled_linear"):
            raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {self.schedule!r}")
        if self.objective not in ("v", "eps", "x0"):
            raise ValueError(f"objective must be 'v', 'eps' or 'x0', got {self.objective!r}")
        if self.min_snr_gamma is not None and self.min_snr_gamma <= 0:
            raise ValueError(f"min_snr_gamma must be > 0 or None, got {self.min_snr_gamma}")
        if self.clip_sample_range <= 0:
            raise ValueError(f"clip_sample_range must be > 0, got {self.clip_sample_range}")

    def xǁDiffusionConfigǁ__post_init____mutmut_1(self) -> None:
        if self.num_train_timesteps <= 1:
            raise ValueError(f"num_train_timesteps must be >= 1, got {self.num_train_timesteps}")
        if self.schedule not in ("cosine", "linear", "scaled_linear"):
            raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {self.schedule!r}")
        if self.objective not in ("v", "eps", "x0"):
            raise ValueError(f"objective must be 'v', 'eps' or 'x0', got {self.objective!r}")
        if self.min_snr_gamma is not None and self.min_snr_gamma <= 0:
            raise ValueError(f"min_snr_gamma must be > 0 or None, got {self.min_snr_gamma}")
        if self.clip_sample_range <= 0:
            raise ValueError(f"clip_sample_range must be > 0, got {self.clip_sample_range}")

    def xǁDiffusionConfigǁ__post_init____mutmut_2(self) -> None:
        if self.num_train_timesteps < 2:
            raise ValueError(f"num_train_timesteps must be >= 1, got {self.num_train_timesteps}")
        if self.schedule not in ("cosine", "linear", "scaled_linear"):
            raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {self.schedule!r}")
        if self.objective not in ("v", "eps", "x0"):
            raise ValueError(f"objective must be 'v', 'eps' or 'x0', got {self.objective!r}")
        if self.min_snr_gamma is not None and self.min_snr_gamma <= 0:
            raise ValueError(f"min_snr_gamma must be > 0 or None, got {self.min_snr_gamma}")
        if self.clip_sample_range <= 0:
            raise ValueError(f"clip_sample_range must be > 0, got {self.clip_sample_range}")

    def xǁDiffusionConfigǁ__post_init____mutmut_3(self) -> None:
        if self.num_train_timesteps < 1:
            raise ValueError(None)
        if self.schedule not in ("cosine", "linear", "scaled_linear"):
            raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {self.schedule!r}")
        if self.objective not in ("v", "eps", "x0"):
            raise ValueError(f"objective must be 'v', 'eps' or 'x0', got {self.objective!r}")
        if self.min_snr_gamma is not None and self.min_snr_gamma <= 0:
            raise ValueError(f"min_snr_gamma must be > 0 or None, got {self.min_snr_gamma}")
        if self.clip_sample_range <= 0:
            raise ValueError(f"clip_sample_range must be > 0, got {self.clip_sample_range}")

    def xǁDiffusionConfigǁ__post_init____mutmut_4(self) -> None:
        if self.num_train_timesteps < 1:
            raise ValueError(f"num_train_timesteps must be >= 1, got {self.num_train_timesteps}")
        if self.schedule in ("cosine", "linear", "scaled_linear"):
            raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {self.schedule!r}")
        if self.objective not in ("v", "eps", "x0"):
            raise ValueError(f"objective must be 'v', 'eps' or 'x0', got {self.objective!r}")
        if self.min_snr_gamma is not None and self.min_snr_gamma <= 0:
            raise ValueError(f"min_snr_gamma must be > 0 or None, got {self.min_snr_gamma}")
        if self.clip_sample_range <= 0:
            raise ValueError(f"clip_sample_range must be > 0, got {self.clip_sample_range}")

    def xǁDiffusionConfigǁ__post_init____mutmut_5(self) -> None:
        if self.num_train_timesteps < 1:
            raise ValueError(f"num_train_timesteps must be >= 1, got {self.num_train_timesteps}")
        if self.schedule not in ("XXcosineXX", "linear", "scaled_linear"):
            raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {self.schedule!r}")
        if self.objective not in ("v", "eps", "x0"):
            raise ValueError(f"objective must be 'v', 'eps' or 'x0', got {self.objective!r}")
        if self.min_snr_gamma is not None and self.min_snr_gamma <= 0:
            raise ValueError(f"min_snr_gamma must be > 0 or None, got {self.min_snr_gamma}")
        if self.clip_sample_range <= 0:
            raise ValueError(f"clip_sample_range must be > 0, got {self.clip_sample_range}")

    def xǁDiffusionConfigǁ__post_init____mutmut_6(self) -> None:
        if self.num_train_timesteps < 1:
            raise ValueError(f"num_train_timesteps must be >= 1, got {self.num_train_timesteps}")
        if self.schedule not in ("COSINE", "linear", "scaled_linear"):
            raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {self.schedule!r}")
        if self.objective not in ("v", "eps", "x0"):
            raise ValueError(f"objective must be 'v', 'eps' or 'x0', got {self.objective!r}")
        if self.min_snr_gamma is not None and self.min_snr_gamma <= 0:
            raise ValueError(f"min_snr_gamma must be > 0 or None, got {self.min_snr_gamma}")
        if self.clip_sample_range <= 0:
            raise ValueError(f"clip_sample_range must be > 0, got {self.clip_sample_range}")

    def xǁDiffusionConfigǁ__post_init____mutmut_7(self) -> None:
        if self.num_train_timesteps < 1:
            raise ValueError(f"num_train_timesteps must be >= 1, got {self.num_train_timesteps}")
        if self.schedule not in ("cosine", "XXlinearXX", "scaled_linear"):
            raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {self.schedule!r}")
        if self.objective not in ("v", "eps", "x0"):
            raise ValueError(f"objective must be 'v', 'eps' or 'x0', got {self.objective!r}")
        if self.min_snr_gamma is not None and self.min_snr_gamma <= 0:
            raise ValueError(f"min_snr_gamma must be > 0 or None, got {self.min_snr_gamma}")
        if self.clip_sample_range <= 0:
            raise ValueError(f"clip_sample_range must be > 0, got {self.clip_sample_range}")

    def xǁDiffusionConfigǁ__post_init____mutmut_8(self) -> None:
        if self.num_train_timesteps < 1:
            raise ValueError(f"num_train_timesteps must be >= 1, got {self.num_train_timesteps}")
        if self.schedule not in ("cosine", "LINEAR", "scaled_linear"):
            raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {self.schedule!r}")
        if self.objective not in ("v", "eps", "x0"):
            raise ValueError(f"objective must be 'v', 'eps' or 'x0', got {self.objective!r}")
        if self.min_snr_gamma is not None and self.min_snr_gamma <= 0:
            raise ValueError(f"min_snr_gamma must be > 0 or None, got {self.min_snr_gamma}")
        if self.clip_sample_range <= 0:
            raise ValueError(f"clip_sample_range must be > 0, got {self.clip_sample_range}")

    def xǁDiffusionConfigǁ__post_init____mutmut_9(self) -> None:
        if self.num_train_timesteps < 1:
            raise ValueError(f"num_train_timesteps must be >= 1, got {self.num_train_timesteps}")
        if self.schedule not in ("cosine", "linear", "XXscaled_linearXX"):
            raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {self.schedule!r}")
        if self.objective not in ("v", "eps", "x0"):
            raise ValueError(f"objective must be 'v', 'eps' or 'x0', got {self.objective!r}")
        if self.min_snr_gamma is not None and self.min_snr_gamma <= 0:
            raise ValueError(f"min_snr_gamma must be > 0 or None, got {self.min_snr_gamma}")
        if self.clip_sample_range <= 0:
            raise ValueError(f"clip_sample_range must be > 0, got {self.clip_sample_range}")

    def xǁDiffusionConfigǁ__post_init____mutmut_10(self) -> None:
        if self.num_train_timesteps < 1:
            raise ValueError(f"num_train_timesteps must be >= 1, got {self.num_train_timesteps}")
        if self.schedule not in ("cosine", "linear", "SCALED_LINEAR"):
            raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {self.schedule!r}")
        if self.objective not in ("v", "eps", "x0"):
            raise ValueError(f"objective must be 'v', 'eps' or 'x0', got {self.objective!r}")
        if self.min_snr_gamma is not None and self.min_snr_gamma <= 0:
            raise ValueError(f"min_snr_gamma must be > 0 or None, got {self.min_snr_gamma}")
        if self.clip_sample_range <= 0:
            raise ValueError(f"clip_sample_range must be > 0, got {self.clip_sample_range}")

    def xǁDiffusionConfigǁ__post_init____mutmut_11(self) -> None:
        if self.num_train_timesteps < 1:
            raise ValueError(f"num_train_timesteps must be >= 1, got {self.num_train_timesteps}")
        if self.schedule not in ("cosine", "linear", "scaled_linear"):
            raise ValueError(None)
        if self.objective not in ("v", "eps", "x0"):
            raise ValueError(f"objective must be 'v', 'eps' or 'x0', got {self.objective!r}")
        if self.min_snr_gamma is not None and self.min_snr_gamma <= 0:
            raise ValueError(f"min_snr_gamma must be > 0 or None, got {self.min_snr_gamma}")
        if self.clip_sample_range <= 0:
            raise ValueError(f"clip_sample_range must be > 0, got {self.clip_sample_range}")

    def xǁDiffusionConfigǁ__post_init____mutmut_12(self) -> None:
        if self.num_train_timesteps < 1:
            raise ValueError(f"num_train_timesteps must be >= 1, got {self.num_train_timesteps}")
        if self.schedule not in ("cosine", "linear", "scaled_linear"):
            raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {self.schedule!r}")
        if self.objective in ("v", "eps", "x0"):
            raise ValueError(f"objective must be 'v', 'eps' or 'x0', got {self.objective!r}")
        if self.min_snr_gamma is not None and self.min_snr_gamma <= 0:
            raise ValueError(f"min_snr_gamma must be > 0 or None, got {self.min_snr_gamma}")
        if self.clip_sample_range <= 0:
            raise ValueError(f"clip_sample_range must be > 0, got {self.clip_sample_range}")

    def xǁDiffusionConfigǁ__post_init____mutmut_13(self) -> None:
        if self.num_train_timesteps < 1:
            raise ValueError(f"num_train_timesteps must be >= 1, got {self.num_train_timesteps}")
        if self.schedule not in ("cosine", "linear", "scaled_linear"):
            raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {self.schedule!r}")
        if self.objective not in ("XXvXX", "eps", "x0"):
            raise ValueError(f"objective must be 'v', 'eps' or 'x0', got {self.objective!r}")
        if self.min_snr_gamma is not None and self.min_snr_gamma <= 0:
            raise ValueError(f"min_snr_gamma must be > 0 or None, got {self.min_snr_gamma}")
        if self.clip_sample_range <= 0:
            raise ValueError(f"clip_sample_range must be > 0, got {self.clip_sample_range}")

    def xǁDiffusionConfigǁ__post_init____mutmut_14(self) -> None:
        if self.num_train_timesteps < 1:
            raise ValueError(f"num_train_timesteps must be >= 1, got {self.num_train_timesteps}")
        if self.schedule not in ("cosine", "linear", "scaled_linear"):
            raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {self.schedule!r}")
        if self.objective not in ("V", "eps", "x0"):
            raise ValueError(f"objective must be 'v', 'eps' or 'x0', got {self.objective!r}")
        if self.min_snr_gamma is not None and self.min_snr_gamma <= 0:
            raise ValueError(f"min_snr_gamma must be > 0 or None, got {self.min_snr_gamma}")
        if self.clip_sample_range <= 0:
            raise ValueError(f"clip_sample_range must be > 0, got {self.clip_sample_range}")

    def xǁDiffusionConfigǁ__post_init____mutmut_15(self) -> None:
        if self.num_train_timesteps < 1:
            raise ValueError(f"num_train_timesteps must be >= 1, got {self.num_train_timesteps}")
        if self.schedule not in ("cosine", "linear", "scaled_linear"):
            raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {self.schedule!r}")
        if self.objective not in ("v", "XXepsXX", "x0"):
            raise ValueError(f"objective must be 'v', 'eps' or 'x0', got {self.objective!r}")
        if self.min_snr_gamma is not None and self.min_snr_gamma <= 0:
            raise ValueError(f"min_snr_gamma must be > 0 or None, got {self.min_snr_gamma}")
        if self.clip_sample_range <= 0:
            raise ValueError(f"clip_sample_range must be > 0, got {self.clip_sample_range}")

    def xǁDiffusionConfigǁ__post_init____mutmut_16(self) -> None:
        if self.num_train_timesteps < 1:
            raise ValueError(f"num_train_timesteps must be >= 1, got {self.num_train_timesteps}")
        if self.schedule not in ("cosine", "linear", "scaled_linear"):
            raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {self.schedule!r}")
        if self.objective not in ("v", "EPS", "x0"):
            raise ValueError(f"objective must be 'v', 'eps' or 'x0', got {self.objective!r}")
        if self.min_snr_gamma is not None and self.min_snr_gamma <= 0:
            raise ValueError(f"min_snr_gamma must be > 0 or None, got {self.min_snr_gamma}")
        if self.clip_sample_range <= 0:
            raise ValueError(f"clip_sample_range must be > 0, got {self.clip_sample_range}")

    def xǁDiffusionConfigǁ__post_init____mutmut_17(self) -> None:
        if self.num_train_timesteps < 1:
            raise ValueError(f"num_train_timesteps must be >= 1, got {self.num_train_timesteps}")
        if self.schedule not in ("cosine", "linear", "scaled_linear"):
            raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {self.schedule!r}")
        if self.objective not in ("v", "eps", "XXx0XX"):
            raise ValueError(f"objective must be 'v', 'eps' or 'x0', got {self.objective!r}")
        if self.min_snr_gamma is not None and self.min_snr_gamma <= 0:
            raise ValueError(f"min_snr_gamma must be > 0 or None, got {self.min_snr_gamma}")
        if self.clip_sample_range <= 0:
            raise ValueError(f"clip_sample_range must be > 0, got {self.clip_sample_range}")

    def xǁDiffusionConfigǁ__post_init____mutmut_18(self) -> None:
        if self.num_train_timesteps < 1:
            raise ValueError(f"num_train_timesteps must be >= 1, got {self.num_train_timesteps}")
        if self.schedule not in ("cosine", "linear", "scaled_linear"):
            raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {self.schedule!r}")
        if self.objective not in ("v", "eps", "X0"):
            raise ValueError(f"objective must be 'v', 'eps' or 'x0', got {self.objective!r}")
        if self.min_snr_gamma is not None and self.min_snr_gamma <= 0:
            raise ValueError(f"min_snr_gamma must be > 0 or None, got {self.min_snr_gamma}")
        if self.clip_sample_range <= 0:
            raise ValueError(f"clip_sample_range must be > 0, got {self.clip_sample_range}")

    def xǁDiffusionConfigǁ__post_init____mutmut_19(self) -> None:
        if self.num_train_timesteps < 1:
            raise ValueError(f"num_train_timesteps must be >= 1, got {self.num_train_timesteps}")
        if self.schedule not in ("cosine", "linear", "scaled_linear"):
            raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {self.schedule!r}")
        if self.objective not in ("v", "eps", "x0"):
            raise ValueError(None)
        if self.min_snr_gamma is not None and self.min_snr_gamma <= 0:
            raise ValueError(f"min_snr_gamma must be > 0 or None, got {self.min_snr_gamma}")
        if self.clip_sample_range <= 0:
            raise ValueError(f"clip_sample_range must be > 0, got {self.clip_sample_range}")

    def xǁDiffusionConfigǁ__post_init____mutmut_20(self) -> None:
        if self.num_train_timesteps < 1:
            raise ValueError(f"num_train_timesteps must be >= 1, got {self.num_train_timesteps}")
        if self.schedule not in ("cosine", "linear", "scaled_linear"):
            raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {self.schedule!r}")
        if self.objective not in ("v", "eps", "x0"):
            raise ValueError(f"objective must be 'v', 'eps' or 'x0', got {self.objective!r}")
        if self.min_snr_gamma is not None or self.min_snr_gamma <= 0:
            raise ValueError(f"min_snr_gamma must be > 0 or None, got {self.min_snr_gamma}")
        if self.clip_sample_range <= 0:
            raise ValueError(f"clip_sample_range must be > 0, got {self.clip_sample_range}")

    def xǁDiffusionConfigǁ__post_init____mutmut_21(self) -> None:
        if self.num_train_timesteps < 1:
            raise ValueError(f"num_train_timesteps must be >= 1, got {self.num_train_timesteps}")
        if self.schedule not in ("cosine", "linear", "scaled_linear"):
            raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {self.schedule!r}")
        if self.objective not in ("v", "eps", "x0"):
            raise ValueError(f"objective must be 'v', 'eps' or 'x0', got {self.objective!r}")
        if self.min_snr_gamma is None and self.min_snr_gamma <= 0:
            raise ValueError(f"min_snr_gamma must be > 0 or None, got {self.min_snr_gamma}")
        if self.clip_sample_range <= 0:
            raise ValueError(f"clip_sample_range must be > 0, got {self.clip_sample_range}")

    def xǁDiffusionConfigǁ__post_init____mutmut_22(self) -> None:
        if self.num_train_timesteps < 1:
            raise ValueError(f"num_train_timesteps must be >= 1, got {self.num_train_timesteps}")
        if self.schedule not in ("cosine", "linear", "scaled_linear"):
            raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {self.schedule!r}")
        if self.objective not in ("v", "eps", "x0"):
            raise ValueError(f"objective must be 'v', 'eps' or 'x0', got {self.objective!r}")
        if self.min_snr_gamma is not None and self.min_snr_gamma < 0:
            raise ValueError(f"min_snr_gamma must be > 0 or None, got {self.min_snr_gamma}")
        if self.clip_sample_range <= 0:
            raise ValueError(f"clip_sample_range must be > 0, got {self.clip_sample_range}")

    def xǁDiffusionConfigǁ__post_init____mutmut_23(self) -> None:
        if self.num_train_timesteps < 1:
            raise ValueError(f"num_train_timesteps must be >= 1, got {self.num_train_timesteps}")
        if self.schedule not in ("cosine", "linear", "scaled_linear"):
            raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {self.schedule!r}")
        if self.objective not in ("v", "eps", "x0"):
            raise ValueError(f"objective must be 'v', 'eps' or 'x0', got {self.objective!r}")
        if self.min_snr_gamma is not None and self.min_snr_gamma <= 1:
            raise ValueError(f"min_snr_gamma must be > 0 or None, got {self.min_snr_gamma}")
        if self.clip_sample_range <= 0:
            raise ValueError(f"clip_sample_range must be > 0, got {self.clip_sample_range}")

    def xǁDiffusionConfigǁ__post_init____mutmut_24(self) -> None:
        if self.num_train_timesteps < 1:
            raise ValueError(f"num_train_timesteps must be >= 1, got {self.num_train_timesteps}")
        if self.schedule not in ("cosine", "linear", "scaled_linear"):
            raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {self.schedule!r}")
        if self.objective not in ("v", "eps", "x0"):
            raise ValueError(f"objective must be 'v', 'eps' or 'x0', got {self.objective!r}")
        if self.min_snr_gamma is not None and self.min_snr_gamma <= 0:
            raise ValueError(None)
        if self.clip_sample_range <= 0:
            raise ValueError(f"clip_sample_range must be > 0, got {self.clip_sample_range}")

    def xǁDiffusionConfigǁ__post_init____mutmut_25(self) -> None:
        if self.num_train_timesteps < 1:
            raise ValueError(f"num_train_timesteps must be >= 1, got {self.num_train_timesteps}")
        if self.schedule not in ("cosine", "linear", "scaled_linear"):
            raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {self.schedule!r}")
        if self.objective not in ("v", "eps", "x0"):
            raise ValueError(f"objective must be 'v', 'eps' or 'x0', got {self.objective!r}")
        if self.min_snr_gamma is not None and self.min_snr_gamma <= 0:
            raise ValueError(f"min_snr_gamma must be > 0 or None, got {self.min_snr_gamma}")
        if self.clip_sample_range < 0:
            raise ValueError(f"clip_sample_range must be > 0, got {self.clip_sample_range}")

    def xǁDiffusionConfigǁ__post_init____mutmut_26(self) -> None:
        if self.num_train_timesteps < 1:
            raise ValueError(f"num_train_timesteps must be >= 1, got {self.num_train_timesteps}")
        if self.schedule not in ("cosine", "linear", "scaled_linear"):
            raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {self.schedule!r}")
        if self.objective not in ("v", "eps", "x0"):
            raise ValueError(f"objective must be 'v', 'eps' or 'x0', got {self.objective!r}")
        if self.min_snr_gamma is not None and self.min_snr_gamma <= 0:
            raise ValueError(f"min_snr_gamma must be > 0 or None, got {self.min_snr_gamma}")
        if self.clip_sample_range <= 1:
            raise ValueError(f"clip_sample_range must be > 0, got {self.clip_sample_range}")

    def xǁDiffusionConfigǁ__post_init____mutmut_27(self) -> None:
        if self.num_train_timesteps < 1:
            raise ValueError(f"num_train_timesteps must be >= 1, got {self.num_train_timesteps}")
        if self.schedule not in ("cosine", "linear", "scaled_linear"):
            raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {self.schedule!r}")
        if self.objective not in ("v", "eps", "x0"):
            raise ValueError(f"objective must be 'v', 'eps' or 'x0', got {self.objective!r}")
        if self.min_snr_gamma is not None and self.min_snr_gamma <= 0:
            raise ValueError(f"min_snr_gamma must be > 0 or None, got {self.min_snr_gamma}")
        if self.clip_sample_range <= 0:
            raise ValueError(None)

mutants_xǁDiffusionConfigǁ__post_init____mutmut['_mutmut_orig'] = DiffusionConfig.xǁDiffusionConfigǁ__post_init____mutmut_orig # type: ignore # mutmut generated
mutants_xǁDiffusionConfigǁ__post_init____mutmut['xǁDiffusionConfigǁ__post_init____mutmut_1'] = DiffusionConfig.xǁDiffusionConfigǁ__post_init____mutmut_1 # type: ignore # mutmut generated
mutants_xǁDiffusionConfigǁ__post_init____mutmut['xǁDiffusionConfigǁ__post_init____mutmut_2'] = DiffusionConfig.xǁDiffusionConfigǁ__post_init____mutmut_2 # type: ignore # mutmut generated
mutants_xǁDiffusionConfigǁ__post_init____mutmut['xǁDiffusionConfigǁ__post_init____mutmut_3'] = DiffusionConfig.xǁDiffusionConfigǁ__post_init____mutmut_3 # type: ignore # mutmut generated
mutants_xǁDiffusionConfigǁ__post_init____mutmut['xǁDiffusionConfigǁ__post_init____mutmut_4'] = DiffusionConfig.xǁDiffusionConfigǁ__post_init____mutmut_4 # type: ignore # mutmut generated
mutants_xǁDiffusionConfigǁ__post_init____mutmut['xǁDiffusionConfigǁ__post_init____mutmut_5'] = DiffusionConfig.xǁDiffusionConfigǁ__post_init____mutmut_5 # type: ignore # mutmut generated
mutants_xǁDiffusionConfigǁ__post_init____mutmut['xǁDiffusionConfigǁ__post_init____mutmut_6'] = DiffusionConfig.xǁDiffusionConfigǁ__post_init____mutmut_6 # type: ignore # mutmut generated
mutants_xǁDiffusionConfigǁ__post_init____mutmut['xǁDiffusionConfigǁ__post_init____mutmut_7'] = DiffusionConfig.xǁDiffusionConfigǁ__post_init____mutmut_7 # type: ignore # mutmut generated
mutants_xǁDiffusionConfigǁ__post_init____mutmut['xǁDiffusionConfigǁ__post_init____mutmut_8'] = DiffusionConfig.xǁDiffusionConfigǁ__post_init____mutmut_8 # type: ignore # mutmut generated
mutants_xǁDiffusionConfigǁ__post_init____mutmut['xǁDiffusionConfigǁ__post_init____mutmut_9'] = DiffusionConfig.xǁDiffusionConfigǁ__post_init____mutmut_9 # type: ignore # mutmut generated
mutants_xǁDiffusionConfigǁ__post_init____mutmut['xǁDiffusionConfigǁ__post_init____mutmut_10'] = DiffusionConfig.xǁDiffusionConfigǁ__post_init____mutmut_10 # type: ignore # mutmut generated
mutants_xǁDiffusionConfigǁ__post_init____mutmut['xǁDiffusionConfigǁ__post_init____mutmut_11'] = DiffusionConfig.xǁDiffusionConfigǁ__post_init____mutmut_11 # type: ignore # mutmut generated
mutants_xǁDiffusionConfigǁ__post_init____mutmut['xǁDiffusionConfigǁ__post_init____mutmut_12'] = DiffusionConfig.xǁDiffusionConfigǁ__post_init____mutmut_12 # type: ignore # mutmut generated
mutants_xǁDiffusionConfigǁ__post_init____mutmut['xǁDiffusionConfigǁ__post_init____mutmut_13'] = DiffusionConfig.xǁDiffusionConfigǁ__post_init____mutmut_13 # type: ignore # mutmut generated
mutants_xǁDiffusionConfigǁ__post_init____mutmut['xǁDiffusionConfigǁ__post_init____mutmut_14'] = DiffusionConfig.xǁDiffusionConfigǁ__post_init____mutmut_14 # type: ignore # mutmut generated
mutants_xǁDiffusionConfigǁ__post_init____mutmut['xǁDiffusionConfigǁ__post_init____mutmut_15'] = DiffusionConfig.xǁDiffusionConfigǁ__post_init____mutmut_15 # type: ignore # mutmut generated
mutants_xǁDiffusionConfigǁ__post_init____mutmut['xǁDiffusionConfigǁ__post_init____mutmut_16'] = DiffusionConfig.xǁDiffusionConfigǁ__post_init____mutmut_16 # type: ignore # mutmut generated
mutants_xǁDiffusionConfigǁ__post_init____mutmut['xǁDiffusionConfigǁ__post_init____mutmut_17'] = DiffusionConfig.xǁDiffusionConfigǁ__post_init____mutmut_17 # type: ignore # mutmut generated
mutants_xǁDiffusionConfigǁ__post_init____mutmut['xǁDiffusionConfigǁ__post_init____mutmut_18'] = DiffusionConfig.xǁDiffusionConfigǁ__post_init____mutmut_18 # type: ignore # mutmut generated
mutants_xǁDiffusionConfigǁ__post_init____mutmut['xǁDiffusionConfigǁ__post_init____mutmut_19'] = DiffusionConfig.xǁDiffusionConfigǁ__post_init____mutmut_19 # type: ignore # mutmut generated
mutants_xǁDiffusionConfigǁ__post_init____mutmut['xǁDiffusionConfigǁ__post_init____mutmut_20'] = DiffusionConfig.xǁDiffusionConfigǁ__post_init____mutmut_20 # type: ignore # mutmut generated
mutants_xǁDiffusionConfigǁ__post_init____mutmut['xǁDiffusionConfigǁ__post_init____mutmut_21'] = DiffusionConfig.xǁDiffusionConfigǁ__post_init____mutmut_21 # type: ignore # mutmut generated
mutants_xǁDiffusionConfigǁ__post_init____mutmut['xǁDiffusionConfigǁ__post_init____mutmut_22'] = DiffusionConfig.xǁDiffusionConfigǁ__post_init____mutmut_22 # type: ignore # mutmut generated
mutants_xǁDiffusionConfigǁ__post_init____mutmut['xǁDiffusionConfigǁ__post_init____mutmut_23'] = DiffusionConfig.xǁDiffusionConfigǁ__post_init____mutmut_23 # type: ignore # mutmut generated
mutants_xǁDiffusionConfigǁ__post_init____mutmut['xǁDiffusionConfigǁ__post_init____mutmut_24'] = DiffusionConfig.xǁDiffusionConfigǁ__post_init____mutmut_24 # type: ignore # mutmut generated
mutants_xǁDiffusionConfigǁ__post_init____mutmut['xǁDiffusionConfigǁ__post_init____mutmut_25'] = DiffusionConfig.xǁDiffusionConfigǁ__post_init____mutmut_25 # type: ignore # mutmut generated
mutants_xǁDiffusionConfigǁ__post_init____mutmut['xǁDiffusionConfigǁ__post_init____mutmut_26'] = DiffusionConfig.xǁDiffusionConfigǁ__post_init____mutmut_26 # type: ignore # mutmut generated
mutants_xǁDiffusionConfigǁ__post_init____mutmut['xǁDiffusionConfigǁ__post_init____mutmut_27'] = DiffusionConfig.xǁDiffusionConfigǁ__post_init____mutmut_27 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut: MutantDict = {}  # type: ignore


@_mutmut_mutated(mutants_x_make_betas__mutmut)
def make_betas(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_orig(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_1(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = None
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_2(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule != "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_3(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "XXcosineXX":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_4(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "COSINE":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_5(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = None
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_6(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 1.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_7(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = None
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_8(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) * n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_9(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(None, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_10(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=None) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_11(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_12(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, ) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_13(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n - 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_14(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 2, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_15(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = None
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_16(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) * 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_17(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos(None) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_18(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi * 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_19(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) / math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_20(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) * (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_21(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps - s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_22(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 - s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_23(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (2 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_24(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 3) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_25(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 3
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_26(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=None)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_27(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 + f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_28(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (2 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_29(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] * f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_30(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[2:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_31(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:+1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_32(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-2]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_33(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=1.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_34(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule != "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_35(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "XXlinearXX":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_36(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "LINEAR":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_37(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = None
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_38(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 * n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_39(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1001 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_40(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(None, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_41(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, None, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_42(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, None, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_43(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=None)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_44(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_45(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_46(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_47(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, )
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_48(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale / 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_49(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1.0001, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_50(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale / 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_51(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 1.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_52(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule != "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_53(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "XXscaled_linearXX":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_54(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "SCALED_LINEAR":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_55(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = None
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_56(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 * n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_57(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1001 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_58(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) * 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_59(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace(None, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_60(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, None, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_61(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, None, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_62(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=None) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_63(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_64(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_65(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_66(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, ) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_67(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) * 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_68(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale / 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_69(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 1.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_70(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 1.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_71(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) * 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_72(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale / 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_73(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 1.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_74(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 1.5, n, dtype=torch.float64) ** 2
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_75(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 3
    raise ValueError(f"schedule must be 'cosine', 'linear' or 'scaled_linear', got {schedule!r}")


def x_make_betas__mutmut_76(schedule: Schedule, num_timesteps: int) -> Tensor:
    """(N,) float64 betas of a named schedule."""
    n = num_timesteps
    if schedule == "cosine":
        # abar(t) = f(t) / f(0), f(t) = cos^2(((t / N) + s) / (1 + s) * pi / 2); beta_t = 1 - f(t + 1) / f(t)
        s = 0.008
        steps = torch.arange(n + 1, dtype=torch.float64) / n
        f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
        return (1 - f[1:] / f[:-1]).clamp(max=0.999)
    if schedule == "linear":
        scale = 1000 / n
        return torch.linspace(scale * 1e-4, scale * 0.02, n, dtype=torch.float64)
    if schedule == "scaled_linear":
        scale = 1000 / n
        return torch.linspace((scale * 0.00085) ** 0.5, (scale * 0.012) ** 0.5, n, dtype=torch.float64) ** 2
    raise ValueError(None)

mutants_x_make_betas__mutmut['_mutmut_orig'] = x_make_betas__mutmut_orig # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_1'] = x_make_betas__mutmut_1 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_2'] = x_make_betas__mutmut_2 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_3'] = x_make_betas__mutmut_3 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_4'] = x_make_betas__mutmut_4 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_5'] = x_make_betas__mutmut_5 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_6'] = x_make_betas__mutmut_6 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_7'] = x_make_betas__mutmut_7 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_8'] = x_make_betas__mutmut_8 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_9'] = x_make_betas__mutmut_9 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_10'] = x_make_betas__mutmut_10 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_11'] = x_make_betas__mutmut_11 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_12'] = x_make_betas__mutmut_12 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_13'] = x_make_betas__mutmut_13 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_14'] = x_make_betas__mutmut_14 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_15'] = x_make_betas__mutmut_15 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_16'] = x_make_betas__mutmut_16 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_17'] = x_make_betas__mutmut_17 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_18'] = x_make_betas__mutmut_18 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_19'] = x_make_betas__mutmut_19 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_20'] = x_make_betas__mutmut_20 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_21'] = x_make_betas__mutmut_21 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_22'] = x_make_betas__mutmut_22 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_23'] = x_make_betas__mutmut_23 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_24'] = x_make_betas__mutmut_24 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_25'] = x_make_betas__mutmut_25 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_26'] = x_make_betas__mutmut_26 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_27'] = x_make_betas__mutmut_27 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_28'] = x_make_betas__mutmut_28 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_29'] = x_make_betas__mutmut_29 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_30'] = x_make_betas__mutmut_30 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_31'] = x_make_betas__mutmut_31 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_32'] = x_make_betas__mutmut_32 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_33'] = x_make_betas__mutmut_33 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_34'] = x_make_betas__mutmut_34 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_35'] = x_make_betas__mutmut_35 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_36'] = x_make_betas__mutmut_36 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_37'] = x_make_betas__mutmut_37 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_38'] = x_make_betas__mutmut_38 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_39'] = x_make_betas__mutmut_39 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_40'] = x_make_betas__mutmut_40 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_41'] = x_make_betas__mutmut_41 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_42'] = x_make_betas__mutmut_42 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_43'] = x_make_betas__mutmut_43 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_44'] = x_make_betas__mutmut_44 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_45'] = x_make_betas__mutmut_45 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_46'] = x_make_betas__mutmut_46 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_47'] = x_make_betas__mutmut_47 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_48'] = x_make_betas__mutmut_48 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_49'] = x_make_betas__mutmut_49 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_50'] = x_make_betas__mutmut_50 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_51'] = x_make_betas__mutmut_51 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_52'] = x_make_betas__mutmut_52 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_53'] = x_make_betas__mutmut_53 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_54'] = x_make_betas__mutmut_54 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_55'] = x_make_betas__mutmut_55 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_56'] = x_make_betas__mutmut_56 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_57'] = x_make_betas__mutmut_57 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_58'] = x_make_betas__mutmut_58 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_59'] = x_make_betas__mutmut_59 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_60'] = x_make_betas__mutmut_60 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_61'] = x_make_betas__mutmut_61 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_62'] = x_make_betas__mutmut_62 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_63'] = x_make_betas__mutmut_63 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_64'] = x_make_betas__mutmut_64 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_65'] = x_make_betas__mutmut_65 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_66'] = x_make_betas__mutmut_66 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_67'] = x_make_betas__mutmut_67 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_68'] = x_make_betas__mutmut_68 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_69'] = x_make_betas__mutmut_69 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_70'] = x_make_betas__mutmut_70 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_71'] = x_make_betas__mutmut_71 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_72'] = x_make_betas__mutmut_72 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_73'] = x_make_betas__mutmut_73 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_74'] = x_make_betas__mutmut_74 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_75'] = x_make_betas__mutmut_75 # type: ignore # mutmut generated
mutants_x_make_betas__mutmut['x_make_betas__mutmut_76'] = x_make_betas__mutmut_76 # type: ignore # mutmut generated
mutants_x__expand__mutmut: MutantDict = {}  # type: ignore


@_mutmut_mutated(mutants_x__expand__mutmut)
def _expand(values: Tensor, like: Tensor) -> Tensor:
    """(B,) -> (B, 1, ..., 1) broadcastable against `like`."""
    return values.reshape(-1, *([1] * (like.ndim - 1)))


def x__expand__mutmut_orig(values: Tensor, like: Tensor) -> Tensor:
    """(B,) -> (B, 1, ..., 1) broadcastable against `like`."""
    return values.reshape(-1, *([1] * (like.ndim - 1)))


def x__expand__mutmut_1(values: Tensor, like: Tensor) -> Tensor:
    """(B,) -> (B, 1, ..., 1) broadcastable against `like`."""
    return values.reshape(None, *([1] * (like.ndim - 1)))


def x__expand__mutmut_2(values: Tensor, like: Tensor) -> Tensor:
    """(B,) -> (B, 1, ..., 1) broadcastable against `like`."""
    return values.reshape(*([1] * (like.ndim - 1)))


def x__expand__mutmut_3(values: Tensor, like: Tensor) -> Tensor:
    """(B,) -> (B, 1, ..., 1) broadcastable against `like`."""
    return values.reshape(-1, )


def x__expand__mutmut_4(values: Tensor, like: Tensor) -> Tensor:
    """(B,) -> (B, 1, ..., 1) broadcastable against `like`."""
    return values.reshape(+1, *([1] * (like.ndim - 1)))


def x__expand__mutmut_5(values: Tensor, like: Tensor) -> Tensor:
    """(B,) -> (B, 1, ..., 1) broadcastable against `like`."""
    return values.reshape(-2, *([1] * (like.ndim - 1)))


def x__expand__mutmut_6(values: Tensor, like: Tensor) -> Tensor:
    """(B,) -> (B, 1, ..., 1) broadcastable against `like`."""
    return values.reshape(-1, *([1] / (like.ndim - 1)))


def x__expand__mutmut_7(values: Tensor, like: Tensor) -> Tensor:
    """(B,) -> (B, 1, ..., 1) broadcastable against `like`."""
    return values.reshape(-1, *([2] * (like.ndim - 1)))


def x__expand__mutmut_8(values: Tensor, like: Tensor) -> Tensor:
    """(B,) -> (B, 1, ..., 1) broadcastable against `like`."""
    return values.reshape(-1, *([1] * (like.ndim + 1)))


def x__expand__mutmut_9(values: Tensor, like: Tensor) -> Tensor:
    """(B,) -> (B, 1, ..., 1) broadcastable against `like`."""
    return values.reshape(-1, *([1] * (like.ndim - 2)))

mutants_x__expand__mutmut['_mutmut_orig'] = x__expand__mutmut_orig # type: ignore # mutmut generated
mutants_x__expand__mutmut['x__expand__mutmut_1'] = x__expand__mutmut_1 # type: ignore # mutmut generated
mutants_x__expand__mutmut['x__expand__mutmut_2'] = x__expand__mutmut_2 # type: ignore # mutmut generated
mutants_x__expand__mutmut['x__expand__mutmut_3'] = x__expand__mutmut_3 # type: ignore # mutmut generated
mutants_x__expand__mutmut['x__expand__mutmut_4'] = x__expand__mutmut_4 # type: ignore # mutmut generated
mutants_x__expand__mutmut['x__expand__mutmut_5'] = x__expand__mutmut_5 # type: ignore # mutmut generated
mutants_x__expand__mutmut['x__expand__mutmut_6'] = x__expand__mutmut_6 # type: ignore # mutmut generated
mutants_x__expand__mutmut['x__expand__mutmut_7'] = x__expand__mutmut_7 # type: ignore # mutmut generated
mutants_x__expand__mutmut['x__expand__mutmut_8'] = x__expand__mutmut_8 # type: ignore # mutmut generated
mutants_x__expand__mutmut['x__expand__mutmut_9'] = x__expand__mutmut_9 # type: ignore # mutmut generated
mutants_x__repeat_kwargs__mutmut: MutantDict = {}  # type: ignore


@_mutmut_mutated(mutants_x__repeat_kwargs__mutmut)
def _repeat_kwargs(kwargs: dict[str, Any], repeats: int) -> dict[str, Any]:
    """Repeat every tensor in `kwargs` `repeats` times along dim 0, row by row: (B, ...) -> (B * repeats, ...)."""
    return {k: v.repeat_interleave(repeats, dim=0) if isinstance(v, Tensor) else v for k, v in kwargs.items()}


def x__repeat_kwargs__mutmut_orig(kwargs: dict[str, Any], repeats: int) -> dict[str, Any]:
    """Repeat every tensor in `kwargs` `repeats` times along dim 0, row by row: (B, ...) -> (B * repeats, ...)."""
    return {k: v.repeat_interleave(repeats, dim=0) if isinstance(v, Tensor) else v for k, v in kwargs.items()}


def x__repeat_kwargs__mutmut_1(kwargs: dict[str, Any], repeats: int) -> dict[str, Any]:
    """Repeat every tensor in `kwargs` `repeats` times along dim 0, row by row: (B, ...) -> (B * repeats, ...)."""
    return {k: v.repeat_interleave(repeats, dim=0) if (isinstance(v, Tensor)) and False else v for k, v in kwargs.items()}


def x__repeat_kwargs__mutmut_2(kwargs: dict[str, Any], repeats: int) -> dict[str, Any]:
    """Repeat every tensor in `kwargs` `repeats` times along dim 0, row by row: (B, ...) -> (B * repeats, ...)."""
    return {k: v.repeat_interleave(repeats, dim=0) if (isinstance(v, Tensor)) or True else v for k, v in kwargs.items()}


def x__repeat_kwargs__mutmut_3(kwargs: dict[str, Any], repeats: int) -> dict[str, Any]:
    """Repeat every tensor in `kwargs` `repeats` times along dim 0, row by row: (B, ...) -> (B * repeats, ...)."""
    return {k: v.repeat_interleave(None, dim=0) if isinstance(v, Tensor) else v for k, v in kwargs.items()}


def x__repeat_kwargs__mutmut_4(kwargs: dict[str, Any], repeats: int) -> dict[str, Any]:
    """Repeat every tensor in `kwargs` `repeats` times along dim 0, row by row: (B, ...) -> (B * repeats, ...)."""
    return {k: v.repeat_interleave(repeats, dim=None) if isinstance(v, Tensor) else v for k, v in kwargs.items()}


def x__repeat_kwargs__mutmut_5(kwargs: dict[str, Any], repeats: int) -> dict[str, Any]:
    """Repeat every tensor in `kwargs` `repeats` times along dim 0, row by row: (B, ...) -> (B * repeats, ...)."""
    return {k: v.repeat_interleave(dim=0) if isinstance(v, Tensor) else v for k, v in kwargs.items()}


def x__repeat_kwargs__mutmut_6(kwargs: dict[str, Any], repeats: int) -> dict[str, Any]:
    """Repeat every tensor in `kwargs` `repeats` times along dim 0, row by row: (B, ...) -> (B * repeats, ...)."""
    return {k: v.repeat_interleave(repeats, ) if isinstance(v, Tensor) else v for k, v in kwargs.items()}


def x__repeat_kwargs__mutmut_7(kwargs: dict[str, Any], repeats: int) -> dict[str, Any]:
    """Repeat every tensor in `kwargs` `repeats` times along dim 0, row by row: (B, ...) -> (B * repeats, ...)."""
    return {k: v.repeat_interleave(repeats, dim=1) if isinstance(v, Tensor) else v for k, v in kwargs.items()}

mutants_x__repeat_kwargs__mutmut['_mutmut_orig'] = x__repeat_kwargs__mutmut_orig # type: ignore # mutmut generated
mutants_x__repeat_kwargs__mutmut['x__repeat_kwargs__mutmut_1'] = x__repeat_kwargs__mutmut_1 # type: ignore # mutmut generated
mutants_x__repeat_kwargs__mutmut['x__repeat_kwargs__mutmut_2'] = x__repeat_kwargs__mutmut_2 # type: ignore # mutmut generated
mutants_x__repeat_kwargs__mutmut['x__repeat_kwargs__mutmut_3'] = x__repeat_kwargs__mutmut_3 # type: ignore # mutmut generated
mutants_x__repeat_kwargs__mutmut['x__repeat_kwargs__mutmut_4'] = x__repeat_kwargs__mutmut_4 # type: ignore # mutmut generated
mutants_x__repeat_kwargs__mutmut['x__repeat_kwargs__mutmut_5'] = x__repeat_kwargs__mutmut_5 # type: ignore # mutmut generated
mutants_x__repeat_kwargs__mutmut['x__repeat_kwargs__mutmut_6'] = x__repeat_kwargs__mutmut_6 # type: ignore # mutmut generated
mutants_x__repeat_kwargs__mutmut['x__repeat_kwargs__mutmut_7'] = x__repeat_kwargs__mutmut_7 # type: ignore # mutmut generated
mutants_x__double_kwargs__mutmut: MutantDict = {}  # type: ignore


@_mutmut_mutated(mutants_x__double_kwargs__mutmut)
def _double_kwargs(kwargs: dict[str, Any]) -> dict[str, Any]:
    """Stack two copies of the batch: (B, ...) -> (2B, ...), first half for the conditional pass."""
    return {k: torch.cat([v, v]) if isinstance(v, Tensor) else v for k, v in kwargs.items()}


def x__double_kwargs__mutmut_orig(kwargs: dict[str, Any]) -> dict[str, Any]:
    """Stack two copies of the batch: (B, ...) -> (2B, ...), first half for the conditional pass."""
    return {k: torch.cat([v, v]) if isinstance(v, Tensor) else v for k, v in kwargs.items()}


def x__double_kwargs__mutmut_1(kwargs: dict[str, Any]) -> dict[str, Any]:
    """Stack two copies of the batch: (B, ...) -> (2B, ...), first half for the conditional pass."""
    return {k: torch.cat([v, v]) if (isinstance(v, Tensor)) and False else v for k, v in kwargs.items()}


def x__double_kwargs__mutmut_2(kwargs: dict[str, Any]) -> dict[str, Any]:
    """Stack two copies of the batch: (B, ...) -> (2B, ...), first half for the conditional pass."""
    return {k: torch.cat([v, v]) if (isinstance(v, Tensor)) or True else v for k, v in kwargs.items()}


def x__double_kwargs__mutmut_3(kwargs: dict[str, Any]) -> dict[str, Any]:
    """Stack two copies of the batch: (B, ...) -> (2B, ...), first half for the conditional pass."""
    return {k: torch.cat(None) if isinstance(v, Tensor) else v for k, v in kwargs.items()}

mutants_x__double_kwargs__mutmut['_mutmut_orig'] = x__double_kwargs__mutmut_orig # type: ignore # mutmut generated
mutants_x__double_kwargs__mutmut['x__double_kwargs__mutmut_1'] = x__double_kwargs__mutmut_1 # type: ignore # mutmut generated
mutants_x__double_kwargs__mutmut['x__double_kwargs__mutmut_2'] = x__double_kwargs__mutmut_2 # type: ignore # mutmut generated
mutants_x__double_kwargs__mutmut['x__double_kwargs__mutmut_3'] = x__double_kwargs__mutmut_3 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut: MutantDict = {}  # type: ignore
mutants_xǁGaussianDiffusionǁ_alpha_sigma__mutmut: MutantDict = {}  # type: ignore
mutants_xǁGaussianDiffusionǁq_sample__mutmut: MutantDict = {}  # type: ignore
mutants_xǁGaussianDiffusionǁloss_weight__mutmut: MutantDict = {}  # type: ignore
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut: MutantDict = {}  # type: ignore
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut: MutantDict = {}  # type: ignore
mutants_xǁGaussianDiffusionǁddim_timesteps__mutmut: MutantDict = {}  # type: ignore


class GaussianDiffusion(nn.Module):
    """Schedule buffers (not saved: they follow from the config) plus the loss and the samplers."""

    @_mutmut_mutated(mutants_xǁGaussianDiffusionǁ__init____mutmut)
    def __init__(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_orig(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_1(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = None
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_2(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config and DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_3(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = None
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_4(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(None, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_5(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, None)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_6(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_7(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, )
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_8(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = None
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_9(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(None, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_10(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=None)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_11(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_12(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, )
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_13(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 + betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_14(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(2 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_15(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=1)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_16(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = None
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_17(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat(None)
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_18(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(None, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_19(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=None), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_20(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_21(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, ), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_22(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(2, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_23(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:+1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_24(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-2]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_25(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = None
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_26(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "XXbetasXX": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_27(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "BETAS": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_28(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "XXalphas_cumprodXX": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_29(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "ALPHAS_CUMPROD": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_30(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "XXalphaXX": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_31(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "ALPHA": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_32(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "XXsigmaXX": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_33(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "SIGMA": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_34(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 + abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_35(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (2 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_36(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "XXsnrXX": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_37(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "SNR": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_38(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar * (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_39(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 + abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_40(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (2 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_41(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "XXposterior_c0XX": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_42(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "POSTERIOR_C0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_43(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() * (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_44(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas / abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_45(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 + abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_46(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (2 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_47(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "XXposterior_ctXX": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_48(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "POSTERIOR_CT": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_49(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() * (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_50(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) / (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_51(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 + abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_52(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (2 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_53(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 + betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_54(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (2 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_55(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 + abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_56(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (2 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_57(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "XXposterior_varXX": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_58(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "POSTERIOR_VAR": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_59(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) * (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_60(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas / (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_61(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 + abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_62(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (2 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_63(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 + abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_64(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (2 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_65(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(None, value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_66(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, None, persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_67(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=None)

    def xǁGaussianDiffusionǁ__init____mutmut_68(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(value.float(), persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_69(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, persistent=False)

    def xǁGaussianDiffusionǁ__init____mutmut_70(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), )

    def xǁGaussianDiffusionǁ__init____mutmut_71(self, config: DiffusionConfig | None = None):
        super().__init__()
        self.config = config or DiffusionConfig()
        betas = make_betas(self.config.schedule, self.config.num_train_timesteps)
        abar = torch.cumprod(1 - betas, dim=0)
        abar_prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
        buffers = {
            "betas": betas,
            "alphas_cumprod": abar,
            "alpha": abar.sqrt(),
            "sigma": (1 - abar).sqrt(),
            "snr": abar / (1 - abar),
            # q(x_{t-1} | x_t, x0) = N(c0 * x0 + ct * x_t, var), c0 = beta_t sqrt(abar_{t-1}) / (1 - abar_t),
            # ct = (1 - abar_{t-1}) sqrt(1 - beta_t) / (1 - abar_t), var = beta_t (1 - abar_{t-1}) / (1 - abar_t)
            "posterior_c0": betas * abar_prev.sqrt() / (1 - abar),
            "posterior_ct": (1 - abar_prev) * (1 - betas).sqrt() / (1 - abar),
            "posterior_var": betas * (1 - abar_prev) / (1 - abar),
        }
        for name, value in buffers.items():
            self.register_buffer(name, value.float(), persistent=True)

    @property
    def num_timesteps(self) -> int:
        return self.config.num_train_timesteps

    @_mutmut_mutated(mutants_xǁGaussianDiffusionǁ_alpha_sigma__mutmut)
    def _alpha_sigma(self, t: Tensor) -> tuple[Tensor, Tensor]:
        """(B,) int timesteps -> (alpha_t, sigma_t), with t = -1 meaning clean data (alpha = 1, sigma = 0)."""
        clean = t < 0
        idx = t.clamp(min=0)
        alpha = torch.where(clean, torch.ones_like(self.alpha[idx]), self.alpha[idx])
        sigma = torch.where(clean, torch.zeros_like(self.sigma[idx]), self.sigma[idx])
        return alpha, sigma

    def xǁGaussianDiffusionǁ_alpha_sigma__mutmut_orig(self, t: Tensor) -> tuple[Tensor, Tensor]:
        """(B,) int timesteps -> (alpha_t, sigma_t), with t = -1 meaning clean data (alpha = 1, sigma = 0)."""
        clean = t < 0
        idx = t.clamp(min=0)
        alpha = torch.where(clean, torch.ones_like(self.alpha[idx]), self.alpha[idx])
        sigma = torch.where(clean, torch.zeros_like(self.sigma[idx]), self.sigma[idx])
        return alpha, sigma

    def xǁGaussianDiffusionǁ_alpha_sigma__mutmut_1(self, t: Tensor) -> tuple[Tensor, Tensor]:
        """(B,) int timesteps -> (alpha_t, sigma_t), with t = -1 meaning clean data (alpha = 1, sigma = 0)."""
        clean = None
        idx = t.clamp(min=0)
        alpha = torch.where(clean, torch.ones_like(self.alpha[idx]), self.alpha[idx])
        sigma = torch.where(clean, torch.zeros_like(self.sigma[idx]), self.sigma[idx])
        return alpha, sigma

    def xǁGaussianDiffusionǁ_alpha_sigma__mutmut_2(self, t: Tensor) -> tuple[Tensor, Tensor]:
        """(B,) int timesteps -> (alpha_t, sigma_t), with t = -1 meaning clean data (alpha = 1, sigma = 0)."""
        clean = t <= 0
        idx = t.clamp(min=0)
        alpha = torch.where(clean, torch.ones_like(self.alpha[idx]), self.alpha[idx])
        sigma = torch.where(clean, torch.zeros_like(self.sigma[idx]), self.sigma[idx])
        return alpha, sigma

    def xǁGaussianDiffusionǁ_alpha_sigma__mutmut_3(self, t: Tensor) -> tuple[Tensor, Tensor]:
        """(B,) int timesteps -> (alpha_t, sigma_t), with t = -1 meaning clean data (alpha = 1, sigma = 0)."""
        clean = t < 1
        idx = t.clamp(min=0)
        alpha = torch.where(clean, torch.ones_like(self.alpha[idx]), self.alpha[idx])
        sigma = torch.where(clean, torch.zeros_like(self.sigma[idx]), self.sigma[idx])
        return alpha, sigma

    def xǁGaussianDiffusionǁ_alpha_sigma__mutmut_4(self, t: Tensor) -> tuple[Tensor, Tensor]:
        """(B,) int timesteps -> (alpha_t, sigma_t), with t = -1 meaning clean data (alpha = 1, sigma = 0)."""
        clean = t < 0
        idx = None
        alpha = torch.where(clean, torch.ones_like(self.alpha[idx]), self.alpha[idx])
        sigma = torch.where(clean, torch.zeros_like(self.sigma[idx]), self.sigma[idx])
        return alpha, sigma

    def xǁGaussianDiffusionǁ_alpha_sigma__mutmut_5(self, t: Tensor) -> tuple[Tensor, Tensor]:
        """(B,) int timesteps -> (alpha_t, sigma_t), with t = -1 meaning clean data (alpha = 1, sigma = 0)."""
        clean = t < 0
        idx = t.clamp(min=None)
        alpha = torch.where(clean, torch.ones_like(self.alpha[idx]), self.alpha[idx])
        sigma = torch.where(clean, torch.zeros_like(self.sigma[idx]), self.sigma[idx])
        return alpha, sigma

    def xǁGaussianDiffusionǁ_alpha_sigma__mutmut_6(self, t: Tensor) -> tuple[Tensor, Tensor]:
        """(B,) int timesteps -> (alpha_t, sigma_t), with t = -1 meaning clean data (alpha = 1, sigma = 0)."""
        clean = t < 0
        idx = t.clamp(min=1)
        alpha = torch.where(clean, torch.ones_like(self.alpha[idx]), self.alpha[idx])
        sigma = torch.where(clean, torch.zeros_like(self.sigma[idx]), self.sigma[idx])
        return alpha, sigma

    def xǁGaussianDiffusionǁ_alpha_sigma__mutmut_7(self, t: Tensor) -> tuple[Tensor, Tensor]:
        """(B,) int timesteps -> (alpha_t, sigma_t), with t = -1 meaning clean data (alpha = 1, sigma = 0)."""
        clean = t < 0
        idx = t.clamp(min=0)
        alpha = None
        sigma = torch.where(clean, torch.zeros_like(self.sigma[idx]), self.sigma[idx])
        return alpha, sigma

    def xǁGaussianDiffusionǁ_alpha_sigma__mutmut_8(self, t: Tensor) -> tuple[Tensor, Tensor]:
        """(B,) int timesteps -> (alpha_t, sigma_t), with t = -1 meaning clean data (alpha = 1, sigma = 0)."""
        clean = t < 0
        idx = t.clamp(min=0)
        alpha = torch.where(None, torch.ones_like(self.alpha[idx]), self.alpha[idx])
        sigma = torch.where(clean, torch.zeros_like(self.sigma[idx]), self.sigma[idx])
        return alpha, sigma

    def xǁGaussianDiffusionǁ_alpha_sigma__mutmut_9(self, t: Tensor) -> tuple[Tensor, Tensor]:
        """(B,) int timesteps -> (alpha_t, sigma_t), with t = -1 meaning clean data (alpha = 1, sigma = 0)."""
        clean = t < 0
        idx = t.clamp(min=0)
        alpha = torch.where(clean, None, self.alpha[idx])
        sigma = torch.where(clean, torch.zeros_like(self.sigma[idx]), self.sigma[idx])
        return alpha, sigma

    def xǁGaussianDiffusionǁ_alpha_sigma__mutmut_10(self, t: Tensor) -> tuple[Tensor, Tensor]:
        """(B,) int timesteps -> (alpha_t, sigma_t), with t = -1 meaning clean data (alpha = 1, sigma = 0)."""
        clean = t < 0
        idx = t.clamp(min=0)
        alpha = torch.where(clean, torch.ones_like(self.alpha[idx]), None)
        sigma = torch.where(clean, torch.zeros_like(self.sigma[idx]), self.sigma[idx])
        return alpha, sigma

    def xǁGaussianDiffusionǁ_alpha_sigma__mutmut_11(self, t: Tensor) -> tuple[Tensor, Tensor]:
        """(B,) int timesteps -> (alpha_t, sigma_t), with t = -1 meaning clean data (alpha = 1, sigma = 0)."""
        clean = t < 0
        idx = t.clamp(min=0)
        alpha = torch.where(torch.ones_like(self.alpha[idx]), self.alpha[idx])
        sigma = torch.where(clean, torch.zeros_like(self.sigma[idx]), self.sigma[idx])
        return alpha, sigma

    def xǁGaussianDiffusionǁ_alpha_sigma__mutmut_12(self, t: Tensor) -> tuple[Tensor, Tensor]:
        """(B,) int timesteps -> (alpha_t, sigma_t), with t = -1 meaning clean data (alpha = 1, sigma = 0)."""
        clean = t < 0
        idx = t.clamp(min=0)
        alpha = torch.where(clean, self.alpha[idx])
        sigma = torch.where(clean, torch.zeros_like(self.sigma[idx]), self.sigma[idx])
        return alpha, sigma

    def xǁGaussianDiffusionǁ_alpha_sigma__mutmut_13(self, t: Tensor) -> tuple[Tensor, Tensor]:
        """(B,) int timesteps -> (alpha_t, sigma_t), with t = -1 meaning clean data (alpha = 1, sigma = 0)."""
        clean = t < 0
        idx = t.clamp(min=0)
        alpha = torch.where(clean, torch.ones_like(self.alpha[idx]), )
        sigma = torch.where(clean, torch.zeros_like(self.sigma[idx]), self.sigma[idx])
        return alpha, sigma

    def xǁGaussianDiffusionǁ_alpha_sigma__mutmut_14(self, t: Tensor) -> tuple[Tensor, Tensor]:
        """(B,) int timesteps -> (alpha_t, sigma_t), with t = -1 meaning clean data (alpha = 1, sigma = 0)."""
        clean = t < 0
        idx = t.clamp(min=0)
        alpha = torch.where(clean, torch.ones_like(None), self.alpha[idx])
        sigma = torch.where(clean, torch.zeros_like(self.sigma[idx]), self.sigma[idx])
        return alpha, sigma

    def xǁGaussianDiffusionǁ_alpha_sigma__mutmut_15(self, t: Tensor) -> tuple[Tensor, Tensor]:
        """(B,) int timesteps -> (alpha_t, sigma_t), with t = -1 meaning clean data (alpha = 1, sigma = 0)."""
        clean = t < 0
        idx = t.clamp(min=0)
        alpha = torch.where(clean, torch.ones_like(self.alpha[idx]), self.alpha[idx])
        sigma = None
        return alpha, sigma

    def xǁGaussianDiffusionǁ_alpha_sigma__mutmut_16(self, t: Tensor) -> tuple[Tensor, Tensor]:
        """(B,) int timesteps -> (alpha_t, sigma_t), with t = -1 meaning clean data (alpha = 1, sigma = 0)."""
        clean = t < 0
        idx = t.clamp(min=0)
        alpha = torch.where(clean, torch.ones_like(self.alpha[idx]), self.alpha[idx])
        sigma = torch.where(None, torch.zeros_like(self.sigma[idx]), self.sigma[idx])
        return alpha, sigma

    def xǁGaussianDiffusionǁ_alpha_sigma__mutmut_17(self, t: Tensor) -> tuple[Tensor, Tensor]:
        """(B,) int timesteps -> (alpha_t, sigma_t), with t = -1 meaning clean data (alpha = 1, sigma = 0)."""
        clean = t < 0
        idx = t.clamp(min=0)
        alpha = torch.where(clean, torch.ones_like(self.alpha[idx]), self.alpha[idx])
        sigma = torch.where(clean, None, self.sigma[idx])
        return alpha, sigma

    def xǁGaussianDiffusionǁ_alpha_sigma__mutmut_18(self, t: Tensor) -> tuple[Tensor, Tensor]:
        """(B,) int timesteps -> (alpha_t, sigma_t), with t = -1 meaning clean data (alpha = 1, sigma = 0)."""
        clean = t < 0
        idx = t.clamp(min=0)
        alpha = torch.where(clean, torch.ones_like(self.alpha[idx]), self.alpha[idx])
        sigma = torch.where(clean, torch.zeros_like(self.sigma[idx]), None)
        return alpha, sigma

    def xǁGaussianDiffusionǁ_alpha_sigma__mutmut_19(self, t: Tensor) -> tuple[Tensor, Tensor]:
        """(B,) int timesteps -> (alpha_t, sigma_t), with t = -1 meaning clean data (alpha = 1, sigma = 0)."""
        clean = t < 0
        idx = t.clamp(min=0)
        alpha = torch.where(clean, torch.ones_like(self.alpha[idx]), self.alpha[idx])
        sigma = torch.where(torch.zeros_like(self.sigma[idx]), self.sigma[idx])
        return alpha, sigma

    def xǁGaussianDiffusionǁ_alpha_sigma__mutmut_20(self, t: Tensor) -> tuple[Tensor, Tensor]:
        """(B,) int timesteps -> (alpha_t, sigma_t), with t = -1 meaning clean data (alpha = 1, sigma = 0)."""
        clean = t < 0
        idx = t.clamp(min=0)
        alpha = torch.where(clean, torch.ones_like(self.alpha[idx]), self.alpha[idx])
        sigma = torch.where(clean, self.sigma[idx])
        return alpha, sigma

    def xǁGaussianDiffusionǁ_alpha_sigma__mutmut_21(self, t: Tensor) -> tuple[Tensor, Tensor]:
        """(B,) int timesteps -> (alpha_t, sigma_t), with t = -1 meaning clean data (alpha = 1, sigma = 0)."""
        clean = t < 0
        idx = t.clamp(min=0)
        alpha = torch.where(clean, torch.ones_like(self.alpha[idx]), self.alpha[idx])
        sigma = torch.where(clean, torch.zeros_like(self.sigma[idx]), )
        return alpha, sigma

    def xǁGaussianDiffusionǁ_alpha_sigma__mutmut_22(self, t: Tensor) -> tuple[Tensor, Tensor]:
        """(B,) int timesteps -> (alpha_t, sigma_t), with t = -1 meaning clean data (alpha = 1, sigma = 0)."""
        clean = t < 0
        idx = t.clamp(min=0)
        alpha = torch.where(clean, torch.ones_like(self.alpha[idx]), self.alpha[idx])
        sigma = torch.where(clean, torch.zeros_like(None), self.sigma[idx])
        return alpha, sigma

    @_mutmut_mutated(mutants_xǁGaussianDiffusionǁq_sample__mutmut)
    def q_sample(self, x0: Tensor, t: Tensor, noise: Tensor) -> Tensor:
        """x_t = alpha_t * x0 + sigma_t * eps for (B, ...) x0 and noise, (B,) int t."""
        alpha, sigma = self._alpha_sigma(t)
        return _expand(alpha, x0) * x0 + _expand(sigma, x0) * noise

    def xǁGaussianDiffusionǁq_sample__mutmut_orig(self, x0: Tensor, t: Tensor, noise: Tensor) -> Tensor:
        """x_t = alpha_t * x0 + sigma_t * eps for (B, ...) x0 and noise, (B,) int t."""
        alpha, sigma = self._alpha_sigma(t)
        return _expand(alpha, x0) * x0 + _expand(sigma, x0) * noise

    def xǁGaussianDiffusionǁq_sample__mutmut_1(self, x0: Tensor, t: Tensor, noise: Tensor) -> Tensor:
        """x_t = alpha_t * x0 + sigma_t * eps for (B, ...) x0 and noise, (B,) int t."""
        alpha, sigma = None
        return _expand(alpha, x0) * x0 + _expand(sigma, x0) * noise

    def xǁGaussianDiffusionǁq_sample__mutmut_2(self, x0: Tensor, t: Tensor, noise: Tensor) -> Tensor:
        """x_t = alpha_t * x0 + sigma_t * eps for (B, ...) x0 and noise, (B,) int t."""
        alpha, sigma = self._alpha_sigma(None)
        return _expand(alpha, x0) * x0 + _expand(sigma, x0) * noise

    def xǁGaussianDiffusionǁq_sample__mutmut_3(self, x0: Tensor, t: Tensor, noise: Tensor) -> Tensor:
        """x_t = alpha_t * x0 + sigma_t * eps for (B, ...) x0 and noise, (B,) int t."""
        alpha, sigma = self._alpha_sigma(t)
        return _expand(alpha, x0) * x0 - _expand(sigma, x0) * noise

    def xǁGaussianDiffusionǁq_sample__mutmut_4(self, x0: Tensor, t: Tensor, noise: Tensor) -> Tensor:
        """x_t = alpha_t * x0 + sigma_t * eps for (B, ...) x0 and noise, (B,) int t."""
        alpha, sigma = self._alpha_sigma(t)
        return _expand(alpha, x0) / x0 + _expand(sigma, x0) * noise

    def xǁGaussianDiffusionǁq_sample__mutmut_5(self, x0: Tensor, t: Tensor, noise: Tensor) -> Tensor:
        """x_t = alpha_t * x0 + sigma_t * eps for (B, ...) x0 and noise, (B,) int t."""
        alpha, sigma = self._alpha_sigma(t)
        return _expand(None, x0) * x0 + _expand(sigma, x0) * noise

    def xǁGaussianDiffusionǁq_sample__mutmut_6(self, x0: Tensor, t: Tensor, noise: Tensor) -> Tensor:
        """x_t = alpha_t * x0 + sigma_t * eps for (B, ...) x0 and noise, (B,) int t."""
        alpha, sigma = self._alpha_sigma(t)
        return _expand(alpha, None) * x0 + _expand(sigma, x0) * noise

    def xǁGaussianDiffusionǁq_sample__mutmut_7(self, x0: Tensor, t: Tensor, noise: Tensor) -> Tensor:
        """x_t = alpha_t * x0 + sigma_t * eps for (B, ...) x0 and noise, (B,) int t."""
        alpha, sigma = self._alpha_sigma(t)
        return _expand(x0) * x0 + _expand(sigma, x0) * noise

    def xǁGaussianDiffusionǁq_sample__mutmut_8(self, x0: Tensor, t: Tensor, noise: Tensor) -> Tensor:
        """x_t = alpha_t * x0 + sigma_t * eps for (B, ...) x0 and noise, (B,) int t."""
        alpha, sigma = self._alpha_sigma(t)
        return _expand(alpha, ) * x0 + _expand(sigma, x0) * noise

    def xǁGaussianDiffusionǁq_sample__mutmut_9(self, x0: Tensor, t: Tensor, noise: Tensor) -> Tensor:
        """x_t = alpha_t * x0 + sigma_t * eps for (B, ...) x0 and noise, (B,) int t."""
        alpha, sigma = self._alpha_sigma(t)
        return _expand(alpha, x0) * x0 + _expand(sigma, x0) / noise

    def xǁGaussianDiffusionǁq_sample__mutmut_10(self, x0: Tensor, t: Tensor, noise: Tensor) -> Tensor:
        """x_t = alpha_t * x0 + sigma_t * eps for (B, ...) x0 and noise, (B,) int t."""
        alpha, sigma = self._alpha_sigma(t)
        return _expand(alpha, x0) * x0 + _expand(None, x0) * noise

    def xǁGaussianDiffusionǁq_sample__mutmut_11(self, x0: Tensor, t: Tensor, noise: Tensor) -> Tensor:
        """x_t = alpha_t * x0 + sigma_t * eps for (B, ...) x0 and noise, (B,) int t."""
        alpha, sigma = self._alpha_sigma(t)
        return _expand(alpha, x0) * x0 + _expand(sigma, None) * noise

    def xǁGaussianDiffusionǁq_sample__mutmut_12(self, x0: Tensor, t: Tensor, noise: Tensor) -> Tensor:
        """x_t = alpha_t * x0 + sigma_t * eps for (B, ...) x0 and noise, (B,) int t."""
        alpha, sigma = self._alpha_sigma(t)
        return _expand(alpha, x0) * x0 + _expand(x0) * noise

    def xǁGaussianDiffusionǁq_sample__mutmut_13(self, x0: Tensor, t: Tensor, noise: Tensor) -> Tensor:
        """x_t = alpha_t * x0 + sigma_t * eps for (B, ...) x0 and noise, (B,) int t."""
        alpha, sigma = self._alpha_sigma(t)
        return _expand(alpha, x0) * x0 + _expand(sigma, ) * noise

    @_mutmut_mutated(mutants_xǁGaussianDiffusionǁloss_weight__mutmut)
    def loss_weight(self, t: Tensor) -> Tensor:
        """(B,) min-SNR-gamma weights. With SNR = alpha^2 / sigma^2 the weight is min(SNR, gamma) / SNR for eps,
        min(SNR, gamma) / (SNR + 1) for v and min(SNR, gamma) for x0, which equals weighting the x0-error by
        min(SNR, gamma) in every parameterisation."""
        gamma = self.config.min_snr_gamma
        if gamma is None:
            return torch.ones(t.shape, device=t.device)
        snr = self.snr[t]
        clipped = snr.clamp(max=gamma)
        if self.config.objective == "eps":
            return clipped / snr
        if self.config.objective == "v":
            return clipped / (snr + 1)
        return clipped

    def xǁGaussianDiffusionǁloss_weight__mutmut_orig(self, t: Tensor) -> Tensor:
        """(B,) min-SNR-gamma weights. With SNR = alpha^2 / sigma^2 the weight is min(SNR, gamma) / SNR for eps,
        min(SNR, gamma) / (SNR + 1) for v and min(SNR, gamma) for x0, which equals weighting the x0-error by
        min(SNR, gamma) in every parameterisation."""
        gamma = self.config.min_snr_gamma
        if gamma is None:
            return torch.ones(t.shape, device=t.device)
        snr = self.snr[t]
        clipped = snr.clamp(max=gamma)
        if self.config.objective == "eps":
            return clipped / snr
        if self.config.objective == "v":
            return clipped / (snr + 1)
        return clipped

    def xǁGaussianDiffusionǁloss_weight__mutmut_1(self, t: Tensor) -> Tensor:
        """(B,) min-SNR-gamma weights. With SNR = alpha^2 / sigma^2 the weight is min(SNR, gamma) / SNR for eps,
        min(SNR, gamma) / (SNR + 1) for v and min(SNR, gamma) for x0, which equals weighting the x0-error by
        min(SNR, gamma) in every parameterisation."""
        gamma = None
        if gamma is None:
            return torch.ones(t.shape, device=t.device)
        snr = self.snr[t]
        clipped = snr.clamp(max=gamma)
        if self.config.objective == "eps":
            return clipped / snr
        if self.config.objective == "v":
            return clipped / (snr + 1)
        return clipped

    def xǁGaussianDiffusionǁloss_weight__mutmut_2(self, t: Tensor) -> Tensor:
        """(B,) min-SNR-gamma weights. With SNR = alpha^2 / sigma^2 the weight is min(SNR, gamma) / SNR for eps,
        min(SNR, gamma) / (SNR + 1) for v and min(SNR, gamma) for x0, which equals weighting the x0-error by
        min(SNR, gamma) in every parameterisation."""
        gamma = self.config.min_snr_gamma
        if gamma is not None:
            return torch.ones(t.shape, device=t.device)
        snr = self.snr[t]
        clipped = snr.clamp(max=gamma)
        if self.config.objective == "eps":
            return clipped / snr
        if self.config.objective == "v":
            return clipped / (snr + 1)
        return clipped

    def xǁGaussianDiffusionǁloss_weight__mutmut_3(self, t: Tensor) -> Tensor:
        """(B,) min-SNR-gamma weights. With SNR = alpha^2 / sigma^2 the weight is min(SNR, gamma) / SNR for eps,
        min(SNR, gamma) / (SNR + 1) for v and min(SNR, gamma) for x0, which equals weighting the x0-error by
        min(SNR, gamma) in every parameterisation."""
        gamma = self.config.min_snr_gamma
        if gamma is None:
            return torch.ones(None, device=t.device)
        snr = self.snr[t]
        clipped = snr.clamp(max=gamma)
        if self.config.objective == "eps":
            return clipped / snr
        if self.config.objective == "v":
            return clipped / (snr + 1)
        return clipped

    def xǁGaussianDiffusionǁloss_weight__mutmut_4(self, t: Tensor) -> Tensor:
        """(B,) min-SNR-gamma weights. With SNR = alpha^2 / sigma^2 the weight is min(SNR, gamma) / SNR for eps,
        min(SNR, gamma) / (SNR + 1) for v and min(SNR, gamma) for x0, which equals weighting the x0-error by
        min(SNR, gamma) in every parameterisation."""
        gamma = self.config.min_snr_gamma
        if gamma is None:
            return torch.ones(t.shape, device=None)
        snr = self.snr[t]
        clipped = snr.clamp(max=gamma)
        if self.config.objective == "eps":
            return clipped / snr
        if self.config.objective == "v":
            return clipped / (snr + 1)
        return clipped

    def xǁGaussianDiffusionǁloss_weight__mutmut_5(self, t: Tensor) -> Tensor:
        """(B,) min-SNR-gamma weights. With SNR = alpha^2 / sigma^2 the weight is min(SNR, gamma) / SNR for eps,
        min(SNR, gamma) / (SNR + 1) for v and min(SNR, gamma) for x0, which equals weighting the x0-error by
        min(SNR, gamma) in every parameterisation."""
        gamma = self.config.min_snr_gamma
        if gamma is None:
            return torch.ones(device=t.device)
        snr = self.snr[t]
        clipped = snr.clamp(max=gamma)
        if self.config.objective == "eps":
            return clipped / snr
        if self.config.objective == "v":
            return clipped / (snr + 1)
        return clipped

    def xǁGaussianDiffusionǁloss_weight__mutmut_6(self, t: Tensor) -> Tensor:
        """(B,) min-SNR-gamma weights. With SNR = alpha^2 / sigma^2 the weight is min(SNR, gamma) / SNR for eps,
        min(SNR, gamma) / (SNR + 1) for v and min(SNR, gamma) for x0, which equals weighting the x0-error by
        min(SNR, gamma) in every parameterisation."""
        gamma = self.config.min_snr_gamma
        if gamma is None:
            return torch.ones(t.shape, )
        snr = self.snr[t]
        clipped = snr.clamp(max=gamma)
        if self.config.objective == "eps":
            return clipped / snr
        if self.config.objective == "v":
            return clipped / (snr + 1)
        return clipped

    def xǁGaussianDiffusionǁloss_weight__mutmut_7(self, t: Tensor) -> Tensor:
        """(B,) min-SNR-gamma weights. With SNR = alpha^2 / sigma^2 the weight is min(SNR, gamma) / SNR for eps,
        min(SNR, gamma) / (SNR + 1) for v and min(SNR, gamma) for x0, which equals weighting the x0-error by
        min(SNR, gamma) in every parameterisation."""
        gamma = self.config.min_snr_gamma
        if gamma is None:
            return torch.ones(t.shape, device=t.device)
        snr = None
        clipped = snr.clamp(max=gamma)
        if self.config.objective == "eps":
            return clipped / snr
        if self.config.objective == "v":
            return clipped / (snr + 1)
        return clipped

    def xǁGaussianDiffusionǁloss_weight__mutmut_8(self, t: Tensor) -> Tensor:
        """(B,) min-SNR-gamma weights. With SNR = alpha^2 / sigma^2 the weight is min(SNR, gamma) / SNR for eps,
        min(SNR, gamma) / (SNR + 1) for v and min(SNR, gamma) for x0, which equals weighting the x0-error by
        min(SNR, gamma) in every parameterisation."""
        gamma = self.config.min_snr_gamma
        if gamma is None:
            return torch.ones(t.shape, device=t.device)
        snr = self.snr[t]
        clipped = None
        if self.config.objective == "eps":
            return clipped / snr
        if self.config.objective == "v":
            return clipped / (snr + 1)
        return clipped

    def xǁGaussianDiffusionǁloss_weight__mutmut_9(self, t: Tensor) -> Tensor:
        """(B,) min-SNR-gamma weights. With SNR = alpha^2 / sigma^2 the weight is min(SNR, gamma) / SNR for eps,
        min(SNR, gamma) / (SNR + 1) for v and min(SNR, gamma) for x0, which equals weighting the x0-error by
        min(SNR, gamma) in every parameterisation."""
        gamma = self.config.min_snr_gamma
        if gamma is None:
            return torch.ones(t.shape, device=t.device)
        snr = self.snr[t]
        clipped = snr.clamp(max=None)
        if self.config.objective == "eps":
            return clipped / snr
        if self.config.objective == "v":
            return clipped / (snr + 1)
        return clipped

    def xǁGaussianDiffusionǁloss_weight__mutmut_10(self, t: Tensor) -> Tensor:
        """(B,) min-SNR-gamma weights. With SNR = alpha^2 / sigma^2 the weight is min(SNR, gamma) / SNR for eps,
        min(SNR, gamma) / (SNR + 1) for v and min(SNR, gamma) for x0, which equals weighting the x0-error by
        min(SNR, gamma) in every parameterisation."""
        gamma = self.config.min_snr_gamma
        if gamma is None:
            return torch.ones(t.shape, device=t.device)
        snr = self.snr[t]
        clipped = snr.clamp(max=gamma)
        if self.config.objective != "eps":
            return clipped / snr
        if self.config.objective == "v":
            return clipped / (snr + 1)
        return clipped

    def xǁGaussianDiffusionǁloss_weight__mutmut_11(self, t: Tensor) -> Tensor:
        """(B,) min-SNR-gamma weights. With SNR = alpha^2 / sigma^2 the weight is min(SNR, gamma) / SNR for eps,
        min(SNR, gamma) / (SNR + 1) for v and min(SNR, gamma) for x0, which equals weighting the x0-error by
        min(SNR, gamma) in every parameterisation."""
        gamma = self.config.min_snr_gamma
        if gamma is None:
            return torch.ones(t.shape, device=t.device)
        snr = self.snr[t]
        clipped = snr.clamp(max=gamma)
        if self.config.objective == "XXepsXX":
            return clipped / snr
        if self.config.objective == "v":
            return clipped / (snr + 1)
        return clipped

    def xǁGaussianDiffusionǁloss_weight__mutmut_12(self, t: Tensor) -> Tensor:
        """(B,) min-SNR-gamma weights. With SNR = alpha^2 / sigma^2 the weight is min(SNR, gamma) / SNR for eps,
        min(SNR, gamma) / (SNR + 1) for v and min(SNR, gamma) for x0, which equals weighting the x0-error by
        min(SNR, gamma) in every parameterisation."""
        gamma = self.config.min_snr_gamma
        if gamma is None:
            return torch.ones(t.shape, device=t.device)
        snr = self.snr[t]
        clipped = snr.clamp(max=gamma)
        if self.config.objective == "EPS":
            return clipped / snr
        if self.config.objective == "v":
            return clipped / (snr + 1)
        return clipped

    def xǁGaussianDiffusionǁloss_weight__mutmut_13(self, t: Tensor) -> Tensor:
        """(B,) min-SNR-gamma weights. With SNR = alpha^2 / sigma^2 the weight is min(SNR, gamma) / SNR for eps,
        min(SNR, gamma) / (SNR + 1) for v and min(SNR, gamma) for x0, which equals weighting the x0-error by
        min(SNR, gamma) in every parameterisation."""
        gamma = self.config.min_snr_gamma
        if gamma is None:
            return torch.ones(t.shape, device=t.device)
        snr = self.snr[t]
        clipped = snr.clamp(max=gamma)
        if self.config.objective == "eps":
            return clipped * snr
        if self.config.objective == "v":
            return clipped / (snr + 1)
        return clipped

    def xǁGaussianDiffusionǁloss_weight__mutmut_14(self, t: Tensor) -> Tensor:
        """(B,) min-SNR-gamma weights. With SNR = alpha^2 / sigma^2 the weight is min(SNR, gamma) / SNR for eps,
        min(SNR, gamma) / (SNR + 1) for v and min(SNR, gamma) for x0, which equals weighting the x0-error by
        min(SNR, gamma) in every parameterisation."""
        gamma = self.config.min_snr_gamma
        if gamma is None:
            return torch.ones(t.shape, device=t.device)
        snr = self.snr[t]
        clipped = snr.clamp(max=gamma)
        if self.config.objective == "eps":
            return clipped / snr
        if self.config.objective != "v":
            return clipped / (snr + 1)
        return clipped

    def xǁGaussianDiffusionǁloss_weight__mutmut_15(self, t: Tensor) -> Tensor:
        """(B,) min-SNR-gamma weights. With SNR = alpha^2 / sigma^2 the weight is min(SNR, gamma) / SNR for eps,
        min(SNR, gamma) / (SNR + 1) for v and min(SNR, gamma) for x0, which equals weighting the x0-error by
        min(SNR, gamma) in every parameterisation."""
        gamma = self.config.min_snr_gamma
        if gamma is None:
            return torch.ones(t.shape, device=t.device)
        snr = self.snr[t]
        clipped = snr.clamp(max=gamma)
        if self.config.objective == "eps":
            return clipped / snr
        if self.config.objective == "XXvXX":
            return clipped / (snr + 1)
        return clipped

    def xǁGaussianDiffusionǁloss_weight__mutmut_16(self, t: Tensor) -> Tensor:
        """(B,) min-SNR-gamma weights. With SNR = alpha^2 / sigma^2 the weight is min(SNR, gamma) / SNR for eps,
        min(SNR, gamma) / (SNR + 1) for v and min(SNR, gamma) for x0, which equals weighting the x0-error by
        min(SNR, gamma) in every parameterisation."""
        gamma = self.config.min_snr_gamma
        if gamma is None:
            return torch.ones(t.shape, device=t.device)
        snr = self.snr[t]
        clipped = snr.clamp(max=gamma)
        if self.config.objective == "eps":
            return clipped / snr
        if self.config.objective == "V":
            return clipped / (snr + 1)
        return clipped

    def xǁGaussianDiffusionǁloss_weight__mutmut_17(self, t: Tensor) -> Tensor:
        """(B,) min-SNR-gamma weights. With SNR = alpha^2 / sigma^2 the weight is min(SNR, gamma) / SNR for eps,
        min(SNR, gamma) / (SNR + 1) for v and min(SNR, gamma) for x0, which equals weighting the x0-error by
        min(SNR, gamma) in every parameterisation."""
        gamma = self.config.min_snr_gamma
        if gamma is None:
            return torch.ones(t.shape, device=t.device)
        snr = self.snr[t]
        clipped = snr.clamp(max=gamma)
        if self.config.objective == "eps":
            return clipped / snr
        if self.config.objective == "v":
            return clipped * (snr + 1)
        return clipped

    def xǁGaussianDiffusionǁloss_weight__mutmut_18(self, t: Tensor) -> Tensor:
        """(B,) min-SNR-gamma weights. With SNR = alpha^2 / sigma^2 the weight is min(SNR, gamma) / SNR for eps,
        min(SNR, gamma) / (SNR + 1) for v and min(SNR, gamma) for x0, which equals weighting the x0-error by
        min(SNR, gamma) in every parameterisation."""
        gamma = self.config.min_snr_gamma
        if gamma is None:
            return torch.ones(t.shape, device=t.device)
        snr = self.snr[t]
        clipped = snr.clamp(max=gamma)
        if self.config.objective == "eps":
            return clipped / snr
        if self.config.objective == "v":
            return clipped / (snr - 1)
        return clipped

    def xǁGaussianDiffusionǁloss_weight__mutmut_19(self, t: Tensor) -> Tensor:
        """(B,) min-SNR-gamma weights. With SNR = alpha^2 / sigma^2 the weight is min(SNR, gamma) / SNR for eps,
        min(SNR, gamma) / (SNR + 1) for v and min(SNR, gamma) for x0, which equals weighting the x0-error by
        min(SNR, gamma) in every parameterisation."""
        gamma = self.config.min_snr_gamma
        if gamma is None:
            return torch.ones(t.shape, device=t.device)
        snr = self.snr[t]
        clipped = snr.clamp(max=gamma)
        if self.config.objective == "eps":
            return clipped / snr
        if self.config.objective == "v":
            return clipped / (snr + 2)
        return clipped

    @_mutmut_mutated(mutants_xǁGaussianDiffusionǁtraining_loss__mutmut)
    def training_loss(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_orig(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_1(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = None
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_2(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[1]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_3(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is not None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_4(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = None
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_5(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(None, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_6(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, None, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_7(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, None, device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_8(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=None)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_9(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_10(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_11(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_12(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), )
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_13(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(1, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_14(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is not None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_15(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = None
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_16(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(None)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_17(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = None
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_18(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(None, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_19(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, None) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_20(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_21(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, ) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_22(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(None))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_23(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = None
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_24(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 - sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_25(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha / x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_26(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma / noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_27(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = None
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_28(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(None, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_29(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, None, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_30(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_31(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_32(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, ).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_33(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs and {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_34(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape == x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_35(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(None)
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_36(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(None)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_37(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(None)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_38(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = None
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_39(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"XXvXX": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_40(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"V": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_41(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise + sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_42(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha / noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_43(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma / x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_44(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "XXepsXX": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_45(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "EPS": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_46(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "XXx0XX": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_47(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "X0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_48(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = None
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_49(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) * 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_50(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction + target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_51(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 3
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_52(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is not None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_53(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = None
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_54(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=None)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_55(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(None).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_56(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(2).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_57(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=2)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_58(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = None
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_59(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(None)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_60(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(None).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_61(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(None).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_62(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(2)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_63(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = None
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_64(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) * weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_65(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=None) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_66(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) / weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_67(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(None) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_68(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(2) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_69(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=2) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_70(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=None)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_71(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=None).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_72(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=2).clamp(min=1.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_73(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=2.0)
        return (self.loss_weight(t) * per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_74(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(t) / per_sample).mean()

    def xǁGaussianDiffusionǁtraining_loss__mutmut_75(
        self,
        model: nn.Module,
        x0: Tensor,
        model_kwargs: dict[str, Any] | None = None,
        mask: Tensor | None = None,
        t: Tensor | None = None,
        noise: Tensor | None = None,
    ) -> Tensor:
        """Scalar weighted MSE between the model output and the objective's target.

        x0: (B, ...) clean data in [-1, 1]. mask: optional, broadcastable to x0, 1 where the error counts; each
        sample's error is averaged over its masked elements. t: (B,) int (default uniform on 0..N-1).
        noise: like x0 (default standard normal).
        """
        b = x0.shape[0]
        if t is None:
            t = torch.randint(0, self.num_timesteps, (b,), device=x0.device)
        if noise is None:
            noise = torch.randn_like(x0)
        alpha, sigma = (_expand(v, x0) for v in self._alpha_sigma(t))
        x_t = alpha * x0 + sigma * noise
        prediction = model(x_t, t, **(model_kwargs or {})).float()
        if prediction.shape != x0.shape:
            raise ValueError(f"model output {tuple(prediction.shape)} does not match x0 {tuple(x0.shape)}")
        target = {"v": alpha * noise - sigma * x0, "eps": noise, "x0": x0}[self.config.objective]
        error = (prediction - target) ** 2
        if mask is None:
            per_sample = error.flatten(1).mean(dim=1)
        else:
            weights = mask.to(error.dtype).expand_as(error).flatten(1)
            per_sample = (error.flatten(1) * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)
        return (self.loss_weight(None) * per_sample).mean()

    @_mutmut_mutated(mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut)
    def predict_x0_eps(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_orig(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_1(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is not None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_2(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = None
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_3(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(None, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_4(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, None, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_5(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_6(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_7(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, ).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_8(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = None
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_9(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[1]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_10(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = None
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_11(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(None)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_12(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat(None).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_13(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(None, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_14(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=None), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_15(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_16(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, ), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_17(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(None, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_18(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=None)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_19(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_20(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, )]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_21(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = None
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_22(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(None, torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_23(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), None, **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_24(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=None)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_25(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_26(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_27(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_28(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), )
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_29(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat(None), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_30(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat(None), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_31(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(None), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_32(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = None
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_33(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(None)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_34(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(3)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_35(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = None
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_36(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond - guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_37(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight / (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_38(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond + uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_39(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = None
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_40(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(None, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_41(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, None) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_42(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_43(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, ) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_44(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(None))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_45(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = None
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_46(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective != "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_47(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "XXvXX":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_48(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "V":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_49(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = None
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_50(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t + sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_51(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha / x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_52(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma / out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_53(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t - alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_54(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma / x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_55(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha / out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_56(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective != "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_57(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "XXepsXX":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_58(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "EPS":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_59(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = None
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_60(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) * alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_61(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t + sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_62(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma / out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_63(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = None
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_64(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) * sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_65(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t + alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_66(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha / out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_67(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=None)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_68(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1.00000001)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_69(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = None
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_70(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if (clip_sample is None) and False else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_71(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if (clip_sample is None) or True else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_72(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is not None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_73(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = None
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_74(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = None
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_75(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(None, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_76(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, None)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_77(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_78(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, )
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_79(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(+limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_80(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = None
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_81(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) * sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_82(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t + alpha * x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_83(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha / x0) / sigma.clamp(min=1e-8)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_84(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=None)
        return x0, eps

    def xǁGaussianDiffusionǁpredict_x0_eps__mutmut_85(
        self,
        model: nn.Module,
        x_t: Tensor,
        t: Tensor,
        model_kwargs: dict[str, Any],
        guidance_weight: float | None = None,
        clip_sample: bool | None = None,
    ) -> tuple[Tensor, Tensor]:
        """Denoise once: returns (x0, eps) estimates, both shaped like x_t.

        guidance_weight None: one conditional pass. A float w: the conditional and the unconditional pass run as
        one batch of 2B rows and combine as eps = (1 + w) eps_cond - w eps_uncond (AVDC). v and x0 are affine in
        eps for a fixed x_t, so combining the raw outputs with the same weights is the same guidance; w = 0
        reproduces the conditional pass (at twice the cost).
        """
        if guidance_weight is None:
            out = model(x_t, t, **model_kwargs).float()
        else:
            b = x_t.shape[0]
            drop = torch.cat([torch.zeros(b, dtype=torch.bool), torch.ones(b, dtype=torch.bool)]).to(x_t.device)
            both = model(torch.cat([x_t, x_t]), torch.cat([t, t]), **_double_kwargs(model_kwargs), drop_cond=drop)
            cond, uncond = both.float().chunk(2)
            out = cond + guidance_weight * (cond - uncond)
        alpha, sigma = (_expand(v, x_t) for v in self._alpha_sigma(t))
        objective = self.config.objective
        if objective == "v":
            x0, eps = alpha * x_t - sigma * out, sigma * x_t + alpha * out
        elif objective == "eps":
            x0, eps = (x_t - sigma * out) / alpha, out
        else:
            x0, eps = out, (x_t - alpha * out) / sigma.clamp(min=1e-8)
        clip = self.config.clip_sample if clip_sample is None else clip_sample
        if clip:
            limit = self.config.clip_sample_range
            x0 = x0.clamp(-limit, limit)
            eps = (x_t - alpha * x0) / sigma.clamp(min=1.00000001)
        return x0, eps

    @_mutmut_mutated(mutants_xǁGaussianDiffusionǁddim_timesteps__mutmut)
    def ddim_timesteps(self, steps: int) -> list[tuple[int, int]]:
        """(t, t_next) pairs from N-1 down to -1 (clean), `steps` of them, on AVDC's grid linspace(-1, N-1, S+1)."""
        if not 1 <= steps <= self.num_timesteps:
            raise ValueError(f"steps must be in [1, num_train_timesteps={self.num_timesteps}], got {steps}")
        times = torch.linspace(-1, self.num_timesteps - 1, steps + 1).long().tolist()[::-1]
        return list(itertools.pairwise(times))

    def xǁGaussianDiffusionǁddim_timesteps__mutmut_orig(self, steps: int) -> list[tuple[int, int]]:
        """(t, t_next) pairs from N-1 down to -1 (clean), `steps` of them, on AVDC's grid linspace(-1, N-1, S+1)."""
        if not 1 <= steps <= self.num_timesteps:
            raise ValueError(f"steps must be in [1, num_train_timesteps={self.num_timesteps}], got {steps}")
        times = torch.linspace(-1, self.num_timesteps - 1, steps + 1).long().tolist()[::-1]
        return list(itertools.pairwise(times))

    def xǁGaussianDiffusionǁddim_timesteps__mutmut_1(self, steps: int) -> list[tuple[int, int]]:
        """(t, t_next) pairs from N-1 down to -1 (clean), `steps` of them, on AVDC's grid linspace(-1, N-1, S+1)."""
        if 1 <= steps <= self.num_timesteps:
            raise ValueError(f"steps must be in [1, num_train_timesteps={self.num_timesteps}], got {steps}")
        times = torch.linspace(-1, self.num_timesteps - 1, steps + 1).long().tolist()[::-1]
        return list(itertools.pairwise(times))

    def xǁGaussianDiffusionǁddim_timesteps__mutmut_2(self, steps: int) -> list[tuple[int, int]]:
        """(t, t_next) pairs from N-1 down to -1 (clean), `steps` of them, on AVDC's grid linspace(-1, N-1, S+1)."""
        if not 2 <= steps <= self.num_timesteps:
            raise ValueError(f"steps must be in [1, num_train_timesteps={self.num_timesteps}], got {steps}")
        times = torch.linspace(-1, self.num_timesteps - 1, steps + 1).long().tolist()[::-1]
        return list(itertools.pairwise(times))

    def xǁGaussianDiffusionǁddim_timesteps__mutmut_3(self, steps: int) -> list[tuple[int, int]]:
        """(t, t_next) pairs from N-1 down to -1 (clean), `steps` of them, on AVDC's grid linspace(-1, N-1, S+1)."""
        if not 1 < steps <= self.num_timesteps:
            raise ValueError(f"steps must be in [1, num_train_timesteps={self.num_timesteps}], got {steps}")
        times = torch.linspace(-1, self.num_timesteps - 1, steps + 1).long().tolist()[::-1]
        return list(itertools.pairwise(times))

    def xǁGaussianDiffusionǁddim_timesteps__mutmut_4(self, steps: int) -> list[tuple[int, int]]:
        """(t, t_next) pairs from N-1 down to -1 (clean), `steps` of them, on AVDC's grid linspace(-1, N-1, S+1)."""
        if not 1 <= steps < self.num_timesteps:
            raise ValueError(f"steps must be in [1, num_train_timesteps={self.num_timesteps}], got {steps}")
        times = torch.linspace(-1, self.num_timesteps - 1, steps + 1).long().tolist()[::-1]
        return list(itertools.pairwise(times))

    def xǁGaussianDiffusionǁddim_timesteps__mutmut_5(self, steps: int) -> list[tuple[int, int]]:
        """(t, t_next) pairs from N-1 down to -1 (clean), `steps` of them, on AVDC's grid linspace(-1, N-1, S+1)."""
        if not 1 <= steps <= self.num_timesteps:
            raise ValueError(None)
        times = torch.linspace(-1, self.num_timesteps - 1, steps + 1).long().tolist()[::-1]
        return list(itertools.pairwise(times))

    def xǁGaussianDiffusionǁddim_timesteps__mutmut_6(self, steps: int) -> list[tuple[int, int]]:
        """(t, t_next) pairs from N-1 down to -1 (clean), `steps` of them, on AVDC's grid linspace(-1, N-1, S+1)."""
        if not 1 <= steps <= self.num_timesteps:
            raise ValueError(f"steps must be in [1, num_train_timesteps={self.num_timesteps}], got {steps}")
        times = None
        return list(itertools.pairwise(times))

    def xǁGaussianDiffusionǁddim_timesteps__mutmut_7(self, steps: int) -> list[tuple[int, int]]:
        """(t, t_next) pairs from N-1 down to -1 (clean), `steps` of them, on AVDC's grid linspace(-1, N-1, S+1)."""
        if not 1 <= steps <= self.num_timesteps:
            raise ValueError(f"steps must be in [1, num_train_timesteps={self.num_timesteps}], got {steps}")
        times = torch.linspace(None, self.num_timesteps - 1, steps + 1).long().tolist()[::-1]
        return list(itertools.pairwise(times))

    def xǁGaussianDiffusionǁddim_timesteps__mutmut_8(self, steps: int) -> list[tuple[int, int]]:
        """(t, t_next) pairs from N-1 down to -1 (clean), `steps` of them, on AVDC's grid linspace(-1, N-1, S+1)."""
        if not 1 <= steps <= self.num_timesteps:
            raise ValueError(f"steps must be in [1, num_train_timesteps={self.num_timesteps}], got {steps}")
        times = torch.linspace(-1, None, steps + 1).long().tolist()[::-1]
        return list(itertools.pairwise(times))

    def xǁGaussianDiffusionǁddim_timesteps__mutmut_9(self, steps: int) -> list[tuple[int, int]]:
        """(t, t_next) pairs from N-1 down to -1 (clean), `steps` of them, on AVDC's grid linspace(-1, N-1, S+1)."""
        if not 1 <= steps <= self.num_timesteps:
            raise ValueError(f"steps must be in [1, num_train_timesteps={self.num_timesteps}], got {steps}")
        times = torch.linspace(-1, self.num_timesteps - 1, None).long().tolist()[::-1]
        return list(itertools.pairwise(times))

    def xǁGaussianDiffusionǁddim_timesteps__mutmut_10(self, steps: int) -> list[tuple[int, int]]:
        """(t, t_next) pairs from N-1 down to -1 (clean), `steps` of them, on AVDC's grid linspace(-1, N-1, S+1)."""
        if not 1 <= steps <= self.num_timesteps:
            raise ValueError(f"steps must be in [1, num_train_timesteps={self.num_timesteps}], got {steps}")
        times = torch.linspace(self.num_timesteps - 1, steps + 1).long().tolist()[::-1]
        return list(itertools.pairwise(times))

    def xǁGaussianDiffusionǁddim_timesteps__mutmut_11(self, steps: int) -> list[tuple[int, int]]:
        """(t, t_next) pairs from N-1 down to -1 (clean), `steps` of them, on AVDC's grid linspace(-1, N-1, S+1)."""
        if not 1 <= steps <= self.num_timesteps:
            raise ValueError(f"steps must be in [1, num_train_timesteps={self.num_timesteps}], got {steps}")
        times = torch.linspace(-1, steps + 1).long().tolist()[::-1]
        return list(itertools.pairwise(times))

    def xǁGaussianDiffusionǁddim_timesteps__mutmut_12(self, steps: int) -> list[tuple[int, int]]:
        """(t, t_next) pairs from N-1 down to -1 (clean), `steps` of them, on AVDC's grid linspace(-1, N-1, S+1)."""
        if not 1 <= steps <= self.num_timesteps:
            raise ValueError(f"steps must be in [1, num_train_timesteps={self.num_timesteps}], got {steps}")
        times = torch.linspace(-1, self.num_timesteps - 1, ).long().tolist()[::-1]
        return list(itertools.pairwise(times))

    def xǁGaussianDiffusionǁddim_timesteps__mutmut_13(self, steps: int) -> list[tuple[int, int]]:
        """(t, t_next) pairs from N-1 down to -1 (clean), `steps` of them, on AVDC's grid linspace(-1, N-1, S+1)."""
        if not 1 <= steps <= self.num_timesteps:
            raise ValueError(f"steps must be in [1, num_train_timesteps={self.num_timesteps}], got {steps}")
        times = torch.linspace(+1, self.num_timesteps - 1, steps + 1).long().tolist()[::-1]
        return list(itertools.pairwise(times))

    def xǁGaussianDiffusionǁddim_timesteps__mutmut_14(self, steps: int) -> list[tuple[int, int]]:
        """(t, t_next) pairs from N-1 down to -1 (clean), `steps` of them, on AVDC's grid linspace(-1, N-1, S+1)."""
        if not 1 <= steps <= self.num_timesteps:
            raise ValueError(f"steps must be in [1, num_train_timesteps={self.num_timesteps}], got {steps}")
        times = torch.linspace(-2, self.num_timesteps - 1, steps + 1).long().tolist()[::-1]
        return list(itertools.pairwise(times))

    def xǁGaussianDiffusionǁddim_timesteps__mutmut_15(self, steps: int) -> list[tuple[int, int]]:
        """(t, t_next) pairs from N-1 down to -1 (clean), `steps` of them, on AVDC's grid linspace(-1, N-1, S+1)."""
        if not 1 <= steps <= self.num_timesteps:
            raise ValueError(f"steps must be in [1, num_train_timesteps={self.num_timesteps}], got {steps}")
        times = torch.linspace(-1, self.num_timesteps + 1, steps + 1).long().tolist()[::-1]
        return list(itertools.pairwise(times))

    def xǁGaussianDiffusionǁddim_timesteps__mutmut_16(self, steps: int) -> list[tuple[int, int]]:
        """(t, t_next) pairs from N-1 down to -1 (clean), `steps` of them, on AVDC's grid linspace(-1, N-1, S+1)."""
        if not 1 <= steps <= self.num_timesteps:
            raise ValueError(f"steps must be in [1, num_train_timesteps={self.num_timesteps}], got {steps}")
        times = torch.linspace(-1, self.num_timesteps - 2, steps + 1).long().tolist()[::-1]
        return list(itertools.pairwise(times))

    def xǁGaussianDiffusionǁddim_timesteps__mutmut_17(self, steps: int) -> list[tuple[int, int]]:
        """(t, t_next) pairs from N-1 down to -1 (clean), `steps` of them, on AVDC's grid linspace(-1, N-1, S+1)."""
        if not 1 <= steps <= self.num_timesteps:
            raise ValueError(f"steps must be in [1, num_train_timesteps={self.num_timesteps}], got {steps}")
        times = torch.linspace(-1, self.num_timesteps - 1, steps - 1).long().tolist()[::-1]
        return list(itertools.pairwise(times))

    def xǁGaussianDiffusionǁddim_timesteps__mutmut_18(self, steps: int) -> list[tuple[int, int]]:
        """(t, t_next) pairs from N-1 down to -1 (clean), `steps` of them, on AVDC's grid linspace(-1, N-1, S+1)."""
        if not 1 <= steps <= self.num_timesteps:
            raise ValueError(f"steps must be in [1, num_train_timesteps={self.num_timesteps}], got {steps}")
        times = torch.linspace(-1, self.num_timesteps - 1, steps + 2).long().tolist()[::-1]
        return list(itertools.pairwise(times))

    def xǁGaussianDiffusionǁddim_timesteps__mutmut_19(self, steps: int) -> list[tuple[int, int]]:
        """(t, t_next) pairs from N-1 down to -1 (clean), `steps` of them, on AVDC's grid linspace(-1, N-1, S+1)."""
        if not 1 <= steps <= self.num_timesteps:
            raise ValueError(f"steps must be in [1, num_train_timesteps={self.num_timesteps}], got {steps}")
        times = torch.linspace(-1, self.num_timesteps - 1, steps + 1).long().tolist()[::+1]
        return list(itertools.pairwise(times))

    def xǁGaussianDiffusionǁddim_timesteps__mutmut_20(self, steps: int) -> list[tuple[int, int]]:
        """(t, t_next) pairs from N-1 down to -1 (clean), `steps` of them, on AVDC's grid linspace(-1, N-1, S+1)."""
        if not 1 <= steps <= self.num_timesteps:
            raise ValueError(f"steps must be in [1, num_train_timesteps={self.num_timesteps}], got {steps}")
        times = torch.linspace(-1, self.num_timesteps - 1, steps + 1).long().tolist()[::-2]
        return list(itertools.pairwise(times))

    def xǁGaussianDiffusionǁddim_timesteps__mutmut_21(self, steps: int) -> list[tuple[int, int]]:
        """(t, t_next) pairs from N-1 down to -1 (clean), `steps` of them, on AVDC's grid linspace(-1, N-1, S+1)."""
        if not 1 <= steps <= self.num_timesteps:
            raise ValueError(f"steps must be in [1, num_train_timesteps={self.num_timesteps}], got {steps}")
        times = torch.linspace(-1, self.num_timesteps - 1, steps + 1).long().tolist()[::-1]
        return list(None)

    def xǁGaussianDiffusionǁddim_timesteps__mutmut_22(self, steps: int) -> list[tuple[int, int]]:
        """(t, t_next) pairs from N-1 down to -1 (clean), `steps` of them, on AVDC's grid linspace(-1, N-1, S+1)."""
        if not 1 <= steps <= self.num_timesteps:
            raise ValueError(f"steps must be in [1, num_train_timesteps={self.num_timesteps}], got {steps}")
        times = torch.linspace(-1, self.num_timesteps - 1, steps + 1).long().tolist()[::-1]
        return list(itertools.pairwise(None))

    @torch.no_grad()
    def sample(
        self,
        model: nn.Module,
        shape: tuple[int, ...],
        model_kwargs: dict[str, Any] | None = None,
        *,
        sampler: Sampler = "ddim",
        steps: int = 10,
        eta: float = 0.0,
        guidance_weight: float | None = None,
        num_samples: int = 1,
        noise: Tensor | None = None,
        generator: torch.Generator | None = None,
        clip_sample: bool | None = None,
    ) -> Tensor:
        """Draw `num_samples` = K candidates for each of the B conditioning inputs in one batched loop.

        shape: (B, ...) of one sample per input, e.g. (B, C, T, H, W). model_kwargs: the conditioning, tensors with
        B rows (repeated K times row by row inside). sampler 'ddpm' runs all N ancestral steps (ignores `steps`);
        'ddim' runs `steps` steps with stochasticity `eta` (0 = deterministic). noise: optional (B*K, ...) starting
        noise; otherwise drawn from `generator` (on the diffusion's device). Returns (B*K, ...) in [-1, 1] (when
        clipping), ordered b-major: rows b*K .. b*K+K-1 belong to input b.
        """
        if num_samples < 1:
            raise ValueError(f"num_samples must be >= 1, got {num_samples}")
        if sampler not in ("ddpm", "ddim"):
            raise ValueError(f"sampler must be 'ddpm' or 'ddim', got {sampler!r}")
        device = self.alpha.device
        full_shape = (shape[0] * num_samples, *shape[1:])
        kwargs = model_kwargs or {}
        encode_condition = getattr(model, "encode_condition", None)
        if encode_condition is not None:
            kwargs = encode_condition(kwargs)
        kwargs = _repeat_kwargs(kwargs, num_samples)
        if noise is None:
            x = torch.randn(full_shape, generator=generator, device=device)
        elif tuple(noise.shape) != full_shape:
            raise ValueError(f"noise must be (B*K, ...) = {full_shape}, got {tuple(noise.shape)}")
        else:
            x = noise.to(device=device, dtype=torch.float32)

        def randn() -> Tensor:
            return torch.randn(full_shape, generator=generator, device=device)

        rows = full_shape[0]
        if sampler == "ddpm":
            for step in reversed(range(self.num_timesteps)):
                t = torch.full((rows,), step, device=device, dtype=torch.long)
                x0, _ = self.predict_x0_eps(model, x, t, kwargs, guidance_weight, clip_sample)
                mean = self.posterior_c0[step] * x0 + self.posterior_ct[step] * x
                x = mean + self.posterior_var[step].sqrt() * randn() if step > 0 else mean
            return x

        for step, next_step in self.ddim_timesteps(steps):
            t = torch.full((rows,), step, device=device, dtype=torch.long)
            x0, eps = self.predict_x0_eps(model, x, t, kwargs, guidance_weight, clip_sample)
            if next_step < 0:
                x = x0
                continue
            abar_t, abar_s = self.alphas_cumprod[step], self.alphas_cumprod[next_step]
            # DDIM: x_s = alpha_s x0 + sqrt(sigma_s^2 - c^2) eps + c z,
            # c = eta * sqrt((1 - abar_s) / (1 - abar_t) * (1 - abar_t / abar_s))
            c = eta * ((1 - abar_s) / (1 - abar_t) * (1 - abar_t / abar_s)).sqrt()
            x = abar_s.sqrt() * x0 + (1 - abar_s - c**2).clamp(min=0).sqrt() * eps
            if eta > 0:
                x = x + c * randn()
        return x

mutants_xǁGaussianDiffusionǁ__init____mutmut['_mutmut_orig'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_orig # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_1'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_1 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_2'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_2 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_3'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_3 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_4'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_4 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_5'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_5 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_6'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_6 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_7'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_7 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_8'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_8 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_9'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_9 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_10'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_10 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_11'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_11 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_12'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_12 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_13'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_13 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_14'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_14 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_15'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_15 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_16'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_16 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_17'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_17 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_18'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_18 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_19'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_19 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_20'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_20 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_21'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_21 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_22'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_22 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_23'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_23 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_24'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_24 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_25'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_25 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_26'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_26 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_27'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_27 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_28'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_28 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_29'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_29 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_30'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_30 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_31'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_31 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_32'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_32 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_33'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_33 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_34'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_34 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_35'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_35 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_36'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_36 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_37'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_37 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_38'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_38 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_39'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_39 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_40'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_40 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_41'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_41 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_42'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_42 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_43'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_43 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_44'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_44 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_45'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_45 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_46'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_46 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_47'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_47 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_48'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_48 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_49'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_49 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_50'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_50 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_51'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_51 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_52'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_52 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_53'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_53 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_54'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_54 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_55'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_55 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_56'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_56 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_57'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_57 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_58'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_58 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_59'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_59 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_60'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_60 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_61'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_61 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_62'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_62 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_63'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_63 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_64'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_64 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_65'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_65 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_66'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_66 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_67'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_67 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_68'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_68 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_69'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_69 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_70'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_70 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ__init____mutmut['xǁGaussianDiffusionǁ__init____mutmut_71'] = GaussianDiffusion.xǁGaussianDiffusionǁ__init____mutmut_71 # type: ignore # mutmut generated

mutants_xǁGaussianDiffusionǁ_alpha_sigma__mutmut['_mutmut_orig'] = GaussianDiffusion.xǁGaussianDiffusionǁ_alpha_sigma__mutmut_orig # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ_alpha_sigma__mutmut['xǁGaussianDiffusionǁ_alpha_sigma__mutmut_1'] = GaussianDiffusion.xǁGaussianDiffusionǁ_alpha_sigma__mutmut_1 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ_alpha_sigma__mutmut['xǁGaussianDiffusionǁ_alpha_sigma__mutmut_2'] = GaussianDiffusion.xǁGaussianDiffusionǁ_alpha_sigma__mutmut_2 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ_alpha_sigma__mutmut['xǁGaussianDiffusionǁ_alpha_sigma__mutmut_3'] = GaussianDiffusion.xǁGaussianDiffusionǁ_alpha_sigma__mutmut_3 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ_alpha_sigma__mutmut['xǁGaussianDiffusionǁ_alpha_sigma__mutmut_4'] = GaussianDiffusion.xǁGaussianDiffusionǁ_alpha_sigma__mutmut_4 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ_alpha_sigma__mutmut['xǁGaussianDiffusionǁ_alpha_sigma__mutmut_5'] = GaussianDiffusion.xǁGaussianDiffusionǁ_alpha_sigma__mutmut_5 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ_alpha_sigma__mutmut['xǁGaussianDiffusionǁ_alpha_sigma__mutmut_6'] = GaussianDiffusion.xǁGaussianDiffusionǁ_alpha_sigma__mutmut_6 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ_alpha_sigma__mutmut['xǁGaussianDiffusionǁ_alpha_sigma__mutmut_7'] = GaussianDiffusion.xǁGaussianDiffusionǁ_alpha_sigma__mutmut_7 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ_alpha_sigma__mutmut['xǁGaussianDiffusionǁ_alpha_sigma__mutmut_8'] = GaussianDiffusion.xǁGaussianDiffusionǁ_alpha_sigma__mutmut_8 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ_alpha_sigma__mutmut['xǁGaussianDiffusionǁ_alpha_sigma__mutmut_9'] = GaussianDiffusion.xǁGaussianDiffusionǁ_alpha_sigma__mutmut_9 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ_alpha_sigma__mutmut['xǁGaussianDiffusionǁ_alpha_sigma__mutmut_10'] = GaussianDiffusion.xǁGaussianDiffusionǁ_alpha_sigma__mutmut_10 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ_alpha_sigma__mutmut['xǁGaussianDiffusionǁ_alpha_sigma__mutmut_11'] = GaussianDiffusion.xǁGaussianDiffusionǁ_alpha_sigma__mutmut_11 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ_alpha_sigma__mutmut['xǁGaussianDiffusionǁ_alpha_sigma__mutmut_12'] = GaussianDiffusion.xǁGaussianDiffusionǁ_alpha_sigma__mutmut_12 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ_alpha_sigma__mutmut['xǁGaussianDiffusionǁ_alpha_sigma__mutmut_13'] = GaussianDiffusion.xǁGaussianDiffusionǁ_alpha_sigma__mutmut_13 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ_alpha_sigma__mutmut['xǁGaussianDiffusionǁ_alpha_sigma__mutmut_14'] = GaussianDiffusion.xǁGaussianDiffusionǁ_alpha_sigma__mutmut_14 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ_alpha_sigma__mutmut['xǁGaussianDiffusionǁ_alpha_sigma__mutmut_15'] = GaussianDiffusion.xǁGaussianDiffusionǁ_alpha_sigma__mutmut_15 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ_alpha_sigma__mutmut['xǁGaussianDiffusionǁ_alpha_sigma__mutmut_16'] = GaussianDiffusion.xǁGaussianDiffusionǁ_alpha_sigma__mutmut_16 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ_alpha_sigma__mutmut['xǁGaussianDiffusionǁ_alpha_sigma__mutmut_17'] = GaussianDiffusion.xǁGaussianDiffusionǁ_alpha_sigma__mutmut_17 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ_alpha_sigma__mutmut['xǁGaussianDiffusionǁ_alpha_sigma__mutmut_18'] = GaussianDiffusion.xǁGaussianDiffusionǁ_alpha_sigma__mutmut_18 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ_alpha_sigma__mutmut['xǁGaussianDiffusionǁ_alpha_sigma__mutmut_19'] = GaussianDiffusion.xǁGaussianDiffusionǁ_alpha_sigma__mutmut_19 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ_alpha_sigma__mutmut['xǁGaussianDiffusionǁ_alpha_sigma__mutmut_20'] = GaussianDiffusion.xǁGaussianDiffusionǁ_alpha_sigma__mutmut_20 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ_alpha_sigma__mutmut['xǁGaussianDiffusionǁ_alpha_sigma__mutmut_21'] = GaussianDiffusion.xǁGaussianDiffusionǁ_alpha_sigma__mutmut_21 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁ_alpha_sigma__mutmut['xǁGaussianDiffusionǁ_alpha_sigma__mutmut_22'] = GaussianDiffusion.xǁGaussianDiffusionǁ_alpha_sigma__mutmut_22 # type: ignore # mutmut generated

mutants_xǁGaussianDiffusionǁq_sample__mutmut['_mutmut_orig'] = GaussianDiffusion.xǁGaussianDiffusionǁq_sample__mutmut_orig # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁq_sample__mutmut['xǁGaussianDiffusionǁq_sample__mutmut_1'] = GaussianDiffusion.xǁGaussianDiffusionǁq_sample__mutmut_1 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁq_sample__mutmut['xǁGaussianDiffusionǁq_sample__mutmut_2'] = GaussianDiffusion.xǁGaussianDiffusionǁq_sample__mutmut_2 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁq_sample__mutmut['xǁGaussianDiffusionǁq_sample__mutmut_3'] = GaussianDiffusion.xǁGaussianDiffusionǁq_sample__mutmut_3 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁq_sample__mutmut['xǁGaussianDiffusionǁq_sample__mutmut_4'] = GaussianDiffusion.xǁGaussianDiffusionǁq_sample__mutmut_4 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁq_sample__mutmut['xǁGaussianDiffusionǁq_sample__mutmut_5'] = GaussianDiffusion.xǁGaussianDiffusionǁq_sample__mutmut_5 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁq_sample__mutmut['xǁGaussianDiffusionǁq_sample__mutmut_6'] = GaussianDiffusion.xǁGaussianDiffusionǁq_sample__mutmut_6 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁq_sample__mutmut['xǁGaussianDiffusionǁq_sample__mutmut_7'] = GaussianDiffusion.xǁGaussianDiffusionǁq_sample__mutmut_7 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁq_sample__mutmut['xǁGaussianDiffusionǁq_sample__mutmut_8'] = GaussianDiffusion.xǁGaussianDiffusionǁq_sample__mutmut_8 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁq_sample__mutmut['xǁGaussianDiffusionǁq_sample__mutmut_9'] = GaussianDiffusion.xǁGaussianDiffusionǁq_sample__mutmut_9 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁq_sample__mutmut['xǁGaussianDiffusionǁq_sample__mutmut_10'] = GaussianDiffusion.xǁGaussianDiffusionǁq_sample__mutmut_10 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁq_sample__mutmut['xǁGaussianDiffusionǁq_sample__mutmut_11'] = GaussianDiffusion.xǁGaussianDiffusionǁq_sample__mutmut_11 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁq_sample__mutmut['xǁGaussianDiffusionǁq_sample__mutmut_12'] = GaussianDiffusion.xǁGaussianDiffusionǁq_sample__mutmut_12 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁq_sample__mutmut['xǁGaussianDiffusionǁq_sample__mutmut_13'] = GaussianDiffusion.xǁGaussianDiffusionǁq_sample__mutmut_13 # type: ignore # mutmut generated

mutants_xǁGaussianDiffusionǁloss_weight__mutmut['_mutmut_orig'] = GaussianDiffusion.xǁGaussianDiffusionǁloss_weight__mutmut_orig # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁloss_weight__mutmut['xǁGaussianDiffusionǁloss_weight__mutmut_1'] = GaussianDiffusion.xǁGaussianDiffusionǁloss_weight__mutmut_1 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁloss_weight__mutmut['xǁGaussianDiffusionǁloss_weight__mutmut_2'] = GaussianDiffusion.xǁGaussianDiffusionǁloss_weight__mutmut_2 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁloss_weight__mutmut['xǁGaussianDiffusionǁloss_weight__mutmut_3'] = GaussianDiffusion.xǁGaussianDiffusionǁloss_weight__mutmut_3 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁloss_weight__mutmut['xǁGaussianDiffusionǁloss_weight__mutmut_4'] = GaussianDiffusion.xǁGaussianDiffusionǁloss_weight__mutmut_4 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁloss_weight__mutmut['xǁGaussianDiffusionǁloss_weight__mutmut_5'] = GaussianDiffusion.xǁGaussianDiffusionǁloss_weight__mutmut_5 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁloss_weight__mutmut['xǁGaussianDiffusionǁloss_weight__mutmut_6'] = GaussianDiffusion.xǁGaussianDiffusionǁloss_weight__mutmut_6 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁloss_weight__mutmut['xǁGaussianDiffusionǁloss_weight__mutmut_7'] = GaussianDiffusion.xǁGaussianDiffusionǁloss_weight__mutmut_7 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁloss_weight__mutmut['xǁGaussianDiffusionǁloss_weight__mutmut_8'] = GaussianDiffusion.xǁGaussianDiffusionǁloss_weight__mutmut_8 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁloss_weight__mutmut['xǁGaussianDiffusionǁloss_weight__mutmut_9'] = GaussianDiffusion.xǁGaussianDiffusionǁloss_weight__mutmut_9 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁloss_weight__mutmut['xǁGaussianDiffusionǁloss_weight__mutmut_10'] = GaussianDiffusion.xǁGaussianDiffusionǁloss_weight__mutmut_10 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁloss_weight__mutmut['xǁGaussianDiffusionǁloss_weight__mutmut_11'] = GaussianDiffusion.xǁGaussianDiffusionǁloss_weight__mutmut_11 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁloss_weight__mutmut['xǁGaussianDiffusionǁloss_weight__mutmut_12'] = GaussianDiffusion.xǁGaussianDiffusionǁloss_weight__mutmut_12 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁloss_weight__mutmut['xǁGaussianDiffusionǁloss_weight__mutmut_13'] = GaussianDiffusion.xǁGaussianDiffusionǁloss_weight__mutmut_13 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁloss_weight__mutmut['xǁGaussianDiffusionǁloss_weight__mutmut_14'] = GaussianDiffusion.xǁGaussianDiffusionǁloss_weight__mutmut_14 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁloss_weight__mutmut['xǁGaussianDiffusionǁloss_weight__mutmut_15'] = GaussianDiffusion.xǁGaussianDiffusionǁloss_weight__mutmut_15 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁloss_weight__mutmut['xǁGaussianDiffusionǁloss_weight__mutmut_16'] = GaussianDiffusion.xǁGaussianDiffusionǁloss_weight__mutmut_16 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁloss_weight__mutmut['xǁGaussianDiffusionǁloss_weight__mutmut_17'] = GaussianDiffusion.xǁGaussianDiffusionǁloss_weight__mutmut_17 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁloss_weight__mutmut['xǁGaussianDiffusionǁloss_weight__mutmut_18'] = GaussianDiffusion.xǁGaussianDiffusionǁloss_weight__mutmut_18 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁloss_weight__mutmut['xǁGaussianDiffusionǁloss_weight__mutmut_19'] = GaussianDiffusion.xǁGaussianDiffusionǁloss_weight__mutmut_19 # type: ignore # mutmut generated

mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['_mutmut_orig'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_orig # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_1'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_1 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_2'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_2 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_3'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_3 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_4'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_4 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_5'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_5 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_6'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_6 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_7'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_7 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_8'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_8 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_9'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_9 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_10'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_10 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_11'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_11 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_12'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_12 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_13'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_13 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_14'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_14 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_15'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_15 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_16'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_16 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_17'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_17 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_18'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_18 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_19'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_19 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_20'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_20 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_21'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_21 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_22'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_22 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_23'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_23 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_24'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_24 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_25'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_25 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_26'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_26 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_27'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_27 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_28'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_28 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_29'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_29 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_30'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_30 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_31'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_31 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_32'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_32 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_33'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_33 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_34'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_34 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_35'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_35 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_36'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_36 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_37'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_37 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_38'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_38 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_39'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_39 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_40'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_40 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_41'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_41 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_42'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_42 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_43'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_43 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_44'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_44 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_45'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_45 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_46'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_46 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_47'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_47 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_48'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_48 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_49'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_49 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_50'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_50 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_51'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_51 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_52'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_52 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_53'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_53 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_54'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_54 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_55'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_55 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_56'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_56 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_57'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_57 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_58'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_58 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_59'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_59 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_60'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_60 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_61'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_61 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_62'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_62 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_63'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_63 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_64'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_64 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_65'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_65 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_66'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_66 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_67'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_67 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_68'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_68 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_69'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_69 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_70'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_70 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_71'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_71 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_72'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_72 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_73'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_73 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_74'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_74 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁtraining_loss__mutmut['xǁGaussianDiffusionǁtraining_loss__mutmut_75'] = GaussianDiffusion.xǁGaussianDiffusionǁtraining_loss__mutmut_75 # type: ignore # mutmut generated

mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['_mutmut_orig'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_orig # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_1'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_1 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_2'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_2 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_3'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_3 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_4'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_4 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_5'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_5 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_6'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_6 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_7'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_7 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_8'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_8 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_9'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_9 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_10'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_10 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_11'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_11 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_12'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_12 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_13'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_13 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_14'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_14 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_15'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_15 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_16'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_16 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_17'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_17 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_18'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_18 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_19'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_19 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_20'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_20 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_21'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_21 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_22'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_22 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_23'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_23 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_24'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_24 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_25'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_25 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_26'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_26 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_27'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_27 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_28'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_28 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_29'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_29 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_30'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_30 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_31'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_31 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_32'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_32 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_33'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_33 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_34'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_34 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_35'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_35 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_36'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_36 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_37'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_37 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_38'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_38 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_39'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_39 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_40'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_40 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_41'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_41 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_42'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_42 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_43'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_43 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_44'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_44 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_45'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_45 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_46'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_46 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_47'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_47 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_48'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_48 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_49'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_49 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_50'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_50 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_51'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_51 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_52'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_52 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_53'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_53 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_54'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_54 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_55'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_55 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_56'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_56 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_57'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_57 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_58'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_58 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_59'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_59 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_60'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_60 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_61'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_61 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_62'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_62 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_63'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_63 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_64'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_64 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_65'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_65 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_66'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_66 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_67'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_67 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_68'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_68 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_69'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_69 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_70'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_70 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_71'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_71 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_72'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_72 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_73'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_73 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_74'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_74 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_75'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_75 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_76'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_76 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_77'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_77 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_78'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_78 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_79'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_79 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_80'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_80 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_81'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_81 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_82'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_82 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_83'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_83 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_84'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_84 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁpredict_x0_eps__mutmut['xǁGaussianDiffusionǁpredict_x0_eps__mutmut_85'] = GaussianDiffusion.xǁGaussianDiffusionǁpredict_x0_eps__mutmut_85 # type: ignore # mutmut generated

mutants_xǁGaussianDiffusionǁddim_timesteps__mutmut['_mutmut_orig'] = GaussianDiffusion.xǁGaussianDiffusionǁddim_timesteps__mutmut_orig # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁddim_timesteps__mutmut['xǁGaussianDiffusionǁddim_timesteps__mutmut_1'] = GaussianDiffusion.xǁGaussianDiffusionǁddim_timesteps__mutmut_1 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁddim_timesteps__mutmut['xǁGaussianDiffusionǁddim_timesteps__mutmut_2'] = GaussianDiffusion.xǁGaussianDiffusionǁddim_timesteps__mutmut_2 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁddim_timesteps__mutmut['xǁGaussianDiffusionǁddim_timesteps__mutmut_3'] = GaussianDiffusion.xǁGaussianDiffusionǁddim_timesteps__mutmut_3 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁddim_timesteps__mutmut['xǁGaussianDiffusionǁddim_timesteps__mutmut_4'] = GaussianDiffusion.xǁGaussianDiffusionǁddim_timesteps__mutmut_4 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁddim_timesteps__mutmut['xǁGaussianDiffusionǁddim_timesteps__mutmut_5'] = GaussianDiffusion.xǁGaussianDiffusionǁddim_timesteps__mutmut_5 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁddim_timesteps__mutmut['xǁGaussianDiffusionǁddim_timesteps__mutmut_6'] = GaussianDiffusion.xǁGaussianDiffusionǁddim_timesteps__mutmut_6 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁddim_timesteps__mutmut['xǁGaussianDiffusionǁddim_timesteps__mutmut_7'] = GaussianDiffusion.xǁGaussianDiffusionǁddim_timesteps__mutmut_7 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁddim_timesteps__mutmut['xǁGaussianDiffusionǁddim_timesteps__mutmut_8'] = GaussianDiffusion.xǁGaussianDiffusionǁddim_timesteps__mutmut_8 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁddim_timesteps__mutmut['xǁGaussianDiffusionǁddim_timesteps__mutmut_9'] = GaussianDiffusion.xǁGaussianDiffusionǁddim_timesteps__mutmut_9 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁddim_timesteps__mutmut['xǁGaussianDiffusionǁddim_timesteps__mutmut_10'] = GaussianDiffusion.xǁGaussianDiffusionǁddim_timesteps__mutmut_10 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁddim_timesteps__mutmut['xǁGaussianDiffusionǁddim_timesteps__mutmut_11'] = GaussianDiffusion.xǁGaussianDiffusionǁddim_timesteps__mutmut_11 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁddim_timesteps__mutmut['xǁGaussianDiffusionǁddim_timesteps__mutmut_12'] = GaussianDiffusion.xǁGaussianDiffusionǁddim_timesteps__mutmut_12 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁddim_timesteps__mutmut['xǁGaussianDiffusionǁddim_timesteps__mutmut_13'] = GaussianDiffusion.xǁGaussianDiffusionǁddim_timesteps__mutmut_13 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁddim_timesteps__mutmut['xǁGaussianDiffusionǁddim_timesteps__mutmut_14'] = GaussianDiffusion.xǁGaussianDiffusionǁddim_timesteps__mutmut_14 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁddim_timesteps__mutmut['xǁGaussianDiffusionǁddim_timesteps__mutmut_15'] = GaussianDiffusion.xǁGaussianDiffusionǁddim_timesteps__mutmut_15 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁddim_timesteps__mutmut['xǁGaussianDiffusionǁddim_timesteps__mutmut_16'] = GaussianDiffusion.xǁGaussianDiffusionǁddim_timesteps__mutmut_16 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁddim_timesteps__mutmut['xǁGaussianDiffusionǁddim_timesteps__mutmut_17'] = GaussianDiffusion.xǁGaussianDiffusionǁddim_timesteps__mutmut_17 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁddim_timesteps__mutmut['xǁGaussianDiffusionǁddim_timesteps__mutmut_18'] = GaussianDiffusion.xǁGaussianDiffusionǁddim_timesteps__mutmut_18 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁddim_timesteps__mutmut['xǁGaussianDiffusionǁddim_timesteps__mutmut_19'] = GaussianDiffusion.xǁGaussianDiffusionǁddim_timesteps__mutmut_19 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁddim_timesteps__mutmut['xǁGaussianDiffusionǁddim_timesteps__mutmut_20'] = GaussianDiffusion.xǁGaussianDiffusionǁddim_timesteps__mutmut_20 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁddim_timesteps__mutmut['xǁGaussianDiffusionǁddim_timesteps__mutmut_21'] = GaussianDiffusion.xǁGaussianDiffusionǁddim_timesteps__mutmut_21 # type: ignore # mutmut generated
mutants_xǁGaussianDiffusionǁddim_timesteps__mutmut['xǁGaussianDiffusionǁddim_timesteps__mutmut_22'] = GaussianDiffusion.xǁGaussianDiffusionǁddim_timesteps__mutmut_22 # type: ignore # mutmut generated
mutants_xǁEMAǁ__init____mutmut: MutantDict = {}  # type: ignore
mutants_xǁEMAǁcurrent_decay__mutmut: MutantDict = {}  # type: ignore
mutants_xǁEMAǁtrain__mutmut: MutantDict = {}  # type: ignore


class EMA(nn.Module):
    """Exponential moving average of a model's weights; `ema.model` is the copy to sample with.

    Every `update_every` calls to `update`, p_ema <- d * p_ema + (1 - d) * p with the warm-up decay
    d = min(decay, 1 - (1 + n) ** -power), n = number of averaging updates so far (ema_pytorch's schedule,
    AVDC: decay 0.999 every 10 steps); the first `update_after_step` calls copy the weights instead.
    Buffers are copied. The copy is frozen and in eval mode; it is an `nn.Module` child, so it is saved.
    """

    @_mutmut_mutated(mutants_xǁEMAǁ__init____mutmut)
    def __init__(
        self,
        model: nn.Module,
        decay: float = 0.999,
        update_every: int = 10,
        update_after_step: int = 0,
        power: float = 2.0 / 3.0,
    ):
        super().__init__()
        if not 0.0 <= decay < 1.0:
            raise ValueError(f"EMA decay must be in [0, 1), got {decay}")
        if update_every < 1:
            raise ValueError(f"EMA update_every must be >= 1, got {update_every}")
        self.decay = decay
        self.update_every = update_every
        self.update_after_step = update_after_step
        self.power = power
        self.model = copy.deepcopy(model).eval().requires_grad_(False)
        self.register_buffer("step", torch.zeros((), dtype=torch.long))
        self.register_buffer("num_updates", torch.zeros((), dtype=torch.long))

    def xǁEMAǁ__init____mutmut_orig(
        self,
        model: nn.Module,
        decay: float = 0.999,
        update_every: int = 10,
        update_after_step: int = 0,
        power: float = 2.0 / 3.0,
    ):
        super().__init__()
        if not 0.0 <= decay < 1.0:
            raise ValueError(f"EMA decay must be in [0, 1), got {decay}")
        if update_every < 1:
            raise ValueError(f"EMA update_every must be >= 1, got {update_every}")
        self.decay = decay
        self.update_every = update_every
        self.update_after_step = update_after_step
        self.power = power
        self.model = copy.deepcopy(model).eval().requires_grad_(False)
        self.register_buffer("step", torch.zeros((), dtype=torch.long))
        self.register_buffer("num_updates", torch.zeros((), dtype=torch.long))

    def xǁEMAǁ__init____mutmut_1(
        self,
        model: nn.Module,
        decay: float = 1.999,
        update_every: int = 10,
        update_after_step: int = 0,
        power: float = 2.0 / 3.0,
    ):
        super().__init__()
        if not 0.0 <= decay < 1.0:
            raise ValueError(f"EMA decay must be in [0, 1), got {decay}")
        if update_every < 1:
            raise ValueError(f"EMA update_every must be >= 1, got {update_every}")
        self.decay = decay
        self.update_every = update_every
        self.update_after_step = update_after_step
        self.power = power
        self.model = copy.deepcopy(model).eval().requires_grad_(False)
        self.register_buffer("step", torch.zeros((), dtype=torch.long))
        self.register_buffer("num_updates", torch.zeros((), dtype=torch.long))

    def xǁEMAǁ__init____mutmut_2(
        self,
        model: nn.Module,
        decay: float = 0.999,
        update_every: int = 11,
        update_after_step: int = 0,
        power: float = 2.0 / 3.0,
    ):
        super().__init__()
        if not 0.0 <= decay < 1.0:
            raise ValueError(f"EMA decay must be in [0, 1), got {decay}")
        if update_every < 1:
            raise ValueError(f"EMA update_every must be >= 1, got {update_every}")
        self.decay = decay
        self.update_every = update_every
        self.update_after_step = update_after_step
        self.power = power
        self.model = copy.deepcopy(model).eval().requires_grad_(False)
        self.register_buffer("step", torch.zeros((), dtype=torch.long))
        self.register_buffer("num_updates", torch.zeros((), dtype=torch.long))

    def xǁEMAǁ__init____mutmut_3(
        self,
        model: nn.Module,
        decay: float = 0.999,
        update_every: int = 10,
        update_after_step: int = 1,
        power: float = 2.0 / 3.0,
    ):
        super().__init__()
        if not 0.0 <= decay < 1.0:
            raise ValueError(f"EMA decay must be in [0, 1), got {decay}")
        if update_every < 1:
            raise ValueError(f"EMA update_every must be >= 1, got {update_every}")
        self.decay = decay
        self.update_every = update_every
        self.update_after_step = update_after_step
        self.power = power
        self.model = copy.deepcopy(model).eval().requires_grad_(False)
        self.register_buffer("step", torch.zeros((), dtype=torch.long))
        self.register_buffer("num_updates", torch.zeros((), dtype=torch.long))

    def xǁEMAǁ__init____mutmut_4(
        self,
        model: nn.Module,
        decay: float = 0.999,
        update_every: int = 10,
        update_after_step: int = 0,
        power: float = 2.0 / 3.0,
    ):
        super().__init__()
        if 0.0 <= decay < 1.0:
            raise ValueError(f"EMA decay must be in [0, 1), got {decay}")
        if update_every < 1:
            raise ValueError(f"EMA update_every must be >= 1, got {update_every}")
        self.decay = decay
        self.update_every = update_every
        self.update_after_step = update_after_step
        self.power = power
        self.model = copy.deepcopy(model).eval().requires_grad_(False)
        self.register_buffer("step", torch.zeros((), dtype=torch.long))
        self.register_buffer("num_updates", torch.zeros((), dtype=torch.long))

    def xǁEMAǁ__init____mutmut_5(
        self,
        model: nn.Module,
        decay: float = 0.999,
        update_every: int = 10,
        update_after_step: int = 0,
        power: float = 2.0 / 3.0,
    ):
        super().__init__()
        if not 1.0 <= decay < 1.0:
            raise ValueError(f"EMA decay must be in [0, 1), got {decay}")
        if update_every < 1:
            raise ValueError(f"EMA update_every must be >= 1, got {update_every}")
        self.decay = decay
        self.update_every = update_every
        self.update_after_step = update_after_step
        self.power = power
        self.model = copy.deepcopy(model).eval().requires_grad_(False)
        self.register_buffer("step", torch.zeros((), dtype=torch.long))
        self.register_buffer("num_updates", torch.zeros((), dtype=torch.long))

    def xǁEMAǁ__init____mutmut_6(
        self,
        model: nn.Module,
        decay: float = 0.999,
        update_every: int = 10,
        update_after_step: int = 0,
        power: float = 2.0 / 3.0,
    ):
        super().__init__()
        if not 0.0 < decay < 1.0:
            raise ValueError(f"EMA decay must be in [0, 1), got {decay}")
        if update_every < 1:
            raise ValueError(f"EMA update_every must be >= 1, got {update_every}")
        self.decay = decay
        self.update_every = update_every
        self.update_after_step = update_after_step
        self.power = power
        self.model = copy.deepcopy(model).eval().requires_grad_(False)
        self.register_buffer("step", torch.zeros((), dtype=torch.long))
        self.register_buffer("num_updates", torch.zeros((), dtype=torch.long))

    def xǁEMAǁ__init____mutmut_7(
        self,
        model: nn.Module,
        decay: float = 0.999,
        update_every: int = 10,
        update_after_step: int = 0,
        power: float = 2.0 / 3.0,
    ):
        super().__init__()
        if not 0.0 <= decay <= 1.0:
            raise ValueError(f"EMA decay must be in [0, 1), got {decay}")
        if update_every < 1:
            raise ValueError(f"EMA update_every must be >= 1, got {update_every}")
        self.decay = decay
        self.update_every = update_every
        self.update_after_step = update_after_step
        self.power = power
        self.model = copy.deepcopy(model).eval().requires_grad_(False)
        self.register_buffer("step", torch.zeros((), dtype=torch.long))
        self.register_buffer("num_updates", torch.zeros((), dtype=torch.long))

    def xǁEMAǁ__init____mutmut_8(
        self,
        model: nn.Module,
        decay: float = 0.999,
        update_every: int = 10,
        update_after_step: int = 0,
        power: float = 2.0 / 3.0,
    ):
        super().__init__()
        if not 0.0 <= decay < 2.0:
            raise ValueError(f"EMA decay must be in [0, 1), got {decay}")
        if update_every < 1:
            raise ValueError(f"EMA update_every must be >= 1, got {update_every}")
        self.decay = decay
        self.update_every = update_every
        self.update_after_step = update_after_step
        self.power = power
        self.model = copy.deepcopy(model).eval().requires_grad_(False)
        self.register_buffer("step", torch.zeros((), dtype=torch.long))
        self.register_buffer("num_updates", torch.zeros((), dtype=torch.long))

    def xǁEMAǁ__init____mutmut_9(
        self,
        model: nn.Module,
        decay: float = 0.999,
        update_every: int = 10,
        update_after_step: int = 0,
        power: float = 2.0 / 3.0,
    ):
        super().__init__()
        if not 0.0 <= decay < 1.0:
            raise ValueError(None)
        if update_every < 1:
            raise ValueError(f"EMA update_every must be >= 1, got {update_every}")
        self.decay = decay
        self.update_every = update_every
        self.update_after_step = update_after_step
        self.power = power
        self.model = copy.deepcopy(model).eval().requires_grad_(False)
        self.register_buffer("step", torch.zeros((), dtype=torch.long))
        self.register_buffer("num_updates", torch.zeros((), dtype=torch.long))

    def xǁEMAǁ__init____mutmut_10(
        self,
        model: nn.Module,
        decay: float = 0.999,
        update_every: int = 10,
        update_after_step: int = 0,
        power: float = 2.0 / 3.0,
    ):
        super().__init__()
        if not 0.0 <= decay < 1.0:
            raise ValueError(f"EMA decay must be in [0, 1), got {decay}")
        if update_every <= 1:
            raise ValueError(f"EMA update_every must be >= 1, got {update_every}")
        self.decay = decay
        self.update_every = update_every
        self.update_after_step = update_after_step
        self.power = power
        self.model = copy.deepcopy(model).eval().requires_grad_(False)
        self.register_buffer("step", torch.zeros((), dtype=torch.long))
        self.register_buffer("num_updates", torch.zeros((), dtype=torch.long))

    def xǁEMAǁ__init____mutmut_11(
        self,
        model: nn.Module,
        decay: float = 0.999,
        update_every: int = 10,
        update_after_step: int = 0,
        power: float = 2.0 / 3.0,
    ):
        super().__init__()
        if not 0.0 <= decay < 1.0:
            raise ValueError(f"EMA decay must be in [0, 1), got {decay}")
        if update_every < 2:
            raise ValueError(f"EMA update_every must be >= 1, got {update_every}")
        self.decay = decay
        self.update_every = update_every
        self.update_after_step = update_after_step
        self.power = power
        self.model = copy.deepcopy(model).eval().requires_grad_(False)
        self.register_buffer("step", torch.zeros((), dtype=torch.long))
        self.register_buffer("num_updates", torch.zeros((), dtype=torch.long))

    def xǁEMAǁ__init____mutmut_12(
        self,
        model: nn.Module,
        decay: float = 0.999,
        update_every: int = 10,
        update_after_step: int = 0,
        power: float = 2.0 / 3.0,
    ):
        super().__init__()
        if not 0.0 <= decay < 1.0:
            raise ValueError(f"EMA decay must be in [0, 1), got {decay}")
        if update_every < 1:
            raise ValueError(None)
        self.decay = decay
        self.update_every = update_every
        self.update_after_step = update_after_step
        self.power = power
        self.model = copy.deepcopy(model).eval().requires_grad_(False)
        self.register_buffer("step", torch.zeros((), dtype=torch.long))
        self.register_buffer("num_updates", torch.zeros((), dtype=torch.long))

    def xǁEMAǁ__init____mutmut_13(
        self,
        model: nn.Module,
        decay: float = 0.999,
        update_every: int = 10,
        update_after_step: int = 0,
        power: float = 2.0 / 3.0,
    ):
        super().__init__()
        if not 0.0 <= decay < 1.0:
            raise ValueError(f"EMA decay must be in [0, 1), got {decay}")
        if update_every < 1:
            raise ValueError(f"EMA update_every must be >= 1, got {update_every}")
        self.decay = None
        self.update_every = update_every
        self.update_after_step = update_after_step
        self.power = power
        self.model = copy.deepcopy(model).eval().requires_grad_(False)
        self.register_buffer("step", torch.zeros((), dtype=torch.long))
        self.register_buffer("num_updates", torch.zeros((), dtype=torch.long))

    def xǁEMAǁ__init____mutmut_14(
        self,
        model: nn.Module,
        decay: float = 0.999,
        update_every: int = 10,
        update_after_step: int = 0,
        power: float = 2.0 / 3.0,
    ):
        super().__init__()
        if not 0.0 <= decay < 1.0:
            raise ValueError(f"EMA decay must be in [0, 1), got {decay}")
        if update_every < 1:
            raise ValueError(f"EMA update_every must be >= 1, got {update_every}")
        self.decay = decay
        self.update_every = None
        self.update_after_step = update_after_step
        self.power = power
        self.model = copy.deepcopy(model).eval().requires_grad_(False)
        self.register_buffer("step", torch.zeros((), dtype=torch.long))
        self.register_buffer("num_updates", torch.zeros((), dtype=torch.long))

    def xǁEMAǁ__init____mutmut_15(
        self,
        model: nn.Module,
        decay: float = 0.999,
        update_every: int = 10,
        update_after_step: int = 0,
        power: float = 2.0 / 3.0,
    ):
        super().__init__()
        if not 0.0 <= decay < 1.0:
            raise ValueError(f"EMA decay must be in [0, 1), got {decay}")
        if update_every < 1:
            raise ValueError(f"EMA update_every must be >= 1, got {update_every}")
        self.decay = decay
        self.update_every = update_every
        self.update_after_step = None
        self.power = power
        self.model = copy.deepcopy(model).eval().requires_grad_(False)
        self.register_buffer("step", torch.zeros((), dtype=torch.long))
        self.register_buffer("num_updates", torch.zeros((), dtype=torch.long))

    def xǁEMAǁ__init____mutmut_16(
        self,
        model: nn.Module,
        decay: float = 0.999,
        update_every: int = 10,
        update_after_step: int = 0,
        power: float = 2.0 / 3.0,
    ):
        super().__init__()
        if not 0.0 <= decay < 1.0:
            raise ValueError(f"EMA decay must be in [0, 1), got {decay}")
        if update_every < 1:
            raise ValueError(f"EMA update_every must be >= 1, got {update_every}")
        self.decay = decay
        self.update_every = update_every
        self.update_after_step = update_after_step
        self.power = None
        self.model = copy.deepcopy(model).eval().requires_grad_(False)
        self.register_buffer("step", torch.zeros((), dtype=torch.long))
        self.register_buffer("num_updates", torch.zeros((), dtype=torch.long))

    def xǁEMAǁ__init____mutmut_17(
        self,
        model: nn.Module,
        decay: float = 0.999,
        update_every: int = 10,
        update_after_step: int = 0,
        power: float = 2.0 / 3.0,
    ):
        super().__init__()
        if not 0.0 <= decay < 1.0:
            raise ValueError(f"EMA decay must be in [0, 1), got {decay}")
        if update_every < 1:
            raise ValueError(f"EMA update_every must be >= 1, got {update_every}")
        self.decay = decay
        self.update_every = update_every
        self.update_after_step = update_after_step
        self.power = power
        self.model = None
        self.register_buffer("step", torch.zeros((), dtype=torch.long))
        self.register_buffer("num_updates", torch.zeros((), dtype=torch.long))

    def xǁEMAǁ__init____mutmut_18(
        self,
        model: nn.Module,
        decay: float = 0.999,
        update_every: int = 10,
        update_after_step: int = 0,
        power: float = 2.0 / 3.0,
    ):
        super().__init__()
        if not 0.0 <= decay < 1.0:
            raise ValueError(f"EMA decay must be in [0, 1), got {decay}")
        if update_every < 1:
            raise ValueError(f"EMA update_every must be >= 1, got {update_every}")
        self.decay = decay
        self.update_every = update_every
        self.update_after_step = update_after_step
        self.power = power
        self.model = copy.deepcopy(model).eval().requires_grad_(None)
        self.register_buffer("step", torch.zeros((), dtype=torch.long))
        self.register_buffer("num_updates", torch.zeros((), dtype=torch.long))

    def xǁEMAǁ__init____mutmut_19(
        self,
        model: nn.Module,
        decay: float = 0.999,
        update_every: int = 10,
        update_after_step: int = 0,
        power: float = 2.0 / 3.0,
    ):
        super().__init__()
        if not 0.0 <= decay < 1.0:
            raise ValueError(f"EMA decay must be in [0, 1), got {decay}")
        if update_every < 1:
            raise ValueError(f"EMA update_every must be >= 1, got {update_every}")
        self.decay = decay
        self.update_every = update_every
        self.update_after_step = update_after_step
        self.power = power
        self.model = copy.deepcopy(None).eval().requires_grad_(False)
        self.register_buffer("step", torch.zeros((), dtype=torch.long))
        self.register_buffer("num_updates", torch.zeros((), dtype=torch.long))

    def xǁEMAǁ__init____mutmut_20(
        self,
        model: nn.Module,
        decay: float = 0.999,
        update_every: int = 10,
        update_after_step: int = 0,
        power: float = 2.0 / 3.0,
    ):
        super().__init__()
        if not 0.0 <= decay < 1.0:
            raise ValueError(f"EMA decay must be in [0, 1), got {decay}")
        if update_every < 1:
            raise ValueError(f"EMA update_every must be >= 1, got {update_every}")
        self.decay = decay
        self.update_every = update_every
        self.update_after_step = update_after_step
        self.power = power
        self.model = copy.copy(model).eval().requires_grad_(False)
        self.register_buffer("step", torch.zeros((), dtype=torch.long))
        self.register_buffer("num_updates", torch.zeros((), dtype=torch.long))

    def xǁEMAǁ__init____mutmut_21(
        self,
        model: nn.Module,
        decay: float = 0.999,
        update_every: int = 10,
        update_after_step: int = 0,
        power: float = 2.0 / 3.0,
    ):
        super().__init__()
        if not 0.0 <= decay < 1.0:
            raise ValueError(f"EMA decay must be in [0, 1), got {decay}")
        if update_every < 1:
            raise ValueError(f"EMA update_every must be >= 1, got {update_every}")
        self.decay = decay
        self.update_every = update_every
        self.update_after_step = update_after_step
        self.power = power
        self.model = copy.deepcopy(model).eval().requires_grad_(True)
        self.register_buffer("step", torch.zeros((), dtype=torch.long))
        self.register_buffer("num_updates", torch.zeros((), dtype=torch.long))

    def xǁEMAǁ__init____mutmut_22(
        self,
        model: nn.Module,
        decay: float = 0.999,
        update_every: int = 10,
        update_after_step: int = 0,
        power: float = 2.0 / 3.0,
    ):
        super().__init__()
        if not 0.0 <= decay < 1.0:
            raise ValueError(f"EMA decay must be in [0, 1), got {decay}")
        if update_every < 1:
            raise ValueError(f"EMA update_every must be >= 1, got {update_every}")
        self.decay = decay
        self.update_every = update_every
        self.update_after_step = update_after_step
        self.power = power
        self.model = copy.deepcopy(model).eval().requires_grad_(False)
        self.register_buffer(None, torch.zeros((), dtype=torch.long))
        self.register_buffer("num_updates", torch.zeros((), dtype=torch.long))

    def xǁEMAǁ__init____mutmut_23(
        self,
        model: nn.Module,
        decay: float = 0.999,
        update_every: int = 10,
        update_after_step: int = 0,
        power: float = 2.0 / 3.0,
    ):
        super().__init__()
        if not 0.0 <= decay < 1.0:
            raise ValueError(f"EMA decay must be in [0, 1), got {decay}")
        if update_every < 1:
            raise ValueError(f"EMA update_every must be >= 1, got {update_every}")
        self.decay = decay
        self.update_every = update_every
        self.update_after_step = update_after_step
        self.power = power
        self.model = copy.deepcopy(model).eval().requires_grad_(False)
        self.register_buffer("step", None)
        self.register_buffer("num_updates", torch.zeros((), dtype=torch.long))

    def xǁEMAǁ__init____mutmut_24(
        self,
        model: nn.Module,
        decay: float = 0.999,
        update_every: int = 10,
        update_after_step: int = 0,
        power: float = 2.0 / 3.0,
    ):
        super().__init__()
        if not 0.0 <= decay < 1.0:
            raise ValueError(f"EMA decay must be in [0, 1), got {decay}")
        if update_every < 1:
            raise ValueError(f"EMA update_every must be >= 1, got {update_every}")
        self.decay = decay
        self.update_every = update_every
        self.update_after_step = update_after_step
        self.power = power
        self.model = copy.deepcopy(model).eval().requires_grad_(False)
        self.register_buffer(torch.zeros((), dtype=torch.long))
        self.register_buffer("num_updates", torch.zeros((), dtype=torch.long))

    def xǁEMAǁ__init____mutmut_25(
        self,
        model: nn.Module,
        decay: float = 0.999,
        update_every: int = 10,
        update_after_step: int = 0,
        power: float = 2.0 / 3.0,
    ):
        super().__init__()
        if not 0.0 <= decay < 1.0:
            raise ValueError(f"EMA decay must be in [0, 1), got {decay}")
        if update_every < 1:
            raise ValueError(f"EMA update_every must be >= 1, got {update_every}")
        self.decay = decay
        self.update_every = update_every
        self.update_after_step = update_after_step
        self.power = power
        self.model = copy.deepcopy(model).eval().requires_grad_(False)
        self.register_buffer("step", )
        self.register_buffer("num_updates", torch.zeros((), dtype=torch.long))

    def xǁEMAǁ__init____mutmut_26(
        self,
        model: nn.Module,
        decay: float = 0.999,
        update_every: int = 10,
        update_after_step: int = 0,
        power: float = 2.0 / 3.0,
    ):
        super().__init__()
        if not 0.0 <= decay < 1.0:
            raise ValueError(f"EMA decay must be in [0, 1), got {decay}")
        if update_every < 1:
            raise ValueError(f"EMA update_every must be >= 1, got {update_every}")
        self.decay = decay
        self.update_every = update_every
        self.update_after_step = update_after_step
        self.power = power
        self.model = copy.deepcopy(model).eval().requires_grad_(False)
        self.register_buffer("XXstepXX", torch.zeros((), dtype=torch.long))
        self.register_buffer("num_updates", torch.zeros((), dtype=torch.long))

    def xǁEMAǁ__init____mutmut_27(
        self,
        model: nn.Module,
        decay: float = 0.999,
        update_every: int = 10,
        update_after_step: int = 0,
        power: float = 2.0 / 3.0,
    ):
        super().__init__()
        if not 0.0 <= decay < 1.0:
            raise ValueError(f"EMA decay must be in [0, 1), got {decay}")
        if update_every < 1:
            raise ValueError(f"EMA update_every must be >= 1, got {update_every}")
        self.decay = decay
        self.update_every = update_every
        self.update_after_step = update_after_step
        self.power = power
        self.model = copy.deepcopy(model).eval().requires_grad_(False)
        self.register_buffer("STEP", torch.zeros((), dtype=torch.long))
        self.register_buffer("num_updates", torch.zeros((), dtype=torch.long))

    def xǁEMAǁ__init____mutmut_28(
        self,
        model: nn.Module,
        decay: float = 0.999,
        update_every: int = 10,
        update_after_step: int = 0,
        power: float = 2.0 / 3.0,
    ):
        super().__init__()
        if not 0.0 <= decay < 1.0:
            raise ValueError(f"EMA decay must be in [0, 1), got {decay}")
        if update_every < 1:
            raise ValueError(f"EMA update_every must be >= 1, got {update_every}")
        self.decay = decay
        self.update_every = update_every
        self.update_after_step = update_after_step
        self.power = power
        self.model = copy.deepcopy(model).eval().requires_grad_(False)
        self.register_buffer("step", torch.zeros(None, dtype=torch.long))
        self.register_buffer("num_updates", torch.zeros((), dtype=torch.long))

    def xǁEMAǁ__init____mutmut_29(
        self,
        model: nn.Module,
        decay: float = 0.999,
        update_every: int = 10,
        update_after_step: int = 0,
        power: float = 2.0 / 3.0,
    ):
        super().__init__()
        if not 0.0 <= decay < 1.0:
            raise ValueError(f"EMA decay must be in [0, 1), got {decay}")
        if update_every < 1:
            raise ValueError(f"EMA update_every must be >= 1, got {update_every}")
        self.decay = decay
        self.update_every = update_every
        self.update_after_step = update_after_step
        self.power = power
        self.model = copy.deepcopy(model).eval().requires_grad_(False)
        self.register_buffer("step", torch.zeros((), dtype=None))
        self.register_buffer("num_updates", torch.zeros((), dtype=torch.long))

    def xǁEMAǁ__init____mutmut_30(
        self,
        model: nn.Module,
        decay: float = 0.999,
        update_every: int = 10,
        update_after_step: int = 0,
        power: float = 2.0 / 3.0,
    ):
        super().__init__()
        if not 0.0 <= decay < 1.0:
            raise ValueError(f"EMA decay must be in [0, 1), got {decay}")
        if update_every < 1:
            raise ValueError(f"EMA update_every must be >= 1, got {update_every}")
        self.decay = decay
        self.update_every = update_every
        self.update_after_step = update_after_step
        self.power = power
        self.model = copy.deepcopy(model).eval().requires_grad_(False)
        self.register_buffer("step", torch.zeros(dtype=torch.long))
        self.register_buffer("num_updates", torch.zeros((), dtype=torch.long))

    def xǁEMAǁ__init____mutmut_31(
        self,
        model: nn.Module,
        decay: float = 0.999,
        update_every: int = 10,
        update_after_step: int = 0,
        power: float = 2.0 / 3.0,
    ):
        super().__init__()
        if not 0.0 <= decay < 1.0:
            raise ValueError(f"EMA decay must be in [0, 1), got {decay}")
        if update_every < 1:
            raise ValueError(f"EMA update_every must be >= 1, got {update_every}")
        self.decay = decay
        self.update_every = update_every
        self.update_after_step = update_after_step
        self.power = power
        self.model = copy.deepcopy(model).eval().requires_grad_(False)
        self.register_buffer("step", torch.zeros((), ))
        self.register_buffer("num_updates", torch.zeros((), dtype=torch.long))

    def xǁEMAǁ__init____mutmut_32(
        self,
        model: nn.Module,
        decay: float = 0.999,
        update_every: int = 10,
        update_after_step: int = 0,
        power: float = 2.0 / 3.0,
    ):
        super().__init__()
        if not 0.0 <= decay < 1.0:
            raise ValueError(f"EMA decay must be in [0, 1), got {decay}")
        if update_every < 1:
            raise ValueError(f"EMA update_every must be >= 1, got {update_every}")
        self.decay = decay
        self.update_every = update_every
        self.update_after_step = update_after_step
        self.power = power
        self.model = copy.deepcopy(model).eval().requires_grad_(False)
        self.register_buffer("step", torch.zeros((), dtype=torch.long))
        self.register_buffer(None, torch.zeros((), dtype=torch.long))

    def xǁEMAǁ__init____mutmut_33(
        self,
        model: nn.Module,
        decay: float = 0.999,
        update_every: int = 10,
        update_after_step: int = 0,
        power: float = 2.0 / 3.0,
    ):
        super().__init__()
        if not 0.0 <= decay < 1.0:
            raise ValueError(f"EMA decay must be in [0, 1), got {decay}")
        if update_every < 1:
            raise ValueError(f"EMA update_every must be >= 1, got {update_every}")
        self.decay = decay
        self.update_every = update_every
        self.update_after_step = update_after_step
        self.power = power
        self.model = copy.deepcopy(model).eval().requires_grad_(False)
        self.register_buffer("step", torch.zeros((), dtype=torch.long))
        self.register_buffer("num_updates", None)

    def xǁEMAǁ__init____mutmut_34(
        self,
        model: nn.Module,
        decay: float = 0.999,
        update_every: int = 10,
        update_after_step: int = 0,
        power: float = 2.0 / 3.0,
    ):
        super().__init__()
        if not 0.0 <= decay < 1.0:
            raise ValueError(f"EMA decay must be in [0, 1), got {decay}")
        if update_every < 1:
            raise ValueError(f"EMA update_every must be >= 1, got {update_every}")
        self.decay = decay
        self.update_every = update_every
        self.update_after_step = update_after_step
        self.power = power
        self.model = copy.deepcopy(model).eval().requires_grad_(False)
        self.register_buffer("step", torch.zeros((), dtype=torch.long))
        self.register_buffer(torch.zeros((), dtype=torch.long))

    def xǁEMAǁ__init____mutmut_35(
        self,
        model: nn.Module,
        decay: float = 0.999,
        update_every: int = 10,
        update_after_step: int = 0,
        power: float = 2.0 / 3.0,
    ):
        super().__init__()
        if not 0.0 <= decay < 1.0:
            raise ValueError(f"EMA decay must be in [0, 1), got {decay}")
        if update_every < 1:
            raise ValueError(f"EMA update_every must be >= 1, got {update_every}")
        self.decay = decay
        self.update_every = update_every
        self.update_after_step = update_after_step
        self.power = power
        self.model = copy.deepcopy(model).eval().requires_grad_(False)
        self.register_buffer("step", torch.zeros((), dtype=torch.long))
        self.register_buffer("num_updates", )

    def xǁEMAǁ__init____mutmut_36(
        self,
        model: nn.Module,
        decay: float = 0.999,
        update_every: int = 10,
        update_after_step: int = 0,
        power: float = 2.0 / 3.0,
    ):
        super().__init__()
        if not 0.0 <= decay < 1.0:
            raise ValueError(f"EMA decay must be in [0, 1), got {decay}")
        if update_every < 1:
            raise ValueError(f"EMA update_every must be >= 1, got {update_every}")
        self.decay = decay
        self.update_every = update_every
        self.update_after_step = update_after_step
        self.power = power
        self.model = copy.deepcopy(model).eval().requires_grad_(False)
        self.register_buffer("step", torch.zeros((), dtype=torch.long))
        self.register_buffer("XXnum_updatesXX", torch.zeros((), dtype=torch.long))

    def xǁEMAǁ__init____mutmut_37(
        self,
        model: nn.Module,
        decay: float = 0.999,
        update_every: int = 10,
        update_after_step: int = 0,
        power: float = 2.0 / 3.0,
    ):
        super().__init__()
        if not 0.0 <= decay < 1.0:
            raise ValueError(f"EMA decay must be in [0, 1), got {decay}")
        if update_every < 1:
            raise ValueError(f"EMA update_every must be >= 1, got {update_every}")
        self.decay = decay
        self.update_every = update_every
        self.update_after_step = update_after_step
        self.power = power
        self.model = copy.deepcopy(model).eval().requires_grad_(False)
        self.register_buffer("step", torch.zeros((), dtype=torch.long))
        self.register_buffer("NUM_UPDATES", torch.zeros((), dtype=torch.long))

    def xǁEMAǁ__init____mutmut_38(
        self,
        model: nn.Module,
        decay: float = 0.999,
        update_every: int = 10,
        update_after_step: int = 0,
        power: float = 2.0 / 3.0,
    ):
        super().__init__()
        if not 0.0 <= decay < 1.0:
            raise ValueError(f"EMA decay must be in [0, 1), got {decay}")
        if update_every < 1:
            raise ValueError(f"EMA update_every must be >= 1, got {update_every}")
        self.decay = decay
        self.update_every = update_every
        self.update_after_step = update_after_step
        self.power = power
        self.model = copy.deepcopy(model).eval().requires_grad_(False)
        self.register_buffer("step", torch.zeros((), dtype=torch.long))
        self.register_buffer("num_updates", torch.zeros(None, dtype=torch.long))

    def xǁEMAǁ__init____mutmut_39(
        self,
        model: nn.Module,
        decay: float = 0.999,
        update_every: int = 10,
        update_after_step: int = 0,
        power: float = 2.0 / 3.0,
    ):
        super().__init__()
        if not 0.0 <= decay < 1.0:
            raise ValueError(f"EMA decay must be in [0, 1), got {decay}")
        if update_every < 1:
            raise ValueError(f"EMA update_every must be >= 1, got {update_every}")
        self.decay = decay
        self.update_every = update_every
        self.update_after_step = update_after_step
        self.power = power
        self.model = copy.deepcopy(model).eval().requires_grad_(False)
        self.register_buffer("step", torch.zeros((), dtype=torch.long))
        self.register_buffer("num_updates", torch.zeros((), dtype=None))

    def xǁEMAǁ__init____mutmut_40(
        self,
        model: nn.Module,
        decay: float = 0.999,
        update_every: int = 10,
        update_after_step: int = 0,
        power: float = 2.0 / 3.0,
    ):
        super().__init__()
        if not 0.0 <= decay < 1.0:
            raise ValueError(f"EMA decay must be in [0, 1), got {decay}")
        if update_every < 1:
            raise ValueError(f"EMA update_every must be >= 1, got {update_every}")
        self.decay = decay
        self.update_every = update_every
        self.update_after_step = update_after_step
        self.power = power
        self.model = copy.deepcopy(model).eval().requires_grad_(False)
        self.register_buffer("step", torch.zeros((), dtype=torch.long))
        self.register_buffer("num_updates", torch.zeros(dtype=torch.long))

    def xǁEMAǁ__init____mutmut_41(
        self,
        model: nn.Module,
        decay: float = 0.999,
        update_every: int = 10,
        update_after_step: int = 0,
        power: float = 2.0 / 3.0,
    ):
        super().__init__()
        if not 0.0 <= decay < 1.0:
            raise ValueError(f"EMA decay must be in [0, 1), got {decay}")
        if update_every < 1:
            raise ValueError(f"EMA update_every must be >= 1, got {update_every}")
        self.decay = decay
        self.update_every = update_every
        self.update_after_step = update_after_step
        self.power = power
        self.model = copy.deepcopy(model).eval().requires_grad_(False)
        self.register_buffer("step", torch.zeros((), dtype=torch.long))
        self.register_buffer("num_updates", torch.zeros((), ))

    @_mutmut_mutated(mutants_xǁEMAǁcurrent_decay__mutmut)
    def current_decay(self) -> float:
        n = int(self.num_updates)
        return min(self.decay, 1.0 - (1.0 + n) ** -self.power)

    def xǁEMAǁcurrent_decay__mutmut_orig(self) -> float:
        n = int(self.num_updates)
        return min(self.decay, 1.0 - (1.0 + n) ** -self.power)

    def xǁEMAǁcurrent_decay__mutmut_1(self) -> float:
        n = None
        return min(self.decay, 1.0 - (1.0 + n) ** -self.power)

    def xǁEMAǁcurrent_decay__mutmut_2(self) -> float:
        n = int(None)
        return min(self.decay, 1.0 - (1.0 + n) ** -self.power)

    def xǁEMAǁcurrent_decay__mutmut_3(self) -> float:
        n = int(self.num_updates)
        return min(None, 1.0 - (1.0 + n) ** -self.power)

    def xǁEMAǁcurrent_decay__mutmut_4(self) -> float:
        n = int(self.num_updates)
        return min(self.decay, None)

    def xǁEMAǁcurrent_decay__mutmut_5(self) -> float:
        n = int(self.num_updates)
        return min(1.0 - (1.0 + n) ** -self.power)

    def xǁEMAǁcurrent_decay__mutmut_6(self) -> float:
        n = int(self.num_updates)
        return min(self.decay, )

    def xǁEMAǁcurrent_decay__mutmut_7(self) -> float:
        n = int(self.num_updates)
        return min(self.decay, 1.0 + (1.0 + n) ** -self.power)

    def xǁEMAǁcurrent_decay__mutmut_8(self) -> float:
        n = int(self.num_updates)
        return min(self.decay, 2.0 - (1.0 + n) ** -self.power)

    def xǁEMAǁcurrent_decay__mutmut_9(self) -> float:
        n = int(self.num_updates)
        return min(self.decay, 1.0 - (1.0 + n) * -self.power)

    def xǁEMAǁcurrent_decay__mutmut_10(self) -> float:
        n = int(self.num_updates)
        return min(self.decay, 1.0 - (1.0 - n) ** -self.power)

    def xǁEMAǁcurrent_decay__mutmut_11(self) -> float:
        n = int(self.num_updates)
        return min(self.decay, 1.0 - (2.0 + n) ** -self.power)

    def xǁEMAǁcurrent_decay__mutmut_12(self) -> float:
        n = int(self.num_updates)
        return min(self.decay, 1.0 - (1.0 + n) ** +self.power)

    @_mutmut_mutated(mutants_xǁEMAǁtrain__mutmut)
    def train(self, mode: bool = True) -> EMA:
        """The averaged copy always stays in eval mode."""
        super().train(mode)
        self.model.eval()
        return self

    def xǁEMAǁtrain__mutmut_orig(self, mode: bool = True) -> EMA:
        """The averaged copy always stays in eval mode."""
        super().train(mode)
        self.model.eval()
        return self

    def xǁEMAǁtrain__mutmut_1(self, mode: bool = False) -> EMA:
        """The averaged copy always stays in eval mode."""
        super().train(mode)
        self.model.eval()
        return self

    def xǁEMAǁtrain__mutmut_2(self, mode: bool = True) -> EMA:
        """The averaged copy always stays in eval mode."""
        super().train(None)
        self.model.eval()
        return self

    @torch.no_grad()
    def update(self, model: nn.Module) -> None:
        """Call once per optimiser step with the online model."""
        self.step += 1
        step = int(self.step)
        if step <= self.update_after_step:
            self.model.load_state_dict(model.state_dict())
            return
        if step % self.update_every:
            return
        decay = self.current_decay()
        for ema_p, p in zip(self.model.parameters(), model.parameters(), strict=True):
            ema_p.lerp_(p.detach().to(ema_p.dtype), 1.0 - decay)
        for ema_b, b in zip(self.model.buffers(), model.buffers(), strict=True):
            ema_b.copy_(b)
        self.num_updates += 1

    @torch.no_grad()
    def copy_to(self, model: nn.Module) -> None:
        """Load the averaged weights into `model`."""
        model.load_state_dict(self.model.state_dict())

mutants_xǁEMAǁ__init____mutmut['_mutmut_orig'] = EMA.xǁEMAǁ__init____mutmut_orig # type: ignore # mutmut generated
mutants_xǁEMAǁ__init____mutmut['xǁEMAǁ__init____mutmut_1'] = EMA.xǁEMAǁ__init____mutmut_1 # type: ignore # mutmut generated
mutants_xǁEMAǁ__init____mutmut['xǁEMAǁ__init____mutmut_2'] = EMA.xǁEMAǁ__init____mutmut_2 # type: ignore # mutmut generated
mutants_xǁEMAǁ__init____mutmut['xǁEMAǁ__init____mutmut_3'] = EMA.xǁEMAǁ__init____mutmut_3 # type: ignore # mutmut generated
mutants_xǁEMAǁ__init____mutmut['xǁEMAǁ__init____mutmut_4'] = EMA.xǁEMAǁ__init____mutmut_4 # type: ignore # mutmut generated
mutants_xǁEMAǁ__init____mutmut['xǁEMAǁ__init____mutmut_5'] = EMA.xǁEMAǁ__init____mutmut_5 # type: ignore # mutmut generated
mutants_xǁEMAǁ__init____mutmut['xǁEMAǁ__init____mutmut_6'] = EMA.xǁEMAǁ__init____mutmut_6 # type: ignore # mutmut generated
mutants_xǁEMAǁ__init____mutmut['xǁEMAǁ__init____mutmut_7'] = EMA.xǁEMAǁ__init____mutmut_7 # type: ignore # mutmut generated
mutants_xǁEMAǁ__init____mutmut['xǁEMAǁ__init____mutmut_8'] = EMA.xǁEMAǁ__init____mutmut_8 # type: ignore # mutmut generated
mutants_xǁEMAǁ__init____mutmut['xǁEMAǁ__init____mutmut_9'] = EMA.xǁEMAǁ__init____mutmut_9 # type: ignore # mutmut generated
mutants_xǁEMAǁ__init____mutmut['xǁEMAǁ__init____mutmut_10'] = EMA.xǁEMAǁ__init____mutmut_10 # type: ignore # mutmut generated
mutants_xǁEMAǁ__init____mutmut['xǁEMAǁ__init____mutmut_11'] = EMA.xǁEMAǁ__init____mutmut_11 # type: ignore # mutmut generated
mutants_xǁEMAǁ__init____mutmut['xǁEMAǁ__init____mutmut_12'] = EMA.xǁEMAǁ__init____mutmut_12 # type: ignore # mutmut generated
mutants_xǁEMAǁ__init____mutmut['xǁEMAǁ__init____mutmut_13'] = EMA.xǁEMAǁ__init____mutmut_13 # type: ignore # mutmut generated
mutants_xǁEMAǁ__init____mutmut['xǁEMAǁ__init____mutmut_14'] = EMA.xǁEMAǁ__init____mutmut_14 # type: ignore # mutmut generated
mutants_xǁEMAǁ__init____mutmut['xǁEMAǁ__init____mutmut_15'] = EMA.xǁEMAǁ__init____mutmut_15 # type: ignore # mutmut generated
mutants_xǁEMAǁ__init____mutmut['xǁEMAǁ__init____mutmut_16'] = EMA.xǁEMAǁ__init____mutmut_16 # type: ignore # mutmut generated
mutants_xǁEMAǁ__init____mutmut['xǁEMAǁ__init____mutmut_17'] = EMA.xǁEMAǁ__init____mutmut_17 # type: ignore # mutmut generated
mutants_xǁEMAǁ__init____mutmut['xǁEMAǁ__init____mutmut_18'] = EMA.xǁEMAǁ__init____mutmut_18 # type: ignore # mutmut generated
mutants_xǁEMAǁ__init____mutmut['xǁEMAǁ__init____mutmut_19'] = EMA.xǁEMAǁ__init____mutmut_19 # type: ignore # mutmut generated
mutants_xǁEMAǁ__init____mutmut['xǁEMAǁ__init____mutmut_20'] = EMA.xǁEMAǁ__init____mutmut_20 # type: ignore # mutmut generated
mutants_xǁEMAǁ__init____mutmut['xǁEMAǁ__init____mutmut_21'] = EMA.xǁEMAǁ__init____mutmut_21 # type: ignore # mutmut generated
mutants_xǁEMAǁ__init____mutmut['xǁEMAǁ__init____mutmut_22'] = EMA.xǁEMAǁ__init____mutmut_22 # type: ignore # mutmut generated
mutants_xǁEMAǁ__init____mutmut['xǁEMAǁ__init____mutmut_23'] = EMA.xǁEMAǁ__init____mutmut_23 # type: ignore # mutmut generated
mutants_xǁEMAǁ__init____mutmut['xǁEMAǁ__init____mutmut_24'] = EMA.xǁEMAǁ__init____mutmut_24 # type: ignore # mutmut generated
mutants_xǁEMAǁ__init____mutmut['xǁEMAǁ__init____mutmut_25'] = EMA.xǁEMAǁ__init____mutmut_25 # type: ignore # mutmut generated
mutants_xǁEMAǁ__init____mutmut['xǁEMAǁ__init____mutmut_26'] = EMA.xǁEMAǁ__init____mutmut_26 # type: ignore # mutmut generated
mutants_xǁEMAǁ__init____mutmut['xǁEMAǁ__init____mutmut_27'] = EMA.xǁEMAǁ__init____mutmut_27 # type: ignore # mutmut generated
mutants_xǁEMAǁ__init____mutmut['xǁEMAǁ__init____mutmut_28'] = EMA.xǁEMAǁ__init____mutmut_28 # type: ignore # mutmut generated
mutants_xǁEMAǁ__init____mutmut['xǁEMAǁ__init____mutmut_29'] = EMA.xǁEMAǁ__init____mutmut_29 # type: ignore # mutmut generated
mutants_xǁEMAǁ__init____mutmut['xǁEMAǁ__init____mutmut_30'] = EMA.xǁEMAǁ__init____mutmut_30 # type: ignore # mutmut generated
mutants_xǁEMAǁ__init____mutmut['xǁEMAǁ__init____mutmut_31'] = EMA.xǁEMAǁ__init____mutmut_31 # type: ignore # mutmut generated
mutants_xǁEMAǁ__init____mutmut['xǁEMAǁ__init____mutmut_32'] = EMA.xǁEMAǁ__init____mutmut_32 # type: ignore # mutmut generated
mutants_xǁEMAǁ__init____mutmut['xǁEMAǁ__init____mutmut_33'] = EMA.xǁEMAǁ__init____mutmut_33 # type: ignore # mutmut generated
mutants_xǁEMAǁ__init____mutmut['xǁEMAǁ__init____mutmut_34'] = EMA.xǁEMAǁ__init____mutmut_34 # type: ignore # mutmut generated
mutants_xǁEMAǁ__init____mutmut['xǁEMAǁ__init____mutmut_35'] = EMA.xǁEMAǁ__init____mutmut_35 # type: ignore # mutmut generated
mutants_xǁEMAǁ__init____mutmut['xǁEMAǁ__init____mutmut_36'] = EMA.xǁEMAǁ__init____mutmut_36 # type: ignore # mutmut generated
mutants_xǁEMAǁ__init____mutmut['xǁEMAǁ__init____mutmut_37'] = EMA.xǁEMAǁ__init____mutmut_37 # type: ignore # mutmut generated
mutants_xǁEMAǁ__init____mutmut['xǁEMAǁ__init____mutmut_38'] = EMA.xǁEMAǁ__init____mutmut_38 # type: ignore # mutmut generated
mutants_xǁEMAǁ__init____mutmut['xǁEMAǁ__init____mutmut_39'] = EMA.xǁEMAǁ__init____mutmut_39 # type: ignore # mutmut generated
mutants_xǁEMAǁ__init____mutmut['xǁEMAǁ__init____mutmut_40'] = EMA.xǁEMAǁ__init____mutmut_40 # type: ignore # mutmut generated
mutants_xǁEMAǁ__init____mutmut['xǁEMAǁ__init____mutmut_41'] = EMA.xǁEMAǁ__init____mutmut_41 # type: ignore # mutmut generated

mutants_xǁEMAǁcurrent_decay__mutmut['_mutmut_orig'] = EMA.xǁEMAǁcurrent_decay__mutmut_orig # type: ignore # mutmut generated
mutants_xǁEMAǁcurrent_decay__mutmut['xǁEMAǁcurrent_decay__mutmut_1'] = EMA.xǁEMAǁcurrent_decay__mutmut_1 # type: ignore # mutmut generated
mutants_xǁEMAǁcurrent_decay__mutmut['xǁEMAǁcurrent_decay__mutmut_2'] = EMA.xǁEMAǁcurrent_decay__mutmut_2 # type: ignore # mutmut generated
mutants_xǁEMAǁcurrent_decay__mutmut['xǁEMAǁcurrent_decay__mutmut_3'] = EMA.xǁEMAǁcurrent_decay__mutmut_3 # type: ignore # mutmut generated
mutants_xǁEMAǁcurrent_decay__mutmut['xǁEMAǁcurrent_decay__mutmut_4'] = EMA.xǁEMAǁcurrent_decay__mutmut_4 # type: ignore # mutmut generated
mutants_xǁEMAǁcurrent_decay__mutmut['xǁEMAǁcurrent_decay__mutmut_5'] = EMA.xǁEMAǁcurrent_decay__mutmut_5 # type: ignore # mutmut generated
mutants_xǁEMAǁcurrent_decay__mutmut['xǁEMAǁcurrent_decay__mutmut_6'] = EMA.xǁEMAǁcurrent_decay__mutmut_6 # type: ignore # mutmut generated
mutants_xǁEMAǁcurrent_decay__mutmut['xǁEMAǁcurrent_decay__mutmut_7'] = EMA.xǁEMAǁcurrent_decay__mutmut_7 # type: ignore # mutmut generated
mutants_xǁEMAǁcurrent_decay__mutmut['xǁEMAǁcurrent_decay__mutmut_8'] = EMA.xǁEMAǁcurrent_decay__mutmut_8 # type: ignore # mutmut generated
mutants_xǁEMAǁcurrent_decay__mutmut['xǁEMAǁcurrent_decay__mutmut_9'] = EMA.xǁEMAǁcurrent_decay__mutmut_9 # type: ignore # mutmut generated
mutants_xǁEMAǁcurrent_decay__mutmut['xǁEMAǁcurrent_decay__mutmut_10'] = EMA.xǁEMAǁcurrent_decay__mutmut_10 # type: ignore # mutmut generated
mutants_xǁEMAǁcurrent_decay__mutmut['xǁEMAǁcurrent_decay__mutmut_11'] = EMA.xǁEMAǁcurrent_decay__mutmut_11 # type: ignore # mutmut generated
mutants_xǁEMAǁcurrent_decay__mutmut['xǁEMAǁcurrent_decay__mutmut_12'] = EMA.xǁEMAǁcurrent_decay__mutmut_12 # type: ignore # mutmut generated

mutants_xǁEMAǁtrain__mutmut['_mutmut_orig'] = EMA.xǁEMAǁtrain__mutmut_orig # type: ignore # mutmut generated
mutants_xǁEMAǁtrain__mutmut['xǁEMAǁtrain__mutmut_1'] = EMA.xǁEMAǁtrain__mutmut_1 # type: ignore # mutmut generated
mutants_xǁEMAǁtrain__mutmut['xǁEMAǁtrain__mutmut_2'] = EMA.xǁEMAǁtrain__mutmut_2 # type: ignore # mutmut generated
