//! The HELIOS-style reach policy: shoot at the target across the mouth that
//! neither the goalie nor a defender reaches in time.

use super::paper::SigmaResolver;
use super::{goal_in_range, post_inset, ShootPolicy, ShotPlan, SigmaChoice};
use crate::kick::{self, KickState};
use crate::reach::{Mover, ReachModel, MAX_CYCLES};
use goalmine_core::{kinematics, math, pitch, PlayerId, PlayerState, Vec2};
use goalmine_mining::p_between_posts;
use goalmine_engine::Observation;

/// A candidate shot: from `ball` along unit `e` at `speed`, reaching the
/// goal line after `n` cycles, kicked `delay` cycles from now.
#[derive(Debug, Clone, Copy)]
struct ShotLine {
    ball: Vec2,
    e: Vec2,
    speed: f64,
    n: usize,
    delay: u32,
}

/// Cycles of slack over which the chance that no opponent gets to the ball
/// grows from even to likely: a logistic of the slack with this scale. The
/// reach model's cycles are a model of the opponents' running, not their
/// running, so one cycle either way is within its error.
const SLACK_SCALE: f64 = 1.0;

/// Shares of `ball_speed_max` tried for shots of two kicks.
const SHOT_SHARES: [f64; 3] = [1.0, 0.9, 0.8];

/// Slowest single-kick shot worth a try (m/cycle): helios-base's shoot
/// generator starts its speeds at 1.5.
const MIN_SHOT_SPEED: f64 = 1.5;

/// HELIOS-style: candidate targets across the mouth and kick speeds; shoots at
/// the best target neither goalie nor defenders reach in time.
///
/// For each target and speed, the ball's noise-free path to the goal line is
/// followed cycle by cycle; every opponent's reach cycles to each point come
/// from the dash/turn model (the goalie reaches with its catch area inside
/// its penalty area, the others with their kickable area). A target's slack
/// is the least, over opponents and points, of (opponent cycles - ball
/// cycles). The speeds are those the shooter will kick: its fastest single
/// kick, and faster shots of two kicks (one cycle more) only where no
/// opponent is within [`kick::TWO_KICK_SHOT_ROOM`], as the team's shot
/// takes them. Only targets whose slack exceeds `safety` are shot at.
///
/// Among them the policy takes the likeliest goal: the chance that the kick
/// noise keeps the ball between the posts (Kok's law refitted to the
/// match's physics, with shot mining's own `p_between_posts`) times a
/// logistic of the slack. A goalie that reaches no target thus no longer
/// sends the shot to the post farthest from him, where the noise puts it
/// wide: like helios-base's shoot generator, which scans inside an inset of
/// up to 1.5 m and rates targets nearer the middle higher, the shots aim
/// where they stay in. With the old tie-break (the target farthest from the
/// goalie) 36 of the 381 strong/elite shots of `goalmine compare --seed 101`
/// went wide, 11 of the 86 the goalie could not reach among them (real: 0
/// of 11).
#[derive(Debug, Clone)]
pub struct ReachPolicy {
    pub targets: usize,
    pub max_distance: f64,
    /// Cycles of slack a target needs to count as open.
    pub safety: f64,
    model: Option<ReachModel>,
    sigma: SigmaResolver,
}

impl PartialEq for ReachPolicy {
    fn eq(&self, o: &Self) -> bool {
        self.targets == o.targets && self.max_distance == o.max_distance && self.safety == o.safety
    }
}

impl ReachPolicy {
    pub fn new(targets: usize, max_distance: f64, safety: f64) -> Self {
        ReachPolicy { targets: targets.max(1), max_distance, safety, model: None, sigma: SigmaResolver::new(SigmaChoice::Refit) }
    }

