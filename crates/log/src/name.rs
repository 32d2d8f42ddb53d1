//! rcssserver's log file names: `YYYYMMDDhhmmss-LEFT_s-vs-RIGHT_s.rcg[.gz]`.

use crate::rcg::TeamRecord;

/// `LEFT_s-vs-RIGHT_s`, or `LEFT_s_p-vs-RIGHT_s_p` once a penalty shoot-out
/// started (p = penalty goals); `null` for an empty side.
pub fn score_part(t: &TeamRecord) -> String {
    let side = |i: usize| {
        let name = t.names[i].as_deref().unwrap_or("null");
        match t.penalty {
            Some(p) => format!("{name}_{}_{}", t.score[i], p[i * 2]),
            None => format!("{name}_{}", t.score[i]),
        }
    };
    format!("{}-vs-{}", side(0), side(1))
}

/// The full file name: `date_prefix` (as `log_date_format` makes it, e.g.
/// `20261213191635-`; see [`date_prefix`]), the score part, `ext` (`rcg` or
/// `rcl`) and `.gz` when compressed.
pub fn log_file_name(date_prefix: &str, team: &TeamRecord, ext: &str, gzip: bool) -> String {
    format!("{date_prefix}{}.{ext}{}", score_part(team), if gzip { ".gz" } else { "" })
}

/// `YYYYMMDDhhmmss-` (rcssserver's default `log_date_format`) for a Unix time, UTC.
pub fn date_prefix(unix_secs: i64) -> String {
    let days = unix_secs.div_euclid(86_400);
    let secs = unix_secs.rem_euclid(86_400);
    let (y, m, d) = civil_from_days(days);
    format!("{y:04}{m:02}{d:02}{:02}{:02}{:02}-", secs / 3600, secs / 60 % 60, secs % 60)
}

/// Howard Hinnant's days-to-civil algorithm.
fn civil_from_days(z: i64) -> (i64, u32, u32) {
    let z = z + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let y = yoe + era * 400;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = (doy - (153 * mp + 2) / 5 + 1) as u32;
    let m = if mp < 10 { mp + 3 } else { mp - 9 } as u32;
    (if m <= 2 { y + 1 } else { y }, m, d)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_like_the_server() {
        let mut t = TeamRecord { names: [Some("HELIOS_A".into()), Some("HELIOS_B".into())], score: [3, 3], ..Default::default() };
        assert_eq!(log_file_name("20261213191635-", &t, "rcg", true), "20261213191635-HELIOS_A_3-vs-HELIOS_B_3.rcg.gz");
        t.score = [1, 1];
        t.penalty = Some([2, 2, 4, 0]);
        assert_eq!(score_part(&t), "HELIOS_A_1_2-vs-HELIOS_B_1_4");
        let e = TeamRecord { names: [Some("std_base".into()), None], ..Default::default() };
        assert_eq!(score_part(&e), "std_base_0-vs-null_0");
        assert_eq!(date_prefix(0), "19700101000000-");
        assert_eq!(date_prefix(951_782_400), "20000229000000-");
    }
}
