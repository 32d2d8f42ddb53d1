"""The pipeline of ``goalmine reproduce``: the paper end to end on built-in defaults.

Steps, each writing into one output directory:

a. ``tournament/``: a round robin of every team preset (novice to elite) with the shots mined
   live (no logs), the shot table (Parquet schema 1), the blocked kicks, the per-match rows,
   and the shot detector's precision and recall against the teams' own shot intents;
b. ``analysis/``: the univariate analysis (the paper's III.B, :mod:`goalmine.analysis`) of the
   training matches' shots (the selection is a modelling choice: the test matches stay unseen);
c. ``models/``: the paper's MLP (on the variables the analysis kept), Kok et al.'s LDA, a
   calibrated logistic regression and boosted trees (:mod:`goalmine.models`), all on the same
   training matches;
d. ``evaluation/``: every model on one independent test set (a quarter of the matches);
e. ``experiment1/``: the paper's policy with the MLP against Kok's LDA policy (the paper's
   Table 2), and ``experiment2/``: the paper's policy with the best learner (by log loss
   on a validation split of the training matches) against the paper's MLP (:mod:`goalmine.experiment.run`);
f. ``replays/``: browser replays (:mod:`goalmine.view`) of the tournament shots the paper's MLP
   scores best and worst, and ``experimentN/replay.html`` of each experiment's first match, each
   match played again with its seed and a log (the same match);
g. ``index.html`` (:mod:`goalmine.reproduce.report`): the headline first (the paper's figures
   next to ours, the verdicts, the plots that carry them), then every table and figure with the
   detection quality, the shot counts, the seeds and the command that re-makes each figure.

>>> result = run(ReproduceConfig.quick(), "out/reproduce")   # doctest: +SKIP
>>> result.index                                              # doctest: +SKIP
PosixPath('out/reproduce/index.html')
"""

from __future__ import annotations

import json
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from goalmine import data, play
from goalmine._format import jsonable
from goalmine.detection import DetectionQuality, detection_quality
from goalmine.reproduce.report import write_index

__all__ = ["PAPER", "ReproduceConfig", "ReproduceResult", "StepProgress", "run", "tiny_config"]

#: The paper's own figures (Oliveira et al.): the data set, the selection, the MLP on its test set.
PAPER = {"kicks": 10700, "variables": 25, "selected": 22, "auc": 0.941, "ks2": 0.740}

#: ``progress(description, total)`` starts a step and returns ``advance(done)``; total None = no count.
StepProgress = Callable[[str, "int | None"], Callable[[int], None]]


def _no_progress(_description: str, _total: int | None) -> Callable[[int], None]:
    return lambda _done: None


@dataclass(frozen=True)
class ReproduceConfig:
    """What ``goalmine reproduce`` runs. :meth:`full` and :meth:`quick` are the built-in defaults."""

    teams: tuple[str, ...] = ("novice", "weak", "club", "mid", "mid_reach", "strong", "elite")
    rounds: int = 32
    """Each pair of presets meets this many times on each side (7 presets: 42 matches a round; 32 rounds,
    1344 matches, give about 9 400 shots at ~7 per match, near the size of the paper's ~10 700 kicks)."""
    profile: str = "v19"
    seed: int = 0
    """The tournament's base seed, the test split's and the models' seed, the bootstrap's, and the
    experiments' base seed: one number re-makes every figure."""
    workers: int | None = None
    n_boot: int = 1000
    """Bootstrap resamples of the AUC intervals (analysis and evaluation)."""
    experiment_matches: int = 100
    experiment_team: str = "mid"
    kok_thresholds: tuple[float, ...] = (0.5, 0.6, 0.7, 0.8, 0.9)
    """Kok's policy's thresholds: the first is experiment 1's (0.5 is ours, not a number of Kok et al.'s
    paper); experiment 1 is re-run with each of the others, so that the comparison never rests on one
    baseline setting."""
    run_experiments: bool = True
    cycles: int | None = None
    """Normal time of each tournament match (None: the profile's 6000; tests shorten it)."""
    quick_run: bool = False
    """Built by :meth:`quick` (the command line's ``--quick``)."""

    @classmethod
    def full(cls, *, profile: str = "v19", seed: int = 0, workers: int | None = None) -> ReproduceConfig:
        """The default run: 1344 matches (about 9 400 shots), two 100-match experiments."""
        return cls(profile=profile, seed=seed, workers=workers)

    @classmethod
    def quick(cls, *, profile: str = "v19", seed: int = 0, workers: int | None = None) -> ReproduceConfig:
        """A smoke run of every step (CI): 84 matches, 200 bootstrap resamples, 10-match experiments."""
        return cls(rounds=2, n_boot=200, experiment_matches=10, profile=profile, seed=seed, workers=workers,
                   quick_run=True)

    def command(self) -> str:
        """The command line that re-makes this run (built-in configurations only)."""
        parts = ["goalmine reproduce"] + (["--quick"] if self.quick_run else [])
        parts += [f"--profile {self.profile}", f"--seed {self.seed}"]
        return " ".join(parts) + " -o DIR"


