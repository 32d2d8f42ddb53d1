"""The planned kick's shot variables beside the detected shot's (training-serving skew):
``play_tournament_shots``' ``live[i]["intent_features"]``."""

from __future__ import annotations

import numpy as np
import pandas as pd

from goalmine import data, play


def test_intent_features_join_the_detected_shots_on_the_frame_the_shooter_saw() -> None:
    # Two rounds: with goalies that catch long shots, one round of short matches may detect a single shot.
    live = play.play_tournament_shots(["mid", "strong"], rounds=2, seed=11, workers=2, cycles=3000)
    names = data.feature_names()
    frames = []
    for m in live.live:
        f = pd.DataFrame(m["intent_features"])
        intents = pd.DataFrame(m["intents"])
        assert len(f) == len(intents)
        assert list(f.columns[:4]) == ["match", "cycle", "side", "shooter_unum"] and list(f.columns[4:]) == names
        assert (f["match"] == m["index"]).all()
        assert f["side"].tolist() == intents["side"].tolist() and f["shooter_unum"].tolist() == intents["unum"].tolist()
        # The planned kick: the intent's own speed, towards its target.
        np.testing.assert_allclose(f["kick_speed"], intents["speed"], rtol=1e-9)
        assert len(f) == 0 or (f["cycle"] == intents["time"]).mean() > 0.95, "the frame seen is the intent's cycle"
        frames.append(f)
    planned = pd.concat(frames, ignore_index=True)
    shots = live.shots.assign(match=live.shots["source"].str.removeprefix("match:").astype(int))
    keys = ["match", "cycle", "side", "shooter_unum"]
    joined = shots.merge(planned, on=keys, suffixes=("", "_planned"))
    assert len(joined) > 0.5 * len(shots) > 0, "most detected shots are an intent's kick"
    # Same frame, same ball: every variable of the situation agrees exactly; the kick's own
    # variables differ by the server's kick noise (and the team's decision noise) only.
    for name in ["ball_x", "ball_y", "goalie_x", "goalie_y", "time", "view_angle", "defenders_in_zone",
                 "dist_ball_goal_centre", "dist_ball_goalie"]:
        np.testing.assert_array_equal(joined[name].to_numpy(), joined[f"{name}_planned"].to_numpy(), err_msg=name)
    assert (joined["kick_speed"] - joined["kick_speed_planned"]).abs().max() < 0.5
    assert (joined["kick_speed"] != joined["kick_speed_planned"]).any(), "noise: the skew is measurable"
