//! `ServerParams`: rcssserver's `server_param` line, with rcssserver-19 defaults.
//!
//! Its length is the table of every server parameter: their one home.

use super::{param_table, ParamError};
use serde::{Deserialize, Serialize};

param_table! {
    /// The server parameters the physics and the referee use, named exactly as
    /// in rcssserver's `server_param` line. `Default` is rcssserver 19.0.0;
    /// [`crate::Profile::v11`] gives the 2005-2007 era. Units: metres, cycles
    /// (`m/cycle` for speeds), degrees for angles, seconds for `half_time` and
    /// `extra_half_time`, milliseconds for `simulator_step`.
    pub struct ServerParams {
        /// Goal mouth width (m); posts at y = +-goal_width/2.
        goal_width: f64 = 14.02,
        /// Ball radius (m).
        ball_size: f64 = 0.085,
        /// Ball velocity kept per cycle.
        ball_decay: f64 = 0.94,
        /// Ball movement noise factor (noise length up to ball_rand * |v|).
        ball_rand: f64 = 0.05,
        /// Ball speed cap (m/cycle), applied in cycles with an acceleration.
        ball_speed_max: f64 = 3.0,
        /// Ball acceleration cap (m/cycle^2).
        ball_accel_max: f64 = 2.7,
        /// Ball weight (wind only).
        ball_weight: f64 = 0.2,
        /// Player radius (m), default type.
        player_size: f64 = 0.3,
        /// Player velocity kept per cycle, default type.
        player_decay: f64 = 0.4,
        /// Player movement, turn and bipedal-dash noise factor.
        player_rand: f64 = 0.1,
        /// Player weight (wind only).
        player_weight: f64 = 60.0,
        /// Player speed cap (m/cycle).
        player_speed_max: f64 = 1.05,
        /// Lowest reachable speed a heterogeneous type may have (m/cycle).
        player_speed_max_min: f64 = 0.75,
        /// Player acceleration cap (m/cycle^2).
        player_accel_max: f64 = 1.0,
        /// Dash power to acceleration, default type.
        dash_power_rate: f64 = 0.006,
        /// Turn inertia, default type.
        inertia_moment: f64 = 5.0,
        /// Kickable margin beyond the bodies (m), default type.
        kickable_margin: f64 = 0.7,
        /// Kick power to acceleration.
        kick_power_rate: f64 = 0.027,
        /// Kick noise factor, default type.
        kick_rand: f64 = 0.1,
        /// Kick noise multiplier for the left team.
        kick_rand_factor_l: f64 = 1.0,
        /// Kick noise multiplier for the right team.
        kick_rand_factor_r: f64 = 1.0,
        /// Player noise multiplier for the left team.
        prand_factor_l: f64 = 1.0,
        /// Player noise multiplier for the right team.
        prand_factor_r: f64 = 1.0,
        /// Stamina ceiling.
        stamina_max: f64 = 8000.0,
        /// Stamina recovered per cycle at recovery 1, default type.
        stamina_inc_max: f64 = 45.0,
        /// Stamina a dash may use beyond 0, default type.
        extra_stamina: f64 = 50.0,
        /// Stamina recoverable per half; negative = unlimited.
        stamina_capacity: f64 = 130600.0,
        /// Initial recovery.
        recover_init: f64 = 1.0,
        /// Recovery falls when stamina <= recover_dec_thr * stamina_max.
        recover_dec_thr: f64 = 0.3,
        /// Recovery decrement per cycle.
        recover_dec: f64 = 0.002,
        /// Recovery floor.
        recover_min: f64 = 0.5,
        /// Initial effort.
        effort_init: f64 = 1.0,
        /// Effort falls when stamina <= effort_dec_thr * stamina_max.
        effort_dec_thr: f64 = 0.3,
        /// Effort decrement per cycle.
        effort_dec: f64 = 0.005,
        /// Effort floor, default type.
        effort_min: f64 = 0.6,
        /// Effort rises when stamina >= effort_inc_thr * stamina_max.
        effort_inc_thr: f64 = 0.6,
        /// Effort increment per cycle.
        effort_inc: f64 = 0.01,
        /// Kick power ceiling.
        maxpower: f64 = 100.0,
        /// Kick power floor.
        minpower: f64 = -100.0,
        /// Dash power ceiling.
        max_dash_power: f64 = 100.0,
        /// Dash power floor (0 since v17; -100 before).
        min_dash_power: f64 = 0.0,
        /// Dash direction ceiling (deg).
        max_dash_angle: f64 = 180.0,
        /// Dash direction floor (deg).
        min_dash_angle: f64 = -180.0,
        /// Dash directions are rounded to multiples of this (deg).
        dash_angle_step: f64 = 1.0,
        /// Dash effectiveness at +-90 deg.
        side_dash_rate: f64 = 0.4,
        /// Dash effectiveness at 180 deg.
        back_dash_rate: f64 = 0.7,
        /// Slowness factor for the left team in y < 0.
        slowness_on_top_for_left_team: f64 = 1.0,
        /// Slowness factor for the right team in y < 0.
        slowness_on_top_for_right_team: f64 = 1.0,
        /// Turn moment ceiling (deg).
        maxmoment: f64 = 180.0,
        /// Turn moment floor (deg).
        minmoment: f64 = -180.0,
        /// turn_neck moment ceiling (deg).
        maxneckmoment: f64 = 180.0,
        /// turn_neck moment floor (deg).
        minneckmoment: f64 = -180.0,
        /// Neck angle ceiling relative to the body (deg).
        maxneckang: f64 = 90.0,
        /// Neck angle floor relative to the body (deg).
        minneckang: f64 = -90.0,
        /// Distance within which players sense everything (m).
        visible_distance: f64 = 3.0,
        /// Half of the normal view width (deg).
        visible_angle: f64 = 90.0,
        /// Catch rectangle length (m).
        catchable_area_l: f64 = 1.2,
        /// Catch rectangle width (m).
        catchable_area_w: f64 = 1.0,
        /// Catch success probability inside the reliable area.
        catch_probability: f64 = 1.0,
        /// Cycles after a catch attempt during which the goalie cannot catch.
        catch_ban_cycle: i64 = 5,
        /// Moves a goalie holding the ball may make.
        goalie_max_moves: i64 = 2,
        /// Catch direction ceiling (deg).
        max_catch_angle: f64 = 90.0,
        /// Catch direction floor (deg).
        min_catch_angle: f64 = -90.0,
        /// Tackle reach in front of the body (m).
        tackle_dist: f64 = 2.0,
        /// Tackle reach behind the body (m).
        tackle_back_dist: f64 = 0.0,
        /// Tackle width (m).
        tackle_width: f64 = 1.25,
        /// Exponent of the tackle failure probability.
        tackle_exponent: f64 = 6.0,
        /// Cycles a tackler is frozen.
        tackle_cycles: i64 = 10,
        /// Tackle power to acceleration.
        tackle_power_rate: f64 = 0.027,
        /// Tackle power forwards.
        max_tackle_power: f64 = 100.0,
        /// Tackle power backwards.
        max_back_tackle_power: f64 = 0.0,
        /// Tackle noise multiplier over kick_rand.
        tackle_rand_factor: f64 = 2.0,
        /// Exponent of the tackle failure probability for an intentional foul.
        foul_exponent: f64 = 10.0,
        /// Cycles a fouled player lies down.
        foul_cycles: i64 = 5,
        /// Probability that the referee sees a foul, default type.
        foul_detect_probability: f64 = 0.5,
        /// Probability that a detected foul gives a red card.
        red_card_probability: f64 = 0.0,
        /// Length of a normal half (s); negative switches timing off.
        half_time: i64 = 300,
        /// Length of one cycle (ms).
        simulator_step: i64 = 100,
        /// Number of normal halves.
        nr_normal_halfs: i64 = 2,
        /// Number of extra halves.
        nr_extra_halfs: i64 = 2,
        /// Length of an extra half (s).
        extra_half_time: i64 = 100,
        /// Penalty shoot-out after a draw in extra time.
        penalty_shoot_outs: bool = true,
        /// Golden goal in extra time.
        golden_goal: bool = false,
        /// Free-kick timeout and ball-stuck timeout (cycles).
        drop_ball_time: i64 = 100,
        /// Radius within which a ball counts as stuck (m).
        ball_stuck_area: f64 = 3.0,
        /// Whether offside is called.
        use_offside: bool = true,
        /// Distance within which an offside candidate is active (m).
        offside_active_area_size: f64 = 2.5,
        /// How far offenders are kept back after offside (m).
        offside_kick_margin: f64 = 9.15,
        /// Players may not stand in the opponent half at kick-off.
        forbid_kick_off_offside: bool = true,
        /// Back passes to the goalie are fouls.
        back_passes: bool = true,
        /// Kicking twice in a free kick is a fault.
        free_kick_faults: bool = true,
        /// Goal kicks must leave the penalty area.
        proper_goal_kicks: bool = false,
        /// Number of retaken goal kicks allowed.
        max_goal_kicks: i64 = 3,
        /// Corner kick distance from the corner (m).
        ckick_margin: f64 = 1.0,
        /// Cycles before an automatic kick-off.
        kick_off_wait: i64 = 100,
        /// Automatic kick-offs.
        auto_mode: bool = false,
        /// Wind force.
        wind_force: f64 = 0.0,
        /// Wind direction (deg).
        wind_dir: f64 = 0.0,
        /// Wind noise.
        wind_rand: f64 = 0.0,
        /// Disables the wind altogether.
        wind_none: bool = false,
        /// Penalty spot distance from the centre (m).
        pen_dist_x: f64 = 42.5,
        /// How far the goalie may come out in a penalty (m).
        pen_max_goalie_dist_x: f64 = 14.0,
        /// Kicks per team in a shoot-out.
        pen_nr_kicks: i64 = 5,
        /// Extra kicks per team in a shoot-out.
        pen_max_extra_kicks: i64 = 5,
        /// Several kicks allowed in one penalty.
        pen_allow_mult_kicks: bool = true,
        /// Cycles from penalty_ready to the deadline of the kick.
        pen_ready_wait: i64 = 10,
        /// Cycles to set up a penalty.
        pen_setup_wait: i64 = 70,
        /// Cycles a taken penalty may run.
        pen_taken_wait: i64 = 150,
        /// Cycles before the setup of a penalty.
        pen_before_setup_wait: i64 = 10,
        /// In a shoot-out the referee puts misplaced players back (the kicker
        /// next to the ball, its goalie beside the goal, the others in the
        /// centre circle) instead of calling a foul.
        pen_coach_moves_players: bool = true,
        /// Illegal defence: players counted (0 = off).
        illegal_defense_number: i64 = 0,
        /// Below this speed (m/cycle) the ball counts as stopped.
        stopped_ball_vel: f64 = 0.01,
        /// Control radius reported to clients (unused by the physics).
        control_radius: f64 = 2.0,
        /// Quantisation step of player/ball distances in see messages.
        quantize_step: f64 = 0.1,
        /// Quantisation step of landmark distances in see messages.
        quantize_step_l: f64 = 0.01,
        /// Version of the game log written.
        game_log_version: i64 = 6,
        /// Game logs compressed (gzip level).
        game_log_compression: i64 = 0,
        /// Text (command) logs compressed (gzip level).
        text_log_compression: i64 = 0,
        /// Referee calls and messages recorded in the rcg.
        record_messages: bool = false,
        /// Synchronous mode.
        synch_mode: bool = false,
        /// Players get fullstate (left).
        fullstate_l: bool = false,
        /// Players get fullstate (right).
        fullstate_r: bool = false,
        /// The log date prefix format.
        log_date_format: String = "%Y%m%d%H%M%S-".to_string(),
    }
}