@dataclass
class ReproduceResult:
    """What :func:`run` wrote and measured."""

    out_dir: Path
    index: Path
    config: ReproduceConfig
    shots: int
    matches: int
    goal_rate: float
    detection: DetectionQuality
    selected: list[str]
    evaluation: list[dict[str, Any]]
    best_learner: str
    experiments: dict[str, dict[str, Any]] = field(default_factory=dict)
    kok_sweep: list[dict[str, Any]] = field(default_factory=list)
    """Experiment 1 per Kok threshold: ``threshold``, Kok's and the paper's kicks, goals and effectiveness
    per match, the pair-level Wilcoxon p of the goals, and the run's directory."""
    #: The best and worst scored shots' replays: ``label``, ``page`` (relative link), ``cycle``, ``score``...
    shot_replays: list[dict[str, Any]] = field(default_factory=list)
    seconds: dict[str, float] = field(default_factory=dict)
    notes: list[str] = field(default_factory=list)

    def summary(self) -> dict[str, Any]:
        """JSON-ready figures (``summary.json``)."""
        return {
            "index": str(self.index), "config": asdict(self.config), "matches": self.matches, "shots": self.shots,
            "shots_per_match": self.shots / self.matches if self.matches else None, "goal_rate": self.goal_rate,
            "detection": self.detection.to_dict(), "selected": self.selected, "evaluation": self.evaluation,
            "best_learner": self.best_learner, "experiments": self.experiments, "kok_sweep": self.kok_sweep,
            "shot_replays": self.shot_replays,
            "seconds": self.seconds,
            "notes": self.notes, "paper": PAPER,
        }


# -- steps --------------------------------------------------------------------------------------


def _tournament(cfg: ReproduceConfig, out: Path, progress: StepProgress) -> tuple[play.LiveTournament, Path]:
    total = cfg.rounds * len(cfg.teams) * (len(cfg.teams) - 1)
    advance = progress(f"(a) tournament: {total} matches, shots mined live", total)
    live = play.play_tournament_shots(list(cfg.teams), cfg.rounds, cfg.seed, cfg.workers, cfg.profile,
                                      lambda done, _total: advance(done), cfg.cycles)
    out.mkdir(parents=True, exist_ok=True)
    shots_path, _ = data.write_shots(live.shots, out / "shots.parquet", live.blocked)
    play.matches_frame(live.matches).to_parquet(out / "matches.parquet", index=False)
    return live, shots_path


