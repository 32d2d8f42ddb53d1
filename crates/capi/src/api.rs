//! The extern "C" functions. Each goes through [`guard`]: a failure is a
//! code plus `gm_last_error()`, a panic is caught, nothing unwinds into C.
//!
//! Decisions reuse one world and one target scan per thread (allocated on a
//! thread's first call), so a decision allocates nothing; several threads
//! may decide at once with their own scenes, sharing models and parameters
//! (read-only; the refitted sigma is measured once, under a lock).
//!
//! Longer than the project's ~500 lines on purpose: the whole C boundary, one
//! function per entry of `goalmine.h` in the header's order, so that every
//! path into Rust and its panic guard can be checked in one file.

use crate::error::{arg, c_str, fail, guard, guard_ptr, no_panic, Failure};
use crate::scene::World;
use crate::types::*;
use goalmine_core::{Profile, Vec2};
use goalmine_engine::Observation;
use goalmine_mining::{
    shot_features_for_kicks, ShotContext, SigmaModel, FEATURE_NAMES, N_FEATURES,
};
use goalmine_team::kick::{self, KickState};
use goalmine_team::{
    check_kok_model, check_width, kok_decision, paper_decision, KokOptions, PaperOptions,
    ShotDecision, SigmaChoice, TargetScan,
};
use std::cell::RefCell;
use std::ffi::{c_char, CString};
use std::sync::OnceLock;

/// The library's version, e.g. "0.1.0" (static, do not free).
#[no_mangle]
pub extern "C" fn gm_version() -> *const c_char {
    concat!(env!("CARGO_PKG_VERSION"), "\0").as_ptr().cast()
}

/// `GM_ABI_VERSION` of the library that is linked (compare with the header's).
#[no_mangle]
pub extern "C" fn gm_abi_version() -> u32 {
    GM_ABI_VERSION
}

fn new_params(profile: Profile) -> Result<Box<gm_params>, Failure> {
    if let Err(e) = profile.validate() {
        fail!(GM_ERR_PARAMS, "{e}");
    }
    Ok(Box::new(gm_params {
        profile,
        refit: OnceLock::new(),
    }))
}

fn profile_named(name: &str) -> Result<Profile, Failure> {
    Profile::by_name(name).map_err(|e| Failure::new(gm_status::GM_ERR_PARAMS, e.to_string()))
}

/// The parameters of a named physics profile: "v19" (rcssserver 19's
/// defaults) or "v11" (the 2005-2007 era of the paper's data). NULL on
/// failure, the code in `*err` (if `err` is not NULL). Free with `gm_params_free`.
///
/// # Safety
/// `profile` is NULL or a NUL-terminated string; `err` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn gm_params_default(
    profile: *const c_char,
    err: *mut gm_status,
) -> *mut gm_params {
    guard_ptr("gm_params_default", err, || {
        // SAFETY: the caller's contract.
        let name = unsafe { c_str(profile, "profile") }?;
        new_params(profile_named(name)?)
    })
}

/// The parameters of a server: its `(server_param ...)` line (as rcssserver
/// sends it to a client at connection, or a game log's header holds it) over
/// the profile `base` ("v19" or "v11"; NULL = "v19") for what the line does
/// not set. Unknown parameter names are ignored. NULL on failure (the column
/// and the parameter are in `gm_last_error()`).
///
/// # Safety
/// `line` and `base` are NULL or NUL-terminated strings; `err` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn gm_params_from_server_param(
    line: *const c_char,
    base: *const c_char,
    err: *mut gm_status,
) -> *mut gm_params {
    guard_ptr("gm_params_from_server_param", err, || {
        // SAFETY: the caller's contract.
        let line = unsafe { c_str(line, "server_param line") }?;
        // SAFETY: the caller's contract.
        let base = if base.is_null() {
            Profile::v19()
        } else {
            profile_named(unsafe { c_str(base, "base profile") }?)?
        };
        if !line.trim_start().starts_with("(server_param") {
            fail!(GM_ERR_PARAMS, "expected a line starting with (server_param");
        }
        let mut header = goalmine_log::Header {
            server: base.server,
            player: base.player,
            ..Default::default()
        };
        if let Err(e) = goalmine_log::read_param_line(line, &mut header) {
            fail!(GM_ERR_PARAMS, "{e}");
        }
        let rules = Profile::rules_for(&header.server);
        new_params(Profile {
            name: "server_param".into(),
            server: header.server,
            player: header.player,
            rules,
        })
    })
}

