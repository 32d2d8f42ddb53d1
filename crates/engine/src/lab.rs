//! Physics experiments run through the engine as a client would see them:
//! the lateral spread of a kicked ball (Kok et al.'s noise curve).

use crate::world::World;
use crate::{step, trainer, EngineError};
use goalmine_core::kinematics::{fit_kok_a, kok_sigma, KOK_A, KOK_D_MAX};
use goalmine_core::{BodyCommand, ClientCommand, PlayMode, PlayerId, Profile, Side, Vec2};

/// How the ball gets its speed in a trial.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum KickSource {
    /// A real `(kick 100 0)` of a player facing +x with the ball touching it
    /// straight ahead: kick noise and ball noise.
    Kick,
    /// The trainer sets the ball's velocity to the best kick from rest
    /// (ball noise only), as in the server measurements of rcss-physics.md 12.6.
    TrainerVelocity,
}

/// The lateral deviation of the ball after travelling each distance.
#[derive(Debug, Clone, PartialEq)]
pub struct KickNoiseReport {
    pub profile: String,
    pub trials: usize,
    pub distances: Vec<f64>,
    /// Standard deviation of the lateral offset (m) over the trials that got that far.
    pub std: Vec<f64>,
    pub mean: Vec<f64>,
    /// Trials that reached each distance.
    pub reached: Vec<usize>,
    /// Kok et al.'s sigma(d) = -1.88 ln(1 - d/45).
    pub kok: Vec<f64>,
    /// First-cycle speed of a kick from rest and the farthest travel v0 / (1 - decay).
    pub v0: f64,
    pub d_max: f64,
    /// Fitted A of sigma(d) = -A ln(1 - d / d_max) to `std`.
    pub fit_a: f64,
}

/// Runs `trials` kicks on an empty pitch and measures the lateral spread at
/// each distance in `distances` (m), interpolating the ball's path between
/// steps. Deterministic in `seed`.
pub fn kick_noise(
    profile: &Profile,
    trials: usize,
    seed: u64,
    distances: &[f64],
    source: KickSource,
) -> Result<KickNoiseReport, EngineError> {
    let mut profile = profile.clone();
    profile.server.half_time = -1; // no half time in a long experiment
    profile.server.use_offside = false;
    let mut world = World::new(profile.clone(), seed)?;
    let kicker = PlayerId::new(Side::Left, 2);
    world.connect(kicker, false);
    trainer::change_mode(&mut world, PlayMode::PlayOn, &mut ());
    let sp = &profile.server;
    let start = Vec2::new(-45.0, 0.0);
    let touch = world.player_types[0].player_size + sp.ball_size;
    let v0 = sp.ball_accel_max.min(sp.ball_speed_max);
    let d_max = v0 / (1.0 - sp.ball_decay);
    let far = distances.iter().copied().fold(0.0, f64::max);
    let mut offsets: Vec<Vec<f64>> = vec![Vec::with_capacity(trials); distances.len()];
    let mut commands = [ClientCommand::NONE; 22];
    for _ in 0..trials {
        trainer::place_player(&mut world, kicker, start, Vec2::ZERO, 0.0);
        world.player_mut(kicker).stamina = sp.stamina_max;
        let ball0 = start + Vec2::new(touch, 0.0);
        match source {
            KickSource::Kick => {
                trainer::place_ball(&mut world, ball0, Vec2::ZERO);
                commands[kicker.index()] = ClientCommand::body(BodyCommand::Kick { power: 100.0, dir: 0.0 });
            }
            KickSource::TrainerVelocity => trainer::place_ball(&mut world, ball0, Vec2::new(v0, 0.0)),
        }
        if world.play_mode != PlayMode::PlayOn {
            trainer::change_mode(&mut world, PlayMode::PlayOn, &mut ());
        }
        let mut prev = ball0;
        let mut next = 0;
        for _ in 0..300 {
            step(&mut world, &commands, &mut ());
            commands[kicker.index()] = ClientCommand::NONE;
            let now = world.ball.pos;
            while next < distances.len() && now.x - ball0.x >= distances[next] {
                let d = distances[next];
                let t = if now.x != prev.x { (ball0.x + d - prev.x) / (now.x - prev.x) } else { 1.0 };
                offsets[next].push(prev.y + (now.y - prev.y) * t);
                next += 1;
            }
            prev = now;
            if next == distances.len() || world.ball.vel.norm() < 1e-3 || now.x - ball0.x > far + 5.0 {
                break;
            }
        }
    }
    let (mut std, mut mean, mut reached) = (vec![], vec![], vec![]);
    for o in &offsets {
        let n = o.len();
        reached.push(n);
        if n < 2 {
            mean.push(f64::NAN);
            std.push(f64::NAN);
            continue;
        }
        let m = o.iter().sum::<f64>() / n as f64;
        let var = o.iter().map(|y| (y - m) * (y - m)).sum::<f64>() / (n - 1) as f64;
        mean.push(m);
        std.push(var.sqrt());
    }
    let kok = distances.iter().map(|&d| kok_sigma(d, KOK_A, KOK_D_MAX).unwrap_or(f64::NAN)).collect();
    let fit_a = fit_kok_a(distances, &std, d_max).unwrap_or(f64::NAN);
    Ok(KickNoiseReport { profile: profile.name.clone(), trials, distances: distances.to_vec(), std, mean, reached, kok, v0, d_max, fit_a })
}


