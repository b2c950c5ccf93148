//! Parameter sweeps: `--set key=v1,v2,...` on the command line and `sweep:` in a file.
//!
//! A key whose first component is one of the scenario's localizer names sets that localizer's
//! parameter (`mcl.max_particles=256,512` makes `mcl[max_particles=256]` and
//! `mcl[max_particles=512]`); any other key sets a scenario field (`crowd.people=0,5` makes
//! scenarios `name[crowd.people=0]` and `name[crowd.people=5]`). Several keys combine as a
//! Cartesian product. Values are YAML scalars (`256`, `0.6`, `null`, `from_sensor`). Changed
//! specs go back through serde, so an unknown parameter or a wrong type is refused by name.
//! Variants keep the scenario's seed name, so every variant replays the same world streams.

use serde_json::Value;

use super::load::LoadedScenario;
use super::localizer_entry::LocalizerEntry;
use super::sweep_error::SweepError;

/// One `key=v1,v2,...`.
#[derive(Debug, Clone, PartialEq)]
pub struct SetArg {
    /// Dotted key.
    pub key: String,
    /// The values, parsed as YAML scalars.
    pub values: Vec<Value>,
}

/// Parses `key=v1,v2,...`.
pub fn parse_set(arg: &str) -> Result<SetArg, SweepError> {
    let (key, vals) = arg
        .split_once('=')
        .ok_or_else(|| SweepError::NoEquals { arg: arg.into() })?;
    let key = key.trim();
    if key.is_empty() || key.split('.').any(str::is_empty) {
        return Err(SweepError::BadKey { arg: arg.into() });
    }
    let values = vals
        .split(',')
        .map(|v| {
            serde_saphyr::from_str::<Value>(v.trim()).map_err(|e| SweepError::BadValue {
                arg: arg.into(),
                value: v.into(),
                reason: e.without_snippet().to_string(),
            })
        })
        .collect::<Result<Vec<_>, _>>()?;
    if values.is_empty() || vals.trim().is_empty() {
        return Err(SweepError::NoValues { arg: arg.into() });
    }
    Ok(SetArg {
        key: key.to_string(),
        values,
    })
}

fn set_path(v: &mut Value, path: &[&str], new: Value) -> Result<(), SweepError> {
    let mut cur = v;
    for (i, p) in path.iter().enumerate() {
        let obj = cur.as_object_mut().ok_or_else(|| SweepError::NotMapping {
            path: path[..i].join("."),
        })?;
        if i + 1 == path.len() {
            obj.insert((*p).to_string(), new);
            return Ok(());
        }
        cur = obj
            .entry((*p).to_string())
            .or_insert_with(|| Value::Object(Default::default()));
        if cur.is_null() {
            *cur = Value::Object(Default::default());
        }
    }
    Ok(())
}

fn show(v: &Value) -> String {
    match v {
        Value::String(s) => s.clone(),
        other => other.to_string(),
    }
}

fn append_label(name: &str, tag: &str) -> String {
    match name.strip_suffix(']') {
        Some(stem) => format!("{stem},{tag}]"),
        None => format!("{name}[{tag}]"),
    }
}

fn sweep_localizer(e: &LocalizerEntry, key: &str, v: &Value) -> Result<LocalizerEntry, SweepError> {
    let Some(spec) = &e.spec else {
        return Err(SweepError::NotBuiltin {
            localizer: e.name.clone(),
            key: key.into(),
        });
    };
    let mut j = serde_json::to_value(spec).map_err(|x| SweepError::Serialize(x.to_string()))?;
    let path: Vec<&str> = key.split('.').collect();
    set_path(&mut j, &path, v.clone())?;
    let spec = serde_json::from_value(j).map_err(|x| SweepError::Rejected {
        what: "localizer",
        name: e.name.clone(),
        key: key.into(),
        value: show(v),
        reason: x.to_string(),
    })?;
    Ok(LocalizerEntry::builtin(
        &append_label(&e.name, &format!("{key}={}", show(v))),
        spec,
    ))
}

