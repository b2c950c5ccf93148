//! The one table from Nav2 AMCL's parameter names (humble and main, `nav2_amcl/src/amcl_node.cpp`)
//! to [`Nav2AmclConfig`]: every key is either mapped, with Nav2's meaning and units, or
//! accepted with a note saying why it has no effect here. Any other key is an error naming it.
//!
//! Values arrive as [`Nav2Value`]s (the harness reads the YAML). Types are checked as ROS 2
//! would: a double parameter also takes an integer (`laser_max_range: 100`), an integer
//! parameter takes no fraction, a bool takes `true`/`false` or Python's `True`/`False`.

use thiserror::Error;

use crate::pf::PfZKind;
use crate::spec::{LaserModelType, Nav2AmclConfig, RobotModelType};

/// One parameter value as a ROS 2 parameter file gives it.
#[derive(Debug, Clone, PartialEq)]
pub enum Nav2Value {
    /// `true` / `false` (also `True` / `False`).
    Bool(bool),
    /// An integer.
    Int(i64),
    /// A floating-point number.
    Float(f64),
    /// A string (quoted or not).
    Str(String),
}

impl Nav2Value {
    fn describe(&self) -> String {
        match self {
            Nav2Value::Bool(b) => format!("the bool {b}"),
            Nav2Value::Int(i) => format!("the integer {i}"),
            Nav2Value::Float(f) => format!("the number {f}"),
            Nav2Value::Str(s) => format!("the string {s:?}"),
        }
    }
}

/// A Nav2 parameter that cannot be used.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum Nav2ParamError {
    /// Not a Nav2 AMCL parameter.
    #[error("unknown AMCL parameter `{key}` (not a Nav2 amcl parameter in humble or main)")]
    UnknownKey {
        /// The key as written.
        key: String,
    },
    /// The value has the wrong type or is not one of the allowed values.
    #[error("parameter `{key}`: expected {expected}, found {found}")]
    BadValue {
        /// The key.
        key: String,
        /// What a valid value looks like.
        expected: String,
        /// What the file has.
        found: String,
    },
}

/// A parameter that was accepted but changes nothing here, or changed meaning, and why.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Nav2Note {
    /// The parameter.
    pub key: String,
    /// Why it has no effect (or what it does instead).
    pub note: String,
}

/// The type a parameter must have.
#[derive(Debug, Clone, Copy)]
enum Ty {
    Bool,
    Int,
    Float,
    Str,
}

fn bad(key: &str, expected: &str, v: &Nav2Value) -> Nav2ParamError {
    Nav2ParamError::BadValue {
        key: key.into(),
        expected: expected.into(),
        found: v.describe(),
    }
}

fn float(key: &str, v: &Nav2Value) -> Result<f64, Nav2ParamError> {
    match v {
        Nav2Value::Float(f) => Ok(*f),
        Nav2Value::Int(i) => Ok(*i as f64),
        _ => Err(bad(key, "a number", v)),
    }
}

fn count(key: &str, v: &Nav2Value) -> Result<usize, Nav2ParamError> {
    match v {
        Nav2Value::Int(i) if *i >= 0 => Ok(*i as usize),
        _ => Err(bad(key, "a non-negative integer", v)),
    }
}

fn boolean(key: &str, v: &Nav2Value) -> Result<bool, Nav2ParamError> {
    match v {
        Nav2Value::Bool(b) => Ok(*b),
        Nav2Value::Str(s) if s == "True" || s == "true" => Ok(true),
        Nav2Value::Str(s) if s == "False" || s == "false" => Ok(false),
        _ => Err(bad(key, "a bool (true/false, True/False)", v)),
    }
}

fn string<'a>(key: &str, v: &'a Nav2Value) -> Result<&'a str, Nav2ParamError> {
    match v {
        Nav2Value::Str(s) => Ok(s.as_str()),
        _ => Err(bad(key, "a string", v)),
    }
}

fn check(key: &str, ty: Ty, v: &Nav2Value) -> Result<(), Nav2ParamError> {
    match ty {
        Ty::Bool => boolean(key, v).map(drop),
        Ty::Int => match v {
            Nav2Value::Int(_) => Ok(()),
            _ => Err(bad(key, "an integer", v)),
        },
        Ty::Float => float(key, v).map(drop),
        Ty::Str => string(key, v).map(drop),
    }
}

const NO_TF: &str = "there is no tf tree here: the runner hands the localizer odometry poses \
                     and scans directly, and the laser mount comes from the robot's URDF";