/// Sets one server parameter by its rcssserver name (`"ball_decay"`) from
/// its text (`"0.94"`), e.g. from a team's own parameter table.
///
/// # Safety
/// `params` is NULL or from `gm_params_*`; `name` and `value` NULL or NUL-terminated.
#[no_mangle]
pub unsafe extern "C" fn gm_params_set(
    params: *mut gm_params,
    name: *const c_char,
    value: *const c_char,
) -> gm_status {
    guard("gm_params_set", || {
        // SAFETY: the caller's contract.
        let (p, name, value) = unsafe {
            (
                params.as_mut(),
                c_str(name, "name")?,
                c_str(value, "value")?,
            )
        };
        let Some(p) = p else {
            fail!(GM_ERR_NULL, "params is NULL")
        };
        let mut server = p.profile.server.clone();
        match server.set_by_name(name, value) {
            Ok(true) => {}
            Ok(false) => fail!(
                GM_ERR_PARAMS,
                "{name:?} is not a server parameter goalmine knows"
            ),
            Err(e) => fail!(GM_ERR_PARAMS, "{e}"),
        }
        if let Err(e) = server.validate() {
            fail!(GM_ERR_PARAMS, "{e}");
        }
        p.profile.server = server;
        p.refit = OnceLock::new();
        Ok(())
    })
}

/// Frees parameters (NULL is ignored).
///
/// # Safety
/// `params` is NULL or from `gm_params_*`, not freed before, not used after.
#[no_mangle]
pub unsafe extern "C" fn gm_params_free(params: *mut gm_params) {
    if !params.is_null() {
        // SAFETY: the caller's contract: it came from Box::into_raw.
        no_panic((), || drop(unsafe { Box::from_raw(params) }));
    }
}

/// Loads a goalmine model file (any kind: mlp, lda, logistic, gbm; `goalmine
/// train`) and binds its variables to goalmine-mining's: a model that reads a
/// variable the library does not compute is refused (`GM_ERR_MODEL_FEATURES`,
/// every missing name in `gm_last_error()`). NULL on failure, the code in
/// `*err`. Free with `gm_model_free`; one model may serve many threads.
///
/// # Safety
/// `path` is NULL or NUL-terminated; `err` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn gm_model_load(path: *const c_char, err: *mut gm_status) -> *mut gm_model {
    guard_ptr("gm_model_load", err, || {
        // SAFETY: the caller's contract.
        let path = unsafe { c_str(path, "path") }?;
        let text = match std::fs::read_to_string(path) {
            Ok(t) => t,
            Err(e) => fail!(GM_ERR_IO, "model file {path}: {e}"),
        };
        let model = match goalmine_model::Model::from_json(&text) {
            Ok(m) => m,
            Err(e) => fail!(GM_ERR_MODEL, "model file {path}: {e}"),
        };
        let bound = match model.bind(FEATURE_NAMES) {
            Ok(b) => b,
            Err(e) => fail!(GM_ERR_MODEL_FEATURES, "model file {path}: its features are not all shot variables of goalmine-mining: {e}"),
        };
        if let Err(e) = check_width(&bound) {
            fail!(GM_ERR_MODEL_FEATURES, "model file {path}: {e}");
        }
        Ok(Box::new(gm_model {
            bound: std::sync::Arc::new(bound),
        }))
    })
}

/// The model's kind: "mlp", "lda", "logistic" or "gbm" (static; "" for NULL).
///
/// # Safety
/// `model` is NULL or from `gm_model_load`.
#[no_mangle]
pub unsafe extern "C" fn gm_model_kind(model: *const gm_model) -> *const c_char {
    // SAFETY: the caller's contract.
    let kind = unsafe { model.as_ref() }.map(|m| m.bound.model().kind());
    let name: &'static str = match kind {
        Some(goalmine_model::Kind::Mlp) => "mlp\0",
        Some(goalmine_model::Kind::Lda) => "lda\0",
        Some(goalmine_model::Kind::Logistic) => "logistic\0",
        Some(goalmine_model::Kind::Gbm) => "gbm\0",
        None => "\0",
    };
    name.as_ptr().cast()
}

