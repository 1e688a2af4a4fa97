"""ResNet encoders: output sizes, FiLM starts as the identity, coordinate and stacked input channels."""

import re

import pytest
import torch

from lerobot_videoglue.models.resnet import STAGE_BLOCKS, ResNet, ResNetConfig, coordinate_channels, spatial_soft_argmax


@pytest.mark.parametrize("depth", [18, 34])
def test_feature_sizes_for_resnet_18_and_34(depth: int) -> None:
    net = ResNet(ResNetConfig(depth=depth, base_width=8, in_channels=6))
    x = torch.rand(2, 6, 32, 32) * 2 - 1
    assert net(x).shape == (2, 64)
    assert net.forward_features(x).shape == (2, 64, 1, 1)
    assert len(net.blocks) == sum(STAGE_BLOCKS[depth])


def test_film_network_starts_equal_to_the_plain_network() -> None:
    torch.manual_seed(0)
    plain = ResNet(ResNetConfig(depth=18, base_width=8))
    film = ResNet(ResNetConfig(depth=18, base_width=8, film_dim=5))
    missing, unexpected = film.load_state_dict(plain.state_dict(), strict=False)
    assert not unexpected and all(k.startswith("films.") for k in missing)
    x, cond = torch.rand(3, 3, 32, 32), torch.randn(3, 5)
    assert torch.allclose(film(x, cond), plain(x), atol=1e-6)
    assert len(film.films) == len(film.blocks)


def test_film_conditions_features_once_trained_away_from_zero() -> None:
    torch.manual_seed(0)
    film = ResNet(ResNetConfig(depth=18, base_width=8, film_dim=5))
    for layer in film.films:
        torch.nn.init.normal_(layer.proj.weight, std=0.1)
    x = torch.rand(1, 3, 32, 32).expand(2, -1, -1, -1)
    out = film(x, torch.randn(2, 5))
    assert not torch.allclose(out[0], out[1], atol=1e-4)


def test_coordinate_channels_span_minus_one_to_one() -> None:
    coords = coordinate_channels(torch.zeros(2, 3, 4, 5))
    assert coords.shape == (2, 2, 4, 5)
    assert torch.equal(coords[0, 0, 0], torch.linspace(-1, 1, 5))
    assert torch.equal(coords[0, 1, :, 0], torch.linspace(-1, 1, 4))
    with_coords = ResNet(ResNetConfig(depth=18, base_width=8))
    without = ResNet(ResNetConfig(depth=18, base_width=8, coord_channels=False))
    assert with_coords.stem[0].in_channels == 5 and without.stem[0].in_channels == 3


def test_wrong_inputs_name_the_field() -> None:
    net = ResNet(ResNetConfig(depth=18, base_width=8, film_dim=4))
    with pytest.raises(ValueError, match="in_channels=3"):
        net(torch.rand(1, 6, 32, 32), torch.randn(1, 4))
    with pytest.raises(ValueError, match="film_dim=4"):
        net(torch.rand(1, 3, 32, 32))
    with pytest.raises(ValueError, match="depth"):
        ResNetConfig(depth=50)
    with pytest.raises(ValueError, match="norm_groups"):
        ResNetConfig(base_width=6, norm_groups=4)
    with pytest.raises(ValueError, match=re.escape("cond must be (B, film_dim) = (1, 4), got (1, 3)")):
        net(torch.rand(1, 3, 32, 32), torch.randn(1, 3))
    no_film = "this ResNet has no FiLM (film_dim=None) but got a cond vector"
    with pytest.raises(ValueError, match="^" + re.escape(no_film) + "$"):
        ResNet(ResNetConfig(depth=18, base_width=8))(torch.rand(1, 3, 32, 32), torch.randn(1, 4))
    for kwargs, message in [({"in_channels": 0}, "in_channels must be >= 1, got 0"),
                            ({"film_dim": 0}, "film_dim must be >= 1 or None, got 0")]:
        with pytest.raises(ValueError, match=re.escape(message)):
            ResNetConfig(**kwargs)


# -- pinned against torchvision's ResNet (an independent implementation of the same network) ----------------------


def _torchvision_twin(net: ResNet) -> torch.nn.Module:
    """torchvision's resnet18/34 rebuilt with our choices (GroupNorm(4), SiLU, the stem's input channels, no head)
    and our weights copied in, key by key."""
    import torchvision

    c = net.config
    builder = {18: torchvision.models.resnet18, 34: torchvision.models.resnet34}[c.depth]
    twin = builder(weights=None, norm_layer=lambda channels: torch.nn.GroupNorm(c.norm_groups, channels))
    twin.conv1 = torch.nn.Conv2d(net.stem[0].in_channels, 64, 7, stride=2, padding=3, bias=False)
    for module in twin.modules():
        for name, child in module.named_children():
            if isinstance(child, torch.nn.ReLU):
                setattr(module, name, torch.nn.SiLU())
    twin.fc = torch.nn.Identity()
    ours = iter(net.blocks)
    for layer in (twin.layer1, twin.layer2, twin.layer3, twin.layer4):
        for block in layer:
            mine = next(ours)
            block.conv1.load_state_dict(mine.conv1.state_dict())
            block.bn1.load_state_dict(mine.norm1.state_dict())
            block.conv2.load_state_dict(mine.conv2.state_dict())
            block.bn2.load_state_dict(mine.norm2.state_dict())
            if block.downsample is not None:
                block.downsample[0].load_state_dict(mine.shortcut[0].state_dict())
                block.downsample[1].load_state_dict(mine.shortcut[1].state_dict())
            else:
                assert isinstance(mine.shortcut, torch.nn.Identity)
    twin.conv1.load_state_dict(net.stem[0].state_dict())
    twin.bn1.load_state_dict(net.stem[1].state_dict())
    return twin.eval()


