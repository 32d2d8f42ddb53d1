//! The goalie benchmark: trainer-driven full-power shots at a preset's
//! goalie, each judged against the physics bound of a save.
//!
//! A shot: the ball rests `distance` m from the goal centre at an angle
//! within `max_angle_deg` of the goal axis; a shooter of the other side
//! stands behind it facing a uniformly random point between the posts. The
//! preset's goalie (its whole team code, acting only through client
//! commands) takes up its own position for that ball while the trainer
//! holds the ball still for `settle_cycles`; then the shooter kicks at full
//! power (the server's kick noise on) and the goalie plays on. Outcome:
//! goal, caught, punched or cleared (the goalie touched the ball and it
//! did not go in), or out (wide, without the goalie).
//!
//! The bound: from the frame that first shows the kicked ball (the one the
//! goalie reacts to), could a goalie of the same player type and state
//! have had the noise-free ball within its catchable area (stretch
//! included) inside its penalty area before the ball crossed the goal
//! line, by the team's dash/turn reach model
//! ([`goalmine_team::reach::ReachModel::first_catch_cycle`])? A shot on
//! target that passes this test is saveable; efficiency = saveable shots
//! saved / saveable shots that needed a save (not those the noisy ball
//! sent wide untouched).

use crate::batch::run_batch;
use crate::error::MatchError;
use goalmine_core::{
    pitch, BodyCommand, ClientCommand, Frame, PlayMode, PlayerId, Profile, Rng, Side, Vec2,
};
use goalmine_engine::{run_cycle, trainer, Client, Event, EventSink, Observation, World};
use goalmine_team::reach::{Mover, ReachModel, MAX_CYCLES};
use goalmine_team::{Preset, Team};

/// The goalie's side: it defends the goal at x = -52.5.
fn goalie_id(side: Side) -> PlayerId {
    PlayerId::new(side, 1)
}

fn shooter_id(side: Side) -> PlayerId {
    PlayerId::new(side.opponent(), 9)
}

/// The left goal's frame to the goalie's side and back (x mirrored for the right goal).
fn mirror(side: Side, v: Vec2) -> Vec2 {
    if side == Side::Left { v } else { Vec2::new(-v.x, v.y) }
}
/// Longest flight followed after the kick (cycles); a full kick stops after ~45 m.
const FLIGHT_CYCLES: u32 = 80;

/// What the benchmark runs.
#[derive(Debug, Clone)]
pub struct GoalieBenchConfig {
    pub profile: Profile,
    /// Distances of the ball from the goal centre (m).
    pub distances: Vec<f64>,
    /// Shots per distance.
    pub shots: usize,
    pub seed: u64,
    /// Largest angle of the ball off the goal axis (deg), drawn uniformly in +-this.
    pub max_angle_deg: f64,
    /// Cycles the goalie positions itself while the trainer holds the ball.
    pub settle_cycles: u32,
    pub workers: usize,
    /// The side whose goalie faces the shots (the figures are in the left goal's frame either way).
    pub goalie_side: Side,
}

impl GoalieBenchConfig {
    /// The defaults: +-50 deg, 30 settling cycles.
    pub fn new(
        profile: Profile,
        distances: Vec<f64>,
        shots: usize,
        seed: u64,
        workers: usize,
    ) -> Self {
        GoalieBenchConfig { profile, distances, shots, seed, max_angle_deg: 50.0, settle_cycles: 30, workers, goalie_side: Side::Left }
    }
}

/// How a shot ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BenchOutcome {
    Goal,
    Caught,
    /// The goalie touched the ball (a punch, a kick, its body) and it did not go in.
    Cleared,
    /// Wide of the goal, or stopped, without the goalie.
    Out,
}

impl BenchOutcome {
    pub fn name(self) -> &'static str {
        match self {
            BenchOutcome::Goal => "goal",
            BenchOutcome::Caught => "caught",
            BenchOutcome::Cleared => "cleared",
            BenchOutcome::Out => "out",
        }
    }

    pub fn saved(self) -> bool {
        matches!(self, BenchOutcome::Caught | BenchOutcome::Cleared)
    }
}

/// One shot of the benchmark (global coordinates, the goal at x = -52.5).
#[derive(Debug, Clone, PartialEq)]
pub struct BenchShot {
    pub distance: f64,
    /// Angle of the ball off the goal axis (deg, + = positive y).
    pub angle_deg: f64,
    pub ball: Vec2,
    /// The aimed point on the goal line (y).
    pub target_y: f64,
    /// The goalie when the kick is made (after settling).
    pub goalie: Vec2,
    /// Where the noise-free kicked ball crosses the goal line (y), NaN if it never does.
    pub cross_y: f64,
    /// Cycles from the first frame of the kicked ball until it crosses the line.
    pub ball_cycles: Option<u32>,
    pub on_target: bool,
    /// The bound: the first cycle a goalie could have had the ball within its catch reach.
    pub catch_cycle: Option<u32>,
    pub outcome: BenchOutcome,
}

