//! The world at the kick, normalised once so that the shooter attacks the
//! goal at x = +52.5; every shot variable reads this. Fixed-size arrays
//! only: building a scene allocates nothing.

use crate::context::{ShotContext, SigmaModel};
use goalmine_core::kinematics::ball_cycles_to;
use goalmine_core::{normalize_deg, pitch, PlayerType, Vec2};

/// The opposing goalie as the shooter sees it.
#[derive(Debug, Clone)]
pub(crate) struct GoalieView {
    pub pos: Vec2,
    /// Body direction (deg), normalised frame.
    pub body: f64,
    pub ptype: PlayerType,
}

/// An opponent other than the goalie.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct Defender {
    pub pos: Vec2,
    /// Distance to the ball (m).
    pub dist: f64,
    /// Kickable distance of the defender's type (m): its reach for a block.
    pub reach: f64,
}

/// Half the width of the paper's zone (|y| <= 20.16: the penalty area).
pub(crate) const ZONE_HALF_WIDTH: f64 = pitch::PENALTY_AREA_WIDTH / 2.0;

#[derive(Debug, Clone)]
pub(crate) struct Scene {
    /// +1 if the attacked goal is at global x = +52.5, else -1 (the normalisation).
    pub sign: f64,
    pub ball: Vec2,
    pub vel: Vec2,
    pub speed: f64,
    /// Unit kick direction (zero for a ball at rest).
    pub dir: Vec2,
    /// x of the goal line (52.5).
    pub goal_x: f64,
    /// Half of the goal mouth (m).
    pub half_width: f64,
    /// Where the ball's straight path crosses the goal line (NaN if it moves away from it).
    pub target_y: f64,
    /// With a target: the distance along the ball's path to the goal test
    /// line, and the cycles the noise-free ball needs for it (None if it
    /// stops before); worked out once per kick for the variables that need it.
    pub to_line: f64,
    pub cycles_to_line: Option<f64>,
    pub goalie: Option<GoalieView>,
    /// Opponents other than the goalie, by distance to the ball.
    pub defenders: [Defender; 11],
    pub n_defenders: usize,
    /// Indices into `defenders` of those in the paper's zone (x between the
    /// ball and the goal line, |y| <= 20.16), by distance to the ball.
    pub zone: [usize; 11],
    pub n_zone: usize,
    /// Shooter's face direction, body + neck (deg).
    pub face: f64,
    pub time: f64,
    pub ball_decay: f64,
    /// The goal test line: goal line plus the ball radius (m).
    pub goal_test_x: f64,
    /// Goalie's catch reach (m) and the server's dash power cap.
    pub catch_l: f64,
    pub catch_w: f64,
    pub max_dash_power: f64,
    pub sigma: SigmaModel,
}

