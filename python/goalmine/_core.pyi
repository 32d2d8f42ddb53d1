"""Stubs for goalmine's Rust extension module (private: use the public modules)."""

from collections.abc import Callable
from typing import Any, Literal, TypedDict

__all__ = ["__version__", "DEFAULT_MIN_GOAL_LINE_SPEED", "DEFAULT_MARGIN", "KOK_SIGMA_A", "KOK_SIGMA_D_MAX", "build_profile", "profile_names", "server_params", "pitch_geometry", "player_state_bits", "kick_noise", "replay_logs", "read_rcg", "read_rcl", "log_info",
           "presets", "play_match", "play_tournament", "play_tournament_shots", "bench_goalie",
           "extract_files", "feature_names", "paper_feature_names", "feature_table",
           "play_experiment", "paired_schedule", "kok_variables", "shot_views", "score_features", "serve",
           "connect_team", "play_server_matches", "tournament_schedule"]

__version__: str
DEFAULT_MIN_GOAL_LINE_SPEED: float
DEFAULT_MARGIN: float
KOK_SIGMA_A: float
KOK_SIGMA_D_MAX: float

class _KickNoiseDict(TypedDict):
    profile: str
    trials: int
    distances: list[float]
    std: list[float]
    mean: list[float]
    reached: list[int]
    kok: list[float]
    v0: float
    d_max: float
    fit_a: float

def build_profile() -> Literal["release", "debug"]: ...
def profile_names() -> list[str]: ...
def server_params(profile: str) -> dict[str, float | int | bool | str]: ...
def pitch_geometry() -> list[tuple[str, float]]: ...
def player_state_bits() -> list[tuple[str, int]]: ...
def kick_noise(
    profile: str,
    trials: int,
    seed: int,
    distances: list[float],
    source: str = "kick",
) -> _KickNoiseDict: ...
def replay_logs(
    pairs: list[tuple[str, str]],
    draws: int = 200,
    seed: int = 1,
    threads: int = 0,
    all_modes: bool = False,
    overrides: list[tuple[str, str]] = ...,
    progress: Callable[[int, int], object] | None = None,
    position_rounding: bool = True,
) -> str: ...
def read_rcg(path: str, lenient: bool = False) -> dict[str, Any]: ...
def read_rcl(path: str, lenient: bool = False) -> dict[str, Any]: ...
def log_info(path: str, lenient: bool = False) -> str: ...

class _PresetDict(TypedDict):
    name: str
    description: str
    skill: dict[str, Any]
    shoot: dict[str, Any]

class _TeamStatsDict(TypedDict):
    goals: int
    shots: int
    kicks: int
    passes: int
    tackles: int
    tackle_attempts: int
    goalie_catches: int
    goalie_punches: int
    possession: float
    kick_offs: int
    kick_ins: int
    corner_kicks: int
    goal_kicks: int
    free_kicks: int
    offsides: int
    fouls: int
    back_passes: int
    free_kick_faults: int
    catch_faults: int
    yellow_cards: int
    red_cards: int

class _IntentDict(TypedDict):
    time: int
    side: str
    unum: int
    target_x: float
    target_y: float
    speed: float

class _LogFilesDict(TypedDict):
    rcg: str
    rcl: str | None

class _MatchDict(TypedDict):
    seed: int
    teams: tuple[str, str]
    cycles: int
    steps: int
    halves: int
    finished: bool
    score: tuple[int, int]
    penalty_score: tuple[int, int] | None
    stats: tuple[_TeamStatsDict, _TeamStatsDict]
    intents: list[_IntentDict]
    log: _LogFilesDict | None

class _TournamentMatchDict(_MatchDict):
    index: int
    round: int
    left: str
    right: str
    left_index: int
    right_index: int

def presets() -> list[_PresetDict]: ...
def play_match(
    left: str,
    right: str,
    seed: int,
    profile: str = "v19",
    log_dir: str | None = None,
    gzip: bool = False,
    cycles: int | None = None,
) -> _MatchDict: ...
class _ServeLogDict(TypedDict):
    rcg: str
    rcl: str | None

class _ServeReportDict(TypedDict):
    teams: tuple[str, str]
    score: tuple[int, int]
    cycles: int
    steps: int
    finished: bool
    missed_cycles: int
    datagrams: int
    log: _ServeLogDict | None

def serve(
    host: str = "0.0.0.0",
    port: int = 6000,
    coach_port: int = 6001,
    olcoach_port: int = 6002,
    synch: bool = False,
    profile: str = "v19",
    fullstate_l: bool = False,
    fullstate_r: bool = False,
    seed: int = 1,
    log_dir: str | None = None,
    auto: bool = False,
    half_time: int | None = None,
    kick_off_wait: int | None = None,
    coach_mode: bool = False,
    players: int = 22,
    extra_halves: int = 2,
    penalty_shoot_outs: bool = True,
    on_ready: Callable[[int, int, int], None] | None = None,
) -> _ServeReportDict: ...
def play_tournament(
    teams: list[str],
    rounds: int,
    seed: int,
    workers: int,
    profile: str = "v19",
    log_dir: str | None = None,
    gzip: bool = True,
    progress: Callable[[int, int], object] | None = None,
    cycles: int | None = None,
) -> list[_TournamentMatchDict]: ...
def play_tournament_shots(
    teams: list[str],
    rounds: int,
    seed: int,
    workers: int,
    profile: str = "v19",
    progress: Callable[[int, int], object] | None = None,
    cycles: int | None = None,
    log_dir: str | None = None,
    gzip: bool = True,
) -> dict[str, Any]:
    """{"matches": [match dicts as play_tournament's], "shots": columns, "blocked": columns,
    "live": [{"index", "source", "match_id", "frames", "intents", "touches", "modes", "intent_features"}]};
    ``intent_features``: per intent, ``match`` (the index), ``cycle``, ``side``, ``shooter_unum`` and every
    shot variable of the planned (noise-free) kick, to join to ``shots`` by match, cycle, side and shooter."""