const NO_ROS: &str = "there are no ROS topics or services here: the runner hands the localizer \
                      the scenario's scans and map";
const INIT: &str = "the scenario's task sets the initial belief (tracking, global or kidnapped)";

/// The keys accepted without effect, their types and why.
fn no_effect(key: &str) -> Option<(Ty, &'static str)> {
    Some(match key {
        "use_sim_time" => (Ty::Bool, "every clock here is the simulation's"),
        "random_seed" => (
            Ty::Int,
            "every random stream derives from the master seed (--seed), so runs replay exactly",
        ),
        "introspection_mode" => (Ty::Str, NO_ROS),
        "scan_topic" | "map_topic" => (Ty::Str, NO_ROS),
        "first_map_only" => (
            Ty::Bool,
            "each run gives the localizer one map, the scenario's",
        ),
        "global_frame_id" | "odom_frame_id" | "base_frame_id" => (Ty::Str, NO_TF),
        "tf_broadcast" => (Ty::Bool, "there is no tf tree to publish map -> odom to"),
        "transform_tolerance" => (Ty::Float, "there are no tf lookups to be late"),
        "save_pose_rate" => (
            Ty::Float,
            "there is no parameter server to save the pose to; every run starts from its task",
        ),
        "set_initial_pose" | "always_reset_initial_pose" => (Ty::Bool, INIT),
        "initial_pose.x" | "initial_pose.y" | "initial_pose.z" | "initial_pose.yaw" => {
            (Ty::Float, INIT)
        }
        "bond_heartbeat_period" => (Ty::Float, "there is no lifecycle manager here"),
        _ => return None,
    })
}

/// Applies Nav2 parameter `key` = `v` to `c`. Returns a note for a parameter that has no
/// effect here; refuses an unknown key or a value of the wrong type, naming the key.
pub fn apply_nav2_parameter(
    c: &mut Nav2AmclConfig,
    key: &str,
    v: &Nav2Value,
) -> Result<Option<Nav2Note>, Nav2ParamError> {
    match key {
        "alpha1" => c.alpha1 = float(key, v)?,
        "alpha2" => c.alpha2 = float(key, v)?,
        "alpha3" => c.alpha3 = float(key, v)?,
        "alpha4" => c.alpha4 = float(key, v)?,
        "alpha5" => c.alpha5 = float(key, v)?,
        "beam_skip_distance" => c.beam_skip_distance = float(key, v)?,
        "beam_skip_error_threshold" => c.beam_skip_error_threshold = float(key, v)?,
        "beam_skip_threshold" => c.beam_skip_threshold = float(key, v)?,
        "do_beamskip" => c.do_beamskip = boolean(key, v)?,
        "lambda_short" => c.lambda_short = float(key, v)?,
        "laser_likelihood_max_dist" => c.laser_likelihood_max_dist = float(key, v)?,
        "laser_max_range" => c.laser_max_range = float(key, v)?,
        "laser_min_range" => c.laser_min_range = float(key, v)?,
        "laser_model_type" => {
            c.laser_model_type = match string(key, v)? {
                "likelihood_field" => LaserModelType::LikelihoodField,
                "likelihood_field_prob" => LaserModelType::LikelihoodFieldProb,
                "beam" => LaserModelType::Beam,
                _ => {
                    return Err(bad(
                        key,
                        "beam, likelihood_field or likelihood_field_prob",
                        v,
                    ));
                }
            }
        }
        "max_beams" => c.max_beams = count(key, v)?,
        "max_particles" => c.max_particles = count(key, v)?,
        "min_particles" => c.min_particles = count(key, v)?,
        "pf_err" => c.pf_err = float(key, v)?,
        "pf_z" => {
            // Nav2 uses the number as the z-value of the KLD bound (`pop_z`, pf.c).
            c.pf_z = float(key, v)?;
            c.pf_z_kind = PfZKind::ZValue;
        }
        "recovery_alpha_fast" => c.recovery_alpha_fast = float(key, v)?,
        "recovery_alpha_slow" => c.recovery_alpha_slow = float(key, v)?,
        "resample_interval" => c.resample_interval = count(key, v)?,
        "robot_model_type" => {
            c.robot_model_type = match string(key, v)? {
                "nav2_amcl::DifferentialMotionModel" | "differential" => {
                    RobotModelType::Differential
                }
                "nav2_amcl::OmniMotionModel" | "omnidirectional" => RobotModelType::Omni,
                _ => {
                    return Err(bad(
                        key,
                        "nav2_amcl::DifferentialMotionModel or nav2_amcl::OmniMotionModel",
                        v,
                    ));
                }
            }
        }
        "sigma_hit" => c.sigma_hit = float(key, v)?,
        "update_min_a" => c.update_min_a = float(key, v)?,
        "update_min_d" => c.update_min_d = float(key, v)?,
        "z_hit" => c.z_hit = float(key, v)?,
        "z_max" => c.z_max = float(key, v)?,
        "z_rand" => c.z_rand = float(key, v)?,
        "z_short" => c.z_short = float(key, v)?,
        _ => {
            let Some((ty, why)) = no_effect(key) else {
                return Err(Nav2ParamError::UnknownKey { key: key.into() });
            };
            check(key, ty, v)?;
            return Ok(Some(Nav2Note {
                key: key.into(),
                note: format!("has no effect here: {why}"),
            }));
        }
    }
    Ok(None)
}