/// Frees a model (NULL is ignored).
///
/// # Safety
/// `model` is NULL or from `gm_model_load`, not freed before, not used after.
#[no_mangle]
pub unsafe extern "C" fn gm_model_free(model: *mut gm_model) {
    if !model.is_null() {
        // SAFETY: the caller's contract: it came from Box::into_raw.
        no_panic((), || drop(unsafe { Box::from_raw(model) }));
    }
}

/// The paper's options: 15 targets, p_min 0.7, score_min 0.5, Kok's
/// threshold 0.5, Kok's sigma, 35 m (goalmine-team's defaults).
#[no_mangle]
pub extern "C" fn gm_options_default() -> gm_options {
    let (p, k) = (PaperOptions::default(), KokOptions::default());
    gm_options {
        targets: p.points as u32,
        p_min: p.p_min,
        score_min: p.score_min,
        kok_threshold: k.threshold,
        sigma: sigma_code(p.sigma),
        max_distance: p.max_distance,
    }
}

fn sigma_code(s: SigmaChoice) -> i32 {
    match s {
        SigmaChoice::Kok => GM_SIGMA_KOK,
        SigmaChoice::Refit => GM_SIGMA_REFIT,
    }
}

fn sigma_choice(code: i32) -> Result<SigmaChoice, Failure> {
    match code {
        GM_SIGMA_KOK => Ok(SigmaChoice::Kok),
        GM_SIGMA_REFIT => Ok(SigmaChoice::Refit),
        other => fail!(
            GM_ERR_INVALID,
            "sigma is {other}: expected GM_SIGMA_KOK (0) or GM_SIGMA_REFIT (1)"
        ),
    }
}

/// The sigma model of a choice for these parameters (a refit is measured once per `gm_params`).
fn sigma_of(params: &gm_params, choice: SigmaChoice) -> SigmaModel {
    match choice {
        SigmaChoice::Kok => SigmaModel::KOK,
        SigmaChoice::Refit => *params
            .refit
            .get_or_init(|| goalmine_team::refit_sigma(&params.profile)),
    }
}

/// The buffers of one thread's decisions.
struct Scratch {
    world: World,
    scan: TargetScan,
}

thread_local! {
    static SCRATCH: RefCell<Option<Box<Scratch>>> = const { RefCell::new(None) };
}

/// Runs `f` with this thread's buffers (made on its first call).
fn with_scratch<R>(f: impl FnOnce(&mut Scratch) -> Result<R, Failure>) -> Result<R, Failure> {
    SCRATCH.with(|cell| {
        let mut slot = cell.borrow_mut();
        if slot.is_none() {
            let scan = TargetScan::new(GM_MAX_TARGETS)
                .map_err(|e| Failure::new(gm_status::GM_ERR_INTERNAL, e.0))?;
            *slot = Some(Box::new(Scratch {
                world: World::new(),
                scan,
            }));
        }
        match slot.as_deref_mut() {
            Some(s) => f(s),
            None => fail!(GM_ERR_INTERNAL, "no scratch buffers"),
        }
    })
}

/// Which rule a decision applies.
#[derive(Clone, Copy)]
enum Rule {
    Paper,
    Kok,
}