def _models(shots_path: Path, selected: list[str], cfg: ReproduceConfig, out: Path,
            progress: StepProgress) -> dict[str, Path]:
    from goalmine.models import read_shots, train
    from goalmine.models._data import SELECTION_DROPS

    shot_data = read_shots(shots_path)
    # The paper's MLP takes the variables its univariate analysis kept (its 25 -> 22), raw and
    # derived alike: the paper builds "new variables ... with stronger semantics" from the raw
    # ones, drops the raw ones they beat, and feeds the 22 survivors to the 22 input nodes. The
    # analysis here kept `selected`; `time` never enters a model (SELECTION_DROPS).
    mlp_inputs = [f for f in selected if f not in SELECTION_DROPS] or \
        [f for f in shot_data.paper_features if f not in SELECTION_DROPS]
    plan = [("paper-mlp", ",".join(mlp_inputs)), ("kok-lda", "kok"), ("logreg", "all"), ("gbm", "all")]
    advance = progress("(c) training paper MLP, Kok LDA, logreg, GBM", len(plan))
    out.mkdir(parents=True, exist_ok=True)
    paths: dict[str, Path] = {}
    for k, (model, features) in enumerate(plan):
        _est, doc = train(shot_data, model, features=features, seed=cfg.seed)
        path = out / f"{model}.json"
        path.write_text(json.dumps(doc, indent=1, allow_nan=False) + "\n")
        paths[model] = path
        advance(k + 1)
    return paths


#: The learners experiment 2 may put in the paper's policy against the paper's MLP.
BEST_LEARNER_CANDIDATES = ("logreg", "gbm")


def _best_learner(shots_path: Path, cfg: ReproduceConfig) -> tuple[str, dict[str, Any]]:
    """The best learner by log loss on a validation split of the *training* matches
    (:func:`goalmine.models._evaluate.select_best`): the test matches stay unseen, so the
    reported test figures of the chosen model are not selected on."""
    from goalmine.models import read_shots
    from goalmine.models._evaluate import select_best

    sel = select_best(list(BEST_LEARNER_CANDIDATES), read_shots(shots_path), seed=cfg.seed, features="all")
    return sel.best, sel.to_json()


def _experiment(name: str, a: str, b: str, a_name: str, b_name: str, cfg: ReproduceConfig, out: Path,
                progress: StepProgress) -> dict[str, Any]:
    from goalmine import experiment
    from goalmine.experiment import run as runner

    advance = progress(f"(e) {name}: {a_name} vs {b_name}, {cfg.experiment_matches} matches", cfg.experiment_matches)
    rows = runner.run_experiment(a, b, team=cfg.experiment_team, matches=cfg.experiment_matches, profile=cfg.profile,
                                 workers=cfg.workers, seed=cfg.seed, progress=lambda done, _total: advance(done))
    seeds = {"base_seed": cfg.seed, "team": cfg.experiment_team, "profile": cfg.profile, "a": a, "b": b}
    results = experiment.write_results(rows, out, a_name, b_name, seeds)
    table = experiment.table2(rows, a_name, b_name)
    replay = _experiment_replay(a, b, cfg, rows, out)
    return {"a": a, "b": b, "a_name": a_name, "b_name": b_name, "dir": out.name, "results": results,
            "table2": asdict(table), "replay": replay}


def _model_of(policy: str) -> str | None:
    """``paper:/m.json?p_min=0.7`` -> ``/m.json``; None for a policy without a model."""
    kind, _, rest = policy.partition(":")
    return rest.split("?", 1)[0] if kind in ("paper", "kok") and rest else None


def _experiment_replay(a: str, b: str, cfg: ReproduceConfig, rows: pd.DataFrame, out: Path) -> str | None:
    """The experiment's first match played again with a log (same seed: the same match, checked
    against its row) and its replay page, scored by A's model; the page's link, or None."""
    from goalmine import _core, experiment, view

    (pair, seed, side), = experiment.paired_seeds(2, cfg.seed)[:1]
    log_dir = out / "replay"
    # A run into a directory of an earlier run replaces that run's log.
    for old in log_dir.glob("*.rc[gl]*"):
        old.unlink()
    logged = _core.play_experiment(a, b, [(pair, seed, side)], team=cfg.experiment_team, profile=cfg.profile,
                                   workers=1, log_dir=str(log_dir))
    first = rows.iloc[0]
    if (logged[0]["goals_a"], logged[0]["goals_b"]) != (int(first["goals_a"]), int(first["goals_b"])):
        return None
    (rcg,) = log_dir.glob("*.rcg.gz")
    view.write_replay(rcg, out / "replay.html", model=_model_of(a))
    return f"{out.name}/replay.html"


