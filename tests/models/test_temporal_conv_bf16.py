"""The temporal conv of the video U-Net under CPU bf16 autocast: finite gradients equal to fp32 ones on the shape
where oneDNN's bf16 Conv3d breaks (T = 2, 64 channels), under every ATEN_CPU_CAPABILITY this CPU offers, since
which kernel runs depends on the instruction set."""

import os
import subprocess
import sys
from functools import cache

import pytest
import torch

from lerobot_videoglue.models.video_unet import FactorizedConv3d, temporal_conv

CAPABILITIES = ("default", "avx2", "avx512")
_RANK = {"DEFAULT": 0, "AVX2": 1, "AVX512": 2}

# The exact shapes: Conv3d(64, 64, (3, 1, 1), padding=(1, 0, 0)) on (2, 64, 2, 8, 8), loss mean(y^2).
_CHECK = """
import torch
from lerobot_videoglue.models.video_unet import FactorizedConv3d, temporal_conv
torch.manual_seed(0)
conv = FactorizedConv3d(64, 64).temporal
torch.nn.init.normal_(conv.weight, std=0.1)
x = torch.randn(2, 64, 2, 8, 8)
grads = []
for autocast in (False, True):
    conv.zero_grad()
    with torch.autocast("cpu", dtype=torch.bfloat16, enabled=autocast):
        y = temporal_conv(conv, x)
    y.float().square().mean().backward()
    grads.append(conv.weight.grad.clone())
fp32, bf16 = grads
assert torch.isfinite(bf16).all(), "non-finite temporal weight gradient"
error = ((bf16 - fp32).norm() / fp32.norm()).item()
assert error < 1e-2, f"relative gradient error {error}"
print(torch.backends.cpu.get_cpu_capability())
"""


@cache
def _best_capability() -> str:
    """What torch picks on this CPU when nothing forces it (this process may run under ATEN_CPU_CAPABILITY)."""
    env = {k: v for k, v in os.environ.items() if k != "ATEN_CPU_CAPABILITY"}
    probe = "import torch; print(torch.backends.cpu.get_cpu_capability())"
    return subprocess.run([sys.executable, "-c", probe], env=env, capture_output=True, text=True, timeout=120,
                          check=True).stdout.strip()


def _offered(capability: str) -> bool:
    return _RANK[capability.upper()] <= _RANK.get(_best_capability(), 0)


@pytest.mark.parametrize("capability", CAPABILITIES)
def test_temporal_conv_gradient_under_bf16_autocast_equals_fp32_on_every_cpu_capability(capability: str) -> None:
    if not _offered(capability):
        pytest.skip(f"this CPU does not offer {capability}")
    env = {**os.environ, "ATEN_CPU_CAPABILITY": capability, "OMP_NUM_THREADS": "1"}
    result = subprocess.run([sys.executable, "-c", _CHECK], env=env, capture_output=True, text=True, timeout=120,
                            check=False)
    assert result.returncode == 0, result.stderr[-2000:]
    assert result.stdout.strip() == capability.upper()  # the capability was really the one in force


def test_temporal_conv_keeps_the_reduced_dtype_and_the_fp32_path() -> None:
    conv = FactorizedConv3d(4, 4).temporal
    x = torch.randn(1, 4, 3, 2, 2)
    with torch.autocast("cpu", dtype=torch.bfloat16):
        assert temporal_conv(conv, x).dtype == torch.bfloat16  # as autocast's own conv would give
    assert temporal_conv(conv, x).dtype == torch.float32
    assert torch.equal(temporal_conv(conv, x), conv(x))  # fp32 is the layer itself, unchanged
    half = FactorizedConv3d(4, 4).temporal.to(torch.bfloat16)
    assert temporal_conv(half, x.bfloat16()).dtype == torch.bfloat16