fn decide(
    rule: Rule,
    model: *const gm_model,
    params: *const gm_params,
    scene: *const gm_scene,
    options: *const gm_options,
    out: *mut gm_decision,
) -> Result<(), Failure> {
    // SAFETY (all four): the caller's contract: NULL or valid for the call.
    let (model, params, scene) = unsafe {
        (
            arg(model, "model")?,
            arg(params, "params")?,
            arg(scene, "scene")?,
        )
    };
    let options = if options.is_null() {
        gm_options_default()
    } else {
        *unsafe { arg(options, "options")? }
    };
    if out.is_null() {
        fail!(GM_ERR_NULL, "out is NULL");
    }
    let sigma = sigma_choice(options.sigma)?;
    let points = options.targets as usize;
    let bound = &*model.bound;
    with_scratch(|s| {
        s.world.fill(scene, &params.profile)?;
        let decision = {
            let obs = Observation {
                frame: &s.world.frame,
                me: s.world.kicker,
                profile: &params.profile,
                player_types: s.world.player_types(),
            };
            match rule {
                Rule::Paper => {
                    let o = PaperOptions {
                        points,
                        p_min: options.p_min,
                        score_min: options.score_min,
                        sigma,
                        max_distance: options.max_distance,
                    };
                    if let Err(e) = o.validate() {
                        fail!(GM_ERR_INVALID, "{e}");
                    }
                    paper_decision(
                        bound,
                        &o,
                        sigma_of(params, sigma),
                        &mut s.scan,
                        &obs,
                        s.world.kicker,
                    )
                }
                Rule::Kok => {
                    let o = KokOptions {
                        points,
                        threshold: options.kok_threshold,
                        sigma,
                        max_distance: options.max_distance,
                    };
                    if let Err(e) = o.validate() {
                        fail!(GM_ERR_INVALID, "{e}");
                    }
                    // Only a wrong kind builds the (allocated) message.
                    if bound.model().kind() != goalmine_model::Kind::Lda {
                        if let Err(e) =
                            check_kok_model(bound, &format!("model {}", bound.model().name()))
                        {
                            fail!(GM_ERR_MODEL_FEATURES, "{e}");
                        }
                    }
                    kok_decision(
                        bound,
                        &o,
                        sigma_of(params, sigma),
                        &mut s.scan,
                        &obs,
                        s.world.kicker,
                    )
                }
            }
        };
        // SAFETY: checked non-NULL; the caller's contract makes it writable.
        unsafe { *out = decision.map_or(gm_decision::NONE, to_c) };
        Ok(())
    })
}

fn to_c(d: ShotDecision) -> gm_decision {
    gm_decision {
        shoot: i32::from(d.shoot),
        evaluated: 1,
        best_index: d.index as i32,
        target: gm_vec2 {
            x: d.target.x,
            y: d.target.y,
        },
        kick_speed: d.velocity.norm(),
        kick_direction: d.velocity.angle().to_degrees(),
        p_inside_posts: d.p_inside_posts,
        score: d.score,
        value: d.value,
    }
}

/// The paper's decision (Oliveira et al., section IV): `options.targets`
/// points across the goal mouth, for each the fastest one-kick shot at it,
/// its 36 shot variables; points with P(inside posts) < `p_min` dropped, the
/// rest scored by `model`; shoot at the best if its score > `score_min`.
/// `options` NULL = `gm_options_default()`. Writes `*out` (also when it
/// does not shoot); allocates nothing after a thread's first call.
///
/// # Safety
/// Every pointer is NULL or valid for the call (`out` writable).
#[no_mangle]
pub unsafe extern "C" fn gm_decide(
    model: *const gm_model,
    params: *const gm_params,
    scene: *const gm_scene,
    options: *const gm_options,
    out: *mut gm_decision,
) -> gm_status {
    guard("gm_decide", || {
        decide(Rule::Paper, model, params, scene, options, out)
    })
}

/// Kok et al.'s decision: the same scan, the target with the largest
/// P(inside posts) x P(passes the goalie) (`model` must be a Kok LDA,
/// `goalmine train --model kok-lda`); shoot if it exceeds `kok_threshold`.
///
/// # Safety
/// Every pointer is NULL or valid for the call (`out` writable).
#[no_mangle]
pub unsafe extern "C" fn gm_decide_kok(
    model: *const gm_model,
    params: *const gm_params,
    scene: *const gm_scene,
    options: *const gm_options,
    out: *mut gm_decision,
) -> gm_status {
    guard("gm_decide_kok", || {
        decide(Rule::Kok, model, params, scene, options, out)
    })
}