/// Behaviour that changed between server versions without a parameter of its
/// own. Part of a [`crate::Profile`], never of the `server_param` line.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Rules {
    /// How movement noise is drawn (polar since 12.0, square before).
    pub noise_model: NoiseModel,
    /// Which offside rule the referee applies.
    pub offside_rule: OffsideRule,
    /// v11 quirk: effort rose once stamina was above effort_dec_thr, not effort_inc_thr.
    pub effort_inc_uses_dec_thr: bool,
    /// Dash with a direction and side/back rates (v13+).
    pub dash_with_direction: bool,
    /// The clock advances by one in the cycle that leaves a stoppage (15.1+).
    pub clock_tick_leaving_stoppage: bool,
    /// The catch ban starts with every legal attempt (v14+), not only on success.
    pub catch_ban_on_attempt: bool,
    /// A failed catch inside the stretched area punches the ball (v15+).
    pub punch_on_failed_catch: bool,
    /// The stretch model of the catch area (v14+).
    pub catch_stretch: bool,
    /// The tackle argument is a direction (v12+), not a power.
    pub tackle_by_direction: bool,
    /// Fouls by tackles (v14+).
    pub fouls: bool,
    /// Offenders are cleared only in the last 5 cycles of a stoppage (v15+);
    /// every cycle before.
    pub late_stoppage_clearing: bool,
    /// Extra halves last `half_time` when false (before 13), `extra_half_time` when true.
    pub extra_half_time_param: bool,
}

