"""Ship an experiment's deployed networks: each group's lowest-seed finished trial's
``model.pt`` (half precision, with its training config) copied under a models folder
as ``<trial>_seed<k>.pt`` (``HV_SC-s0`` -> ``hv_sc_seed0.pt``), with a ``README.md``
card listing every file: its trial, training episodes, commit and test results (written
by :func:`symco_sumo.cards.card_text`, as every model card is).

``symco evaluate --checkpoint models/settings/hv_sc_seed0.pt`` runs such a file as it
runs any deployed model.
"""

from __future__ import annotations

import functools
import shutil
from pathlib import Path

import pandas as pd

from symco_sumo.cards import card_text
from symco_sumo.experiments.tables import GROUP_ORDER, load_episodes, results_table
from symco_sumo.files import atomic_write, read_json, write_text
from symco_sumo.markdown import table


def model_name(trial: str) -> str:
    """``HV_SC-s0`` -> ``hv_sc_seed0``; ``svo0.5-s1`` -> ``svo0.5_seed1``."""
    stem, _, seed = trial.rpartition("-s")
    return f"{stem.lower()}_seed{seed}"


def _copy(src: Path, f) -> None:
    with open(src, "rb") as r:
        shutil.copyfileobj(r, f)


def export_models(out, dest) -> list[Path]:
    """Copy each group's lowest-seed ``model.pt`` of the experiment ``out`` into ``dest``
    and write ``dest/README.md``; returns the files written (none: nothing finished)."""
    out, dest = Path(out), Path(dest)
    chosen: dict[str, tuple[int, Path]] = {}
    for done in sorted(out.glob("trials/*/DONE.json")):
        trial = read_json(done.parent / "trial.json", "trial definition")
        model = done.parent / read_json(done, "trial record").get("model", "model.pt")
        group, seed = str(trial["group"]), int(trial["seed"])
        if model.exists() and (group not in chosen or seed < chosen[group][0]):
            chosen[group] = (seed, done.parent)
    if not chosen:
        return []
    dest.mkdir(parents=True, exist_ok=True)
    episodes = load_episodes(out)
    rows = []
    written = []
    order = [g for g in GROUP_ORDER if g in chosen] + sorted(
        g for g in chosen if g not in GROUP_ORDER
    )
    for group in order:
        seed, d = chosen[group]
        record = read_json(d / "DONE.json", "trial record")
        dst = dest / f"{model_name(d.name)}.pt"
        src = d / record.get("model", "model.pt")
        atomic_write(dst, functools.partial(_copy, src), binary=True)
        written.append(dst)
        mine = episodes[episodes["trial"] == d.name] if not episodes.empty else pd.DataFrame()
        tests = (
            "; ".join(
                f"{r['randomness']} {r['C %']:.1f} / {r['MF %']:.1f} ({int(r['episodes'])})"
                for _, r in results_table(mine).iterrows()
            )
            if not mine.empty
            else "not evaluated"
        )
        rows.append(
            {
                "file": f"`{dst.name}`",
                "trial": f"{group} seed {seed}",
                "train episodes": str(record.get("train_episodes")),
                "commit": str(record.get("commit", "not recorded")),
                "test C % / MF %": tests,
            }
        )
    text = card_text(
        f"Deployed networks of `{out}`",
        [
            "Each group's lowest-seed trial, half precision, with its training config "
            f"(`symco plot {out} --models {dest}` remakes this folder). Test results: crashed % / "
            "merge failed % of that seed's test episodes at each randomness level.",
            "",
            table(rows),
        ],
    )
    written.append(write_text(dest / "README.md", text))
    return written


__all__ = ["export_models", "model_name"]
