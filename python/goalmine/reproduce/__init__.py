"""``goalmine reproduce``: the paper end to end, into one directory and one report.

:mod:`~goalmine.reproduce.pipeline` runs the steps (tournament with live mining, analysis, four
models, evaluation, two experiments, replays) and writes ``summary.json``;
:mod:`~goalmine.reproduce.report` renders ``index.html`` from ``templates/index.html.j2``.

>>> result = run(ReproduceConfig.quick(), "out/reproduce")   # doctest: +SKIP
>>> result.index                                              # doctest: +SKIP
PosixPath('out/reproduce/index.html')
"""

from __future__ import annotations

from goalmine.reproduce.pipeline import PAPER, ReproduceConfig, ReproduceResult, StepProgress, run, tiny_config

__all__ = ["PAPER", "ReproduceConfig", "ReproduceResult", "StepProgress", "run", "tiny_config"]