/// Movement noise (rcss-physics.md section 3).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum NoiseModel {
    /// Length U(0, rand*|v|), direction U(-pi, pi): v12 and later.
    Polar,
    /// Each axis U(-rand*|v|, rand*|v|): v11 and before.
    Square,
}

/// Offside rule (rcss-physics.md section 9).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum OffsideRule {
    /// Called when a candidate plays or tries to play the ball within 2.5 m (v15+).
    PlaysBall,
    /// Called as soon as a candidate comes within 2.5 m of the ball (v11).
    ComesNear,
}

impl Rules {
    /// rcssserver 19.
    pub const fn v19() -> Self {
        Rules {
            noise_model: NoiseModel::Polar,
            offside_rule: OffsideRule::PlaysBall,
            effort_inc_uses_dec_thr: false,
            dash_with_direction: true,
            clock_tick_leaving_stoppage: true,
            catch_ban_on_attempt: true,
            punch_on_failed_catch: true,
            catch_stretch: true,
            tackle_by_direction: true,
            fouls: true,
            late_stoppage_clearing: true,
            extra_half_time_param: true,
        }
    }

    /// rcssserver 9.x-11.1 (2004-2007).
    pub const fn v11() -> Self {
        Rules {
            noise_model: NoiseModel::Square,
            offside_rule: OffsideRule::ComesNear,
            effort_inc_uses_dec_thr: true,
            dash_with_direction: false,
            clock_tick_leaving_stoppage: false,
            catch_ban_on_attempt: false,
            punch_on_failed_catch: false,
            catch_stretch: false,
            tackle_by_direction: false,
            fouls: false,
            late_stoppage_clearing: false,
            extra_half_time_param: false,
        }
    }
}