def _shot_replays(live: play.LiveTournament, model: Path, cfg: ReproduceConfig, out: Path) -> list[dict[str, Any]]:
    """Replays of the tournament's shots the model scores best and worst: each match played again
    with its seed and a log (the same match), the page opened at the shot."""
    from goalmine import _core, view

    shots = live.shots
    if not len(shots):
        return []
    scores = np.asarray(_core.score_features(str(model), shots[data.feature_names()].to_numpy(float).tolist()))
    if not np.isfinite(scores).any():
        return []
    links = []
    for label, i in (("best", int(np.nanargmax(scores))), ("worst", int(np.nanargmin(scores)))):
        row = shots.iloc[i]
        m = live.matches[int(str(row["source"]).split(":", 1)[1])]
        result = play.play_match(m.left, m.right, seed=m.result.seed, profile=cfg.profile, log_dir=out / label,
                                 gzip=True, cycles=cfg.cycles)
        if result.rcg is None or result.score != m.result.score:
            continue
        replay = view.write_replay(result.rcg, out / f"{label}.html", model=model)
        k = next((j for j, s in enumerate(replay.data["shots"]) if s["cycle"] == int(row["cycle"])
                  and s["side"] == row["side"] and s["unum"] == int(row["shooter_unum"])), None)
        anchor = f"#shot={k + 1}&zoom=1" if k is not None else f"#cycle={int(row['cycle'])}&zoom=1"
        links.append({"label": label, "page": f"{out.name}/{label}.html{anchor}", "score": float(scores[i]),
                      "outcome": str(row["outcome"]), "cycle": int(row["cycle"]), "match": f"{m.left} vs {m.right}",
                      "seed": m.result.seed})
    return links


def _kok_sweep(experiment1: dict[str, Any], mlp: str, lda: str, cfg: ReproduceConfig, out: Path,
               progress: StepProgress) -> list[dict[str, Any]]:
    """Experiment 1 again for each of ``cfg.kok_thresholds`` but the first, which is experiment 1's own."""
    rows = []
    for k, t in enumerate(cfg.kok_thresholds):
        if k == 0:
            exp, where = experiment1, experiment1["dir"]
        else:
            name = f"threshold-{t:g}"
            exp = _experiment(f"Kok threshold {t:g}", f"paper:{mlp}", f"kok:{lda}?threshold={t:g}", "paper (MLP)",
                              f"kok (LDA, threshold {t:g})", cfg, out / name, progress)
            where = f"{out.name}/{name}"
        a, b = exp["table2"]["a"], exp["table2"]["b"]
        wilcoxon = exp["results"]["tests"].get("goals_wilcoxon_pairs", {})
        rows.append({"threshold": t, "dir": where, "kok_kicks_per_match": b["kicks_mean"],
                     "kok_goals_per_match": b["goals_mean"], "kok_effectiveness": b["effectiveness"],
                     "paper_kicks_per_match": a["kicks_mean"], "paper_goals_per_match": a["goals_mean"],
                     "paper_effectiveness": a["effectiveness"], "goals_p_value": wilcoxon.get("p_value")})
    return rows


# -- the whole run ------------------------------------------------------------------------------


