//! The plain C structs and constants of the header (`include/goalmine.h`).
//! Every field a caller writes is an integer or a double: no Rust enum, bool
//! or reference crosses the boundary, so no bit pattern a C program can write
//! is undefined behaviour here; the library checks the values instead.

use goalmine_core::PlayerType;

/// The version of the structs below; bumped whenever one changes layout.
pub const GM_ABI_VERSION: u32 = 1;
/// Players a scene holds: 11 a side.
pub const GM_MAX_PLAYERS: usize = 22;
/// Heterogeneous player types a scene holds (rcssserver 19 sends 18).
pub const GM_MAX_PLAYER_TYPES: usize = 32;
/// Shot variables per kick (`gm_feature_count()`; goalmine-mining's table).
pub const GM_FEATURE_COUNT: usize = 36;
/// The most target points a decision may scan.
pub const GM_MAX_TARGETS: usize = 101;
// The header needs literals; these hold them to the crates that own the numbers.
const _: () = assert!(GM_FEATURE_COUNT == goalmine_mining::N_FEATURES);
const _: () = assert!(GM_MAX_TARGETS == goalmine_team::MAX_POINTS);

/// `gm_player.side`: a team-mate of the kicker (or the kicker).
pub const GM_SIDE_OWN: i32 = 0;
/// `gm_player.side`: an opponent (the goalie and defenders of the attacked goal).
pub const GM_SIDE_OPPONENT: i32 = 1;

/// `gm_options.sigma`: Kok et al.'s sigma(d) = -1.88 ln(1 - d/45).
pub const GM_SIGMA_KOK: i32 = 0;
/// `gm_options.sigma`: the same law refitted to the parameters' physics
/// (measured once per `gm_params`, on first use: about a second).
pub const GM_SIGMA_REFIT: i32 = 1;

/// `gm_features` kick speed: the fastest one kick gives towards the target.
pub const GM_KICK_SPEED_MAX: f64 = -1.0;

/// The result of every call that can fail; `gm_last_error()` says why.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum gm_status {
    GM_OK = 0,
    /// A required pointer was NULL.
    GM_ERR_NULL = 1,
    /// A value out of its range (an option, a side, a unum, a play mode, a flag).
    GM_ERR_INVALID = 2,
    /// A coordinate, velocity, angle or parameter is NaN or infinite.
    GM_ERR_NOT_FINITE = 3,
    /// More than 11 players of one side, or more than `GM_MAX_PLAYERS` / `GM_MAX_PLAYER_TYPES` entries.
    GM_ERR_TOO_MANY = 4,
    /// A player's type id is not in the scene's player types table.
    GM_ERR_UNKNOWN_PLAYER_TYPE = 5,
    /// A file could not be read.
    GM_ERR_IO = 6,
    /// A model file is not a valid goalmine model file.
    GM_ERR_MODEL = 7,
    /// A model reads variables that goalmine-mining does not compute, or is the wrong kind (Kok needs an LDA).
    GM_ERR_MODEL_FEATURES = 8,
    /// A parameter line, name or value is wrong, or an unknown profile.
    GM_ERR_PARAMS = 9,
    /// An output buffer is shorter than needed.
    GM_ERR_BUFFER = 10,
    /// A bug inside the library (a Rust panic, caught at the boundary).
    GM_ERR_INTERNAL = 11,
}

/// A point or a velocity in the caller's coordinates (m, or m/cycle).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct gm_vec2 {
    pub x: f64,
    pub y: f64,
}

/// One player of a scene.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct gm_player {
    /// `GM_SIDE_OWN` or `GM_SIDE_OPPONENT`.
    pub side: i32,
    /// Uniform number, 1..11, unique per side.
    pub unum: i32,
    pub pos: gm_vec2,
    /// As the world model reports it (after the last step's decay), m/cycle.
    pub vel: gm_vec2,
    /// Body direction (deg), in the caller's coordinates.
    pub body: f64,
    /// Neck angle relative to the body (deg).
    pub neck: f64,
    /// Heterogeneous player type id: an `id` of the scene's `player_types`.
    pub type_id: i32,
    /// Non-zero for a goalie (at most one a side).
    pub goalie: i32,
    /// Non-zero when the caller knows where the player is; unseen players are
    /// left out of the decision (their other fields are not read).
    pub seen: i32,
}

