//! The trainer (offline coach, coach mode) and the online coaches
//! (rcss-protocol.md 9): their commands and replies, and `see_global`.

use super::audio::CoachAudio;
use super::player::Slot;
use super::socket::ClientSocket;
use goalmine_core::params::push_float;
use goalmine_core::{PlayMode, PlayerId, Side, Vec2};
use goalmine_engine::{trainer, EventSink, World};
use std::io::Write;

/// A connected trainer or online coach.
#[derive(Debug)]
pub struct CoachConn {
    pub socket: ClientSocket,
    pub version: u32,
    pub eye: bool,
    pub ear: bool,
    pub done: bool,
    /// Online coaches only: the team's side, substitutions made after kick-off, freeform messages said.
    pub side: Option<Side>,
    pub subs: i64,
    pub freeforms: i64,
}

impl CoachConn {
    pub fn new(socket: ClientSocket, version: u32, side: Option<Side>) -> Self {
        CoachConn { socket, version, eye: false, ear: false, done: false, side, subs: 0, freeforms: 0 }
    }
}

/// What a coach command did beyond its reply.
#[derive(Debug, Default)]
pub struct CoachEffects {
    /// `(change_player_type l 2 3)`-style changes to announce to the players: (player, type).
    pub type_change: Option<(PlayerId, usize)>,
    pub bye: bool,
}

fn words(args: &str) -> Vec<&str> {
    args.split(|c: char| c.is_whitespace() || c == '(' || c == ')').filter(|w| !w.is_empty()).collect()
}

/// `(name args)` split into the name and the rest.
fn split_command(text: &str) -> Option<(&str, &str)> {
    let inner = text.trim().strip_prefix('(')?.strip_suffix(')')?;
    Some(inner.split_once(' ').unwrap_or((inner, "")))
}

/// The trainer's commands. Replies go into `reply`.
pub fn trainer_command(
    text: &str,
    conn: &mut CoachConn,
    world: &mut World,
    audio: &mut CoachAudio,
    sink: &mut impl EventSink,
    reply: &mut Vec<u8>,
) -> CoachEffects {
    let mut fx = CoachEffects::default();
    reply.clear();
    let Some((name, args)) = split_command(text) else {
        reply.extend_from_slice(b"(error illegal_command_form)");
        return fx;
    };
    let w = words(args);
    match name {
        "start" => {
            trainer::start(world, sink);
            reply.extend_from_slice(b"(ok start)");
        }
        "change_mode" => match w.first().and_then(|m| PlayMode::from_name(m)) {
            Some(m) => {
                trainer::change_mode(world, m, sink);
                reply.extend_from_slice(b"(ok change_mode)");
            }
            None => reply.extend_from_slice(b"(error illegal_mode)"),
        },
        "move" => {
            let ok = match w.first() {
                Some(&"ball") => {
                    let v: Vec<f64> = w[1..].iter().map_while(|t| t.parse().ok().filter(|v: &f64| v.is_finite())).collect();
                    match v.len() {
                        2 => {
                            trainer::place_ball(world, Vec2::new(v[0], v[1]), Vec2::ZERO);
                            Ok(())
                        }
                        5 => {
                            trainer::place_ball(world, Vec2::new(v[0], v[1]), Vec2::new(v[3], v[4]));
                            Ok(())
                        }
                        _ => Err("(error illegal_command_form)"),
                    }
                }
                Some(&"player") => {
                    let team = w.get(1).copied().unwrap_or_default();
                    let side = [Side::Left, Side::Right].into_iter().find(|s| world.team_names[s.index()] == team);
                    let unum = w.get(2).and_then(|u| u.parse::<u8>().ok()).filter(|u| (1..=11).contains(u));
                    let v: Vec<f64> = w.get(3..).unwrap_or_default().iter().map_while(|t| t.parse().ok().filter(|v: &f64| v.is_finite())).collect();
                    match (side, unum, v.len()) {
                        (Some(side), Some(unum), 2..=5) => {
                            let id = PlayerId::new(side, unum);
                            let p = world.player(id);
                            let body = v.get(2).map_or(p.body.to_degrees(), |b| b.clamp(-180.0, 180.0));
                            let vel = if v.len() == 5 { Vec2::new(v[3], v[4]) } else { Vec2::ZERO };
                            trainer::place_player(world, id, Vec2::new(v[0], v[1]), vel, body);
                            Ok(())
                        }
                        (Some(_), Some(_), _) => Err("(error illegal_command_form)"),
                        _ => Err("(error illegal_object_form)"),
                    }
                }
                _ => Err("(error illegal_object_form)"),
            };
            reply.extend_from_slice(ok.err().unwrap_or("(ok move)").as_bytes());
        }
        "recover" => {
            let sp = world.profile.server.clone();
            for p in world.players.iter_mut() {
                p.stamina = sp.stamina_max;
                p.recovery = sp.recover_init;
                p.capacity = sp.stamina_capacity;
            }
            for i in 0..world.players.len() {
                let t = world.players[i].player_type;
                world.players[i].effort = world.player_types[t].effort_max;
            }
            reply.extend_from_slice(b"(ok recover)\n");
        }
        "change_player_type" => {
            let team = w.first().copied().unwrap_or_default();
            let side = [Side::Left, Side::Right].into_iter().find(|s| world.team_names[s.index()] == team);
            let unum = w.get(1).and_then(|u| u.parse::<u8>().ok());
            let ty = w.get(2).and_then(|t| t.parse::<usize>().ok());
            match (side, unum, ty) {
                (None, _, _) => reply.extend_from_slice(b"(warning no_team_found)"),
                (_, _, None) => reply.extend_from_slice(b"(error illegal_command_form)"),
                (Some(_), _, Some(t)) if t >= world.player_types.len() => reply.extend_from_slice(b"(error out_of_range_player_type)"),
                (Some(side), Some(u), Some(t)) if (1..=11).contains(&u) && world.player(PlayerId::new(side, u)).enabled => {
                    let id = PlayerId::new(side, u);
                    let effort = world.player_types[t].effort_max;
                    let p = world.player_mut(id);
                    p.player_type = t;
                    p.effort = effort;
                    fx.type_change = Some((id, t));
                    let _ = write!(reply, "(ok change_player_type {team} {u} {t})");
                }
                _ => reply.extend_from_slice(b"(warning no_such_player)"),
            }
        }
        "ear" | "eye" => match w.first() {
            Some(&on @ ("on" | "off")) => {
                if name == "ear" {
                    conn.ear = on == "on";
                } else {
                    conn.eye = on == "on";
                }
                let _ = write!(reply, "(ok {name} {on})");
            }
            _ => reply.extend_from_slice(b"(error illegal_command_form)"),
        },
        "say" => {
            let msg = args.trim().trim_matches('"');
            audio.trainer.push(msg.to_string());
            reply.extend_from_slice(b"(ok say)");
        }
        _ => common(name, &w, conn, world, reply, &mut fx),
    }
    fx
}

