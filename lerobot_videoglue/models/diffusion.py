"""Gaussian diffusion around any denoiser: schedules, v/eps/x0 objectives, min-SNR loss, DDPM and DDIM sampling
with classifier-free guidance and K candidates per conditioning input, and an EMA of the weights.

Conventions (VDM, discrete time t = 0..N-1 with N = `num_train_timesteps`):
    alpha_t = sqrt(abar_t), sigma_t = sqrt(1 - abar_t), x_t = alpha_t * x0 + sigma_t * eps,
    SNR_t = alpha_t^2 / sigma_t^2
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


def check_sampling(sampler: str, steps: int, num_train_timesteps: int, prefix: str) -> None:
    """Refuse sampler settings that cannot mean what they say: 'ddpm' runs every one of the `num_train_timesteps`
    ancestral steps, so fewer `steps` need 'ddim'. `prefix` names the config fields in the message.

    Raises:
        ValueError: an unknown sampler, steps outside [1, num_train_timesteps], or 'ddpm' with fewer steps.
    """
    if sampler not in ("ddpm", "ddim"):
        raise ValueError(f"{prefix}sampler must be 'ddpm' or 'ddim', got {sampler!r}")
    if not 1 <= steps <= num_train_timesteps:
        raise ValueError(f"{prefix}sampling_steps must be in [1, diffusion.num_train_timesteps="
                         f"{num_train_timesteps}], got {steps}")
    if sampler == "ddpm" and steps != num_train_timesteps:
        raise ValueError(f"{prefix}sampler='ddpm' runs all {num_train_timesteps} steps; for "
                         f"{prefix}sampling_steps={steps} set {prefix}sampler=ddim")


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


def _expand(values: Tensor, like: Tensor) -> Tensor:
    """(B,) -> (B, 1, ..., 1) broadcastable against `like`."""
    return values.reshape(-1, *([1] * (like.ndim - 1)))


def _repeat_kwargs(kwargs: dict[str, Any], repeats: int) -> dict[str, Any]:
    """Repeat every tensor in `kwargs` `repeats` times along dim 0, row by row: (B, ...) -> (B * repeats, ...)."""
    return {k: v.repeat_interleave(repeats, dim=0) if isinstance(v, Tensor) else v for k, v in kwargs.items()}


def _double_kwargs(kwargs: dict[str, Any]) -> dict[str, Any]:
    """Stack two copies of the batch: (B, ...) -> (2B, ...), first half for the conditional pass."""
    return {k: torch.cat([v, v]) if isinstance(v, Tensor) else v for k, v in kwargs.items()}


class GaussianDiffusion(nn.Module):
    """Schedule buffers (not saved: they follow from the config) plus the loss and the samplers."""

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

    @property
    def num_timesteps(self) -> int:
        return self.config.num_train_timesteps

    def _alpha_sigma(self, t: Tensor) -> tuple[Tensor, Tensor]:
        """(B,) int timesteps -> (alpha_t, sigma_t), with t = -1 meaning clean data (alpha = 1, sigma = 0)."""
        clean = t < 0
        idx = t.clamp(min=0)
        alpha = torch.where(clean, torch.ones_like(self.alpha[idx]), self.alpha[idx])
        sigma = torch.where(clean, torch.zeros_like(self.sigma[idx]), self.sigma[idx])
        return alpha, sigma

    def q_sample(self, x0: Tensor, t: Tensor, noise: Tensor) -> Tensor:
        """x_t = alpha_t * x0 + sigma_t * eps for (B, ...) x0 and noise, (B,) int t."""
        alpha, sigma = self._alpha_sigma(t)
        return _expand(alpha, x0) * x0 + _expand(sigma, x0) * noise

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

    def ddim_timesteps(self, steps: int) -> list[tuple[int, int]]:
        """(t, t_next) pairs from N-1 down to -1 (clean), `steps` of them, on AVDC's grid linspace(-1, N-1, S+1)."""
        if not 1 <= steps <= self.num_timesteps:
            raise ValueError(f"steps must be in [1, num_train_timesteps={self.num_timesteps}], got {steps}")
        times = torch.linspace(-1, self.num_timesteps - 1, steps + 1).long().tolist()[::-1]
        return list(itertools.pairwise(times))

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


class EMA(nn.Module):
    """Exponential moving average of a model's weights; `ema.model` is the copy to sample with.

    Every `update_every` calls to `update`, p_ema <- d * p_ema + (1 - d) * p with the warm-up decay
    d = min(decay, 1 - (1 + n) ** -power), n = number of averaging updates so far (ema_pytorch's schedule,
    AVDC: decay 0.999 every 10 steps); the first `update_after_step` calls copy the weights instead.
    Buffers are copied. The copy is frozen and in eval mode; it is an `nn.Module` child, so it is saved.
    """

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

    def current_decay(self) -> float:
        n = int(self.num_updates)
        return min(self.decay, 1.0 - (1.0 + n) ** -self.power)

    def train(self, mode: bool = True) -> EMA:
        """The averaged copy always stays in eval mode."""
        super().train(mode)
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
