"""scripts/same_figures.py: two reproduce summaries compared figure by figure."""

from __future__ import annotations

import copy
import importlib.util
import json
import subprocess
import sys
from pathlib import Path
from typing import Any

SCRIPT = Path(__file__).resolve().parents[1] / "scripts" / "same_figures.py"


def _summary() -> dict[str, Any]:
    side = {"kicks": 34, "goals": 5, "wins": 3, "losses": 2, "draws": 5, "effectiveness": 5 / 34,
            "kicks_mean": 3.4, "kicks_std": 1.5, "goals_mean": 0.5, "goals_std": 0.7}
    return {
        "matches": 84, "shots": 612, "goal_rate": 0.405, "selected": ["ball_x", "kick_speed"],
        "detection": {"intents": 982, "detected": 612, "precision": 0.946, "recall": 0.895},
        "evaluation": [{"name": "paper-mlp", "auc": 0.891, "auc_ci": [0.835, 0.940], "ks2": 0.687, "brier": 0.13,
                        "log_loss": 0.41, "ece": 0.1}],
        "best_learner": "logreg",
        "experiments": {"experiment1": {"results": {
            "a": dict(side), "b": dict(side, goals=4, effectiveness=4 / 34),
            "tests": {"goals_wilcoxon_pairs": {"p_value": 0.7}}, "schedule": [[0, 11, "l"], [0, 11, "r"]]}}},
        "kok_sweep": [{"threshold": 0.5, "dir": "experiment1", "kok_goals_per_match": 0.5}],
    }


def _run(tmp_path: Path, a: dict[str, Any], b: dict[str, Any]) -> subprocess.CompletedProcess[str]:
    (tmp_path / "a.json").write_text(json.dumps(a))
    (tmp_path / "b.json").write_text(json.dumps(b))
    return subprocess.run([sys.executable, str(SCRIPT), str(tmp_path / "a.json"), str(tmp_path / "b.json")],
                          capture_output=True, text=True)


def test_the_same_summary_passes_and_every_kind_of_change_fails(tmp_path: Path) -> None:
    base = _summary()
    assert _run(tmp_path, base, copy.deepcopy(base)).returncode == 0
    changes = {
        "shots": lambda s: s.update(shots=613),
        "evaluation[paper-mlp].auc": lambda s: s["evaluation"][0].update(auc=0.8911),
        "experiment1.b.goals": lambda s: s["experiments"]["experiment1"]["results"]["b"].update(goals=5),
        "experiment1.tests.goals_wilcoxon_pairs.p_value":
            lambda s: s["experiments"]["experiment1"]["results"]["tests"]["goals_wilcoxon_pairs"].update(p_value=0.6),
        "selected": lambda s: s["selected"].append("time"),
        "kok_sweep[0.5].kok_goals_per_match": lambda s: s["kok_sweep"][0].update(kok_goals_per_match=0.6),
    }
    for name, change in changes.items():
        other = copy.deepcopy(base)
        change(other)
        run = _run(tmp_path, base, other)
        assert run.returncode == 1 and name in run.stdout, (name, run.stdout)


def test_last_digit_noise_in_a_rate_is_the_same_figure() -> None:
    spec = importlib.util.spec_from_file_location("same_figures", SCRIPT)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    base = _summary()
    other = copy.deepcopy(base)
    other["goal_rate"] += 1e-13
    assert module.compare(base, other, 1e-9) == []
    other["shots"] += 1
    assert module.compare(base, other, 1e-9) == ["shots: 612 -> 613"]