impl Scene {
    pub fn new(ctx: &ShotContext<'_>) -> Scene {
        let sp = &ctx.profile.server;
        let side = ctx.shooter.side;
        let s = ctx.goal_sign();
        let norm = |v: Vec2| Vec2::new(v.x * s, v.y * s);
        let turn = if s > 0.0 { 0.0 } else { 180.0 };
        let shooter = ctx.frame.player(ctx.shooter);
        let ball = norm(ctx.ball_pos);
        let goal_x = pitch::HALF_LENGTH;

        let opp = side.opponent();
        let goalie = ctx.frame.goalie(opp).map(|g| GoalieView {
            pos: norm(g.pos),
            body: normalize_deg(g.body + turn),
            ptype: ctx.player_type(g.player_type),
        });
        let mut defenders = [Defender::default(); 11];
        let mut n = 0;
        for p in ctx.frame.team(opp) {
            if !p.is_enabled() || p.is_goalie() {
                continue;
            }
            let pos = norm(p.pos);
            let reach = ctx.kickable_area(p.player_type);
            // Insertion by distance to the ball keeps the array sorted.
            let d = Defender { pos, dist: pos.dist(ball), reach };
            let mut i = n;
            while i > 0 && defenders[i - 1].dist > d.dist {
                defenders[i] = defenders[i - 1];
                i -= 1;
            }
            defenders[i] = d;
            n += 1;
        }
        let mut zone = [0usize; 11];
        let mut n_zone = 0;
        for (i, d) in defenders[..n].iter().enumerate() {
            if d.pos.x >= ball.x && d.pos.x <= goal_x && d.pos.y.abs() <= ZONE_HALF_WIDTH {
                zone[n_zone] = i;
                n_zone += 1;
            }
        }
        let stretch = goalie.as_ref().map_or(1.0, |g| g.ptype.catchable_area_l_stretch);
        let mut scene = Scene {
            sign: s,
            ball,
            vel: Vec2::ZERO,
            speed: 0.0,
            dir: Vec2::ZERO,
            goal_x,
            half_width: sp.goal_half_width(),
            target_y: f64::NAN,
            to_line: f64::NAN,
            cycles_to_line: None,
            goalie,
            defenders,
            n_defenders: n,
            zone,
            n_zone,
            face: normalize_deg(shooter.body + shooter.neck + turn),
            time: f64::from(ctx.frame.time),
            ball_decay: sp.ball_decay,
            goal_test_x: sp.goal_line_x(),
            catch_l: sp.catchable_area_l * if ctx.profile.rules.catch_stretch { stretch } else { 1.0 },
            catch_w: sp.catchable_area_w,
            max_dash_power: sp.max_dash_power,
            sigma: ctx.sigma,
        };
        scene.set_velocity(ctx.ball_vel);
        scene
    }

    /// Sets the kick (global ball velocity just after it); everything else
    /// in the scene stays, so a player can weigh many targets cheaply.
    pub fn set_velocity(&mut self, global: Vec2) {
        let vel = global * self.sign;
        self.vel = vel;
        self.speed = vel.norm();
        self.dir = if self.speed > 0.0 { vel / self.speed } else { Vec2::ZERO };
        self.target_y = if vel.x > 1e-9 && self.ball.x < self.goal_x {
            self.ball.y + (self.goal_x - self.ball.x) * vel.y / vel.x
        } else {
            f64::NAN
        };
        if self.has_target() {
            self.to_line = (self.goal_test_x - self.ball.x) / self.dir.x;
            self.cycles_to_line = ball_cycles_to(self.to_line, self.speed, self.ball_decay);
        } else {
            self.to_line = f64::NAN;
            self.cycles_to_line = None;
        }
    }

    /// The target point on the goal line (NaN y when there is none).
    pub fn target(&self) -> Vec2 {
        Vec2::new(self.goal_x, self.target_y)
    }

    pub fn has_target(&self) -> bool {
        self.target_y.is_finite()
    }

    /// The near (y < 0) and far (y > 0) posts on the goal line.
    pub fn posts(&self) -> (Vec2, Vec2) {
        (Vec2::new(self.goal_x, -self.half_width), Vec2::new(self.goal_x, self.half_width))
    }

    /// The goalie's catch reach (m): the catch area is a `catch_l` x
    /// `catch_w` rectangle the goalie can turn towards the ball, and its far
    /// corner is the reach.
    pub fn catch_reach(&self) -> f64 {
        goalmine_core::math::hypot(self.catch_l, self.catch_w / 2.0)
    }

    pub fn defenders(&self) -> &[Defender] {
        &self.defenders[..self.n_defenders]
    }

    /// The k-th (0-based) defender of the zone, by distance to the ball.
    pub fn zone_defender(&self, k: usize) -> Option<&Defender> {
        (k < self.n_zone).then(|| &self.defenders[self.zone[k]])
    }
}

/// The opposing goalie's position (global coordinates, m) and catch reach
/// (m, [`Scene::catch_reach`]: what `goalie_reach_margin` measures against),
/// for a report or a replay; None without a goalie.
pub fn goalie_catch_reach(ctx: &ShotContext<'_>) -> Option<(goalmine_core::Vec2, f64)> {
    let goalie = ctx.frame.goalie(ctx.goal_side)?;
    Some((goalie.pos, Scene::new(ctx).catch_reach()))
}
