//! Loading once per scenario what every trial shares ([`prepare`]).

use robots::{DriveConfig, RobotModel, UrdfError};
use world::{MapSpec, World, WorldConfig};

use crate::results::{SimulationFailure, SimulationFailureKind};
use crate::spec::error::{At, SpecError, invalid};
use crate::spec::load::LoadedScenario;
use crate::spec::validate::{FreeSpace, validate_geometry};
use crate::spec::{MapSource, Route, Scenario};

use robots::navigation::{MIN_REGION_M2, region_area_m2, region_too_small, tour_region_cells};

/// Why a simulation could not run.
#[derive(Debug, thiserror::Error)]
pub enum SimError {
    /// The world refused something (an event's door, a person's start...).
    #[error("world: {0}")]
    World(#[from] world::WorldError),
    /// The robot refused something.
    #[error("robot: {0}")]
    Robot(#[from] robots::RobotError),
    /// No valid placement or plan was found.
    #[error("{0}")]
    Setup(String),
    /// No random tour could be drawn.
    #[error(transparent)]
    Tour(#[from] robots::TourError),
    /// The world's map could not be given to the localizers.
    #[error(transparent)]
    Bridge(#[from] crate::bridge::BridgeError),
}

impl SimError {
    /// The failure recorded against the trial's runs: which part refused, and its message.
    pub fn failure(&self) -> SimulationFailure {
        let kind = match self {
            SimError::World(_) => SimulationFailureKind::World,
            SimError::Robot(_) => SimulationFailureKind::Robot,
            SimError::Setup(_) => SimulationFailureKind::Setup,
            SimError::Tour(_) => SimulationFailureKind::Tour,
            SimError::Bridge(_) => SimulationFailureKind::Bridge,
        };
        SimulationFailure {
            kind,
            message: self.to_string(),
        }
    }
}

/// What every trial of a scenario shares: the map and the robot, loaded and checked once.
#[derive(Debug, Clone)]
pub struct Prepared {
    /// The scenario.
    pub scenario: LoadedScenario,
    /// The world map with the scenario's friction zones added.
    pub map: MapSpec,
    /// The robot.
    pub model: RobotModel,
    /// The drive, with the scenario's odometry calibration.
    pub drive: DriveConfig,
    /// The validated scenario in plain form (route, events, kidnap), what trials simulate. A
    /// snapshot of `scenario` taken by [`prepare`]: change the scenario, then prepare again.
    pub plan: Scenario,
    /// The configuration as JSON, serialized once by [`prepare`] so that what the config
    /// digests and fingerprints hash cannot fail later; a snapshot like `plan`.
    pub config_json: ConfigJson,
}

/// A prepared scenario's configuration as JSON text.
#[derive(Debug, Clone, PartialEq)]
pub struct ConfigJson {
    /// The whole loaded scenario (source, seed name, specification).
    pub scenario: String,
    /// Its specification alone.
    pub spec: String,
    /// Each localizer entry, in the order of `LoadedScenario::localizers`.
    pub localizers: Vec<String>,
}

impl ConfigJson {
    /// Serializes `sc`, refusing a configuration that has no JSON form (a map with non-string
    /// keys, a custom localizer whose factory cannot be written) by the field that fails.
    fn of(sc: &LoadedScenario) -> Result<ConfigJson, SpecError> {
        let refuse = |field: &str, e: serde_json::Error| {
            invalid(
                &sc.source,
                At::default(),
                field,
                "a configuration with a JSON form",
                e.to_string(),
            )
        };
        let localizers = sc
            .localizers()
            .iter()
            .enumerate()
            .map(|(i, e)| {
                serde_json::to_string(e).map_err(|err| refuse(&format!("localizers[{i}]"), err))
            })
            .collect::<Result<_, _>>()?;
        Ok(ConfigJson {
            scenario: serde_json::to_string(sc).map_err(|e| refuse("scenario", e))?,
            spec: serde_json::to_string(&sc.spec).map_err(|e| refuse("scenario", e))?,
            localizers,
        })
    }
}

pub(super) struct WorldFree<'a>(&'a World);

impl FreeSpace for WorldFree<'_> {
    fn is_free(&self, x: f64, y: f64, clearance: f64) -> bool {
        self.0.is_free(x, y, clearance)
    }
    fn has_door(&self, id: &str) -> bool {
        self.0.door_open(id).is_some()
    }
}

/// Loads the map and robot of a scenario and checks its poses and routes against the world,
/// so a scenario that cannot run is refused before anything runs; an error is located in the
/// scenario's text where it names a field.
pub fn prepare(sc: &LoadedScenario) -> Result<Prepared, SpecError> {
    prepare_unlocated(sc).map_err(|e| sc.locate_error(e))
}

fn prepare_unlocated(sc: &LoadedScenario) -> Result<Prepared, SpecError> {
    let map = scenario_map(sc)?;
    let model = robot_model(sc)?;
    let drive = checked_drive(sc, &model)?;
    let mut w = world_with_doors(sc, &map)?;
    validate_geometry(
        &sc.spec,
        &sc.source,
        &WorldFree(&w),
        model.footprint.reach(),
    )?;
    let plan = Scenario::of(&sc.spec, &sc.source)?;
    check_tour_region(sc, &plan, &mut w, &model)?;
    Ok(Prepared {
        plan,
        config_json: ConfigJson::of(sc)?,
        scenario: sc.clone(),
        map,
        model,
        drive,
    })
}

/// The scenario's map, with its own friction zones first (the first zone containing a point
/// wins).
fn scenario_map(sc: &LoadedScenario) -> Result<MapSpec, SpecError> {
    let file = sc.source.as_str();
    let s = &sc.spec;
    let mut map = match &s.map {
        MapSource::Apartment => MapSpec::apartment(),
        MapSource::File(p) | MapSource::Ros(p) => MapSpec::from_any_file(p)
            .map_err(|e| invalid(file, At::default(), "map", "a loadable map", e.to_string()))?,
    };
    for (i, z) in s.friction_zones.iter().enumerate() {
        let rect = world::Rect::new(z.rect[0], z.rect[1], z.rect[2], z.rect[3]);
        map.friction_zones.insert(
            i,
            world::FrictionZone {
                id: format!("scenario_zone_{i}"),
                rect,
                friction: z.friction,
            },
        );
    }
    Ok(map)
}

/// The robot the scenario names (its URDF, with the scenario's overrides), or Rusty. A URDF
/// error points at the override it is about (`robot.laser_link`, `robot.drive_joints`), else at
/// `robot.urdf`; its message carries the URDF's own line where it has one.
fn robot_model(sc: &LoadedScenario) -> Result<RobotModel, SpecError> {
    let options = sc.spec.robot.urdf_options(&sc.source)?;
    match &sc.spec.robot.urdf {
        None => Ok(RobotModel::rusty()),
        Some(p) => RobotModel::from_urdf_file(p, &options).map_err(|e| {
            let field = match &e {
                UrdfError::UnknownLink {
                    role: "laser link", ..
                }
                | UrdfError::AmbiguousLaserLink { .. }
                    if options.laser_link.is_some() =>
                {
                    "robot.laser_link"
                }
                UrdfError::BadDriveJoint { .. } if options.drive_joints.is_some() => {
                    "robot.drive_joints"
                }
                _ => "robot.urdf",
            };
            invalid(
                &sc.source,
                At::default(),
                field,
                "a usable URDF",
                e.to_string(),
            )
        }),
    }
}

/// The drive with the scenario's odometry calibration, checked by the drive itself now
/// (every trial's spawn would otherwise fail on it).
fn checked_drive(sc: &LoadedScenario, model: &RobotModel) -> Result<DriveConfig, SpecError> {
    let s = &sc.spec;
    let mut drive = s.robot.drive.clone().unwrap_or_default().to_robots();
    drive.odometry = s.odometry.to_robots();
    if let Err(e) = drive.resolve(model) {
        let field = match &e {
            robots::RobotError::InvalidConfig { field, .. } => format!("robot.drive.{field}"),
            _ => "robot.drive".into(),
        };
        return Err(invalid(
            &sc.source,
            At::default(),
            &field,
            "a drive this robot accepts",
            e.to_string(),
        ));
    }
    Ok(drive)
}

/// The world of `map` with the scenario's door states, refusing a door the map lacks.
fn world_with_doors(sc: &LoadedScenario, map: &MapSpec) -> Result<World, SpecError> {
    let file = sc.source.as_str();
    let mut w = World::new(map, WorldConfig::default())
        .map_err(|e| invalid(file, At::default(), "map", "a valid world", e.to_string()))?;
    for (id, st) in &sc.spec.doors {
        w.set_door(id, st.is_open()).map_err(|e| {
            invalid(
                file,
                At::default(),
                &format!("doors.{id}"),
                "a door of the map",
                e.to_string(),
            )
        })?;
    }
    Ok(w)
}

/// A random tour needs room: a start in a pocket would fail every trial the same way, so it
/// is refused now.
fn check_tour_region(
    sc: &LoadedScenario,
    plan: &Scenario,
    w: &mut World,
    model: &RobotModel,
) -> Result<(), SpecError> {
    let Route::RandomTour { clearance_m, .. } = &plan.route else {
        return Ok(());
    };
    let r = clearance_m.max(model.footprint.reach());
    let nav = w.nav_grid();
    let Some(start) = &plan.start else {
        // A drawn start: the map must have somewhere the robot can drive at all.
        let largest = nav.largest_region_cells(r);
        if !region_too_small(&nav, largest) {
            return Ok(());
        }
        return Err(invalid(
            &sc.source,
            At::default(),
            "route.random_tour",
            format!(
                "a map with at least {MIN_REGION_M2} m^2 of connected free space where the \
                 robot fits (clearance {r:.2} m: the larger of clearance_m and the footprint's \
                 reach {:.2} m)",
                model.footprint.reach()
            ),
            format!(
                "a largest region of {:.2} m^2",
                region_area_m2(&nav, largest)
            ),
        ));
    };
    let cells = tour_region_cells(&nav, (start.x, start.y), r).len();
    if !region_too_small(&nav, cells) {
        return Ok(());
    }
    let at = sc.spec.start.as_ref().map(|s| s.referenced.into());
    Err(invalid(
        &sc.source,
        at.unwrap_or_default(),
        "start",
        format!(
            "a start from which a random tour at clearance {r:.2} m can reach at least \
             {MIN_REGION_M2} m^2 of free space"
        ),
        format!(
            "({}, {}) in a pocket of {:.2} m^2",
            start.x,
            start.y,
            region_area_m2(&nav, cells)
        ),
    ))
}