def run(config: ReproduceConfig, out_dir: str | Path, *, progress: StepProgress | None = None) -> ReproduceResult:
    """Runs every step into ``out_dir`` and writes ``index.html`` and ``summary.json``."""
    from goalmine import analysis
    from goalmine.models import read_shots
    from goalmine.models._evaluate import evaluate, write_report

    prog = progress or _no_progress
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    seconds: dict[str, float] = {}
    notes: list[str] = []
    t_all = time.perf_counter()

    t0 = time.perf_counter()
    live, shots_path = _tournament(config, out / "tournament", prog)
    seconds["(a) tournament + live mining"] = time.perf_counter() - t0

    t0 = time.perf_counter()
    advance = prog("shot detector vs intents", None)
    quality = detection_quality(live.live, live.shots, live.blocked)
    quality.pairs.to_parquet(out / "tournament" / "intents.parquet", index=False)
    advance(1)
    seconds["detection quality"] = time.perf_counter() - t0

    t0 = time.perf_counter()
    advance = prog(f"(b) univariate analysis of {len(live.shots)} shots", None)
    # The selection is a modelling choice: it sees the training matches only, never the test
    # matches the evaluation keeps out (the same split as `train` with this seed).
    from goalmine.models import read_shots as read_model_shots
    from goalmine.models import training_rows
    train_shots = training_rows(read_model_shots(shots_path), config.seed)
    an = analysis.analyze(train_shots, out / "analysis", n_boot=config.n_boot, seed=config.seed)
    advance(1)
    seconds["(b) univariate analysis"] = time.perf_counter() - t0

    t0 = time.perf_counter()
    model_paths = _models(shots_path, an.selected, config, out / "models", prog)
    seconds["(c) training"] = time.perf_counter() - t0

    t0 = time.perf_counter()
    advance = prog("(d) evaluation on the test matches", None)
    ev = evaluate([str(p) for p in model_paths.values()], read_shots(shots_path), seed=config.seed,
                  n_boot=config.n_boot)
    write_report(ev, out / "evaluation")
    advance(1)
    seconds["(d) evaluation"] = time.perf_counter() - t0
    by_name = {json.loads(p.read_text())["name"]: m for m, p in model_paths.items()}
    evaluation = []
    for r in ev.results:
        base = r.name.removesuffix(" [uncalibrated]")
        evaluation.append({**r.to_json(), "model": by_name.get(base, base)})
    best, selection = _best_learner(shots_path, config)
    notes.append(f"best learner for experiment 2 by validation log loss on the training matches: "
                 f"{', '.join(f'{k} {v:.4f}' for k, v in selection['log_loss'].items())}")

    t0 = time.perf_counter()
    advance = prog("replays of the best and worst scored shots", None)
    shot_replays = _shot_replays(live, model_paths["paper-mlp"].resolve(), config, out / "replays")
    advance(1)
    seconds["replays"] = time.perf_counter() - t0

    n, goals = len(live.shots), int(live.shots.goal.sum())
    res = ReproduceResult(out_dir=out, index=out / "index.html", config=config, shots=n, matches=len(live.matches),
                          goal_rate=goals / n if n else float("nan"), detection=quality, selected=an.selected,
                          evaluation=evaluation, best_learner=best, shot_replays=shot_replays, seconds=seconds,
                          notes=notes)
    # A report of the steps so far: a failing experiment still leaves one.
    write_index(res, live, an.table, out)
    if config.run_experiments:
        mlp, lda, best_path = (str(model_paths["paper-mlp"].resolve()), str(model_paths["kok-lda"].resolve()),
                               str(model_paths[best].resolve()))
        kok = f"kok:{lda}?threshold={config.kok_thresholds[0]:g}"
        plans = [("experiment1", f"paper:{mlp}", kok, "paper (MLP)", "kok (LDA)"),
                 ("experiment2", f"paper:{best_path}", f"paper:{mlp}", f"paper ({best})", "paper (MLP)")]
        for key, a, b, a_name, b_name in plans:
            t0 = time.perf_counter()
            res.experiments[key] = _experiment(key, a, b, a_name, b_name, config, out / key, prog)
            seconds[f"(e) {key}"] = time.perf_counter() - t0
        t0 = time.perf_counter()
        res.kok_sweep = _kok_sweep(res.experiments["experiment1"], mlp, lda, config, out / "kok-sweep", prog)
        seconds["(e) Kok threshold sweep"] = time.perf_counter() - t0
    else:
        notes.append("The experiments were not run (run_experiments=False).")
    seconds["total"] = time.perf_counter() - t_all
    write_index(res, live, an.table, out)
    (out / "summary.json").write_text(json.dumps(jsonable(res.summary()), indent=1) + "\n")
    return res


def tiny_config(**overrides: Any) -> ReproduceConfig:
    """A test-sized run (two presets, short matches, no experiments): every step but (e) in seconds."""
    base = ReproduceConfig(teams=("mid", "strong"), rounds=4, cycles=None, n_boot=50, experiment_matches=2,
                           run_experiments=False)
    return replace(base, **overrides)

