//! Injection inside the resampling step (Table 8.3 lines 11-17 with KLD-sampling, as Fox 2003
//! and Nav2 interleave them): injected samples enter the KLD histogram and grow the set; the
//! published estimate comes from the weighted set, not from poses injected after weighting;
//! and the memory figure of a sensor-driven injector counts its tables.

mod pf_support;

use std::sync::Arc;

use rand::RngExt;

use localizers::Diagnostics;
use localizers::{
    AmclConfig, FilterRng, LocalizerError, LocalizerSpec, OdometryControl, Pose2, build, filter_rng,
};
use localizers::{
    AugmentedRecovery, FilterConfig, FreeSpace, KldParams, ParticleFilter, Recovery, RecoveryPlan,
    SurpriseDetector, UniformFree, WeightingContext,
};
use localizers::{FromSensorConfig, FromSensorInjector};
use localizers::{LikelihoodField, LikelihoodFieldParams, PreparedScan};
use localizers::{kld_resample, kld_resample_with};

/// A pose uniform over a 20 m x 20 m square and all headings (about 57 600 KLD bins).
fn spread_pose(rng: &mut FilterRng) -> Pose2 {
    Pose2::new(
        rng.random::<f64>() * 20.0,
        rng.random::<f64>() * 20.0,
        (rng.random::<f64>() * 2.0 - 1.0) * std::f64::consts::PI,
    )
}

#[test]
fn injected_samples_enter_the_kld_histogram_and_grow_the_set() {
    let p = KldParams::default();
    // A converged set: every particle in one bin, so plain KLD stops at min_particles.
    let tight = vec![Pose2::new(1.01, 1.02, 0.01); 500];
    let w = vec![1.0 / 500.0; 500];
    let mut out = Vec::new();
    let plain = kld_resample(&tight, &w, &p, 50, 5000, &mut filter_rng(3), &mut out);
    assert_eq!(plain, 50);
    // Half the samples injected, spread out: nearly every injected sample opens a bin and the
    // bound (about 10 per bin here) outruns the count, so KLD runs to max_particles. Replacing
    // half of plain KLD's 50 slots afterwards (the old design) would have injected about 25.
    out.clear();
    let mut rng = filter_rng(3);
    let d = kld_resample_with(&tight, &w, &p, 50, 5000, 0.5, &mut rng, &mut out, |_, r| {
        Some(spread_pose(r))
    });
    assert_eq!(d.count, 5000);
    assert_eq!(out.len(), 5000);
    // Binomial(5000, 0.5): mean 2500, sd 35.4; 4 sd.
    assert!((d.injected as f64 - 2500.0).abs() < 4.0 * 35.4, "{d:?}");
    let at_tight = out.iter().filter(|q| **q == tight[0]).count();
    assert_eq!(
        at_tight,
        5000 - d.injected,
        "resampled draws come from the set"
    );
    // An injector with nothing to give falls back to resampling: plain KLD's count, 0 injected.
    out.clear();
    let d = kld_resample_with(&tight, &w, &p, 50, 5000, 0.5, &mut rng, &mut out, |_, _| {
        None
    });
    assert_eq!((d.count, d.injected), (50, 0));
}

#[test]
fn a_surprised_amcl_with_kld_grows_to_max_particles() {
    let map = pf_support::asymmetric_map(0.05);
    let mount = pf_support::mount();
    let free = Arc::new(FreeSpace::new(&map).unwrap());
    let sensor = LikelihoodField::new(&map, mount, LikelihoodFieldParams::default()).unwrap();
    let config = FilterConfig {
        max_particles: 2000,
        min_particles: 100,
        kld: Some(KldParams::default()),
        ..FilterConfig::default()
    };
    let recovery = AugmentedRecovery::new(
        SurpriseDetector::validated(0.5, 0.05).unwrap(),
        UniformFree::new(free.clone()),
    );
    let mut pf = ParticleFilter::new("amcl", config, sensor, recovery, None, free, 5).unwrap();
    let truth = Pose2::new(5.5, 4.0, 0.3);
    pf.initialize_tracking(&truth, &[[0.0; 3]; 3]).unwrap();
    let still = OdometryControl::default();
    let scan = pf_support::synth_scan(&map, &mount, &truth, 180, 0.0, None);
    assert_eq!(pf.step(&still, &scan, false).unwrap().particle_count, 100);
    let elsewhere =
        pf_support::synth_scan(&map, &mount, &Pose2::new(1.5, 2.5, -2.0), 180, 0.0, None);
    let d = pf.step(&still, &elsewhere, false).unwrap();
    let p = d.p_inject.unwrap();
    assert!(p > 0.2, "p_inject {p}");
    // Interleaved, the uniform poses spread over the map's bins and KLD grows the set to its
    // cap; the injected count is Binomial(2000, p) within 4 sd.
    assert_eq!(d.particle_count, 2000);
    let sd = (2000.0 * p * (1.0 - p)).sqrt();
    assert!(
        (d.injected as f64 - 2000.0 * p).abs() < 4.0 * sd,
        "{} vs {}",
        d.injected,
        2000.0 * p
    );
}

