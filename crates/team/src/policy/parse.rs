//! Shoot policies named on a command line: `paper:mlp.json?p_min=0.6`.

use super::{KokOptions, PaperOptions, PolicyError, PolicySpec, SigmaChoice};
use std::path::PathBuf;

/// The policy names [`policy_from_str`] knows.
pub const POLICY_NAMES: [&str; 4] = ["naive", "reach", "paper", "kok"];

/// Parses a policy: `naive`, `reach`, `paper:PATH` or `kok:PATH`, each with
/// optional `?key=value&key=value` options:
///
/// * `naive?max_distance=18` (defaults: [`PolicySpec::NAIVE`]);
/// * `reach?targets=9&max_distance=24&safety=0` (defaults: [`PolicySpec::REACH`]);
/// * `paper:PATH?points=15&p_min=0.7&score_min=0.5&sigma=kok|refit&max_distance=35`
///   (defaults: [`PaperOptions::default`], the paper's);
/// * `kok:PATH?points=15&threshold=0.5&sigma=kok|refit&max_distance=35`
///   (defaults: [`KokOptions::default`]).
///
/// The model file is not read here (see [`PolicySource::new`](super::PolicySource::new)). Errors name
/// the problem: an unknown policy or option (listing the valid ones), a
/// missing model path, a value that is not a number or out of range.
pub fn policy_from_str(text: &str) -> Result<PolicySpec, PolicyError> {
    let text = text.trim();
    let (head, query) = match text.rfind('?') {
        Some(i) => (&text[..i], Some(&text[i + 1..])),
        None => (text, None),
    };
    let (kind, path) = match head.find(':') {
        Some(i) => (&head[..i], Some(&head[i + 1..])),
        None => (head, None),
    };
    let options = parse_query(text, query)?;
    let need_path = |p: Option<&str>| -> Result<PathBuf, PolicyError> {
        match p {
            Some(p) if !p.trim().is_empty() => Ok(PathBuf::from(p.trim())),
            _ => Err(PolicyError(format!("policy {text:?}: {kind} needs a model file, e.g. {kind}:model.json"))),
        }
    };
    let no_path = |p: Option<&str>| -> Result<(), PolicyError> {
        match p {
            Some(p) => Err(PolicyError(format!("policy {text:?}: {kind} takes no model file (got {p:?})"))),
            None => Ok(()),
        }
    };
    let spec = match kind {
        "naive" => {
            no_path(path)?;
            let PolicySpec::Naive { mut max_distance } = PolicySpec::NAIVE else { unreachable!("NAIVE is a naive spec") };
            for (k, v) in &options {
                match *k {
                    "max_distance" => max_distance = number(text, k, v)?,
                    _ => return Err(unknown_option(text, kind, k, &["max_distance"])),
                }
            }
            PolicySpec::Naive { max_distance }
        }
        "reach" => {
            no_path(path)?;
            let PolicySpec::Reach { mut targets, mut max_distance, mut safety } = PolicySpec::REACH else { unreachable!("REACH is a reach spec") };
            for (k, v) in &options {
                match *k {
                    "targets" => targets = count(text, k, v)?,
                    "max_distance" => max_distance = number(text, k, v)?,
                    "safety" => safety = number(text, k, v)?,
                    _ => return Err(unknown_option(text, kind, k, &["targets", "max_distance", "safety"])),
                }
            }
            PolicySpec::Reach { targets, max_distance, safety }
        }
        "paper" => {
            let model = need_path(path)?;
            let mut o = PaperOptions::default();
            for (k, v) in &options {
                match *k {
                    "points" => o.points = count(text, k, v)?,
                    "p_min" => o.p_min = number(text, k, v)?,
                    "score_min" => o.score_min = number(text, k, v)?,
                    "sigma" => o.sigma = sigma(text, v)?,
                    "max_distance" => o.max_distance = number(text, k, v)?,
                    _ => return Err(unknown_option(text, kind, k, &["points", "p_min", "score_min", "sigma", "max_distance"])),
                }
            }
            o.validate().map_err(|e| PolicyError(format!("policy {text:?}: {e}")))?;
            PolicySpec::Paper { model, options: o }
        }
        "kok" => {
            let model = need_path(path)?;
            let mut o = KokOptions::default();
            for (k, v) in &options {
                match *k {
                    "points" => o.points = count(text, k, v)?,
                    "threshold" => o.threshold = number(text, k, v)?,
                    "sigma" => o.sigma = sigma(text, v)?,
                    "max_distance" => o.max_distance = number(text, k, v)?,
                    _ => return Err(unknown_option(text, kind, k, &["points", "threshold", "sigma", "max_distance"])),
                }
            }
            o.validate().map_err(|e| PolicyError(format!("policy {text:?}: {e}")))?;
            PolicySpec::Kok { model, options: o }
        }
        other => {
            return Err(PolicyError(format!(
                "policy {text:?}: unknown policy {other:?}; expected one of {} (paper and kok as NAME:MODEL_FILE)",
                POLICY_NAMES.join(", ")
            )))
        }
    };
    Ok(spec)
}

fn parse_query<'a>(text: &str, query: Option<&'a str>) -> Result<Vec<(&'a str, &'a str)>, PolicyError> {
    let Some(q) = query else { return Ok(Vec::new()) };
    let mut out: Vec<(&str, &str)> = Vec::new();
    for part in q.split('&').filter(|p| !p.is_empty()) {
        let Some((k, v)) = part.split_once('=') else {
            return Err(PolicyError(format!("policy {text:?}: option {part:?} is not key=value")));
        };
        let (k, v) = (k.trim(), v.trim());
        if out.iter().any(|(seen, _)| *seen == k) {
            return Err(PolicyError(format!("policy {text:?}: option {k:?} given twice")));
        }
        out.push((k, v));
    }
    Ok(out)
}

fn unknown_option(text: &str, kind: &str, key: &str, valid: &[&str]) -> PolicyError {
    PolicyError(format!("policy {text:?}: unknown option {key:?} for {kind}; expected one of {}", valid.join(", ")))
}

fn number(text: &str, key: &str, v: &str) -> Result<f64, PolicyError> {
    v.parse::<f64>()
        .ok()
        .filter(|x| x.is_finite())
        .ok_or_else(|| PolicyError(format!("policy {text:?}: option {key} must be a number, got {v:?}")))
}

fn count(text: &str, key: &str, v: &str) -> Result<usize, PolicyError> {
    v.parse::<usize>()
        .ok()
        .filter(|n| *n > 0)
        .ok_or_else(|| PolicyError(format!("policy {text:?}: option {key} must be a positive integer, got {v:?}")))
}

fn sigma(text: &str, v: &str) -> Result<SigmaChoice, PolicyError> {
    match v {
        "kok" => Ok(SigmaChoice::Kok),
        "refit" => Ok(SigmaChoice::Refit),
        _ => Err(PolicyError(format!("policy {text:?}: option sigma must be kok or refit, got {v:?}"))),
    }
}