/// One heterogeneous player type (a `player_type` line), named as rcssserver
/// names its parameters (goalmine-core's `PlayerType`).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct gm_player_type {
    pub id: i32,
    pub player_speed_max: f64,
    pub stamina_inc_max: f64,
    pub player_decay: f64,
    pub inertia_moment: f64,
    pub dash_power_rate: f64,
    pub player_size: f64,
    pub kickable_margin: f64,
    pub kick_rand: f64,
    pub extra_stamina: f64,
    pub effort_max: f64,
    pub effort_min: f64,
    pub kick_power_rate: f64,
    pub foul_detect_probability: f64,
    pub catchable_area_l_stretch: f64,
}

impl gm_player_type {
    /// goalmine-core's type. A struct literal without `..`: a field added to
    /// `PlayerType` fails to compile here until it is added above.
    pub fn to_core(&self) -> PlayerType {
        PlayerType {
            id: i64::from(self.id),
            player_speed_max: self.player_speed_max,
            stamina_inc_max: self.stamina_inc_max,
            player_decay: self.player_decay,
            inertia_moment: self.inertia_moment,
            dash_power_rate: self.dash_power_rate,
            player_size: self.player_size,
            kickable_margin: self.kickable_margin,
            kick_rand: self.kick_rand,
            extra_stamina: self.extra_stamina,
            effort_max: self.effort_max,
            effort_min: self.effort_min,
            kick_power_rate: self.kick_power_rate,
            foul_detect_probability: self.foul_detect_probability,
            catchable_area_l_stretch: self.catchable_area_l_stretch,
        }
    }

    /// The C struct of a core type (its id must fit an int).
    pub fn from_core(t: &PlayerType) -> gm_player_type {
        let PlayerType {
            id,
            player_speed_max,
            stamina_inc_max,
            player_decay,
            inertia_moment,
            dash_power_rate,
            player_size,
            kickable_margin,
            kick_rand,
            extra_stamina,
            effort_max,
            effort_min,
            kick_power_rate,
            foul_detect_probability,
            catchable_area_l_stretch,
        } = *t;
        gm_player_type {
            id: i32::try_from(id).unwrap_or(-1),
            player_speed_max,
            stamina_inc_max,
            player_decay,
            inertia_moment,
            dash_power_rate,
            player_size,
            kickable_margin,
            kick_rand,
            extra_stamina,
            effort_max,
            effort_min,
            kick_power_rate,
            foul_detect_probability,
            catchable_area_l_stretch,
        }
    }

    pub(crate) fn values(&self) -> [f64; 14] {
        [
            self.player_speed_max,
            self.stamina_inc_max,
            self.player_decay,
            self.inertia_moment,
            self.dash_power_rate,
            self.player_size,
            self.kickable_margin,
            self.kick_rand,
            self.extra_stamina,
            self.effort_max,
            self.effort_min,
            self.kick_power_rate,
            self.foul_detect_probability,
            self.catchable_area_l_stretch,
        ]
    }
}

/// The world as the kicker sees it, in the caller's own coordinates: the
/// attacked goal is at x = +52.5 when `attacks_positive_x` is 1, at x = -52.5
/// when it is 0 (librcsc's world model always attacks +x). The library
/// normalises. Angles in degrees, distances in metres, speeds in m/cycle.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct gm_scene {
    pub ball_pos: gm_vec2,
    /// As the world model reports it (after the last step's decay), m/cycle.
    pub ball_vel: gm_vec2,
    /// Entries used in `players`.
    pub n_players: u32,
    pub players: [gm_player; GM_MAX_PLAYERS],
    /// Entries used in `player_types`; 0 = every player is of the default
    /// type of the parameters (then every `type_id` must be 0).
    pub n_player_types: u32,
    pub player_types: [gm_player_type; GM_MAX_PLAYER_TYPES],
    /// The kicker: a seen `GM_SIDE_OWN` player with this unum.
    pub kicker_unum: i32,
    /// The game cycle (the `time` variable).
    pub cycle: u32,
    /// rcssserver's play mode id, as in its binary log (3 = play_on); carried
    /// into the world, it does not change the decision.
    pub play_mode: i32,
    /// 1 when the kicker attacks the goal at x = +52.5, 0 when it attacks x = -52.5.
    pub attacks_positive_x: i32,
}