/// What the combination of parameters means here, once all are applied: Nav2 skips beams only
/// in `likelihood_field_prob`, so `do_beamskip: true` with another model is turned off (with a
/// note), as it is in Nav2; with the beam model the laser range limits are the scan's own.
pub fn finish_nav2(c: &mut Nav2AmclConfig) -> Vec<Nav2Note> {
    let mut notes = Vec::new();
    if c.do_beamskip && c.laser_model_type != LaserModelType::LikelihoodFieldProb {
        c.do_beamskip = false;
        notes.push(Nav2Note {
            key: "do_beamskip".into(),
            note: format!(
                "has no effect with laser_model_type {:?}, as in Nav2: only \
                 likelihood_field_prob skips beams (likelihood_field_model_prob.cpp)",
                c.laser_model_type
            ),
        });
    }
    if c.laser_model_type == LaserModelType::Beam {
        notes.push(Nav2Note {
            key: "laser_max_range".into(),
            note: "with laser_model_type beam the scan's own range_min / range_max are used \
                   here (laser_min_range / laser_max_range bound the likelihood field only)"
                .into(),
        });
    }
    notes
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mapped_noted_and_unknown_keys() {
        let mut c = Nav2AmclConfig::default();
        assert_eq!(
            apply_nav2_parameter(&mut c, "max_particles", &Nav2Value::Int(700)),
            Ok(None)
        );
        assert_eq!(c.max_particles, 700);
        apply_nav2_parameter(&mut c, "laser_max_range", &Nav2Value::Int(30)).unwrap();
        assert_eq!(c.laser_max_range, 30.0);
        apply_nav2_parameter(&mut c, "do_beamskip", &Nav2Value::Str("True".into())).unwrap();
        assert!(c.do_beamskip);
        let n = apply_nav2_parameter(&mut c, "tf_broadcast", &Nav2Value::Bool(true))
            .unwrap()
            .unwrap();
        assert_eq!(n.key, "tf_broadcast");
        assert!(n.note.starts_with("has no effect here"), "{n:?}");
        assert_eq!(
            apply_nav2_parameter(&mut c, "laser_max_beams", &Nav2Value::Int(3)),
            Err(Nav2ParamError::UnknownKey {
                key: "laser_max_beams".into()
            })
        );
        let e = apply_nav2_parameter(&mut c, "max_beams", &Nav2Value::Float(60.5)).unwrap_err();
        assert_eq!(
            e.to_string(),
            "parameter `max_beams`: expected a non-negative integer, found the number 60.5"
        );
        let e = apply_nav2_parameter(&mut c, "tf_broadcast", &Nav2Value::Int(1)).unwrap_err();
        assert!(e.to_string().contains("expected a bool"), "{e}");
        let e = apply_nav2_parameter(&mut c, "laser_model_type", &Nav2Value::Str("lf".into()))
            .unwrap_err();
        assert!(e.to_string().contains("likelihood_field_prob"), "{e}");
    }

    #[test]
    fn beamskip_without_the_prob_model_is_turned_off_with_a_note() {
        let mut c = Nav2AmclConfig {
            do_beamskip: true,
            ..Nav2AmclConfig::default()
        };
        let notes = finish_nav2(&mut c);
        assert!(!c.do_beamskip);
        assert_eq!(notes.len(), 1);
        assert_eq!(notes[0].key, "do_beamskip");
        let mut c = Nav2AmclConfig {
            do_beamskip: true,
            laser_model_type: LaserModelType::LikelihoodFieldProb,
            ..Nav2AmclConfig::default()
        };
        assert!(finish_nav2(&mut c).is_empty());
        assert!(c.do_beamskip);
    }
}