/// The shot variables of one kick from the scene: the ball sent from its
/// position towards `target` at `kick_speed` (m/cycle just after the kick;
/// `GM_KICK_SPEED_MAX` (< 0) = the fastest one kick gives that way, as
/// `gm_decide` plans it), with sigma `sigma` (`GM_SIGMA_*`) for
/// `p_inside_posts`. Writes `gm_feature_count()` values into `out` (`n` >=
/// that), in `gm_feature_names()` order; NaN where a variable does not exist.
///
/// # Safety
/// Pointers NULL or valid; `out` has room for `n` doubles.
#[no_mangle]
pub unsafe extern "C" fn gm_features(
    params: *const gm_params,
    scene: *const gm_scene,
    target: gm_vec2,
    kick_speed: f64,
    sigma: i32,
    out: *mut f64,
    n: usize,
) -> gm_status {
    guard("gm_features", || {
        // SAFETY: the caller's contract.
        let (params, scene) = unsafe { (arg(params, "params")?, arg(scene, "scene")?) };
        if out.is_null() {
            fail!(GM_ERR_NULL, "out is NULL");
        }
        if n < N_FEATURES {
            fail!(
                GM_ERR_BUFFER,
                "out has room for {n} values, {N_FEATURES} are needed"
            );
        }
        if !(target.x.is_finite() && target.y.is_finite() && kick_speed.is_finite()) {
            fail!(
                GM_ERR_NOT_FINITE,
                "target ({}, {}) or kick_speed {kick_speed} is not finite",
                target.x,
                target.y
            );
        }
        let sigma = sigma_of(params, sigma_choice(sigma)?);
        with_scratch(|s| {
            s.world.fill(scene, &params.profile)?;
            let frame = &s.world.frame;
            let ball = frame.ball.pos;
            let dir = (Vec2::new(target.x, target.y) - ball).angle();
            let speed = if kick_speed < 0.0 {
                one_kick_speed(s, &params.profile, dir)?
            } else {
                kick_speed
            };
            let velocity = [Vec2::polar(speed, dir)];
            let mut ctx =
                ShotContext::new(frame, s.world.kicker, ball, frame.ball.vel, &params.profile);
            ctx.player_types = s.world.player_types();
            ctx.sigma = sigma;
            let mut features = [[f64::NAN; N_FEATURES]];
            shot_features_for_kicks(&ctx, &velocity, &mut features);
            // SAFETY: non-NULL with room for n >= N_FEATURES doubles (the caller's contract).
            unsafe { std::ptr::copy_nonoverlapping(features[0].as_ptr(), out, N_FEATURES) };
            Ok(())
        })
    })
}

/// The fastest one-kick speed of the scene's kicker towards `dir` (rad), as the policies plan it.
fn one_kick_speed(s: &Scratch, profile: &Profile, dir: f64) -> Result<f64, Failure> {
    let frame = &s.world.frame;
    let me = frame.player(s.world.kicker);
    let Some(pt) = goalmine_core::player_type_of(s.world.player_types(), me.player_type) else {
        fail!(
            GM_ERR_UNKNOWN_PLAYER_TYPE,
            "the kicker's type {} is unknown",
            me.player_type
        );
    };
    let state = KickState {
        me_pos: me.pos,
        me_vel: me.vel,
        me_body: me.body.to_radians(),
        ball_pos: frame.ball.pos,
        ball_vel: frame.ball.vel,
    };
    Ok(kick::max_speed_toward(&profile.server, pt, &state, dir))
}

/// The number of shot variables (`GM_FEATURE_COUNT`).
#[no_mangle]
pub extern "C" fn gm_feature_count() -> usize {
    N_FEATURES
}

fn feature_names() -> &'static (Vec<CString>, Vec<usize>) {
    static NAMES: OnceLock<(Vec<CString>, Vec<usize>)> = OnceLock::new();
    NAMES.get_or_init(|| {
        let names: Vec<CString> = FEATURE_NAMES
            .iter()
            .map(|n| CString::new(*n).unwrap_or_default())
            .collect();
        let mut pointers: Vec<usize> = names.iter().map(|c| c.as_ptr() as usize).collect();
        pointers.push(0);
        (names, pointers)
    })
}

/// The shot variables' names in `gm_features` order: `gm_feature_count()`
/// strings then NULL (static, do not free).
#[no_mangle]
pub extern "C" fn gm_feature_names() -> *const *const c_char {
    no_panic(std::ptr::null(), || feature_names().1.as_ptr().cast())
}

/// The name of variable `i`, or NULL if `i >= gm_feature_count()` (static).
#[no_mangle]
pub extern "C" fn gm_feature_name(i: usize) -> *const c_char {
    no_panic(std::ptr::null(), || {
        feature_names()
            .0
            .get(i)
            .map_or(std::ptr::null(), |c| c.as_ptr())
    })
}