impl Default for gm_scene {
    fn default() -> Self {
        gm_scene {
            ball_pos: gm_vec2::default(),
            ball_vel: gm_vec2::default(),
            n_players: 0,
            players: [gm_player::default(); GM_MAX_PLAYERS],
            n_player_types: 0,
            player_types: [gm_player_type::default(); GM_MAX_PLAYER_TYPES],
            kicker_unum: 0,
            cycle: 0,
            play_mode: goalmine_core::PlayMode::PlayOn as i32,
            attacks_positive_x: 1,
        }
    }
}

/// Options of `gm_decide` and `gm_decide_kok` (`gm_options_default()`: the paper's).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct gm_options {
    /// Target points across the goal mouth (the paper: 15), 1..`GM_MAX_TARGETS`.
    pub targets: u32,
    /// The paper's rule drops targets whose P(inside posts) is below this (0.7).
    pub p_min: f64,
    /// The paper's rule shoots if the best score exceeds this (0.5).
    pub score_min: f64,
    /// Kok's rule shoots if the best P(inside posts) x P(passes the goalie) exceeds this (0.5).
    pub kok_threshold: f64,
    /// `GM_SIGMA_KOK` or `GM_SIGMA_REFIT`.
    pub sigma: i32,
    /// No target is evaluated when the ball is farther than this from the goal centre (m; 35).
    pub max_distance: f64,
}

/// What a decision found. When `evaluated` is 0 no target could be scored
/// (the ball too far, every target dropped) and the other fields are NaN / -1.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct gm_decision {
    /// Non-zero: shoot at `target` with the kick below.
    pub shoot: i32,
    /// Non-zero when a best target exists (even if the rule does not shoot).
    pub evaluated: i32,
    /// The best target's index among the scanned points (0 = most negative y), or -1.
    pub best_index: i32,
    /// The best target on the goal line, caller's coordinates.
    pub target: gm_vec2,
    /// The one-kick maximum ball speed towards the target (m/cycle, after the kick).
    pub kick_speed: f64,
    /// Its direction (deg, caller's coordinates, global, not relative to the body).
    pub kick_direction: f64,
    /// Kok et al.'s probability that the ball passes between the posts.
    pub p_inside_posts: f64,
    /// The model's score of that kick.
    pub score: f64,
    /// What the rule compared with its threshold: the score (paper) or P(inside posts) x score (Kok).
    pub value: f64,
}

impl Default for gm_decision {
    /// What a decision that scored no target writes.
    fn default() -> Self {
        gm_decision::NONE
    }
}

impl gm_decision {
    pub(crate) const NONE: gm_decision = gm_decision {
        shoot: 0,
        evaluated: 0,
        best_index: -1,
        target: gm_vec2 {
            x: f64::NAN,
            y: f64::NAN,
        },
        kick_speed: f64::NAN,
        kick_direction: f64::NAN,
        p_inside_posts: f64::NAN,
        score: f64::NAN,
        value: f64::NAN,
    };
}

/// Parameters: a physics profile (opaque; `gm_params_default`, `gm_params_from_server_param`).
pub struct gm_params {
    pub(crate) profile: goalmine_core::Profile,
    /// Kok's law refitted to `profile`, measured on first use.
    pub(crate) refit: std::sync::OnceLock<goalmine_mining::SigmaModel>,
}

/// A loaded model file bound to the shot variables (opaque; `gm_model_load`).
pub struct gm_model {
    pub(crate) bound: std::sync::Arc<goalmine_model::BoundModel>,
}
