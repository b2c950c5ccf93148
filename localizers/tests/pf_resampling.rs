//! Resampling and KLD-sampling: the low-variance comb preserves the weighted distribution,
//! the alias table draws in proportion, and the KLD bound is Fox's formula with the pf_z
//! quantile computed correctly.

use localizers::kld_resample;
use localizers::{AliasTable, KldParams, effective_sample_size, kld_bound, low_variance_resample};
use localizers::{Pose2, filter_rng};
use rand::RngExt;

fn indexed_poses(n: usize) -> Vec<Pose2> {
    (0..n).map(|i| Pose2::new(i as f64, 0.0, 0.0)).collect()
}

fn normalized(mut w: Vec<f64>) -> Vec<f64> {
    let s: f64 = w.iter().sum();
    w.iter_mut().for_each(|v| *v /= s);
    w
}

#[test]
fn low_variance_counts_are_within_one_of_expected() {
    // The comb puts floor(N w_i) or ceil(N w_i) copies on each particle: tested on 200 seeded
    // random weight vectors of 50 particles resampled to 1000.
    let mut rng = filter_rng(21);
    for _ in 0..200 {
        let w = normalized((0..50).map(|_| rng.random::<f64>().powi(3)).collect());
        let mut out = Vec::new();
        low_variance_resample(&indexed_poses(50), &w, 1000, &mut rng, &mut out);
        assert_eq!(out.len(), 1000);
        let mut counts = [0usize; 50];
        out.iter().for_each(|p| counts[p.x as usize] += 1);
        for i in 0..50 {
            let e = 1000.0 * w[i];
            assert!(
                (counts[i] as f64 - e).abs() < 1.0 + 1e-9,
                "{i}: {} vs {e}",
                counts[i]
            );
        }
    }
}

#[test]
fn low_variance_preserves_the_weighted_mean_and_variance() {
    // 2000 particles with x ~ U(0, 10) and weights exp(-(x-6)^2 / 2) (weighted s.d. about 1),
    // resampled 2000 -> 2000 over 100 seeds. Multinomial resampling's standard error of the
    // mean would be 1/sqrt(2000) = 0.022 and of the variance sqrt(2/2000) = 0.032: each seed
    // must stay within 4 of those, the average error over seeds within 4 of its own s.e.
    // (0.0022), and the comb's mean squared error must not exceed the multinomial draws'.
    let mut rng = filter_rng(22);
    let (mut mean_err_sum, mut lv_sq, mut mult_sq) = (0.0, 0.0, 0.0);
    for _ in 0..100 {
        let poses: Vec<Pose2> = (0..2000)
            .map(|_| Pose2::new(rng.random::<f64>() * 10.0, 0.0, 0.0))
            .collect();
        let w = normalized(
            poses
                .iter()
                .map(|p| (-(p.x - 6.0).powi(2) / 2.0).exp())
                .collect(),
        );
        let wm: f64 = poses.iter().zip(&w).map(|(p, w)| w * p.x).sum();
        let wv: f64 = poses
            .iter()
            .zip(&w)
            .map(|(p, w)| w * (p.x - wm).powi(2))
            .sum();
        let mut out = Vec::new();
        low_variance_resample(&poses, &w, 2000, &mut rng, &mut out);
        let m = out.iter().map(|p| p.x).sum::<f64>() / 2000.0;
        let v = out.iter().map(|p| (p.x - m).powi(2)).sum::<f64>() / 2000.0;
        assert!((m - wm).abs() < 0.09, "mean {m} vs {wm}");
        assert!((v - wv).abs() < 0.13, "variance {v} vs {wv}");
        mean_err_sum += m - wm;
        lv_sq += (m - wm).powi(2);
        let table = AliasTable::new(&w);
        let mm = (0..2000)
            .map(|_| poses[table.draw(&mut rng)].x)
            .sum::<f64>()
            / 2000.0;
        mult_sq += (mm - wm).powi(2);
    }
    assert!(
        (mean_err_sum / 100.0).abs() < 0.009,
        "{}",
        mean_err_sum / 100.0
    );
    assert!(
        lv_sq <= mult_sq,
        "low-variance MSE {lv_sq} vs multinomial {mult_sq}"
    );
}

