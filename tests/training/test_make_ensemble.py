"""`symco ensemble` (symco_sumo.training.ensemble): two shipped networks become one policy
that `symco evaluate` and `symco select --weights` play; unlike members are a one-line
error that writes nothing."""

from pathlib import Path

import pandas as pd

from symco_sumo.agents.dqn import DQNAgent
from symco_sumo.files import read_json
from symco_sumo.training.checkpoints import checkpoint_env, checkpoint_networks
from tests.conftest import run_symco
from tests.markdown_rows import md_rows

ROOT = Path(__file__).resolve().parents[2]
V1, V2 = (
    ROOT / "models" / "archive" / "generalist_shield_v1.pt",
    ROOT / "models" / "archive" / "generalist_shield_v2.pt",
)


def symco(*args):
    return run_symco(*args, cwd=ROOT)


def test_an_ensemble_of_two_shipped_networks_plays_as_a_run_network(tmp_path):
    out = tmp_path / "ens"
    r = symco("ensemble", V1, V2, "--out", out)
    assert r.returncode == 0, r.stderr
    agent = DQNAgent.load(out / "policy.pt")
    assert agent.config.ensemble == 2 and agent.config.ensemble_combine == "normalized"
    assert checkpoint_env(out / "policy.pt") == checkpoint_env(V1)  # the members' env
    union = checkpoint_networks(out / "policy.pt")["train_networks"]
    assert set(union) == set(checkpoint_networks(V1)["train_networks"]) | set(
        checkpoint_networks(V2)["train_networks"]
    )
    manifest = read_json(out / "config.json")
    assert [m["file"] for m in manifest["members"]] == [str(V1), str(V2)] and manifest[
        "combine"
    ] == "normalized"
    # a candidate of symco select like any weights file; its training networks are refused unless asked for
    r = symco(
        "select",
        "--weights",
        out / "policy.pt",
        "--networks",
        "merge_2lane",
        "--episodes",
        1,
        "--out",
        tmp_path / "rs",
    )
    assert r.returncode == 2 and "is one of the run's training networks" in r.stderr
    r = symco(
        "select",
        "--weights",
        out / "policy.pt",
        "--networks",
        "merge_2lane",
        "--episodes",
        1,
        "--with-training-networks",
        "--out",
        tmp_path / "rs",
        "--quiet",
    )
    assert r.returncode == 0, r.stderr
    rows = pd.read_csv(tmp_path / "rs" / "reselect.csv")
    assert list(rows["episodes"]) == [1] and list(rows["episode"]) == [-1]
    (ranked,) = md_rows((tmp_path / "rs" / "reselect.md").read_text())
    assert ranked["rank"] == "1" and ranked["episode"] == "—" and ranked["weights"].startswith("`")
    r = symco(
        "evaluate",
        "--checkpoint",
        out / "policy.pt",
        "--episodes",
        1,
        "--out",
        tmp_path / "ev",
        "--quiet",
    )
    assert r.returncode == 0, r.stderr


def test_unlike_members_are_one_line_and_write_nothing(tmp_path):
    out = tmp_path / "ens"
    for members, needle in (
        ((V1, ROOT / "models" / "archive" / "generalist_v1.pt"), "made for observations"),
        ((V1,), "at least 2 member files"),
        ((V1, tmp_path / "none.pt"), "checkpoint not found"),
    ):
        r = symco("ensemble", *members, "--out", out)
        assert r.returncode == 2 and needle in r.stderr and "Traceback" not in r.stderr, r.stderr
        assert len(r.stderr.strip().splitlines()) == 1, r.stderr
        assert not out.exists()


def test_out_that_is_a_file_is_one_line(tmp_path):
    """--out naming an existing file: exit 2, one line naming it, the file untouched."""
    ens = ROOT / "models" / "archive" / "generalist_ensemble_v1.pt"
    taken = tmp_path / "taken"
    taken.write_text("mine")
    for args in ((V1, V2), ("--recombine", ens)):
        r = symco("ensemble", *args, "--out", taken)
        assert r.returncode == 2 and str(taken) in r.stderr and "is a file" in r.stderr, r.stderr
        assert "Traceback" not in r.stderr and len(r.stderr.strip().splitlines()) == 1
        assert taken.read_text() == "mine"


def test_recombine_rewrites_a_shipped_ensemble_with_another_combination(tmp_path):
    import numpy as np
    import torch

    ens = ROOT / "models" / "archive" / "generalist_ensemble_v1.pt"
    out = tmp_path / "vote"
    r = symco("ensemble", "--recombine", ens, "--combine", "vote", "--out", out)
    assert r.returncode == 0, r.stderr
    vote, base = DQNAgent.load(out / "policy.pt"), DQNAgent.load(ens)
    assert vote.config.ensemble_combine == "vote" and base.config.ensemble_combine == "normalized"
    for a, b in zip(
        vote.q_network.state_dict().values(), base.q_network.state_dict().values(), strict=True
    ):
        assert torch.equal(a, b)  # the weights are copied as they are
    assert checkpoint_networks(out / "policy.pt") == checkpoint_networks(ens)
    assert read_json(out / "config.json")["recombined_from"] == str(ens)
    obs = np.random.default_rng(0).integers(0, 256, size=(4, *base.obs_shape), dtype=np.uint8)
    members = torch.stack(
        [m(torch.from_numpy(obs).float() / 255) for m in base.q_network.members]
    ).detach()
    np.testing.assert_array_equal(vote.act(obs, greedy=True), combine_vote_argmax(members))
    for extra, needle in (
        ((V1, "--recombine", ens), "either two or more WEIGHTS"),
        (("--recombine", V1), "not an ensemble"),
    ):
        r = symco("ensemble", *extra, "--out", tmp_path / "bad")
        assert r.returncode == 2 and needle in r.stderr and "Traceback" not in r.stderr, r.stderr
        assert not (tmp_path / "bad").exists()


def test_help_explains_every_option():
    r = symco("ensemble", "--help")
    assert r.returncode == 0, r.stderr
    for opt in ("WEIGHTS", "--recombine", "--combine", "--out"):
        assert opt in r.stdout


def combine_vote_argmax(members):
    from symco_sumo.agents.ensemble import combine_q

    return combine_q(members, "vote").argmax(1).numpy()