/// The online coach's commands.
pub fn online_coach_command(
    text: &str,
    conn: &mut CoachConn,
    world: &mut World,
    audio: &mut CoachAudio,
    reply: &mut Vec<u8>,
) -> CoachEffects {
    let mut fx = CoachEffects::default();
    reply.clear();
    let side = conn.side.unwrap_or(Side::Left);
    let Some((name, args)) = split_command(text) else {
        reply.extend_from_slice(b"(error illegal_command_form)");
        return fx;
    };
    let w = words(args);
    match name {
        "eye" => match w.first() {
            Some(&on @ ("on" | "off")) => {
                conn.eye = on == "on";
                let _ = write!(reply, "(ok eye {on})");
            }
            _ => reply.extend_from_slice(b"(error illegal_command_form)"),
        },
        "change_player_type" => {
            let unum = w.first().and_then(|u| u.parse::<u8>().ok());
            let which = w.get(1).copied();
            match (unum, which) {
                // Making a field player the goalie is not implemented.
                (Some(_), Some("goalie")) => reply.extend_from_slice(b"(error illegal_command_form)"),
                (Some(u), Some(t)) => {
                    let Ok(t) = t.parse::<usize>() else {
                        reply.extend_from_slice(b"(error illegal_command_form)");
                        return fx;
                    };
                    let id = PlayerId::new(side, u.clamp(1, 11));
                    let after_kick_off = world.referee.half > 0 || world.time > 0;
                    if world.play_mode == PlayMode::PlayOn {
                        reply.extend_from_slice(b"(warning cannot_sub_while_playon)");
                    } else if t >= world.player_types.len() {
                        reply.extend_from_slice(b"(error out_of_range_player_type)");
                    } else if !(1..=11).contains(&u) || !world.player(id).enabled {
                        reply.extend_from_slice(b"(warning no_such_player)");
                    } else if after_kick_off && conn.subs >= world.profile.player.subs_max {
                        reply.extend_from_slice(b"(warning no_subs_left)");
                    } else {
                        match world.set_player_type(id, t) {
                            Ok(()) => {
                                if after_kick_off {
                                    conn.subs += 1;
                                }
                                fx.type_change = Some((id, t));
                                let _ = write!(reply, "(ok change_player_type {u} {t})");
                            }
                            Err(_) => reply.extend_from_slice(b"(warning max_of_that_type_on_field)"),
                        }
                    }
                }
                _ => reply.extend_from_slice(b"(error illegal_command_form)"),
            }
        }
        "say" => {
            let text = args.trim();
            let inner = text.strip_prefix("(freeform").and_then(|r| r.strip_suffix(')')).map(|r| r.trim().trim_matches('"'));
            match inner {
                None => reply.extend_from_slice(b"(error could_not_parse_say)"),
                Some(_) if world.play_mode == PlayMode::PlayOn => reply.extend_from_slice(b"(error cannot_say_freeform_while_playon)"),
                Some(_) if conn.freeforms >= 128 => reply.extend_from_slice(b"(error said_too_many_freeform_messages)"),
                Some(m) if m.len() <= 128 => {
                    conn.freeforms += 1;
                    audio.online[side.index()].push(m.to_string());
                    reply.extend_from_slice(b"(ok say)");
                }
                Some(_) => reply.extend_from_slice(b"(error could_not_parse_say)"),
            }
        }
        _ => common(name, &w, conn, world, reply, &mut fx),
    }
    fx
}

