"""Q-networks: output shapes at every preset, the paper's exact Conv3D, the fitting rule."""

from __future__ import annotations

import pytest
import torch

from symco_sumo.agents.networks import (
    IMAGE_NETWORKS,
    NETWORKS,
    Conv3DQNet,
    QNetwork,
    fit_conv,
    make_network,
    stack_shape,
)
from symco_sumo.errors import ConfigError

PAPER = (4, 10, 64, 512)
CPU = (4, 10, 16, 64)
SMALL_SHAPES = [CPU, (4, 4, 16, 64), (4, 1, 16, 64), (1, 2, 4, 4), (2, 3, 1, 1)]


@pytest.mark.parametrize("shape", SMALL_SHAPES)
@pytest.mark.parametrize("name", sorted(NETWORKS))
def test_output_shape_small(name: str, shape: tuple[int, int, int, int]) -> None:
    net = make_network(name, shape, n_actions=5)
    x = torch.randint(0, 256, (3, *shape), dtype=torch.uint8)
    q = net(x)
    assert q.shape == (3, 5)
    assert q.dtype == torch.float32
    assert torch.isfinite(q).all()


@pytest.mark.parametrize("name", IMAGE_NETWORKS)  # mlp is for small grids and tables
def test_output_shape_paper(name: str) -> None:
    net = make_network(name, PAPER, n_actions=5)
    with torch.no_grad():
        q = net(torch.zeros((1, *PAPER), dtype=torch.uint8))
    assert q.shape == (1, 5)


@pytest.mark.parametrize("name", sorted(NETWORKS))
def test_uint8_is_scaled_by_255(name: str) -> None:
    net = make_network(name, CPU, n_actions=5)
    x = torch.randint(0, 256, (2, *CPU), dtype=torch.uint8)
    with torch.no_grad():
        torch.testing.assert_close(net(x), net(x.float() / 255.0))


@pytest.mark.parametrize("name", sorted(NETWORKS))
def test_parameter_count(name: str) -> None:
    net = make_network(name, CPU, n_actions=5)
    assert net.parameter_count() == sum(p.numel() for p in net.parameters()) > 0
    assert isinstance(net, QNetwork) and net.name == name


def test_conv3d_is_the_papers_network_at_paper_size() -> None:
    net = make_network("conv3d", PAPER, n_actions=5)
    convs = [m for m in net.features if isinstance(m, torch.nn.Conv3d)]
    assert [(c.in_channels, c.out_channels) for c in convs] == [(4, 32), (32, 64), (64, 64)]
    assert [c.kernel_size for c in convs] == [(1, 8, 8), (3, 4, 4), (3, 3, 3)]
    assert [c.stride for c in convs] == [(1, 4, 4), (1, 2, 2), (1, 1, 1)]
    assert net.flat_features == 64 * 6 * 4 * 60
    linears = [m for m in net.head if isinstance(m, torch.nn.Linear)]
    assert [(lin.in_features, lin.out_features) for lin in linears] == [(92160, 512), (512, 5)]


def test_conv3d_matches_authors_flatten_on_their_500px_map() -> None:
    # the authors' code (docs/paper.md): their 500 x 64 map gives FC 90,624 -> 512.
    assert Conv3DQNet((4, 10, 64, 500), 5).flat_features == 90_624


def test_mnih_folds_history_into_channels() -> None:
    net = make_network("mnih2013", PAPER, n_actions=5)
    first = net.features[0]
    assert (first.in_channels, first.out_channels, first.kernel_size, first.stride) == (
        40,
        16,
        (8, 8),
        (4, 4),
    )


def test_frame_selection() -> None:
    # toghi2021 sees the newest frame only: older frames must not change its output.
    for name, n_seen in (("toghi2021", 1), ("egorov2016", 2)):
        net = make_network(name, CPU, n_actions=5)
        x = torch.rand(1, *CPU)
        y = x.clone()
        y[:, :, : CPU[1] - n_seen] = torch.rand_like(y[:, :, : CPU[1] - n_seen])
        with torch.no_grad():
            torch.testing.assert_close(net(x), net(y))
            z = x.clone()
            z[:, :, -1] = 0.0
            assert not torch.allclose(net(x), net(z))


