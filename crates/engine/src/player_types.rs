//! Heterogeneous player types drawn from a seed (rcss-physics.md 5.5).

use goalmine_core::{PlayerType, Profile, Rng};

/// Type 0 (the server defaults) followed by `player_types - 1` random types.
/// Since v12 a type is kept only if its reachable speed lies in
/// [player_speed_max_min, player_speed_max]; otherwise it is drawn again.
pub fn draw_player_types(profile: &Profile, rng: &mut Rng) -> Vec<PlayerType> {
    let sp = &profile.server;
    let pp = &profile.player;
    let n = pp.player_types.max(1) as usize;
    let default = PlayerType::default_of(sp);
    let mut types = vec![default.clone()];
    let checks_speed = profile.rules.dash_with_direction; // the v13+ trade-offs
    while types.len() < n {
        let id = types.len() as i64;
        let mut t = default.clone();
        t.id = id;
        let speed_delta = rng.uniform(pp.player_speed_max_delta_min, pp.player_speed_max_delta_max.max(pp.player_speed_max_delta_min));
        t.player_speed_max = sp.player_speed_max + speed_delta;
        let decay_delta = rng.uniform(pp.player_decay_delta_min, pp.player_decay_delta_max);
        t.player_decay = sp.player_decay + decay_delta;
        t.inertia_moment = sp.inertia_moment + pp.inertia_moment_delta_factor * decay_delta;
        if checks_speed {
            let dpr_delta = rng.uniform(pp.new_dash_power_rate_delta_min, pp.new_dash_power_rate_delta_max);
            t.dash_power_rate = sp.dash_power_rate + dpr_delta;
            t.stamina_inc_max = sp.stamina_inc_max + pp.new_stamina_inc_max_delta_factor * dpr_delta;
        } else {
            let dpr_delta = rng.uniform(pp.dash_power_rate_delta_min, pp.dash_power_rate_delta_max);
            t.dash_power_rate = sp.dash_power_rate + dpr_delta;
            t.stamina_inc_max = sp.stamina_inc_max + pp.new_stamina_inc_max_delta_factor * dpr_delta;
        }
        let km_delta = rng.uniform(pp.kickable_margin_delta_min, pp.kickable_margin_delta_max);
        t.kickable_margin = sp.kickable_margin + km_delta;
        t.kick_rand = sp.kick_rand + pp.kick_rand_delta_factor * km_delta;
        let extra_delta = rng.uniform(pp.extra_stamina_delta_min, pp.extra_stamina_delta_max);
        t.extra_stamina = sp.extra_stamina + extra_delta;
        t.effort_max = sp.effort_init + pp.effort_max_delta_factor * extra_delta;
        t.effort_min = sp.effort_min + pp.effort_min_delta_factor * extra_delta;
        t.kick_power_rate = sp.kick_power_rate
            + rng.uniform(pp.kick_power_rate_delta_min, pp.kick_power_rate_delta_max.max(pp.kick_power_rate_delta_min));
        t.catchable_area_l_stretch = rng.uniform(
            pp.catchable_area_l_stretch_min,
            pp.catchable_area_l_stretch_max.max(pp.catchable_area_l_stretch_min),
        );
        if !profile.rules.catch_stretch {
            t.catchable_area_l_stretch = 1.0;
        }
        t.foul_detect_probability = sp.foul_detect_probability;
        if checks_speed {
            let reach = t.reachable_speed(sp);
            if reach < sp.player_speed_max_min - 1e-12 || reach > t.player_speed_max + 1e-12 {
                continue;
            }
        }
        types.push(t);
    }
    types
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn v19_types_respect_the_ranges() {
        let p = Profile::v19();
        let types = draw_player_types(&p, &mut Rng::new(3));
        assert_eq!(types.len(), 18);
        assert_eq!(types[0], PlayerType::default_of(&p.server));
        for t in &types[1..] {
            assert!((0.3..=0.5).contains(&t.player_decay));
            assert!((2.5..=7.5).contains(&t.inertia_moment));
            assert!((0.0048..=0.0068).contains(&t.dash_power_rate));
            assert!((40.2..=52.2 + 1e-9).contains(&t.stamina_inc_max));
            assert!((0.6..=0.8).contains(&t.kickable_margin));
            assert!((0.0..=0.2 + 1e-12).contains(&t.kick_rand));
            assert!((50.0..=100.0).contains(&t.extra_stamina));
            assert!((0.8..=1.0).contains(&t.effort_max));
            assert!((0.4..=0.6).contains(&t.effort_min));
            assert!((1.0..=1.3).contains(&t.catchable_area_l_stretch));
            let reach = t.reachable_speed(&p.server);
            assert!((0.75 - 1e-9..=1.05 + 1e-9).contains(&reach), "reach {reach}");
        }
    }

    #[test]
    fn spec_12_8_too_fast_type_is_rejected() {
        // decay 0.5, dpr 0.0068, effort_max 0.8 -> 1.088 > 1.05.
        let sp = goalmine_core::ServerParams::default();
        let t = PlayerType { player_decay: 0.5, dash_power_rate: 0.0068, effort_max: 0.8, ..PlayerType::default_of(&sp) };
        assert!((t.reachable_speed(&sp) - 1.088).abs() < 1e-12);
        assert!(t.reachable_speed(&sp) > sp.player_speed_max);
    }

    #[test]
    fn v11_has_seven_types_in_old_ranges() {
        let p = Profile::v11();
        let types = draw_player_types(&p, &mut Rng::new(5));
        assert_eq!(types.len(), 7);
        for t in &types[1..] {
            assert!((0.4..=0.6).contains(&t.player_decay));
            assert!((0.7..=0.9).contains(&t.kickable_margin));
            assert!((0.0..=0.1 + 1e-12).contains(&t.kick_rand));
            assert!((25.0..=45.0).contains(&t.stamina_inc_max));
            assert_eq!(t.catchable_area_l_stretch, 1.0);
        }
    }
}