    /// The slack (cycles) of a shot: the least, over opponents and the
    /// ball's points on the way, of opponent cycles minus ball cycles.
    fn slack(model: &ReachModel, opponents: &[PlayerState], goal_sign: f64, shot: &ShotLine) -> f64 {
        let ShotLine { ball, e, speed, n, delay } = *shot;
        let decay = model.ball_decay;
        let mut least = f64::from(MAX_CYCLES as u32);
        for o in opponents.iter().filter(|o| o.is_enabled()) {
            let m = Mover::from_state(o);
            let motion = model.motion(m.player_type);
            let radius = if o.is_goalie() { motion.catch_reach.max(motion.kickable_area) } else { motion.kickable_area };
            let from = model.inertia_point(&m);
            // Cheap bound: an opponent that cannot come within reach of the shot
            // line in the time the ball needs is no threat.
            let rel = from - ball;
            let along = rel.dot(e).clamp(0.0, kinematics::ball_travel(speed, decay, n as f64));
            let lateral = (rel - e * along).norm();
            let horizon = (n + delay as usize).min(MAX_CYCLES);
            if lateral - radius > motion.dash_table[horizon] + 0.5 {
                continue;
            }
            let mut travel = 0.0;
            let mut v = speed;
            for t in 1..=n {
                travel += v;
                v *= decay;
                let b = ball + e * travel;
                let r = if o.is_goalie() && !pitch::in_penalty_area(b, goal_sign, 0.0) { motion.kickable_area } else { radius };
                let cycles = model.cycles_to(&m, b, r) as f64;
                let ball_t = (t as u32 + delay) as f64;
                least = least.min(cycles - ball_t);
            }
        }
        least
    }
}

impl ShootPolicy for ReachPolicy {
    fn name(&self) -> &str {
        "reach"
    }

    fn decide(&mut self, obs: &Observation<'_>, shooter: PlayerId) -> Option<ShotPlan> {
        let (goal, ball, distance) = goal_in_range(obs, shooter, self.max_distance)?;
        let frame = obs.frame;
        let sp = &obs.profile.server;
        if !self.model.as_ref().is_some_and(|m| m.fits(obs.profile, obs.player_types)) {
            self.model = Some(ReachModel::new(obs.profile, obs.player_types));
        }
        let model = self.model.as_ref()?;
        let me = frame.player(shooter);
        let pt = goalmine_core::player_type_of(obs.player_types, me.player_type)?;
        let state = KickState {
            me_pos: me.pos,
            me_vel: me.vel,
            me_body: me.body.to_radians(),
            ball_pos: ball,
            ball_vel: frame.ball.vel,
        };
        let opponents = frame.team(shooter.side.opponent());
        let hw = sp.goal_half_width();
        let y_max = hw - post_inset(hw, distance);
        let goalie = frame.goalie(shooter.side.opponent()).map_or(goal, |g| g.pos);
        let sigma = self.sigma.get(obs.profile);
        let posts = (Vec2::new(goal.x, -hw), Vec2::new(goal.x, hw));
        let two_kicks = opponents.iter().filter(|o| o.is_enabled()).all(|o| o.pos.dist(me.pos) > kick::TWO_KICK_SHOT_ROOM);
        let mut best: Option<(f64, ShotPlan)> = None;
        for i in 0..self.targets {
            let y = if self.targets == 1 { 0.0 } else { -y_max + 2.0 * y_max * i as f64 / (self.targets - 1) as f64 };
            let target = Vec2::new(goal.x, y);
            let to = target - ball;
            let e = to / to.norm().max(1e-9);
            let one_kick = kick::max_speed_toward(sp, pt, &state, e.angle()).min(sp.ball_speed_max);
            let inside = p_between_posts(ball, e, target, posts, &sigma);
            let inside = if inside.is_nan() { 0.0 } else { inside };
            let two_kick_speeds = SHOT_SHARES.iter().map(|share| sp.ball_speed_max * share).filter(|&v| two_kicks && v > one_kick + 1e-6);
            for speed in std::iter::once(one_kick).filter(|&v| v >= MIN_SHOT_SPEED).chain(two_kick_speeds) {
                let Some(n) = kinematics::ball_cycles_to(to.norm(), speed, sp.ball_decay) else { continue };
                let n = (n.ceil() as usize).clamp(1, MAX_CYCLES);
                let delay = u32::from(speed > one_kick + 1e-6);
                let slack = Self::slack(model, opponents, goal.x.signum(), &ShotLine { ball, e, speed, n, delay });
                if slack <= self.safety {
                    continue;
                }
                // The likeliest goal; ties (both factors saturated) go to the
                // faster shot, then to the target farther from the goalie.
                let unreached = 1.0 / (1.0 + math::exp(-slack / SLACK_SCALE));
                let score = inside * unreached + 1e-3 * speed / sp.ball_speed_max + 1e-4 * goalie.dist(target).min(10.0);
                if best.as_ref().is_none_or(|b| score > b.0) {
                    best = Some((score, ShotPlan { target, speed }));
                }
            }
        }
        best.map(|(_, plan)| plan)
    }
}