impl BenchShot {
    /// On target and within the bound.
    pub fn saveable(&self) -> bool {
        self.on_target && self.catch_cycle.is_some()
    }
}

/// The figures of one distance.
#[derive(Debug, Clone, PartialEq)]
pub struct DistanceSummary {
    pub distance: f64,
    pub shots: usize,
    pub on_target: usize,
    pub saveable: usize,
    /// Shots the goalie caught or cleared (saveable or not).
    pub saved: usize,
    /// Saveable shots it saved.
    pub saved_saveable: usize,
    /// Saveable shots that went wide untouched (the noisy ball missed; no save was needed).
    pub saveable_wide: usize,
    pub goals: usize,
    pub caught: usize,
    pub cleared: usize,
    pub out: usize,
    /// saved_saveable / (saveable - saveable_wide): the share of the saveable
    /// shots that needed a save which the goalie saved (NaN without one).
    pub efficiency: f64,
}

impl DistanceSummary {
    fn of(distance: f64, shots: &[&BenchShot]) -> Self {
        let count = |f: &dyn Fn(&BenchShot) -> bool| shots.iter().filter(|s| f(s)).count();
        let saveable = count(&|s| s.saveable());
        let saved_saveable = count(&|s| s.saveable() && s.outcome.saved());
        let saveable_wide = count(&|s| s.saveable() && s.outcome == BenchOutcome::Out);
        let needed = saveable - saveable_wide;
        DistanceSummary {
            distance,
            shots: shots.len(),
            on_target: count(&|s| s.on_target),
            saveable,
            saved: count(&|s| s.outcome.saved()),
            saved_saveable,
            saveable_wide,
            goals: count(&|s| s.outcome == BenchOutcome::Goal),
            caught: count(&|s| s.outcome == BenchOutcome::Caught),
            cleared: count(&|s| s.outcome == BenchOutcome::Cleared),
            out: count(&|s| s.outcome == BenchOutcome::Out),
            efficiency: if needed > 0 { saved_saveable as f64 / needed as f64 } else { f64::NAN },
        }
    }
}

/// Every shot and the per-distance figures.
#[derive(Debug, Clone, PartialEq)]
pub struct GoalieBenchReport {
    pub preset: String,
    pub profile: String,
    pub shots: Vec<BenchShot>,
    pub rows: Vec<DistanceSummary>,
}

/// Runs the benchmark for `preset`'s goalie; `progress(done, total)` after
/// each shot (false cancels). Same seed, same report, whatever the workers.
pub fn bench_goalie(
    preset: &Preset,
    config: &GoalieBenchConfig,
    progress: &(dyn Fn(usize, usize) -> bool + Sync),
) -> Result<GoalieBenchReport, MatchError> {
    if config.shots == 0 {
        return Err(MatchError::Zero { what: "shots" });
    }
    let mut profile = config.profile.clone();
    profile.server.half_time = -1;
    profile.server.use_offside = false;
    profile.validate()?;
    let total = config.shots * config.distances.len();
    let shots = run_batch(total, config.workers.max(1), progress, |k| {
        let distance = config.distances[k / config.shots];
        one_shot(preset, &profile, config, distance, k as u64)
    })?;
    let rows = config
        .distances
        .iter()
        .map(|&d| {
            DistanceSummary::of(
                d,
                &shots.iter().filter(|s| s.distance == d).collect::<Vec<_>>(),
            )
        })
        .collect();
    Ok(GoalieBenchReport {
        preset: preset.name.clone(),
        profile: config.profile.name.clone(),
        shots,
        rows,
    })
}

/// A team's player as an engine client (its last command kept for a trace).
struct TeamClient(Team, ClientCommand);

impl Client for TeamClient {
    fn act(&mut self, obs: &Observation<'_>) -> ClientCommand {
        self.1 = self.0.act(obs);
        self.1
    }
}

/// One cycle of a traced shot, after the kick (the left goal's frame):
/// the ball and the goalie as the cycle's frame shows them, and the command
/// the goalie sent in the cycle that led to it.
#[derive(Debug, Clone, PartialEq)]
pub struct TraceStep {
    /// Cycles since the frame that first shows the kicked ball (0: that frame).
    pub t: u32,
    pub ball: Vec2,
    pub ball_vel: Vec2,
    pub goalie: Vec2,
    pub goalie_vel: Vec2,
    /// Body direction (deg).
    pub goalie_body: f64,
    /// The command that moved the goalie into this frame (None at t = 0: the kick's own cycle).
    pub command: Option<BodyCommand>,
}

