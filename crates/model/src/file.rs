//! Reading a model file (JSON, `format_version` 1) into a validated [`Model`].
//!
//! The JSON is parsed into a `serde_json::Value` first so that the version can be checked
//! before anything else (a newer file then says "version", not "missing field"), and
//! every later error can name its field by dotted path (`params.trees.3.left`).

use goalmine_core::math;
use serde_json::Value;

use crate::error::ModelError;
use crate::{Body, Calibration, Kind, Model, Node, Preprocessing, FORMAT_VERSION};

type R<T> = Result<T, ModelError>;

fn field<'a>(obj: &'a Value, key: &str, path: &str) -> R<&'a Value> {
    let full = if path.is_empty() {
        key.to_string()
    } else {
        format!("{path}.{key}")
    };
    match obj.as_object() {
        Some(map) => map.get(key).ok_or(ModelError::MissingField { field: full }),
        None => Err(ModelError::bad(
            if path.is_empty() {
                "(top level)".to_string()
            } else {
                path.to_string()
            },
            "must be a JSON object",
        )),
    }
}

fn number(v: &Value, path: &str) -> R<f64> {
    v.as_f64()
        .ok_or_else(|| ModelError::bad(path, format!("must be a number, found {}", short(v))))
}

fn index(v: &Value, path: &str) -> R<usize> {
    v.as_u64().map(|u| u as usize).ok_or_else(|| {
        ModelError::bad(
            path,
            format!("must be a non-negative integer, found {}", short(v)),
        )
    })
}

fn boolean(v: &Value, path: &str) -> R<bool> {
    v.as_bool()
        .ok_or_else(|| ModelError::bad(path, format!("must be true or false, found {}", short(v))))
}

fn array<'a>(v: &'a Value, path: &str) -> R<&'a Vec<Value>> {
    v.as_array()
        .ok_or_else(|| ModelError::bad(path, format!("must be a list, found {}", short(v))))
}

fn numbers(v: &Value, len: Option<usize>, path: &str) -> R<Vec<f64>> {
    let items = array(v, path)?;
    if let Some(n) = len {
        if items.len() != n {
            return Err(ModelError::shape(path, format!("{n} values"), items.len()));
        }
    }
    items
        .iter()
        .enumerate()
        .map(|(i, x)| number(x, &format!("{path}.{i}")))
        .collect()
}

fn short(v: &Value) -> String {
    let s = v.to_string();
    if s.len() > 40 {
        format!("{}...", &s[..40])
    } else {
        s
    }
}

