//! The stamina model, once per step after the move (rcss-physics.md 5.4).

use crate::world::World;

pub fn update_stamina(world: &mut World) {
    let sp = &world.profile.server;
    let quirk = world.profile.rules.effort_inc_uses_dec_thr;
    let inc_thr = if quirk { sp.effort_dec_thr } else { sp.effort_inc_thr } * sp.stamina_max;
    let dec_thr = sp.effort_dec_thr * sp.stamina_max;
    let rec_thr = sp.recover_dec_thr * sp.stamina_max;
    for p in world.players.iter_mut().filter(|p| p.enabled) {
        let pt = &world.player_types[p.player_type];
        if p.stamina <= rec_thr {
            p.recovery = (p.recovery - sp.recover_dec).max(sp.recover_min);
        }
        if p.stamina <= dec_thr {
            p.effort = (p.effort - sp.effort_dec).max(pt.effort_min);
        }
        if p.stamina >= inc_thr {
            p.effort = (p.effort + sp.effort_inc).min(pt.effort_max);
        }
        let mut inc = (p.recovery * pt.stamina_inc_max).min(sp.stamina_max - p.stamina).max(0.0);
        if p.capacity >= 0.0 {
            inc = inc.min(p.capacity);
            p.capacity -= inc;
        }
        p.stamina += inc;
        if p.catch_ban > 0 {
            p.catch_ban -= 1;
        }
    }
}