impl Default for Rules {
    fn default() -> Self {
        Rules::v19()
    }
}

impl ServerParams {
    /// The 2005-2007 server (9.x-11.1) values that differ from v19.
    pub fn v11() -> Self {
        ServerParams {
            ball_speed_max: 2.7,
            player_speed_max: 1.2,
            player_speed_max_min: 1.2,
            kick_rand: 0.0,
            stamina_max: 4000.0,
            extra_stamina: 0.0,
            stamina_capacity: -1.0,
            catchable_area_l: 2.0,
            min_dash_power: -100.0,
            max_dash_angle: 0.0,
            min_dash_angle: 0.0,
            dash_angle_step: 90.0,
            side_dash_rate: 0.0,
            back_dash_rate: 0.0,
            max_catch_angle: 180.0,
            min_catch_angle: -180.0,
            tackle_back_dist: 0.5,
            tackle_width: 1.0,
            max_back_tackle_power: 50.0,
            tackle_rand_factor: 0.0,
            foul_detect_probability: 0.0,
            extra_half_time: 300,
            golden_goal: true,
            drop_ball_time: 200,
            game_log_version: 3,
            ..ServerParams::default()
        }
    }

    /// Cycles in a normal half; None when timing is off (negative half_time).
    pub fn half_time_cycles(&self) -> Option<u32> {
        (self.half_time >= 0).then(|| (self.half_time * 1000 / self.simulator_step.max(1)) as u32)
    }

    /// Cycles in an extra half.
    pub fn extra_half_time_cycles(&self) -> u32 {
        (self.extra_half_time.max(0) * 1000 / self.simulator_step.max(1)) as u32
    }