#[test]
fn alias_table_draws_in_proportion() {
    // 400 000 draws over 6 weights: each frequency within 5 standard errors.
    let w = normalized(vec![0.5, 3.0, 0.0, 1.0, 2.5, 3.0]);
    let t = AliasTable::new(&w);
    let mut rng = filter_rng(23);
    let n = 400_000;
    let mut counts = [0usize; 6];
    for _ in 0..n {
        counts[t.draw(&mut rng)] += 1;
    }
    for i in 0..6 {
        let f = counts[i] as f64 / n as f64;
        let se = (w[i] * (1.0 - w[i]) / n as f64).sqrt();
        assert!((f - w[i]).abs() <= 5.0 * se + 1e-12, "{i}: {f} vs {}", w[i]);
    }
    assert_eq!(counts[2], 0, "a zero weight is never drawn");
}

#[test]
fn kld_bound_is_foxs_formula() {
    let p = KldParams::default();
    let z = p.z_quantile();
    // pf_z = 0.99 is a probability; its upper standard normal quantile is 2.3263478740.
    assert!((z - 2.326_347_874_040_841).abs() < 1e-8, "{z}");
    // n = (k-1)/(2 eps) (1 - 2/(9(k-1)) + sqrt(2/(9(k-1))) z)^3, e.g. k = 10, eps = 0.05:
    // 90 * (1 - 0.0246914 + 0.1571348 * 2.3263479)^3 = 90 * 1.3408607^3 = 216.966.
    for (k, eps, want) in [
        (2, 0.05, 65.857_730_969_267_59),
        (10, 0.05, 216.966_053_132_734_34),
        (100, 0.05, 1_346.550_364_539_354_4),
        (1000, 0.01, 55_296.074_365_629_66),
    ] {
        let got = kld_bound(k, eps, 2.326_347_874_040_840_8);
        assert!((got - want).abs() < 1e-9 * want, "k = {k}: {got} vs {want}");
    }
    // Nav2 plugs 0.99 itself in as z, which gives 130 instead of 217 at k = 10.
    assert!((kld_bound(10, 0.05, 0.99) - 130.161_641_601_901).abs() < 1e-9);
    assert_eq!(kld_bound(1, 0.05, z), 0.0);
}

#[test]
fn kld_resampling_adapts_the_count() {
    let p = KldParams::default();
    let mut rng = filter_rng(24);
    // One bin: the count is min_particles.
    let tight = vec![Pose2::new(1.01, 1.02, 0.01); 500];
    let w = vec![1.0 / 500.0; 500];
    let mut out = Vec::new();
    assert_eq!(
        kld_resample(&tight, &w, &p, 50, 5000, &mut rng, &mut out),
        50
    );
    // Spread over a 20 m x 20 m area and all headings: far more bins, capped at max_particles.
    let spread: Vec<Pose2> = (0..5000)
        .map(|_| {
            Pose2::new(
                rng.random::<f64>() * 20.0,
                rng.random::<f64>() * 20.0,
                (rng.random::<f64>() * 2.0 - 1.0) * std::f64::consts::PI,
            )
        })
        .collect();
    let w = vec![1.0 / 5000.0; 5000];
    out.clear();
    assert_eq!(
        kld_resample(&spread, &w, &p, 50, 5000, &mut rng, &mut out),
        5000
    );
    // A few bins: the count is the bound for the number of occupied bins reached.
    let few: Vec<Pose2> = (0..600)
        .map(|i| Pose2::new((i % 6) as f64 * 0.5 + 0.25, 0.25, 0.05))
        .collect();
    let w = vec![1.0 / 600.0; 600];
    out.clear();
    let n = kld_resample(&few, &w, &p, 10, 5000, &mut rng, &mut out);
    // Six bins: stop once n >= bound(6) = 125.5, or a little earlier if the sixth bin was
    // reached late; never beyond the bound.
    assert!(
        n <= kld_bound(6, 0.05, p.z_quantile()).ceil() as usize,
        "{n}"
    );
    assert!(
        n >= kld_bound(5, 0.05, p.z_quantile()).floor() as usize,
        "{n}"
    );
    assert_eq!(effective_sample_size(&w).round(), 600.0);
}
