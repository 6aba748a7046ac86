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