    /// Half of the goal mouth (m).
    pub fn goal_half_width(&self) -> f64 {
        self.goal_width / 2.0
    }

    /// Kickable distance, centre to centre, for the default type (m).
    pub fn kickable_area(&self) -> f64 {
        self.player_size + self.ball_size + self.kickable_margin
    }

    /// Farthest a ball kicked from rest travels (m): ball_accel_max / (1 - decay),
    /// capped by ball_speed_max.
    pub fn max_kick_travel(&self) -> f64 {
        self.ball_accel_max.min(self.ball_speed_max) / (1.0 - self.ball_decay)
    }

    /// The line x the goal test uses: the goal line plus the ball radius (m).
    pub fn goal_line_x(&self) -> f64 {
        crate::pitch::HALF_LENGTH + self.ball_size
    }

    /// Kick noise multiplier for a side.
    pub fn kick_rand_factor(&self, side: crate::Side) -> f64 {
        match side {
            crate::Side::Left => self.kick_rand_factor_l,
            crate::Side::Right => self.kick_rand_factor_r,
        }
    }

    /// Player noise multiplier for a side.
    pub fn prand_factor(&self, side: crate::Side) -> f64 {
        match side {
            crate::Side::Left => self.prand_factor_l,
            crate::Side::Right => self.prand_factor_r,
        }
    }

    /// Every value out of its physical range, all at once.
    pub fn validate(&self) -> Result<(), ParamError> {
        let mut problems = Vec::new();
        let mut check = |name: &'static str, value: f64, ok: bool, expected: &'static str| {
            if !ok || value.is_nan() {
                problems.push(ParamError::OutOfRange { param: name, value, expected });
            }
        };
        let unit = "a value in [0, 1)";
        let pos = "a positive value";
        let nonneg = "a value >= 0";
        for (name, v) in [
            ("ball_decay", self.ball_decay),
            ("player_decay", self.player_decay),
        ] {
            check(name, v, (0.0..1.0).contains(&v), unit);
        }
        for (name, v) in [
            ("goal_width", self.goal_width),
            ("ball_size", self.ball_size),
            ("player_size", self.player_size),
            ("ball_speed_max", self.ball_speed_max),
            ("ball_accel_max", self.ball_accel_max),
            ("player_speed_max", self.player_speed_max),
            ("player_accel_max", self.player_accel_max),
            ("dash_power_rate", self.dash_power_rate),
            ("kick_power_rate", self.kick_power_rate),
            ("stamina_max", self.stamina_max),
            ("catchable_area_l", self.catchable_area_l),
            ("catchable_area_w", self.catchable_area_w),
            ("simulator_step", self.simulator_step as f64),
            ("maxpower", self.maxpower),
            ("max_dash_power", self.max_dash_power),
        ] {
            check(name, v, v > 0.0 && v.is_finite(), pos);
        }
        for (name, v) in [
            ("ball_rand", self.ball_rand),
            ("player_rand", self.player_rand),
            ("kick_rand", self.kick_rand),
            ("kickable_margin", self.kickable_margin),
            ("inertia_moment", self.inertia_moment),
            ("stamina_inc_max", self.stamina_inc_max),
            ("extra_stamina", self.extra_stamina),
            ("tackle_dist", self.tackle_dist),
            ("tackle_back_dist", self.tackle_back_dist),
            ("tackle_width", self.tackle_width),
            ("ball_stuck_area", self.ball_stuck_area),
            ("catch_ban_cycle", self.catch_ban_cycle as f64),
            ("tackle_cycles", self.tackle_cycles as f64),
            ("drop_ball_time", self.drop_ball_time as f64),
        ] {
            check(name, v, v >= 0.0 && v.is_finite(), nonneg);
        }
        for (name, v) in [
            ("catch_probability", self.catch_probability),
            ("foul_detect_probability", self.foul_detect_probability),
            ("red_card_probability", self.red_card_probability),
        ] {
            check(name, v, (0.0..=1.0).contains(&v), "a probability in [0, 1]");
        }
        check(
            "goal_width",
            self.goal_width,
            self.goal_width < crate::pitch::WIDTH,
            "a goal narrower than the pitch (68 m)",
        );
        ParamError::collect(problems)
    }
}
