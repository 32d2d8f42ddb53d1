//! Inference of goalmine's portable model files, so players can score shots in a match.
//!
//! A model file (JSON, written by `goalmine train` / `goalmine.models.save_model`) holds a
//! format version, the model kind (`mlp`, `lda`, `logistic`, `gbm`), the ordered feature
//! names, the preprocessing (NaN imputation values, scaler mean and scale), the parameters
//! and the output transform with an optional calibration map. The format is defined in
//! `python/goalmine/models/_file.py`; this crate scores it with the same result as the
//! Python reference (|difference| <= 1e-9, checked on shared fixtures in `tests/`).
//!
//! ```
//! # let json = include_str!("../tests/fixtures/logistic.model.json");
//! use goalmine_model::Model;
//! let model = Model::from_json(json).unwrap();
//! // the caller's own feature vector layout, by name (any order, extra names allowed)
//! let mut names: Vec<&str> = model.features().iter().map(String::as_str).collect();
//! names.reverse();
//! let bound = model.bind(&names).unwrap();
//! let x = vec![f64::NAN; names.len()]; // NaN = missing: imputed as in training
//! let p = bound.score(&x);
//! assert!((0.0..=1.0).contains(&p));
//! ```
//!
//! Scoring does not allocate: [`BoundModel::score`] reads the caller's slice through the
//! bound positions (an MLP of up to 64 inputs keeps its standardised inputs on the stack).

mod error;
mod file;

pub use error::ModelError;

use goalmine_core::math;
use std::path::Path;

/// The model file version this crate reads.
pub const FORMAT_VERSION: u32 = 1;
/// Inputs up to this count are standardised once into a stack buffer (an MLP reads them per hidden unit).
const STACK_INPUTS: usize = 64;

/// The model family of a file.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// The paper's perceptron: tanh hidden layer, two tanh outputs, score (o1 - o2)/4 + 0.5.
    Mlp,
    /// Kok et al.'s Fisher projection with class Gaussians and Bayes' rule.
    Lda,
    /// Logistic regression.
    Logistic,
    /// Boosted regression trees on log-odds.
    Gbm,
}

impl Kind {
    /// The name used in the file (`"mlp"`, `"lda"`, `"logistic"`, `"gbm"`).
    pub fn name(self) -> &'static str {
        match self {
            Kind::Mlp => "mlp",
            Kind::Lda => "lda",
            Kind::Logistic => "logistic",
            Kind::Gbm => "gbm",
        }
    }
}

#[derive(Debug, Clone)]
struct Preprocessing {
    impute: Vec<f64>,
    mean: Vec<f64>,
    scale: Vec<f64>,
}

#[derive(Debug, Clone, Copy)]
struct Node {
    feature: u32,
    threshold: f64,
    left: u32,
    right: u32,
    value: f64,
    missing_left: bool,
    leaf: bool,
}

#[derive(Debug, Clone)]
enum Body {
    /// `w1` row-major hidden x n, `w2` row-major 2 x hidden.
    Mlp {
        hidden: usize,
        w1: Vec<f64>,
        b1: Vec<f64>,
        w2: Vec<f64>,
        b2: [f64; 2],
    },
    Logistic {
        coef: Vec<f64>,
        intercept: f64,
    },
    /// `log_const[c]` = ln prior_c - ln(2 pi var_c)/2.
    Lda {
        projection: Vec<f64>,
        means: [f64; 2],
        variances: [f64; 2],
        log_const: [f64; 2],
    },
    Gbm {
        baseline: f64,
        trees: Vec<Vec<Node>>,
    },
}

#[derive(Debug, Clone)]
enum Calibration {
    None,
    Platt { a: f64, b: f64 },
    Isotonic { x: Vec<f64>, y: Vec<f64> },
}

/// A validated model file.
#[derive(Debug, Clone)]
pub struct Model {
    name: String,
    kind: Kind,
    features: Vec<String>,
    preprocessing: Option<Preprocessing>,
    body: Body,
    calibration: Calibration,
}

impl Model {
    /// Parses and validates a model file; the error names the field that is wrong.
    pub fn from_json(text: &str) -> Result<Model, ModelError> {
        file::parse(text)
    }

    /// Reads a model file from disk.
    pub fn load(path: impl AsRef<Path>) -> Result<Model, ModelError> {
        let p = path.as_ref();
        let text = std::fs::read_to_string(p).map_err(|e| ModelError::Io {
            path: p.display().to_string(),
            message: e.to_string(),
        })?;
        Model::from_json(&text)
    }

    /// The model's input features, in the order of its parameters.
    pub fn features(&self) -> &[String] {
        &self.features
    }

    /// The free-text name in the file (e.g. `"paper-mlp"`).
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The model family.
    pub fn kind(&self) -> Kind {
        self.kind
    }

    /// Whether an output calibration map is applied.
    pub fn is_calibrated(&self) -> bool {
        !matches!(self.calibration, Calibration::None)
    }