/// Kicks measured by [`kick_noise_fit`] (the fitted A varies by ~5 % between
/// seeds at 1000 kicks, ~1 % at 5000; 5000 kicks take ~70 ms, once per
/// profile per process).
pub const REFIT_TRIALS: usize = 5000;
/// Seed of [`kick_noise_fit`]'s measurement (fixed: the refit is a pure function of the profile).
pub const REFIT_SEED: u64 = 0x0053_4947_4d41; // "SIGMA"
/// Distances (m) at which [`kick_noise_fit`] measures the spread: 5, 10, ..., 40.
pub const REFIT_DISTANCES: [f64; 8] = [5.0, 10.0, 15.0, 20.0, 25.0, 30.0, 35.0, 40.0];

/// Refits measured so far in this process, keyed by everything of the
/// profile the measurement reads (its server and player parameters and its
/// rules, in their `Debug` form: a new field is covered without touching
/// this key; only the name is left out, it changes no physics).
static REFITS: std::sync::Mutex<Vec<(String, (f64, f64))>> = std::sync::Mutex::new(Vec::new());

fn refit_key(profile: &Profile) -> String {
    format!("{:?}", (&profile.server, &profile.player, &profile.rules))
}

/// The kick-noise fit of `profile`: Kok et al.'s law sigma(d) = -A ln(1 - d / D_max) refitted to it,
/// `(A, D_max)`, A by least squares on [`kick_noise`] ([`REFIT_TRIALS`] full
/// kicks from rest, seed [`REFIT_SEED`], spread at [`REFIT_DISTANCES`]) and
/// D_max the farthest travel of a kick. Kok's own `(KOK_A, KOK_D_MAX)` when
/// the measurement cannot give a finite fit. Measured once per profile per
/// process: the one refit that shot mining and the shoot policies share.
pub fn kick_noise_fit(profile: &Profile) -> (f64, f64) {
    let key = refit_key(profile);
    let lock = || REFITS.lock().unwrap_or_else(|e| e.into_inner());
    if let Some(&(_, fit)) = lock().iter().find(|(k, _)| *k == key) {
        return fit;
    }
    let fit = kick_noise(profile, REFIT_TRIALS, REFIT_SEED, &REFIT_DISTANCES, KickSource::Kick)
        .ok()
        .filter(|r| r.fit_a.is_finite() && r.fit_a > 0.0 && r.d_max.is_finite() && r.d_max > 0.0)
        .map_or((KOK_A, KOK_D_MAX), |r| (r.fit_a, r.d_max));
    lock().push((key, fit));
    fit
}
