"""`scripts/export_model.py`: how a model card names a warm start's weights file."""

import importlib.util
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
spec = importlib.util.spec_from_file_location("export_model", ROOT / "scripts" / "export_model.py")
export_model = importlib.util.module_from_spec(spec)
spec.loader.exec_module(export_model)


def test_card_names_warm_start_relative_to_the_repository(tmp_path):
    # the bench's recipes give absolute paths; a card must not carry this machine's checkout
    assert export_model._shown(str(ROOT / "models" / "a.pt")) == "models/a.pt"
    assert export_model._shown("models/a.pt") == "models/a.pt"
    outside = str(tmp_path / "b.pt")
    assert export_model._shown(outside) == outside


def test_card_says_which_network_is_deployed_and_why():
    import pandas as pd

    best = {"episode": 1150, "crashed": 0.0, "merge_failed": 0.267, "episodes": 30}
    vlog = pd.DataFrame({"episode": [650, 1150], "crashed": [0.0, 0.0], "merge_failed": [0.4, 0.267],
                         "episodes": [30, 30]})
    line = export_model._deployed(Path("runs/r/best.pt"), best, vlog, None)
    assert "the best validation check, episode 1150" in line and "merge failed 27 %" in line
    line = export_model._deployed(Path("runs/r/policies/policy_000650.pt"), best, vlog, "docs/rs.md")
    assert "the network of episode 650 (`policies/policy_000650.pt`)" in line
    assert "chosen by re-selection on more networks (`docs/rs.md`" in line and "merge failed 40 % on 30" in line
    assert "re-selection" not in export_model._deployed(Path("runs/r/policies/policy_000650.pt"), best, vlog, None)


def test_card_names_an_ensembles_members():
    members = [{"file": str(ROOT / "runs" / "a" / "policies" / "policy_000650.pt"), "train_networks": ["x", "y"]},
               {"file": "runs/b/best.pt", "train_networks": ["x"]}]
    line = export_model._ensemble(members, "normalized", "docs/rs.md")
    assert line.startswith("- deployed network: an ensemble of 2 networks acting on their normalized Q-values")
    assert "`runs/a/policies/policy_000650.pt` (trained over 2 networks); `runs/b/best.pt` (trained over 1" in line
    assert "chosen by re-selection (`docs/rs.md`" in line
    assert "re-selection" not in export_model._ensemble(members, "mean", None)