/// The shooter: one full kick straight ahead when told, nothing otherwise.
struct Shooter {
    kick: bool,
}

impl Client for Shooter {
    fn act(&mut self, _obs: &Observation<'_>) -> ClientCommand {
        if std::mem::take(&mut self.kick) {
            ClientCommand::body(BodyCommand::Kick {
                power: 100.0,
                dir: 0.0,
            })
        } else {
            ClientCommand::NONE
        }
    }
}

/// What the goalie did to the ball.
struct GoalieTouches {
    goalie: PlayerId,
    caught: bool,
    touched: bool,
}

impl EventSink for GoalieTouches {
    fn event(&mut self, _time: u32, _stoppage: u32, event: &Event) {
        match *event {
            Event::Catch {
                player,
                success,
                punched,
            } if player == self.goalie => {
                self.caught |= success;
                self.touched |= success || punched;
            }
            Event::Kick { player, .. } | Event::BallCollision { player }
                if player == self.goalie =>
            {
                self.touched = true
            }
            Event::Tackle {
                player,
                success: true,
                ..
            } if player == self.goalie => self.touched = true,
            _ => {}
        }
    }
}

fn one_shot(preset: &Preset, profile: &Profile, config: &GoalieBenchConfig, distance: f64, k: u64) -> Result<BenchShot, MatchError> {
    one_shot_traced(preset, profile, config, distance, k, None)
}

/// Shot `index` of the benchmark (its place in the run: `distances[index /
/// shots]`), played again with every cycle after the kick recorded: what
/// the goalie did next to what the bound allowed it.
pub fn trace_goalie_shot(preset: &Preset, config: &GoalieBenchConfig, index: usize) -> Result<(BenchShot, Vec<TraceStep>), MatchError> {
    let mut profile = config.profile.clone();
    profile.server.half_time = -1;
    profile.server.use_offside = false;
    profile.validate()?;
    let distance = *config.distances.get(index / config.shots.max(1)).ok_or(MatchError::Zero { what: "distances" })?;
    let mut trace = Vec::new();
    let shot = one_shot_traced(preset, &profile, config, distance, index as u64, Some(&mut trace))?;
    Ok((shot, trace))
}

