//! Renders the Apartment to a PNG: `cargo run -p world --example render_apartment -- OUT.png
//! [--scan]` (with `--scan`: a noise-free scan from the corridor and three people).

use rand::SeedableRng;
use world::RenderOptions;
use world::people::PersonSpec;
use world::{LidarSpec, Pose2, World, Xoshiro256PlusPlus};

fn main() -> Result<(), world::WorldError> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let out = args.first().map_or("apartment.png", String::as_str);
    let mut w = World::apartment();
    let mut opts = RenderOptions::default();
    if args.iter().any(|a| a == "--scan") {
        for p in [[6.3, 7.0], [2.2, 4.6], [4.0, 2.9]] {
            w.add_person(PersonSpec {
                start: Some(p),
                ..PersonSpec::random_tour()
            })?;
        }
        let pose = Pose2::new(5.2, 4.75, 0.0);
        let scan = w.scan(
            pose,
            false,
            &LidarSpec::default(),
            None,
            &mut Xoshiro256PlusPlus::seed_from_u64(0),
        )?;
        opts.scan = Some((pose, false, scan));
        opts.robot = Some((pose, 0.18));
    }
    w.render_png(&opts, out)?;
    println!("wrote {out}");
    Ok(())
}
