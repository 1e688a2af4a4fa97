"""ResNet encoders: output sizes, FiLM starts as the identity, coordinate and stacked input channels."""

import pytest
import torch

from lerobot_videoglue.models.resnet import STAGE_BLOCKS, ResNet, ResNetConfig, coordinate_channels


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