fn one_shot_traced(
    preset: &Preset,
    profile: &Profile,
    config: &GoalieBenchConfig,
    distance: f64,
    k: u64,
    mut trace: Option<&mut Vec<TraceStep>>,
) -> Result<BenchShot, MatchError> {
    let shot_seed =
        config.seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) ^ k.wrapping_mul(0xD1B5_4A32_D192_ED03);
    let mut rng = Rng::new(shot_seed);
    let sp = &profile.server;
    let hw = sp.goal_half_width();
    let angle = (2.0 * rng.unit() - 1.0) * config.max_angle_deg;
    let target_y = (2.0 * rng.unit() - 1.0) * (hw - sp.ball_size);
    // Drawn in the left goal's frame, played on the goalie's side.
    let side = config.goalie_side;
    let (keeper, kicker) = (goalie_id(side), shooter_id(side));
    let goal = Vec2::new(-pitch::HALF_LENGTH, 0.0);
    let ball = goal + Vec2::polar(distance, angle.to_radians());
    let target = Vec2::new(-pitch::HALF_LENGTH, target_y);
    let (ball_g, target_g, goal_g) = (mirror(side, ball), mirror(side, target), mirror(side, goal));

    let mut world = World::new(profile.clone(), rng.next_u64())?;
    world.connect(keeper, true);
    world.connect(kicker, false);
    let aim = (target_g - ball_g) / (target_g - ball_g).norm();
    let touch = world.player_types[world.player(kicker).player_type].player_size + sp.ball_size;
    let shooter_at = ball_g - aim * touch;
    let hold = |w: &mut World| {
        trainer::place_ball(w, ball_g, Vec2::ZERO);
        trainer::place_player(w, kicker, shooter_at, Vec2::ZERO, aim.angle().to_degrees());
    };
    hold(&mut world);
    let facing = (ball_g - goal_g).angle().to_degrees();
    trainer::place_player(&mut world, keeper, mirror(side, goal + Vec2::new(1.0, 0.0)), Vec2::ZERO, facing);
    trainer::change_mode(&mut world, PlayMode::PlayOn, &mut ());

    let mut goalie = TeamClient(Team::new(side, preset, rng.next_u64()), ClientCommand::NONE);
    let mut shooter = Shooter { kick: false };
    let mut frame = Frame::empty();
    let fresh = || GoalieTouches { goalie: keeper, caught: false, touched: false };
    let mut touches = fresh();
    for _ in 0..config.settle_cycles {
        cycle(&mut world, &mut frame, (keeper, &mut goalie), (kicker, &mut shooter), &mut touches);
        if world.play_mode != PlayMode::PlayOn {
            trainer::change_mode(&mut world, PlayMode::PlayOn, &mut ());
        }
        hold(&mut world);
    }
    let goalie_at = mirror(side, world.player(keeper).pos);
    touches = fresh();
    shooter.kick = true;
    cycle(&mut world, &mut frame, (keeper, &mut goalie), (kicker, &mut shooter), &mut touches);

    // The bound, from the frame the goalie reacts to, in the left goal's frame.
    let kicked = world.to_frame();
    let model = ReachModel::new(profile, &world.player_types);
    let mut path = [Vec2::ZERO; MAX_CYCLES + 1];
    let bounds = Vec2::new(pitch::HALF_LENGTH + 5.0, pitch::HALF_WIDTH + 5.0);
    let n = model.ball_path(mirror(side, kicked.ball.pos), mirror(side, kicked.ball.vel), bounds, &mut path);
    let path = &path[..n];
    let crossing = path.windows(2).enumerate().find(|(_, w)| w[1].x < -pitch::HALF_LENGTH && w[0].x >= -pitch::HALF_LENGTH);
    let (cross_y, ball_cycles) = match crossing {
        Some((t, w)) => {
            let s = (w[0].x + pitch::HALF_LENGTH) / (w[0].x - w[1].x);
            (w[0].y + (w[1].y - w[0].y) * s, Some(t as u32 + 1))
        }
        None => (f64::NAN, None),
    };
    let on_target = cross_y.abs() < hw;
    let mut mover = Mover::from_state(kicked.player(keeper));
    if side == Side::Right {
        mover.pos = mirror(side, mover.pos);
        mover.vel = mirror(side, mover.vel);
        mover.body = goalmine_core::normalize_angle(std::f64::consts::PI - mover.body);
    }
    let catch_cycle = model.first_catch_cycle(&mover, path, -pitch::HALF_LENGTH, |b| pitch::in_penalty_area(b, -1.0, 0.0));
    let mut record = |w: &World, t: u32, command: Option<BodyCommand>| {
        if let Some(out) = trace.as_deref_mut() {
            let g = w.player(keeper);
            let body = if side == Side::Left { g.body } else { goalmine_core::normalize_angle(std::f64::consts::PI - g.body) }.to_degrees();
            out.push(TraceStep { t, ball: mirror(side, w.ball.pos), ball_vel: mirror(side, w.ball.vel), goalie: mirror(side, g.pos), goalie_vel: mirror(side, g.vel), goalie_body: body, command });
        }
    };
    record(&world, 0, None);

    let mut outcome = None;
    let mut t = 0;
    for _ in 0..FLIGHT_CYCLES {
        if world.play_mode.is_goal() {
            outcome = Some(BenchOutcome::Goal);
            break;
        }
        if touches.caught {
            outcome = Some(BenchOutcome::Caught);
            break;
        }
        if world.play_mode != PlayMode::PlayOn || world.ball.vel.norm() < 0.05 {
            break;
        }
        cycle(&mut world, &mut frame, (keeper, &mut goalie), (kicker, &mut shooter), &mut touches);
        t += 1;
        record(&world, t, goalie.1.body);
    }
    let outcome = outcome.unwrap_or(if touches.caught {
        BenchOutcome::Caught
    } else if touches.touched {
        BenchOutcome::Cleared
    } else {
        BenchOutcome::Out
    });
    Ok(BenchShot {
        distance,
        angle_deg: angle,
        ball,
        target_y,
        goalie: goalie_at,
        cross_y,
        ball_cycles,
        on_target,
        catch_cycle,
        outcome,
    })
}

fn cycle(
    world: &mut World,
    frame: &mut Frame,
    goalie: (PlayerId, &mut TeamClient),
    shooter: (PlayerId, &mut Shooter),
    sink: &mut GoalieTouches,
) {
    let mut clients: [Option<&mut dyn Client>; 22] = std::array::from_fn(|_| None);
    clients[goalie.0.index()] = Some(goalie.1);
    clients[shooter.0.index()] = Some(shooter.1);
    run_cycle(world, frame, &mut clients, sink);
}