def test_fit_conv_rule() -> None:
    assert fit_conv((1, 8, 8), (1, 4, 4), (10, 64, 512)) == ((1, 8, 8), (1, 4, 4), (10, 15, 127))
    # kernel clamped to the input, stride clamped to the kernel
    assert fit_conv((3, 4, 4), (1, 2, 2), (10, 3, 15)) == ((3, 3, 4), (1, 2, 2), (8, 1, 6))
    assert fit_conv((8,), (4,), (2,)) == ((2,), (2,), (1,))


def test_bad_arguments() -> None:
    with pytest.raises(ValueError, match="unknown network 'resnet'"):
        make_network("resnet", CPU, 5)
    with pytest.raises(ValueError, match=r"obs_shape must be 4 positive ints.*\(4, 16, 64\)"):
        make_network("conv3d", (4, 16, 64), 5)
    with pytest.raises(ValueError, match="n_actions must be > 0, actual value: 0"):
        make_network("conv3d", CPU, 0)
    net = make_network("conv3d", CPU, 5)
    with pytest.raises(ValueError, match="actual shape"):
        net(torch.zeros(1, 4, 9, 16, 64))


def test_mlp_on_tables_and_grids() -> None:
    # kinematics (rows, features) is given to the networks as (1, 1, rows, features)
    assert stack_shape((8, 9)) == (1, 1, 8, 9)
    assert stack_shape((7, 1, 20, 8)) == (7, 1, 20, 8)
    with pytest.raises(ValueError, match="obs_shape"):
        stack_shape((3, 4, 5))
    net = make_network("mlp", stack_shape((8, 9)), n_actions=5)
    q = net(torch.rand(4, 1, 1, 8, 9) * 2 - 1)
    assert q.shape == (4, 5) and torch.isfinite(q).all()


@pytest.mark.parametrize("name", sorted(NETWORKS))
def test_width_scales_every_layer(name):
    """width 0.5: every conv and hidden layer at half its channels, same depth and
    kernels; the output is still (B, n_actions)."""
    shape = (4, 10, 64, 16) if name != "mlp" else (1, 1, 8, 7)
    full = make_network(name, shape, 5)
    half = make_network(name, shape, 5, width=0.5)

    def convs(net):
        return [
            m
            for m in net.modules()
            if isinstance(m, (torch.nn.Conv2d, torch.nn.Conv3d, torch.nn.Linear))
        ]

    a, b = convs(full), convs(half)
    assert len(a) == len(b)
    for x, y in zip(a[:-1], b[:-1], strict=True):  # every layer but the Q-value output
        out_x = x.out_channels if hasattr(x, "out_channels") else x.out_features
        out_y = y.out_channels if hasattr(y, "out_channels") else y.out_features
        assert out_y == round(out_x / 2)
        if hasattr(x, "kernel_size"):
            assert x.kernel_size == y.kernel_size and x.stride == y.stride
    assert half.parameter_count() < full.parameter_count() / 2.5
    assert half(torch.zeros((2, *shape), dtype=torch.uint8)).shape == (2, 5)
    with pytest.raises(ConfigError, match="width"):
        make_network(name, shape, 5, width=0)


@pytest.mark.parametrize("name", sorted(NETWORKS))
def test_dueling_head_is_value_plus_centred_advantages(name):
    import torch

    shape = SMALL_SHAPES[0]
    net = make_network(name, shape, 5, dueling=True)
    assert net.dueling and not make_network(name, shape, 5).dueling
    x = torch.rand((3, *shape))
    h = net.head.trunk(net.features(net._select(x)))
    a = net.head.advantage(h)
    torch.testing.assert_close(net(x), net.head.value(h) + a - a.mean(dim=1, keepdim=True))
    torch.testing.assert_close(net(x).mean(dim=1, keepdim=True), net.head.value(h))


def test_the_torch_free_names_match_the_registry():
    from symco_sumo.agents.config import IMAGE_NETWORKS, NETWORK_NAMES

    assert set(NETWORK_NAMES) == set(NETWORKS) and set(IMAGE_NETWORKS) < set(NETWORKS)
