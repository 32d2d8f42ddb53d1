//! Shoot policies built many times from one load of their model file.

use super::{policy_from_str, KokPolicy, NaivePolicy, PaperPolicy, PolicyError, PolicySpec, ReachPolicy, ShootPolicy};

/// A ready policy prototype: built (model file loaded, bound, checked) once.
#[derive(Debug, Clone)]
enum Prototype {
    Naive(NaivePolicy),
    Reach(ReachPolicy),
    Paper(PaperPolicy),
    Kok(KokPolicy),
}

/// A shoot policy that can be instantiated for many matches: the model file
/// of a `paper` or `kok` spec is loaded once, and every [`PolicySource::build`]
/// shares it (`Arc<BoundModel>`; scoring is read-only).
#[derive(Debug, Clone)]
pub struct PolicySource {
    spec: PolicySpec,
    proto: Prototype,
}

impl PolicySource {
    /// Checks the spec and loads its model file; the error names the file
    /// and what is wrong with it (unreadable, not a model, features that are
    /// not shot variables, not an LDA for `kok`).
    pub fn new(spec: PolicySpec) -> Result<Self, PolicyError> {
        let proto = match &spec {
            PolicySpec::Naive { max_distance } => {
                if !(max_distance.is_finite() && *max_distance > 0.0) {
                    return Err(PolicyError(format!("naive policy: max_distance must be a positive number, got {max_distance}")));
                }
                Prototype::Naive(NaivePolicy { max_distance: *max_distance })
            }
            PolicySpec::Reach { targets, max_distance, safety } => {
                if *targets == 0 || !max_distance.is_finite() || !safety.is_finite() {
                    return Err(PolicyError(format!(
                        "reach policy: targets must be >= 1 and distances finite, got targets={targets}, max_distance={max_distance}, safety={safety}"
                    )));
                }
                Prototype::Reach(ReachPolicy::new(*targets, *max_distance, *safety))
            }
            PolicySpec::Paper { model, options } => Prototype::Paper(PaperPolicy::from_file(model, *options)?),
            PolicySpec::Kok { model, options } => Prototype::Kok(KokPolicy::from_file(model, *options)?),
        };
        Ok(PolicySource { spec, proto })
    }

    /// [`policy_from_str`] then [`PolicySource::new`].
    pub fn parse(text: &str) -> Result<Self, PolicyError> {
        PolicySource::new(policy_from_str(text)?)
    }

    pub fn spec(&self) -> &PolicySpec {
        &self.spec
    }

    /// `naive`, `reach`, `paper` or `kok`.
    pub fn name(&self) -> &'static str {
        match self.spec {
            PolicySpec::Naive { .. } => "naive",
            PolicySpec::Reach { .. } => "reach",
            PolicySpec::Paper { .. } => "paper",
            PolicySpec::Kok { .. } => "kok",
        }
    }

    /// A fresh policy for one team of one match (cheap: no file is read).
    pub fn build(&self) -> Box<dyn ShootPolicy> {
        match &self.proto {
            Prototype::Naive(p) => Box::new(p.clone()),
            Prototype::Reach(p) => Box::new(p.clone()),
            Prototype::Paper(p) => Box::new(p.clone()),
            Prototype::Kok(p) => Box::new(p.clone()),
        }
    }
}
