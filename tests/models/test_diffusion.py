"""Diffusion core: schedules, objectives and min-SNR weights, samplers with CFG and K candidates, EMA, and a tiny
video U-Net that overfits a fixed batch and is reproduced by DDIM-10 sampling."""

import math
import re

import diffusers
import pytest
import torch
from model_weights import randomize_weights
from torch import Tensor, nn

from lerobot_videoglue.models.diffusion import EMA, DiffusionConfig, GaussianDiffusion, check_sampling, make_betas
from lerobot_videoglue.models.video_unet import VideoUNet, VideoUNetConfig


class Oracle(nn.Module):
    """Knows the clean sample and answers the objective exactly for any x_t."""

    def __init__(self, diffusion: GaussianDiffusion, x0: Tensor):
        super().__init__()
        self.diffusion, self.x0 = diffusion, x0

    def forward(self, x_t: Tensor, t: Tensor, drop_cond: Tensor | None = None) -> Tensor:
        alpha, sigma = (v.view(-1, *[1] * (x_t.ndim - 1)) for v in self.diffusion._alpha_sigma(t))
        x0 = self.x0.repeat_interleave(x_t.shape[0] // self.x0.shape[0], dim=0)
        eps = (x_t - alpha * x0) / sigma
        return {"v": alpha * eps - sigma * x0, "eps": eps, "x0": x0}[self.diffusion.config.objective]


class CallCounter(nn.Module):
    def __init__(self, model: nn.Module):
        super().__init__()
        self.model, self.rows = model, []

    def forward(self, x_t: Tensor, t: Tensor, **kwargs: Tensor) -> Tensor:
        self.rows.append(x_t.shape[0])
        return self.model(x_t, t, **kwargs)


@pytest.mark.parametrize("schedule", ["cosine", "linear", "scaled_linear"])
def test_schedules_decrease_from_clean_to_noise(schedule: str) -> None:
    betas = make_betas(schedule, 100)
    abar = torch.cumprod(1 - betas, dim=0)
    assert betas.dtype == torch.float64 and ((betas > 0) & (betas <= 0.999)).all()
    assert (abar[1:] < abar[:-1]).all() and abar[0] > 0.99 and abar[-1] < 0.05


@pytest.mark.parametrize("objective", ["v", "eps", "x0"])
@pytest.mark.parametrize("sampler,eta", [("ddim", 0.0), ("ddim", 1.0), ("ddpm", 0.0)])
def test_samplers_return_the_data_under_an_exact_denoiser(objective: str, sampler: str, eta: float) -> None:
    diffusion = GaussianDiffusion(DiffusionConfig(objective=objective, num_train_timesteps=20))
    x0 = torch.rand(2, 3, 2, 4, 4) * 1.8 - 0.9
    out = diffusion.sample(Oracle(diffusion, x0), x0.shape, sampler=sampler, steps=5, eta=eta, num_samples=2)
    assert torch.allclose(out, x0.repeat_interleave(2, dim=0), atol=1e-4)


def test_min_snr_weighting_is_the_same_x0_error_weight_for_every_objective() -> None:
    """Each objective's weight turns its squared error into min(SNR, 5) * |x0_hat - x0|^2."""
    torch.manual_seed(0)
    x0, noise, delta = torch.randn(6, 3, 1, 4, 4), torch.randn(6, 3, 1, 4, 4), torch.randn(6, 3, 1, 4, 4) * 0.1
    t = torch.tensor([0, 5, 20, 50, 80, 99])
    losses = {}
    for objective in ("v", "eps", "x0"):
        diffusion = GaussianDiffusion(DiffusionConfig(objective=objective))
        oracle = Oracle(diffusion, x0 + delta)
        losses[objective] = diffusion.training_loss(oracle, x0, t=t, noise=noise)
    expected = (diffusion.snr[t].clamp(max=5) * delta.square().flatten(1).mean(dim=1)).mean()
    for objective, loss in losses.items():
        assert torch.allclose(loss, expected, rtol=1e-3), objective


def test_loss_mask_ignores_the_masked_out_elements() -> None:
    diffusion = GaussianDiffusion()
    x0 = torch.randn(2, 3, 4, 4, 4)
    wrong_in_late_frames = x0.clone()
    wrong_in_late_frames[:, :, 2:] += 1.0
    mask = torch.zeros(2, 1, 4, 1, 1)
    mask[:, :, :2] = 1
    oracle = Oracle(diffusion, wrong_in_late_frames)
    assert diffusion.training_loss(oracle, x0, mask=mask) < 1e-8
    assert diffusion.training_loss(oracle, x0) > 1e-3


def test_ddpm_runs_every_step_and_ddim_its_steps_with_cfg_batched_in_one_call() -> None:
    diffusion = GaussianDiffusion(DiffusionConfig(num_train_timesteps=30))
    x0 = torch.zeros(2, 3, 1, 4, 4)
    ddpm = CallCounter(Oracle(diffusion, x0))
    diffusion.sample(ddpm, x0.shape, sampler="ddpm", num_samples=4)
    assert ddpm.rows == [8] * 30
    ddim = CallCounter(Oracle(diffusion, x0))
    diffusion.sample(ddim, x0.shape, steps=10, num_samples=4, guidance_weight=2.0)
    assert ddim.rows == [16] * 10
    assert diffusion.ddim_timesteps(3) == [(29, 19), (19, 9), (9, -1)]


def _randomized_unet(frames: int = 2) -> VideoUNet:
    config = VideoUNetConfig.tiny(num_frames=frames, text_pooling="vector", cond_dim=8)
    return randomize_weights(VideoUNet(config).eval())


def test_k_samples_give_b_times_k_distinct_rows_equal_to_sequential_calls() -> None:
    model, diffusion = _randomized_unet(), GaussianDiffusion()
    b, k = 2, 3
    kwargs = {"cond_frame": torch.rand(b, 3, 8, 8) * 2 - 1, "text": torch.randn(b, 8)}
    noise = torch.randn(b * k, 3, 2, 8, 8, generator=torch.Generator().manual_seed(5))
    batched = diffusion.sample(model, (b, 3, 2, 8, 8), kwargs, steps=4, num_samples=k, noise=noise)
    assert batched.shape == (b * k, 3, 2, 8, 8)
    rows = batched.flatten(1)
    assert torch.cdist(rows, rows)[~torch.eye(b * k, dtype=torch.bool)].min() > 1e-2
    for row in range(b * k):
        single = {key: v[row // k : row // k + 1] for key, v in kwargs.items()}
        alone = diffusion.sample(model, (1, 3, 2, 8, 8), single, steps=4, noise=noise[row : row + 1])
        assert torch.allclose(alone[0], batched[row], atol=1e-4)


def test_the_text_condition_is_encoded_once_per_sampling_call_with_the_same_result() -> None:
    model = randomize_weights(VideoUNet(VideoUNetConfig.tiny(num_frames=1)).eval())
    calls = []
    model.cond_embed.perceiver.register_forward_hook(lambda module, args, out: calls.append(out.shape[0]))
    diffusion, b, k = GaussianDiffusion(), 2, 3
    kwargs = {
        "cond_frame": torch.rand(b, 3, 8, 8) * 2 - 1,
        "text": torch.randn(b, 5, 32),
        "text_mask": torch.tensor([[True] * 5, [True] * 3 + [False] * 2]),
    }
    noise = torch.randn(b * k, 3, 1, 8, 8, generator=torch.Generator().manual_seed(5))
    args = {"steps": 4, "num_samples": k, "noise": noise, "guidance_weight": 1.5}
    encoded_once = diffusion.sample(model, (b, 3, 1, 8, 8), kwargs, **args)
    assert calls == [b]
    every_step = diffusion.sample(CallCounter(model), (b, 3, 1, 8, 8), kwargs, **args)  # hides encode_condition
    assert calls == [b] + [2 * b * k] * 4
    assert torch.allclose(encoded_once, every_step, atol=1e-5)


def test_sampling_is_reproducible_under_a_generator() -> None:
    model, diffusion = _randomized_unet(1), GaussianDiffusion()
    kwargs = {"cond_frame": torch.zeros(1, 3, 8, 8), "text": torch.ones(1, 8)}
    draw = [
        diffusion.sample(
            model, (1, 3, 1, 8, 8), kwargs, eta=1.0, num_samples=2, generator=torch.Generator().manual_seed(s)
        )
        for s in (1, 1, 2)
    ]
    assert torch.equal(draw[0], draw[1]) and not torch.allclose(draw[0], draw[2])


def _video_batch() -> tuple[Tensor, dict[str, Tensor]]:
    """Two distinct 2-frame 8x8 RGB clips in [-0.8, 0.8], each with its own current frame and text vector."""
    xs = torch.linspace(-1, 1, 8)
    yy, xx = torch.meshgrid(xs, xs, indexing="ij")
    clips = []
    for b in range(2):
        frames = []
        for k in range(2):
            phase = 0.5 * k + 2 * b
            frames.append(
                torch.stack([torch.sin(3 * xx + phase), torch.cos(3 * yy - phase), torch.sin(2 * (xx + yy) + phase)])
            )
        clips.append(torch.stack(frames, dim=1) * 0.8)
    g = torch.Generator().manual_seed(0)
    cond = {"cond_frame": torch.rand(2, 3, 8, 8, generator=g) * 2 - 1, "text": torch.randn(2, 8, generator=g)}
    return torch.stack(clips), cond


def _fixed_eval_loss(model: nn.Module, diffusion: GaussianDiffusion, x0: Tensor, cond: dict[str, Tensor]) -> float:
    """Loss on a fixed grid of 10 noise levels with fixed noise, in eval mode (no condition dropout)."""
    t = torch.arange(0, 100, 10).repeat_interleave(x0.shape[0])
    reps = t.shape[0] // x0.shape[0]
    noise = torch.randn((t.shape[0], *x0.shape[1:]), generator=torch.Generator().manual_seed(1))
    tiled = {k: v.repeat(reps, *[1] * (v.ndim - 1)) for k, v in cond.items()}
    model.eval()
    with torch.no_grad():
        loss = diffusion.training_loss(model, x0.repeat(reps, 1, 1, 1, 1), tiled, t=t, noise=noise).item()
    model.train()
    return loss


@pytest.fixture(scope="module")
def overfitted() -> dict[str, object]:
    torch.manual_seed(0)
    config = VideoUNetConfig.tiny(
        num_frames=2, text_pooling="vector", cond_dim=8, channel_mult=(1, 2), attention_resolutions=(2,)
    )
    model, diffusion = VideoUNet(config), GaussianDiffusion()
    x0, cond = _video_batch()
    before = _fixed_eval_loss(model, diffusion, x0, cond)
    steps, reps = 300, 4
    batch = x0.repeat(reps, 1, 1, 1, 1)
    batch_cond = {k: v.repeat(reps, *[1] * (v.ndim - 1)) for k, v in cond.items()}
    optimizer = torch.optim.Adam(model.parameters(), lr=3e-3, foreach=True)
    schedule = torch.optim.lr_scheduler.OneCycleLR(optimizer, max_lr=3e-3, total_steps=steps, pct_start=0.1)
    for _ in range(steps):
        loss = diffusion.training_loss(model, batch, batch_cond)
        optimizer.zero_grad()
        loss.backward()
        optimizer.step()
        schedule.step()
    after = _fixed_eval_loss(model, diffusion, x0, cond)
    return {"model": model.eval(), "diffusion": diffusion, "x0": x0, "cond": cond, "before": before, "after": after}


@pytest.mark.slow
def test_tiny_unet_overfits_a_fixed_batch(overfitted: dict) -> None:
    assert overfitted["after"] < overfitted["before"] / 10


@pytest.mark.slow
def test_ddim10_from_the_overfitted_unet_reproduces_the_training_target(overfitted: dict) -> None:
    x0, diffusion = overfitted["x0"], overfitted["diffusion"]
    samples = diffusion.sample(
        overfitted["model"], x0.shape, overfitted["cond"], steps=10, generator=torch.Generator().manual_seed(3)
    )
    assert (samples - x0).square().mean() < 0.02
    assert (samples[[1, 0]] - x0).square().mean() > 0.2


@pytest.mark.slow
def test_cfg_weight_zero_equals_the_conditional_pass(overfitted: dict) -> None:
    x0, diffusion, model = overfitted["x0"], overfitted["diffusion"], overfitted["model"]
    noise = torch.randn((4, *x0.shape[1:]), generator=torch.Generator().manual_seed(4))
    run = {
        "model": model,
        "shape": x0.shape,
        "model_kwargs": overfitted["cond"],
        "steps": 10,
        "num_samples": 2,
        "noise": noise,
    }
    conditional = diffusion.sample(**run)
    assert torch.allclose(diffusion.sample(**run, guidance_weight=0.0), conditional, atol=1e-5)
    assert not torch.allclose(diffusion.sample(**run, guidance_weight=3.0), conditional, atol=1e-3)


def test_ema_warms_up_then_averages_every_n_steps() -> None:
    online = nn.Linear(2, 2)
    ema = EMA(online, decay=0.9, update_every=2)
    with torch.no_grad():
        online.weight.fill_(1.0)
    ema.update(online)
    assert not torch.equal(ema.model.weight, online.weight)
    ema.update(online)
    assert torch.equal(ema.model.weight, online.weight)
    with torch.no_grad():
        online.weight.fill_(3.0)
    ema.update(online)
    ema.update(online)
    decay = min(0.9, 1 - 2 ** (-2 / 3))
    assert torch.allclose(ema.model.weight, torch.full((2, 2), 1 + (1 - decay) * 2))
    assert math.isclose(ema.current_decay(), min(0.9, 1 - 3 ** (-2 / 3)))
    assert not ema.model.weight.requires_grad and not ema.train().model.training
    assert {"model.weight", "model.bias", "step", "num_updates"} == set(ema.state_dict())


# -- the maths, pinned against closed forms and diffusers' schedulers (an independent, well-kept implementation) --

PREDICTION_TYPE = {"eps": "epsilon", "v": "v_prediction", "x0": "sample"}
BETA_SCHEDULE = {"cosine": "squaredcos_cap_v2", "linear": "linear", "scaled_linear": "scaled_linear"}


class Smooth(nn.Module):
    """A fixed, non-trivial denoiser: its output depends on x_t and t, so every sampler step matters."""

    def forward(self, x_t: Tensor, t: Tensor, drop_cond: Tensor | None = None) -> Tensor:
        return 0.7 * torch.tanh(x_t) + 0.01 * t.float().view(-1, *[1] * (x_t.ndim - 1))


@pytest.mark.parametrize("schedule", ["cosine", "linear", "scaled_linear"])
def test_betas_match_diffusers_at_1000_steps_and_scale_with_n(schedule: str) -> None:
    reference = diffusers.DDPMScheduler(num_train_timesteps=1000, beta_schedule=BETA_SCHEDULE[schedule],
                                        beta_start=0.00085 if schedule == "scaled_linear" else 1e-4,
                                        beta_end=0.012 if schedule == "scaled_linear" else 0.02).betas
    assert torch.allclose(make_betas(schedule, 1000).float(), reference, atol=1e-7, rtol=1e-5)
    if schedule == "cosine":
        steps = torch.arange(101, dtype=torch.float64) / 100
        abar = torch.cos((steps + 0.008) / 1.008 * math.pi / 2) ** 2
        assert torch.allclose(make_betas("cosine", 100), (1 - abar[1:] / abar[:-1]).clamp(max=0.999))
    else:
        low, high = (0.00085, 0.012) if schedule == "scaled_linear" else (1e-4, 0.02)
        betas = make_betas(schedule, 100)
        assert math.isclose(betas[0], 10 * low, rel_tol=1e-9) and math.isclose(betas[-1], 10 * high, rel_tol=1e-9)


def test_ddpm_posterior_variance_matches_closed_form() -> None:
    """beta~_t = beta_t (1 - abar_{t-1}) / (1 - abar_t), and the posterior mean coefficients of DDPM's eq. 7."""
    diffusion = GaussianDiffusion(DiffusionConfig(num_train_timesteps=50))
    betas = make_betas("cosine", 50)
    abar = torch.cumprod(1 - betas, dim=0)
    prev = torch.cat([torch.ones(1, dtype=torch.float64), abar[:-1]])
    assert torch.allclose(diffusion.posterior_var.double(), betas * (1 - prev) / (1 - abar), rtol=1e-5)
    assert torch.allclose(diffusion.posterior_c0.double(), betas * prev.sqrt() / (1 - abar), rtol=1e-5)
    assert torch.allclose(diffusion.posterior_ct.double(), (1 - betas).sqrt() * (1 - prev) / (1 - abar), rtol=1e-5)
    reference = diffusers.DDPMScheduler(num_train_timesteps=50, beta_schedule="squaredcos_cap_v2")
    assert torch.allclose(diffusion.posterior_var[1:], torch.stack([reference._get_variance(t) for t in range(1, 50)]),
                          rtol=1e-4)
    assert diffusion.posterior_var[0] == 0


@pytest.mark.parametrize("objective", ["eps", "v", "x0"])
def test_ddpm_sampling_matches_diffusers_step_by_step(objective: str) -> None:
    n, shape = 20, (2, 3, 1, 4, 4)
    diffusion = GaussianDiffusion(DiffusionConfig(num_train_timesteps=n, objective=objective))
    ours = diffusion.sample(Smooth(), shape, sampler="ddpm", generator=torch.Generator().manual_seed(0))
    scheduler = diffusers.DDPMScheduler(num_train_timesteps=n, beta_schedule="squaredcos_cap_v2",
                                        prediction_type=PREDICTION_TYPE[objective], clip_sample=True)
    scheduler.set_timesteps(n)
    g = torch.Generator().manual_seed(0)
    x = torch.randn(shape, generator=g)
    for t in scheduler.timesteps:
        x = scheduler.step(Smooth()(x, torch.full((2,), int(t))), t, x, generator=g).prev_sample
    assert torch.allclose(ours, x, atol=1e-4)


@pytest.mark.parametrize("objective", ["eps", "v"])
@pytest.mark.parametrize("eta", [0.0, 0.6])
@pytest.mark.parametrize("clip", [True, False])
def test_ddim_sampling_matches_diffusers_step_by_step(objective: str, eta: float, clip: bool) -> None:
    """Our grid linspace(-1, N-1, S+1) is diffusers' 'trailing' spacing with the final step to abar = 1."""
    n, steps, shape = 40, 8, (2, 3, 1, 4, 4)
    diffusion = GaussianDiffusion(DiffusionConfig(num_train_timesteps=n, objective=objective, clip_sample=clip))
    ours = diffusion.sample(Smooth(), shape, steps=steps, eta=eta, generator=torch.Generator().manual_seed(1))
    scheduler = diffusers.DDIMScheduler(num_train_timesteps=n, beta_schedule="squaredcos_cap_v2",
                                        prediction_type=PREDICTION_TYPE[objective], clip_sample=clip,
                                        set_alpha_to_one=True, timestep_spacing="trailing")
    scheduler.set_timesteps(steps)
    assert [t for t, _ in diffusion.ddim_timesteps(steps)] == scheduler.timesteps.tolist()
    g = torch.Generator().manual_seed(1)
    x = torch.randn(shape, generator=g)
    for t in scheduler.timesteps:
        out = Smooth()(x, torch.full((2,), int(t)))
        x = scheduler.step(out, t, x, eta=eta, use_clipped_model_output=True, generator=g).prev_sample
    assert torch.allclose(ours, x, atol=1e-4)


def test_ddim_with_eta_one_matches_ddpm_variance() -> None:
    """DDIM's sigma at eta = 1 over every step is the DDPM posterior's: the two samplers draw the same path."""
    diffusion = GaussianDiffusion(DiffusionConfig(num_train_timesteps=25))
    shape = (2, 3, 1, 4, 4)
    ddpm = diffusion.sample(Smooth(), shape, sampler="ddpm", generator=torch.Generator().manual_seed(2))
    ddim = diffusion.sample(Smooth(), shape, steps=25, eta=1.0, generator=torch.Generator().manual_seed(2))
    assert torch.allclose(ddim, ddpm, atol=1e-4)
    ddim_half = diffusion.sample(Smooth(), shape, steps=25, eta=0.5, generator=torch.Generator().manual_seed(2))
    assert (ddim_half - ddpm).abs().max() > 1e-2


def test_guidance_combines_the_two_passes_as_one_plus_w_cond_minus_w_uncond() -> None:
    class TwoAnswers(nn.Module):
        def forward(self, x_t: Tensor, t: Tensor, drop_cond: Tensor | None = None) -> Tensor:
            return torch.where(drop_cond.view(-1, 1, 1, 1, 1), torch.full_like(x_t, -0.2), torch.full_like(x_t, 0.3))

    diffusion = GaussianDiffusion(DiffusionConfig(objective="x0", clip_sample=False))
    x_t, t = torch.zeros(2, 3, 1, 2, 2), torch.full((2,), 40)
    x0, eps = diffusion.predict_x0_eps(TwoAnswers(), x_t, t, {}, guidance_weight=2.0)
    assert torch.allclose(x0, torch.full_like(x0, 3 * 0.3 - 2 * -0.2))
    alpha, sigma = diffusion.alpha[40], diffusion.sigma[40]
    assert torch.allclose(eps, (x_t - alpha * x0) / sigma)


@pytest.mark.parametrize("objective", ["eps", "v", "x0"])
def test_training_target_is_the_objectives_closed_form(objective: str) -> None:
    """With the model answering the target exactly the loss is 0; the target is eps, v = alpha eps - sigma x0, or x0."""
    diffusion = GaussianDiffusion(DiffusionConfig(objective=objective, min_snr_gamma=None))
    g = torch.Generator().manual_seed(3)
    x0, noise = torch.randn(3, 2, 1, 4, 4, generator=g), torch.randn(3, 2, 1, 4, 4, generator=g)
    t = torch.tensor([0, 30, 99])
    alpha, sigma = (v.view(-1, 1, 1, 1, 1) for v in (diffusion.alpha[t], diffusion.sigma[t]))
    target = {"eps": noise, "v": alpha * noise - sigma * x0, "x0": x0}[objective]

    class Answer(nn.Module):
        def forward(self, x_t: Tensor, t_in: Tensor) -> Tensor:
            assert torch.allclose(x_t, alpha * x0 + sigma * noise)
            return target + 0.5

    loss = diffusion.training_loss(Answer(), x0, t=t, noise=noise)
    assert torch.isclose(loss, torch.tensor(0.25))


def test_clean_timestep_minus_one_is_the_data_itself() -> None:
    diffusion = GaussianDiffusion()
    x0, noise = torch.randn(2, 3), torch.randn(2, 3)
    assert torch.equal(diffusion.q_sample(x0, torch.tensor([-1, -1]), noise), x0)
    mixed = diffusion.q_sample(x0, torch.tensor([-1, 99]), noise)
    assert torch.equal(mixed[0], x0[0]) and not torch.allclose(mixed[1], x0[1])


def test_config_and_sampler_arguments_are_checked() -> None:
    for kwargs, message in [({"num_train_timesteps": 0}, "num_train_timesteps must be >= 1, got 0"),
                            ({"schedule": "cos"}, "schedule must be 'cosine'"),
                            ({"objective": "score"}, "objective must be 'v', 'eps' or 'x0', got 'score'"),
                            ({"min_snr_gamma": 0.0}, "min_snr_gamma must be > 0 or None, got 0.0"),
                            ({"clip_sample_range": 0.0}, "clip_sample_range must be > 0, got 0.0")]:
        with pytest.raises(ValueError, match=re.escape(message)):
            DiffusionConfig(**kwargs)
    diffusion = GaussianDiffusion(DiffusionConfig(num_train_timesteps=10))
    model = Smooth()
    with pytest.raises(ValueError, match=re.escape("steps must be in [1, num_train_timesteps=10], got 11")):
        diffusion.sample(model, (1, 2), steps=11)
    with pytest.raises(ValueError, match="num_samples must be >= 1, got 0"):
        diffusion.sample(model, (1, 2), num_samples=0)
    with pytest.raises(ValueError, match="sampler must be 'ddpm' or 'ddim', got 'plms'"):
        diffusion.sample(model, (1, 2), sampler="plms")
    with pytest.raises(ValueError, match=re.escape("noise must be (B*K, ...) = (2, 2), got (1, 2)")):
        diffusion.sample(model, (1, 2), num_samples=2, noise=torch.zeros(1, 2))


def test_q_sample_is_alpha_x0_plus_sigma_noise_and_the_schedule_buffers_are_not_saved() -> None:
    diffusion = GaussianDiffusion(DiffusionConfig(num_train_timesteps=30))
    g = torch.Generator().manual_seed(4)
    x0, noise, t = torch.randn(3, 2, 5, generator=g), torch.randn(3, 2, 5, generator=g), torch.tensor([0, 11, 29])
    abar = torch.cumprod(1 - make_betas("cosine", 30), dim=0)[t].float().view(-1, 1, 1)
    assert torch.allclose(diffusion.q_sample(x0, t, noise), abar.sqrt() * x0 + (1 - abar).sqrt() * noise, atol=1e-6)
    assert torch.equal(diffusion.betas, make_betas("cosine", 30).float())
    assert diffusion.state_dict() == {}


def test_per_sample_masked_error_is_averaged_over_that_samples_own_mask() -> None:
    diffusion = GaussianDiffusion(DiffusionConfig(objective="x0", min_snr_gamma=None))
    x0 = torch.zeros(2, 4)

    class Offset(nn.Module):
        def forward(self, x_t: Tensor, t: Tensor) -> Tensor:
            return torch.tensor([[1.0, 1.0, 3.0, 3.0], [2.0, 2.0, 2.0, 2.0]])

    mask = torch.tensor([[1.0, 1.0, 1.0, 0.0], [1.0, 0.0, 0.0, 0.0]])
    loss = diffusion.training_loss(Offset(), x0, mask=mask, t=torch.tensor([5, 5]))
    assert torch.isclose(loss, torch.tensor(((1 + 1 + 9) / 3 + 4 / 1) / 2))


def test_training_draws_every_timestep_including_zero() -> None:
    diffusion = GaussianDiffusion(DiffusionConfig(num_train_timesteps=4))
    seen: list[Tensor] = []

    class Record(nn.Module):
        def forward(self, x_t: Tensor, t: Tensor) -> Tensor:
            seen.append(t)
            return x_t

    torch.manual_seed(0)
    diffusion.training_loss(Record(), torch.zeros(256, 1))
    assert set(torch.cat(seen).tolist()) == {0, 1, 2, 3}


def test_non_tensor_conditioning_passes_through_sampling_unchanged() -> None:
    class Scaled(nn.Module):
        def forward(self, x_t: Tensor, t: Tensor, scale: float, drop_cond: Tensor | None = None) -> Tensor:
            return scale * torch.tanh(x_t)

    diffusion = GaussianDiffusion(DiffusionConfig(num_train_timesteps=10))
    out = diffusion.sample(Scaled(), (2, 3), {"scale": 0.5}, steps=2, num_samples=2, guidance_weight=1.0)
    assert out.shape == (4, 3)
    assert diffusion.training_loss(Scaled(), torch.zeros(2, 3), {"scale": 0.0}) > 0
    with pytest.raises(ValueError, match=re.escape("model output (2, 3) does not match x0 (2, 4)")):
        diffusion.training_loss(lambda x_t, t: torch.zeros(2, 3), torch.zeros(2, 4))


def test_clip_sample_argument_overrides_the_config() -> None:
    diffusion = GaussianDiffusion(DiffusionConfig(objective="x0", clip_sample=True))
    far = torch.full((1, 2), 3.0)
    oracle = Oracle(diffusion, far)
    x_t, t = diffusion.q_sample(far, torch.tensor([50]), torch.zeros(1, 2)), torch.tensor([50])
    clipped, _ = diffusion.predict_x0_eps(oracle, x_t, t, {})
    free, _ = diffusion.predict_x0_eps(oracle, x_t, t, {}, clip_sample=False)
    assert torch.equal(clipped, torch.ones(1, 2)) and torch.allclose(free, far)
    limited = GaussianDiffusion(DiffusionConfig(objective="x0", clip_sample_range=2.0))
    assert torch.equal(limited.predict_x0_eps(Oracle(limited, far), x_t, t, {})[0], torch.full((1, 2), 2.0))


def test_boundary_values_of_the_configs_are_accepted() -> None:
    for schedule in ("cosine", "linear", "scaled_linear"):
        DiffusionConfig(num_train_timesteps=1, schedule=schedule, min_snr_gamma=1.0)
    assert GaussianDiffusion(DiffusionConfig(num_train_timesteps=10)).ddim_timesteps(1) == [(9, -1)]
    with pytest.raises(ValueError, match=re.escape("schedule must be 'cosine', 'linear' or 'scaled_linear', got 'x'")):
        make_betas("x", 10)
    EMA(nn.Linear(1, 1), decay=0.0, update_every=1)
    for kwargs, message in [({"decay": 1.0}, "EMA decay must be in [0, 1), got 1.0"),
                            ({"decay": -0.1}, "EMA decay must be in [0, 1), got -0.1"),
                            ({"update_every": 0}, "EMA update_every must be >= 1, got 0")]:
        with pytest.raises(ValueError, match=re.escape(message)):
            EMA(nn.Linear(1, 1), **kwargs)


def test_ema_defaults_are_avdcs_and_its_counters_are_integers() -> None:
    ema = EMA(nn.Linear(1, 1))
    assert (ema.decay, ema.update_every, ema.update_after_step) == (0.999, 10, 0)
    assert ema.step.dtype == ema.num_updates.dtype == torch.long
    assert ema.train().training and not ema.model.training


class ExactGaussianDenoiser(nn.Module):
    """The optimal v-prediction for data x0 ~ N(mu, s^2) per pixel: E[x0 | x_t] = mu + alpha s^2 / (alpha^2 s^2 +
    sigma^2) (x_t - alpha mu), and v = (alpha x_t - x0) / sigma."""

    def __init__(self, diffusion: GaussianDiffusion, mu: float, s: float) -> None:
        super().__init__()
        self.diffusion, self.mu, self.s = diffusion, mu, s

    def forward(self, x: Tensor, t: Tensor, **kwargs: object) -> Tensor:
        alpha, sigma = (v.view(-1, *[1] * (x.dim() - 1)) for v in self.diffusion._alpha_sigma(t))
        x0 = self.mu + alpha * self.s**2 / (alpha**2 * self.s**2 + sigma**2) * (x - alpha * self.mu)
        return (alpha * x - x0) / sigma


def test_samplers_with_the_exact_denoiser_reach_the_data_distribution_and_ddim_sharpens_with_steps() -> None:
    """With the optimal denoiser, DDPM draws close to N(mu, s^2) (its posterior variance, exact for point-mass data,
    leaves Gaussian data a few percent narrow); deterministic DDIM keeps the mean at every step count and its spread
    grows towards s with more steps (few steps under-disperse: a mean-like, smooth sample). So samples of a trained
    model that get grainier with more DDIM steps show the model's own per-pixel variance, not a sampler that fails
    to converge."""
    mu, s = 0.3, 0.2
    diffusion = GaussianDiffusion(DiffusionConfig(clip_sample=False))
    model = ExactGaussianDenoiser(diffusion, mu, s)
    draw = torch.Generator().manual_seed(0)
    ddpm = diffusion.sample(model, (4000, 1, 4, 4), sampler="ddpm", generator=draw)
    assert abs(ddpm.mean().item() - mu) < 0.01 and abs(ddpm.std().item() - s) < 0.1 * s
    spreads = []
    for steps in (5, 10, 20, 50, 100):
        x = diffusion.sample(model, (4000, 1, 4, 4), steps=steps, generator=torch.Generator().manual_seed(0))
        assert abs(x.mean().item() - mu) < 0.01
        spreads.append(x.std().item())
    assert spreads == sorted(spreads) and spreads[0] < 0.6 * s and abs(spreads[-1] - s) < 0.015


def test_sampler_settings_that_cannot_mean_what_they_say_are_refused_by_field():
    for sampler, steps in (("ddim", 1), ("ddim", 100), ("ddpm", 100)):  # the edges that are allowed
        check_sampling(sampler, steps, 100, "p.")
    refused = {("DDIM", 10): "p.sampler must be 'ddpm' or 'ddim', got 'DDIM'",
               ("euler", 10): "p.sampler must be 'ddpm' or 'ddim', got 'euler'",
               ("ddim", 0): "p.sampling_steps must be in [1, diffusion.num_train_timesteps=100], got 0",
               ("ddim", 101): "p.sampling_steps must be in [1, diffusion.num_train_timesteps=100], got 101",
               ("ddpm", 10): "p.sampler='ddpm' runs all 100 steps; for p.sampling_steps=10 set p.sampler=ddim"}
    for (sampler, steps), message in refused.items():
        with pytest.raises(ValueError, match=f"^{re.escape(message)}$"):
            check_sampling(sampler, steps, 100, "p.")