    /// Maps each model feature to its position in the caller's feature names; lists every missing one.
    pub fn bind(&self, available: &[&str]) -> Result<BoundModel, ModelError> {
        let mut positions = Vec::with_capacity(self.features.len());
        let mut missing = Vec::new();
        for f in &self.features {
            match available.iter().position(|a| a == f) {
                Some(i) => positions.push(i),
                None => missing.push(f.clone()),
            }
        }
        if !missing.is_empty() {
            return Err(ModelError::MissingFeatures {
                model: self.name.clone(),
                missing,
            });
        }
        let width = positions.iter().map(|p| p + 1).max().unwrap_or(0);
        Ok(BoundModel {
            model: self.clone(),
            positions,
            width,
        })
    }

    /// Scores a vector laid out in [`Model::features`] order.
    pub fn score_ordered(&self, x: &[f64]) -> Result<f64, ModelError> {
        if x.len() != self.features.len() {
            return Err(ModelError::ShortInput {
                expected: self.features.len(),
                found: x.len(),
            });
        }
        Ok(self.score_by(|i| x[i]))
    }

    #[inline]
    fn input(&self, i: usize, v: f64) -> f64 {
        match &self.preprocessing {
            Some(p) => {
                let v = if v.is_nan() { p.impute[i] } else { v };
                (v - p.mean[i]) / p.scale[i]
            }
            None => v,
        }
    }

    /// The score, reading raw feature `i` (model order) through `x(i)`.
    #[inline]
    fn score_by(&self, x: impl Fn(usize) -> f64) -> f64 {
        let n = self.features.len();
        let raw = match &self.body {
            Body::Mlp {
                hidden,
                w1,
                b1,
                w2,
                b2,
            } => {
                let mut buf = [0.0_f64; STACK_INPUTS];
                let on_stack = n <= STACK_INPUTS;
                if on_stack {
                    for (i, slot) in buf.iter_mut().enumerate().take(n) {
                        *slot = self.input(i, x(i));
                    }
                }
                let (mut o1, mut o2) = (0.0, 0.0);
                for j in 0..*hidden {
                    let row = &w1[j * n..(j + 1) * n];
                    let mut a = 0.0;
                    for (i, w) in row.iter().enumerate() {
                        let z = if on_stack {
                            buf[i]
                        } else {
                            self.input(i, x(i))
                        };
                        a += w * z;
                    }
                    let h = math::tanh(a + b1[j]);
                    o1 += w2[j] * h;
                    o2 += w2[hidden + j] * h;
                }
                (math::tanh(o1 + b2[0]) - math::tanh(o2 + b2[1])) / 4.0 + 0.5
            }
            Body::Logistic { coef, intercept } => {
                let mut s = 0.0;
                for (i, c) in coef.iter().enumerate() {
                    s += c * self.input(i, x(i));
                }
                s + intercept
            }
            Body::Lda {
                projection,
                means,
                variances,
                log_const,
            } => {
                let mut u = 0.0;
                for (i, w) in projection.iter().enumerate() {
                    u += w * self.input(i, x(i));
                }
                let d1 = u - means[1];
                let d0 = u - means[0];
                (log_const[1] - d1 * d1 / (2.0 * variances[1]))
                    - (log_const[0] - d0 * d0 / (2.0 * variances[0]))
            }
            Body::Gbm { baseline, trees } => {
                let mut s = *baseline;
                for tree in trees {
                    let mut node = &tree[0];
                    while !node.leaf {
                        let v = self.input(node.feature as usize, x(node.feature as usize));
                        let left = if v.is_nan() {
                            node.missing_left
                        } else {
                            v <= node.threshold
                        };
                        node = &tree[if left { node.left } else { node.right } as usize];
                    }
                    s += node.value;
                }
                s
            }
        };
        match &self.calibration {
            Calibration::None => match self.kind {
                Kind::Mlp => raw,
                _ => sigmoid(raw),
            },
            Calibration::Platt { a, b } => sigmoid(a * raw + b),
            Calibration::Isotonic { x, y } => interp(raw, x, y),
        }
    }
}

#[inline]
fn sigmoid(z: f64) -> f64 {
    1.0 / (1.0 + math::exp(-z))
}

/// NumPy's `np.interp`: linear between the points, flat beyond the ends, NaN stays NaN.
fn interp(v: f64, xs: &[f64], ys: &[f64]) -> f64 {
    if v.is_nan() {
        return f64::NAN;
    }
    let last = xs.len() - 1;
    if v <= xs[0] {
        return ys[0];
    }
    if v >= xs[last] {
        return ys[last];
    }
    // first index with xs[j] > v; then xs[j-1] <= v < xs[j]
    let j = xs.partition_point(|&x| x <= v);
    let (x0, x1, y0, y1) = (xs[j - 1], xs[j], ys[j - 1], ys[j]);
    y0 + (v - x0) * (y1 - y0) / (x1 - x0)
}

/// A model whose features are mapped to positions in a caller's feature vector.
#[derive(Debug, Clone)]
pub struct BoundModel {
    model: Model,
    positions: Vec<usize>,
    width: usize,
}