/// Parses and validates a model file.
pub(crate) fn parse(text: &str) -> R<Model> {
    let doc: Value = serde_json::from_str(text).map_err(|e| ModelError::Json {
        message: e.to_string(),
        line: e.line(),
        column: e.column(),
    })?;
    let version = field(&doc, "format_version", "")?;
    if version.as_u64() != Some(u64::from(FORMAT_VERSION)) {
        return Err(ModelError::UnsupportedVersion {
            found: version.to_string(),
            supported: FORMAT_VERSION,
        });
    }
    let kind_v = field(&doc, "kind", "")?;
    let kind = match kind_v.as_str() {
        Some("mlp") => Kind::Mlp,
        Some("lda") => Kind::Lda,
        Some("logistic") => Kind::Logistic,
        Some("gbm") => Kind::Gbm,
        _ => {
            return Err(ModelError::UnknownKind {
                found: kind_v
                    .as_str()
                    .map(str::to_string)
                    .unwrap_or_else(|| kind_v.to_string()),
            })
        }
    };
    let name = doc
        .get("name")
        .and_then(Value::as_str)
        .unwrap_or("")
        .to_string();
    let feats = array(field(&doc, "features", "")?, "features")?;
    let mut features = Vec::with_capacity(feats.len());
    for (i, f) in feats.iter().enumerate() {
        let s = f
            .as_str()
            .ok_or_else(|| ModelError::bad(format!("features.{i}"), "must be a name (string)"))?;
        if features.iter().any(|g: &String| g == s) {
            return Err(ModelError::bad("features", format!("{s:?} appears twice")));
        }
        features.push(s.to_string());
    }
    if features.is_empty() {
        return Err(ModelError::bad(
            "features",
            "must name at least one feature",
        ));
    }
    let n = features.len();
    let pre_v = field(&doc, "preprocessing", "")?;
    let preprocessing = if pre_v.is_null() {
        if kind != Kind::Gbm {
            return Err(ModelError::bad(
                "preprocessing",
                "must not be null for this kind (only gbm reads raw features)",
            ));
        }
        None
    } else {
        let impute = numbers(
            field(pre_v, "impute", "preprocessing")?,
            Some(n),
            "preprocessing.impute",
        )?;
        let mean = numbers(
            field(pre_v, "mean", "preprocessing")?,
            Some(n),
            "preprocessing.mean",
        )?;
        let scale = numbers(
            field(pre_v, "scale", "preprocessing")?,
            Some(n),
            "preprocessing.scale",
        )?;
        if let Some(i) = scale.iter().position(|s| *s == 0.0) {
            return Err(ModelError::bad(
                format!("preprocessing.scale.{i}"),
                "must not be zero",
            ));
        }
        Some(Preprocessing {
            impute,
            mean,
            scale,
        })
    };
    let params = field(&doc, "params", "")?;
    let body = match kind {
        Kind::Mlp => parse_mlp(params, n)?,
        Kind::Logistic => Body::Logistic {
            coef: numbers(field(params, "coef", "params")?, Some(n), "params.coef")?,
            intercept: number(field(params, "intercept", "params")?, "params.intercept")?,
        },
        Kind::Lda => parse_lda(params, n)?,
        Kind::Gbm => parse_gbm(params, n)?,
    };
    let output = field(&doc, "output", "")?;
    let (raw, link) = (
        field(output, "raw", "output")?,
        field(output, "link", "output")?,
    );
    let expected = if kind == Kind::Mlp {
        ("two_node_difference", "identity")
    } else {
        ("log_odds", "sigmoid")
    };
    if raw.as_str() != Some(expected.0) || link.as_str() != Some(expected.1) {
        return Err(ModelError::bad(
            "output",
            format!(
                "a {} model has raw {:?} and link {:?}; found {} and {}",
                kind.name(),
                expected.0,
                expected.1,
                raw,
                link
            ),
        ));
    }
    let calibration = match output.get("calibration") {
        None | Some(Value::Null) => Calibration::None,
        Some(cal) => parse_calibration(cal)?,
    };
    Ok(Model {
        name,
        kind,
        features,
        preprocessing,
        body,
        calibration,
    })
}

fn parse_mlp(params: &Value, n: usize) -> R<Body> {
    let w1_rows = array(field(params, "w1", "params")?, "params.w1")?;
    let hidden = w1_rows.len();
    if hidden == 0 {
        return Err(ModelError::shape(
            "params.w1",
            "at least one hidden unit",
            0,
        ));
    }
    let mut w1 = Vec::with_capacity(hidden * n);
    for (j, row) in w1_rows.iter().enumerate() {
        w1.extend(numbers(row, Some(n), &format!("params.w1.{j}"))?);
    }
    let b1 = numbers(field(params, "b1", "params")?, Some(hidden), "params.b1")?;
    let w2_rows = array(field(params, "w2", "params")?, "params.w2")?;
    if w2_rows.len() != 2 {
        return Err(ModelError::shape(
            "params.w2",
            "2 rows (the two output nodes)",
            w2_rows.len(),
        ));
    }
    let mut w2 = Vec::with_capacity(2 * hidden);
    for (k, row) in w2_rows.iter().enumerate() {
        w2.extend(numbers(row, Some(hidden), &format!("params.w2.{k}"))?);
    }
    let b2v = numbers(field(params, "b2", "params")?, Some(2), "params.b2")?;
    Ok(Body::Mlp {
        hidden,
        w1,
        b1,
        w2,
        b2: [b2v[0], b2v[1]],
    })
}

fn pair(params: &Value, key: &str) -> R<[f64; 2]> {
    let path = format!("params.{key}");
    let v = numbers(field(params, key, "params")?, Some(2), &path)?;
    Ok([v[0], v[1]])
}

fn parse_lda(params: &Value, n: usize) -> R<Body> {
    let projection = numbers(
        field(params, "projection", "params")?,
        Some(n),
        "params.projection",
    )?;
    let means = pair(params, "means")?;
    let variances = pair(params, "variances")?;
    let priors = pair(params, "priors")?;
    if variances.iter().any(|v| *v <= 0.0) {
        return Err(ModelError::bad("params.variances", "must be positive"));
    }
    if priors.iter().any(|p| *p <= 0.0) {
        return Err(ModelError::bad("params.priors", "must be positive"));
    }
    // the constant parts of the two log densities, folded once
    let c = [
        math::ln(priors[0]) - 0.5 * math::ln(2.0 * std::f64::consts::PI * variances[0]),
        math::ln(priors[1]) - 0.5 * math::ln(2.0 * std::f64::consts::PI * variances[1]),
    ];
    Ok(Body::Lda {
        projection,
        means,
        variances,
        log_const: c,
    })
}