@pytest.mark.parametrize("depth", [18, 34])
def test_features_equal_torchvisions_resnet_with_the_same_weights_and_norms(depth: int) -> None:
    torch.manual_seed(0)
    net = ResNet(ResNetConfig(depth=depth)).eval()
    with torch.no_grad():
        for module in net.modules():
            if isinstance(module, torch.nn.GroupNorm):
                module.weight.uniform_(0.5, 1.5)
                module.bias.uniform_(-0.2, 0.2)
    x = torch.rand(2, 3, 64, 48) * 2 - 1
    twin = _torchvision_twin(net)
    with torch.no_grad():
        assert torch.allclose(net(x), twin(torch.cat([x, coordinate_channels(x)], dim=1)), atol=1e-4)


def test_film_is_one_plus_gamma_times_x_plus_beta_after_every_block() -> None:
    from lerobot_videoglue.models.resnet import FiLM

    film = FiLM(cond_dim=2, channels=3)
    with torch.no_grad():
        film.proj.weight.copy_(torch.tensor([[1.0, 0.0], [0.0, 1.0], [1.0, 1.0], [2.0, 0.0], [0.0, -1.0], [0.5, 0.5]]))
        film.proj.bias.copy_(torch.tensor([0.0, 0.0, 0.0, 0.1, 0.2, 0.3]))
    x, cond = torch.rand(2, 3, 4, 4), torch.tensor([[1.0, 2.0], [-1.0, 0.5]])
    gamma = cond @ film.proj.weight[:3].T + film.proj.bias[:3]
    beta = cond @ film.proj.weight[3:].T + film.proj.bias[3:]
    expected = x * (1 + gamma[:, :, None, None]) + beta[:, :, None, None]
    assert torch.allclose(film(x, cond), expected, atol=1e-6)
    net = ResNet(ResNetConfig(depth=18, base_width=8, film_dim=2))
    calls = []
    for layer in net.films:
        layer.register_forward_hook(lambda module, args, out: calls.append(args[0].shape[1]))
    net(torch.rand(1, 3, 32, 32), torch.randn(1, 2))
    assert calls == [8, 8, 16, 16, 32, 32, 64, 64]


def test_smallest_valid_settings_are_accepted_and_a_strided_block_projects_its_shortcut() -> None:
    from lerobot_videoglue.models.resnet import BasicBlock

    ResNet(ResNetConfig(depth=18, in_channels=1, base_width=4, film_dim=1))(torch.rand(1, 1, 32, 32), torch.ones(1, 1))
    block = BasicBlock(8, 8, stride=2, groups=4)
    assert block(torch.rand(1, 8, 16, 16)).shape == (1, 8, 8, 8)


def test_coordinate_channels_follow_the_input_dtype() -> None:
    assert coordinate_channels(torch.zeros(1, 3, 2, 2, dtype=torch.bfloat16)).dtype == torch.bfloat16


def test_out_dim_and_stage_strides() -> None:
    net = ResNet(ResNetConfig(depth=34, base_width=16, coord_channels=False))
    assert net.out_dim == 128 and ResNetConfig().out_dim == 512
    assert net.forward_features(torch.rand(1, 3, 64, 96)).shape == (1, 128, 2, 3)


def test_spatial_soft_argmax_equals_lerobots_spatial_softmax() -> None:
    from lerobot.policies.diffusion.modeling_diffusion import SpatialSoftmax

    torch.manual_seed(0)
    logits = torch.randn(3, 5, 4, 6) * 3
    reference = SpatialSoftmax((5, 4, 6))(logits)  # (B, K, 2), no keypoint projection
    assert torch.allclose(spatial_soft_argmax(logits), reference.flatten(1), atol=1e-6)


def test_spatial_soft_argmax_of_a_sharp_peak_is_its_pixel_and_of_flat_logits_the_centre() -> None:
    logits = torch.zeros(1, 2, 5, 9)
    logits[0, 0, 1, 6] = 100.0  # keypoint 0 at row 1, column 6
    out = spatial_soft_argmax(logits)
    assert torch.allclose(out[0, :2], torch.tensor([6 / 8 * 2 - 1, 1 / 4 * 2 - 1]), atol=1e-6)  # (x, y)
    assert torch.allclose(out[0, 2:], torch.zeros(2), atol=1e-6)  # keypoint 1: uniform


def test_spatial_softmax_pooling_gives_two_coordinates_per_keypoint_and_trains_its_keypoints() -> None:
    config = ResNetConfig(depth=18, base_width=8, pooling="spatial_softmax", keypoints=7)
    net = ResNet(config)
    out = net(torch.rand(2, 3, 64, 64) * 2 - 1)
    assert out.shape == (2, 14) == (2, config.out_dim) and out.abs().max() <= 1
    out.sum().backward()
    assert net.keypoint_logits.weight.grad.abs().sum() > 0
    assert ResNetConfig(depth=18, base_width=8).out_dim == config.feature_channels == 64
    with pytest.raises(ValueError, match="pooling must be 'avg' or 'spatial_softmax'"):
        ResNetConfig(pooling="max")
    with pytest.raises(ValueError, match="keypoints must be >= 1"):
        ResNetConfig(pooling="spatial_softmax", keypoints=0)