/// A recovery part that asks for `p` of the slots and fills them with one fixed far pose.
struct FixedInjection {
    p: f64,
    at: Pose2,
}

impl Recovery for FixedInjection {
    fn reset(&mut self) {}
    fn after_weighting(&mut self, _: WeightingContext<'_>) -> Result<RecoveryPlan, LocalizerError> {
        Ok(RecoveryPlan {
            p_inject: self.p,
            force_resample: false,
        })
    }
    fn inject(&mut self, count: usize, _: &PreparedScan, _: &mut FilterRng, out: &mut Vec<Pose2>) {
        out.extend(std::iter::repeat_n(self.at, count));
    }
    fn report(&self, _: &mut Diagnostics) {}
}

#[test]
fn the_estimate_ignores_poses_injected_after_the_weighting() {
    let map = pf_support::asymmetric_map(0.05);
    let mount = pf_support::mount();
    let free = Arc::new(FreeSpace::new(&map).unwrap());
    let sensor = LikelihoodField::new(&map, mount, LikelihoodFieldParams::default()).unwrap();
    let config = FilterConfig {
        max_particles: 1000,
        ..FilterConfig::default()
    };
    let far = Pose2::new(1.5, 2.5, -2.0);
    let recovery = FixedInjection { p: 0.9, at: far };
    let mut pf = ParticleFilter::new("inj", config, sensor, recovery, None, free, 8).unwrap();
    let truth = Pose2::new(5.5, 4.0, 0.3);
    let c = 0.05f64 * 0.05;
    let cov = [[c, 0.0, 0.0], [0.0, c, 0.0], [0.0, 0.0, c]];
    pf.initialize_tracking(&truth, &cov).unwrap();
    let scan = pf_support::synth_scan(&map, &mount, &truth, 180, 0.0, None);
    let d = pf.step(&OdometryControl::default(), &scan, false).unwrap();
    // Binomial(1000, 0.9): mean 900, sd 9.5; 4 sd. Those poses now make up the set...
    assert!((d.injected as f64 - 900.0).abs() < 38.0, "{}", d.injected);
    let at_far = pf.particles().iter().filter(|q| **q == far).count();
    assert_eq!(at_far, d.injected);
    // ...but no measurement has weighted them: the estimate is the weighted set's, at the
    // truth with (nearly) all of its mass. Taken from the new set it would sit at `far`.
    let e = pf.estimate().unwrap();
    assert!(e.pose.distance(&truth) < 0.05, "{:?}", e.pose);
    assert!(e.mass > 0.99, "{}", e.mass);
}

#[test]
fn amcl_memory_counts_the_from_sensor_tables() {
    let map = Arc::new(pf_support::asymmetric_map(0.05));
    let mount = pf_support::mount();
    let uniform = AmclConfig::default();
    let from_sensor = AmclConfig {
        injector: localizers::InjectorKind::FromSensor,
        ..AmclConfig::default()
    };
    let bytes = |c: &AmclConfig| {
        build(&LocalizerSpec::Amcl(c.clone()), map.clone(), mount, 1)
            .unwrap()
            .memory_bytes()
            .unwrap()
    };
    let free = Arc::new(FreeSpace::new(&map).unwrap());
    let tables = FromSensorInjector::new(
        &map,
        from_sensor.laser_max_range,
        FromSensorConfig::default(),
        free,
    )
    .unwrap()
    .memory_bytes();
    assert!(tables > 10_000, "{tables}");
    // Same filter, sensor model and free space; the only difference is the proposal's tables.
    assert_eq!(bytes(&from_sensor), bytes(&uniform) + tables);
}
