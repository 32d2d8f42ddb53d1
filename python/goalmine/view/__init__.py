"""A self-contained browser replay of a game log with its shots and the model's view.

``goalmine view FILE.rcg[.gz] -o replay.html [--shots shots.parquet] [--model model.json]``
writes one HTML file (data, script and style inlined; no network): the match on a
pitch to scale, the shots on the timeline, and for a selected shot the paper
policy's 15 target points coloured by Kok's P(inside posts) and by the model's
score, the goalie's catch reach, the shot's variables and the policy's decision.
The targets, probabilities, scores and the decision are computed in Rust by the
code the players run (goalmine-team's ``paper_view``).

>>> replay = write_replay("match.rcg.gz", "replay.html")   # doctest: +SKIP
>>> replay.frames, replay.shots                           # doctest: +SKIP
(6749, 10)
"""

from goalmine.view._build import BODY_SCALE, POSITION_SCALE, Replay, build_replay, render_html, write_replay

__all__ = ["BODY_SCALE", "POSITION_SCALE", "Replay", "build_replay", "render_html", "write_replay"]