impl BoundModel {
    /// The score of one feature vector in the caller's layout (NaN = missing, imputed as in training).
    ///
    /// Returns NaN if `x` is shorter than [`BoundModel::width`] (use [`BoundModel::try_score`]
    /// for an error instead). Does not allocate.
    #[inline]
    pub fn score(&self, x: &[f64]) -> f64 {
        if x.len() < self.width {
            return f64::NAN;
        }
        self.model.score_by(|i| x[self.positions[i]])
    }

    /// As [`BoundModel::score`], with an error for a short vector.
    pub fn try_score(&self, x: &[f64]) -> Result<f64, ModelError> {
        if x.len() < self.width {
            return Err(ModelError::ShortInput {
                expected: self.width,
                found: x.len(),
            });
        }
        Ok(self.score(x))
    }

    /// The smallest length of a feature vector this binding can read.
    pub fn width(&self) -> usize {
        self.width
    }

    /// Position in the caller's vector of each model feature (model order).
    pub fn positions(&self) -> &[usize] {
        &self.positions
    }

    /// The bound model.
    pub fn model(&self) -> &Model {
        &self.model
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interp_matches_numpy_rules() {
        let xs = [0.0, 1.0, 3.0];
        let ys = [0.1, 0.5, 0.9];
        assert_eq!(interp(-1.0, &xs, &ys), 0.1);
        assert_eq!(interp(5.0, &xs, &ys), 0.9);
        assert_eq!(interp(1.0, &xs, &ys), 0.5);
        assert!((interp(2.0, &xs, &ys) - 0.7).abs() < 1e-15);
        assert!((interp(0.25, &xs, &ys) - 0.2).abs() < 1e-15);
        assert!(interp(f64::NAN, &xs, &ys).is_nan());
    }

    fn logistic(version: &str) -> String {
        format!(
            r#"{{"format_version": {version}, "kind": "logistic", "name": "t", "features": ["a", "b"],
               "preprocessing": {{"impute": [1.0, 2.0], "mean": [0.0, 1.0], "scale": [2.0, 1.0]}},
               "params": {{"coef": [0.5, -1.0], "intercept": 0.25}},
               "output": {{"raw": "log_odds", "link": "sigmoid", "calibration": null}}}}"#
        )
    }

    #[test]
    fn logistic_by_hand() {
        let m = Model::from_json(&logistic("1")).unwrap();
        // z = ((3-0)/2, (NaN->2 - 1)/1) = (1.5, 1); raw = 0.75 - 1 + 0.25 = 0
        assert!((m.score_ordered(&[3.0, f64::NAN]).unwrap() - 0.5).abs() < 1e-15);
        let b = m.bind(&["x", "b", "a"]).unwrap();
        assert_eq!(b.positions(), &[2, 1]);
        assert_eq!(b.width(), 3);
        assert!((b.score(&[9.0, f64::NAN, 3.0]) - 0.5).abs() < 1e-15);
        assert!(b.score(&[1.0]).is_nan());
        assert_eq!(b.try_score(&[1.0]).unwrap_err().kind(), "short_input");
    }

    #[test]
    fn errors_name_what_is_wrong() {
        let e = Model::from_json(&logistic("2")).unwrap_err();
        assert_eq!(
            e,
            ModelError::UnsupportedVersion {
                found: "2".into(),
                supported: 1
            }
        );
        assert!(e.to_string().contains("format_version 2"));
        let m = Model::from_json(&logistic("1")).unwrap();
        let e = m.bind(&["b", "c"]).unwrap_err();
        assert_eq!(
            e,
            ModelError::MissingFeatures {
                model: "t".into(),
                missing: vec!["a".into()]
            }
        );
        assert!(e.to_string().contains(": a"), "{e}");
        let bad = logistic("1").replace("[0.5, -1.0]", "[0.5]");
        let e = Model::from_json(&bad).unwrap_err();
        assert_eq!(e.kind(), "shape_mismatch");
        assert!(e.to_string().contains("params.coef"), "{e}");
        let e = Model::from_json(&logistic("1").replace("\"logistic\"", "\"svm\"")).unwrap_err();
        assert_eq!(
            e,
            ModelError::UnknownKind {
                found: "svm".into()
            }
        );
        let e = Model::from_json(&logistic("1").replace("\"coef\"", "\"coefs\"")).unwrap_err();
        assert_eq!(
            e,
            ModelError::MissingField {
                field: "params.coef".into()
            }
        );
        let e = Model::from_json("{\"format_version\": 1,").unwrap_err();
        assert_eq!(e.kind(), "model_file_not_json");
        let e = Model::from_json(&logistic("1").replace("[2.0, 1.0]", "[0.0, 1.0]")).unwrap_err();
        assert!(e.to_string().contains("preprocessing.scale.0"), "{e}");
        let e = Model::load("/nonexistent/model.json").unwrap_err();
        assert_eq!(e.kind(), "model_file_unreadable");
    }
}