/// Applies one sweep to a set of scenarios.
pub fn apply_set(
    scenarios: Vec<LoadedScenario>,
    set: &SetArg,
) -> Result<Vec<LoadedScenario>, SweepError> {
    let (head, rest) = set.key.split_once('.').unwrap_or((set.key.as_str(), ""));
    let mut out = Vec::new();
    for sc in scenarios {
        let locs = sc.localizers();
        let is_localizer_key = locs
            .iter()
            .any(|l| l.name == head || l.name.starts_with(&format!("{head}[")));
        if is_localizer_key {
            if rest.is_empty() {
                return Err(SweepError::NoParameter {
                    key: set.key.clone(),
                });
            }
            let mut new_locs = Vec::new();
            for l in locs {
                if l.name == head || l.name.starts_with(&format!("{head}[")) {
                    for v in &set.values {
                        new_locs.push(sweep_localizer(l, rest, v)?);
                    }
                } else {
                    new_locs.push(l.clone());
                }
            }
            let mut sc = sc;
            sc.spec.localizers = Some(new_locs);
            out.push(sc);
        } else {
            for v in &set.values {
                let mut j = serde_json::to_value(&sc.spec)
                    .map_err(|x| SweepError::Serialize(x.to_string()))?;
                let path: Vec<&str> = set.key.split('.').collect();
                set_path(&mut j, &path, v.clone())?;
                let mut spec: super::scenario::ScenarioSpec =
                    serde_json::from_value(j).map_err(|x| SweepError::Rejected {
                        what: "scenario",
                        name: sc.spec.name.clone(),
                        key: set.key.clone(),
                        value: show(v),
                        reason: x.to_string(),
                    })?;
                spec.resolve_localizers(None)
                    .map_err(|(_, _, l)| SweepError::Rejected {
                        what: "scenario",
                        name: sc.spec.name.clone(),
                        key: set.key.clone(),
                        value: show(v),
                        reason: l.message,
                    })?;
                spec.name = append_label(&sc.spec.name, &format!("{}={}", set.key, show(v)));
                let variant = LoadedScenario {
                    source: sc.source.clone(),
                    seed_name: sc.seed_name.clone(),
                    spec,
                    // The variant's value is not the file's: no location to point at.
                    text: None,
                };
                variant.validate().map_err(Box::new)?;
                out.push(variant);
            }
        }
    }
    Ok(out)
}

/// Expands a scenario's own `sweep:` block (keys in sorted order), then clears it.
pub fn expand_file_sweeps(sc: LoadedScenario) -> Result<Vec<LoadedScenario>, SweepError> {
    let sets: Vec<SetArg> = sc
        .spec
        .sweep
        .iter()
        .map(|(k, v)| SetArg {
            key: k.clone(),
            values: v.clone(),
        })
        .collect();
    let mut base = sc;
    base.spec.sweep.clear();
    let mut all = vec![base];
    for s in &sets {
        all = apply_set(all, s)?;
    }
    Ok(all)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spec::load::load_str;

    fn sc() -> LoadedScenario {
        let text = "name: s\nduration_s: 10\nroute:\n  waypoints: [[1, 1], [2, 1]]\ntask: {type: tracking}\nlocalizers:\n  - {name: mcl, spec: {type: mcl}}\n  - {name: amcl, spec: {type: amcl}}\n";
        load_str(text, "s.yaml", None).unwrap()
    }

    #[test]
    fn localizer_sweep_makes_labelled_variants() {
        let set = parse_set("mcl.max_particles=256,512").unwrap();
        let out = apply_set(vec![sc()], &set).unwrap();
        assert_eq!(out.len(), 1);
        let names: Vec<_> = out[0].localizers().iter().map(|l| l.name.clone()).collect();
        assert_eq!(
            names,
            ["mcl[max_particles=256]", "mcl[max_particles=512]", "amcl"]
        );
        let j = serde_json::to_value(&out[0].localizers()[1].spec).unwrap();
        assert_eq!(j["max_particles"], 512);
        // A second key on the same localizer nests the label.
        let out = apply_set(out, &parse_set("mcl.alpha1=0.1").unwrap()).unwrap();
        assert_eq!(
            out[0].localizers()[0].name,
            "mcl[max_particles=256,alpha1=0.1]"
        );
    }

    #[test]
    fn scenario_sweep_makes_variants_sharing_the_seed_name() {
        let out = apply_set(vec![sc()], &parse_set("crowd.people=0,5").unwrap()).unwrap();
        assert_eq!(out.len(), 2);
        assert_eq!(out[1].spec.name, "s[crowd.people=5]");
        assert_eq!(out[1].spec.crowd.people, 5);
        assert_eq!(out[1].seed_name, "s");
    }

    #[test]
    fn unknown_parameters_and_bad_values_are_refused() {
        let e = apply_set(vec![sc()], &parse_set("mcl.max_particle=3").unwrap()).unwrap_err();
        assert!(
            matches!(
                e,
                SweepError::Rejected {
                    what: "localizer",
                    ..
                }
            ),
            "{e}"
        );
        assert!(e.to_string().contains("max_particle"), "{e}");
        let e = apply_set(vec![sc()], &parse_set("duration_s=-1").unwrap()).unwrap_err();
        assert!(matches!(e, SweepError::Invalid(_)), "{e}");
        assert!(e.to_string().contains("duration_s"), "{e}");
        assert!(matches!(
            parse_set("novalue"),
            Err(SweepError::NoEquals { .. })
        ));
    }
}