fn parse_gbm(params: &Value, n: usize) -> R<Body> {
    let baseline = number(field(params, "baseline", "params")?, "params.baseline")?;
    let trees_v = array(field(params, "trees", "params")?, "params.trees")?;
    let mut trees = Vec::with_capacity(trees_v.len());
    for (t, tree) in trees_v.iter().enumerate() {
        let path = format!("params.trees.{t}");
        let value = numbers(field(tree, "value", &path)?, None, &format!("{path}.value"))?;
        let m = value.len();
        if m == 0 {
            return Err(ModelError::shape(
                format!("{path}.value"),
                "at least one node",
                0,
            ));
        }
        let col = |key: &str| -> R<&Vec<Value>> {
            let p = format!("{path}.{key}");
            let a = array(field(tree, key, &path)?, &p)?;
            if a.len() != m {
                return Err(ModelError::shape(
                    p,
                    format!("{m} values (one per node)"),
                    a.len(),
                ));
            }
            Ok(a)
        };
        let (feature, threshold, left, right) = (
            col("feature")?,
            col("threshold")?,
            col("left")?,
            col("right")?,
        );
        let (missing_left, is_leaf) = (col("missing_left")?, col("is_leaf")?);
        let mut nodes = Vec::with_capacity(m);
        for j in 0..m {
            let leaf = boolean(&is_leaf[j], &format!("{path}.is_leaf.{j}"))?;
            let mut node = Node {
                feature: 0,
                threshold: 0.0,
                left: 0,
                right: 0,
                value: value[j],
                missing_left: false,
                leaf,
            };
            if !leaf {
                let f = index(&feature[j], &format!("{path}.feature.{j}"))?;
                if f >= n {
                    return Err(ModelError::bad(
                        format!("{path}.feature.{j}"),
                        format!("feature index {f} outside 0..{}", n - 1),
                    ));
                }
                let (l, r) = (
                    index(&left[j], &format!("{path}.left.{j}"))?,
                    index(&right[j], &format!("{path}.right.{j}"))?,
                );
                // children after their parent: the walk always moves forward, so it ends
                if l <= j || r <= j || l >= m || r >= m {
                    return Err(ModelError::bad(
                        format!("{path}.left/right.{j}"),
                        format!("children {l} and {r} must come after node {j} and lie below {m}"),
                    ));
                }
                node.feature = f as u32;
                node.threshold = number(&threshold[j], &format!("{path}.threshold.{j}"))?;
                node.left = l as u32;
                node.right = r as u32;
                node.missing_left = boolean(&missing_left[j], &format!("{path}.missing_left.{j}"))?;
            }
            nodes.push(node);
        }
        trees.push(nodes);
    }
    Ok(Body::Gbm { baseline, trees })
}

fn parse_calibration(cal: &Value) -> R<Calibration> {
    let method = field(cal, "method", "output.calibration")?;
    match method.as_str() {
        Some("platt") => Ok(Calibration::Platt {
            a: number(
                field(cal, "a", "output.calibration")?,
                "output.calibration.a",
            )?,
            b: number(
                field(cal, "b", "output.calibration")?,
                "output.calibration.b",
            )?,
        }),
        Some("isotonic") => {
            let x = numbers(
                field(cal, "x", "output.calibration")?,
                None,
                "output.calibration.x",
            )?;
            let y = numbers(
                field(cal, "y", "output.calibration")?,
                Some(x.len()),
                "output.calibration.y",
            )?;
            if x.len() < 2 || x.windows(2).any(|w| w[1] <= w[0]) {
                return Err(ModelError::bad(
                    "output.calibration.x",
                    "must hold at least 2 strictly increasing values",
                ));
            }
            Ok(Calibration::Isotonic { x, y })
        }
        _ => Err(ModelError::bad(
            "output.calibration.method",
            format!("unknown method {method}; expected \"platt\" or \"isotonic\""),
        )),
    }
}