class _ExtractFileDict(TypedDict):
    path: str
    shots: int
    goals_in_shots: int
    blocked: int
    frames: int
    goals: int
    profile: str
    warnings: list[str]
    error: str | None
    rcl: str | None
    rcl_confirmed: int

class _ExtractDict(TypedDict):
    shots: dict[str, list[Any]]
    blocked: dict[str, list[Any]]
    files: list[_ExtractFileDict]

def extract_files(
    paths: list[str],
    margin: float = 2.0,
    workers: int = 0,
    progress: Callable[[int, int, str], object] | None = None,
    lenient: bool = False,
    sigma: str = "kok",
    min_kick_speed: float = 0.0,
    min_goal_line_speed: float = 0.5,
) -> _ExtractDict: ...
def feature_names() -> list[str]: ...
def paper_feature_names() -> list[str]: ...
def feature_table() -> list[tuple[str, str, str, bool]]: ...
class _ExperimentRowDict(TypedDict):
    pair: int
    seed: int
    a_side: str
    goals_a: int
    goals_b: int
    kicks_a: int
    kicks_b: int
    caught_a: int
    caught_b: int
    cycles: int
    penalties_a: int | None
    penalties_b: int | None
    finished: bool
def play_experiment(
    a: str,
    b: str,
    schedule: list[tuple[int, int, str]],
    team: str = "mid",
    profile: str = "v19",
    workers: int = 1,
    progress: Callable[[int, int], object] | None = None,
    cycles: int | None = None,
    log_dir: str | None = None,
) -> list[_ExperimentRowDict]: ...
def paired_schedule(n_matches: int, base_seed: int) -> list[tuple[int, int, str]] | None: ...
def kok_variables(
    ball_x: list[float],
    ball_y: list[float],
    goalie_x: list[float],
    goalie_y: list[float],
    target_y: list[float],
    goal_x: float,
) -> tuple[list[float], list[float]]: ...
class _TargetViewDict(TypedDict):
    x: float
    y: float
    vx: float
    vy: float
    p_inside_posts: float
    score: float
    kept: bool
    features: list[float]
class _ShotViewDict(TypedDict):
    targets: list[_TargetViewDict]
    in_range: bool
    chosen: int | None
    p_min: float
    score_min: float
    max_distance: float
    goalie: tuple[float, float, float] | None
def shot_views(
    path: str,
    shots: list[tuple[int, int, str, int]],
    model: str | None = None,
    lenient: bool = False,
    sigma: str = "kok",
) -> list[_ShotViewDict | None]: ...
def score_features(model: str, rows: list[list[float]]) -> list[float]: ...

class _GoalieBenchRowDict(TypedDict):
    distance: float
    shots: int
    on_target: int
    saveable: int
    saved: int
    saved_saveable: int
    saveable_wide: int
    goals: int
    caught: int
    cleared: int
    out: int
    efficiency: float

class _GoalieBenchDict(TypedDict):
    preset: str
    profile: str
    rows: list[_GoalieBenchRowDict]
    shots: dict[str, list[Any]]

def bench_goalie(
    preset: str,
    distances: list[float],
    shots: int,
    seed: int,
    workers: int,
    profile: str = "v19",
    max_angle_deg: float = 50.0,
    settle_cycles: int = 30,
    goalie_side: str = "left",
    progress: Callable[[int, int], object] | None = None,
) -> _GoalieBenchDict: ...

class _ConnectReportDict(TypedDict):
    side: str
    team_name: str
    unums: list[int]
    synch: bool
    time: int
    cycles_answered: int
    commands_sent: int
    score: list[int]
    finished: bool
    server_replies: list[tuple[str, int]]
    shots: int
    passes: int

def connect_team(
    preset: str,
    team_name: str,
    host: str = "127.0.0.1",
    port: int = 6000,
    players: list[int] | None = None,
    policy: str | None = None,
    seed: int = 1,
    init_timeout: float = 5.0,
    silence_timeout: float = 30.0,
) -> _ConnectReportDict: ...

class _ServerMatchRowDict(TypedDict):
    index: int
    seed: int
    status: str
    detail: str
    teams: list[str]
    ports: list[int]
    rcg: str | None
    rcl: str | None
    score: list[int] | None
    log_teams: list[str | None] | None
    players: list[int] | None
    cycles: int | None
    server_output: str
    left_output: str
    right_output: str
    seconds: float

def play_server_matches(
    matches: list[tuple[str, str, str, str, str, bool, bool, int, str, int | None, str, float]],
    workers: int = 1,
    progress: Callable[[int, int], object] | None = None,
) -> list[_ServerMatchRowDict]: ...
def tournament_schedule(teams: int, rounds: int, seed: int) -> list[tuple[int, int, int, int, int]]: ...