/// Commands both coaches have: look, team_names, check_ball, done, bye.
fn common(name: &str, w: &[&str], conn: &mut CoachConn, world: &World, reply: &mut Vec<u8>, fx: &mut CoachEffects) {
    match name {
        "look" if w.is_empty() => see_global(reply, world, None, true),
        "team_names" if w.is_empty() => {
            reply.extend_from_slice(b"(ok team_names");
            for side in [Side::Left, Side::Right] {
                let n = &world.team_names[side.index()];
                if !n.is_empty() {
                    let _ = write!(reply, " (team {} {n})", side.letter());
                }
            }
            reply.extend_from_slice(b")\n");
        }
        "check_ball" if w.is_empty() => {
            let b = world.ball.pos;
            let half_goal = world.profile.server.goal_width / 2.0;
            let (hl, hw) = (goalmine_core::pitch::HALF_LENGTH, goalmine_core::pitch::HALF_WIDTH);
            let state = if b.x.abs() <= hl && b.y.abs() <= hw {
                "in_field"
            } else if b.x < -hl && b.y.abs() < half_goal {
                "goal_l"
            } else if b.x > hl && b.y.abs() < half_goal {
                "goal_r"
            } else {
                "out_of_field"
            };
            let _ = write!(reply, "(ok check_ball {} {state})", world.time);
        }
        "done" => conn.done = true,
        "bye" => fx.bye = true,
        "look" | "team_names" | "check_ball" => reply.extend_from_slice(b"(error illegal_command_form)"),
        _ => reply.extend_from_slice(b"(error unknown_command)"),
    }
}

/// `(see_global T ...)` or, for `look`, `(ok look T ...)`: goals, ball and
/// every enabled player, exact and absolute.
pub fn see_global(out: &mut Vec<u8>, world: &World, slots: Option<&[Slot]>, look: bool) {
    out.clear();
    let _ = write!(out, "({} {}", if look { "ok look" } else { "see_global" }, world.time);
    let hl = goalmine_core::pitch::HALF_LENGTH;
    out.extend_from_slice(b" ((g r) ");
    push_float(out, hl);
    out.extend_from_slice(b" 0) ((g l) ");
    push_float(out, -hl);
    out.extend_from_slice(b" 0) ((b)");
    for v in [world.ball.pos.x, world.ball.pos.y, world.ball.vel.x, world.ball.vel.y] {
        out.push(b' ');
        push_float(out, v);
    }
    out.push(b')');
    for (k, p) in world.players.iter().enumerate() {
        if !p.enabled {
            continue;
        }
        let team = &world.team_names[p.id.side.index()];
        let _ = write!(out, " ((p \"{team}\" {}{})", p.id.unum, if p.goalie { " goalie" } else { "" });
        for v in [p.pos.x, p.pos.y, p.vel.x, p.vel.y] {
            out.push(b' ');
            push_float(out, v);
        }
        let deg = |r: f64| r.to_degrees().round_ties_even() as i64;
        let _ = write!(out, " {} {}", deg(p.body), deg(p.neck));
        let slot = slots.map(|s| &s[k]);
        if let Some(t) = slot.and_then(|s| s.arm.target.filter(|_| s.arm.expires > 0)) {
            let _ = write!(out, " {}", deg((t - p.pos).angle()));
        }
        if p.tackle_cycles > 0 {
            out.extend_from_slice(b" t");
        } else if !look && slot.is_some_and(|s| s.kick_marker) {
            out.extend_from_slice(b" k");
        } else if !look && p.foul_cycles > 0 {
            out.extend_from_slice(b" f");
        }
        if !look && p.red_card {
            out.extend_from_slice(b" r");
        } else if !look && p.yellow_card {
            out.extend_from_slice(b" y");
        }
        out.push(b')');
    }
    out.push(b')');
}
