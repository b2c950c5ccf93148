//! The wheel-ground contact solve on hand-built states: sticking, saturation, sideways
//! sliding and caster resistance, with the exact impulses worked out by hand.

use robots::drive::{CasterContact, ChassisState, WheelContact, solve_contacts};

fn body() -> ChassisState {
    ChassisState {
        v: [0.0, 0.0],
        omega: 0.0,
        inv_mass: 1.0 / 4.0,
        inv_inertia: 1.0 / 0.08,
    }
}

fn wheel(y: f64, spin: f64, spin_ref: f64, mu_n_dt: f64) -> WheelContact {
    WheelContact {
        r: [0.0, y],
        forward: [1.0, 0.0],
        radius: 0.05,
        inv_wheel_inertia: 1.0 / 0.001,
        spin,
        spin_ref,
        max_motor_impulse: 1.0,
        max_tyre_impulse: mu_n_dt,
        motor_impulse: 0.0,
        tyre_impulse: [0.0, 0.0],
        long_compliance: 0.0,
    }
}

#[test]
fn ample_grip_sticks_the_tyres_exactly() {
    // Both wheels commanded 10 rad/s from rest, huge grip and torque: after one solve the
    // chassis rolls at w R = 0.5 m/s with no slip left.
    let mut b = body();
    let mut w = [
        wheel(0.15, 0.0, 10.0, 100.0),
        wheel(-0.15, 0.0, 10.0, 100.0),
    ];
    solve_contacts(&mut b, &mut w, &mut [], 50);
    assert!((b.v[0] - w[0].spin * 0.05).abs() < 1e-9, "{b:?} {w:?}");
    assert!((w[0].spin - 10.0).abs() < 1e-6 && b.v[1].abs() < 1e-12 && b.omega.abs() < 1e-9);
    assert!(!w[0].saturated());
}

#[test]
fn friction_circle_caps_the_push_and_the_wheel_spins() {
    // Grip 0.01 N s per wheel: the chassis gains at most 2 * 0.01 / 4 m/s, the wheels
    // reach their reference anyway (motor impulse available): wheel spin.
    let mut b = body();
    let mut w = [wheel(0.15, 0.0, 10.0, 0.01), wheel(-0.15, 0.0, 10.0, 0.01)];
    solve_contacts(&mut b, &mut w, &mut [], 20);
    assert!((b.v[0] - 0.005).abs() < 1e-12, "{b:?}");
    assert!(w[0].saturated() && w[1].saturated());
    assert!((w[0].spin - 10.0).abs() < 1e-9, "spin {}", w[0].spin);
}

#[test]
fn sideways_slide_is_resisted_within_the_circle() {
    // The chassis slides sideways at 1 m/s with the wheels locked on the reference 0:
    // the lateral impulse removes exactly the sliding when grip allows it.
    let mut b = body();
    b.v = [0.0, 1.0];
    let mut w = [wheel(0.15, 0.0, 0.0, 100.0), wheel(-0.15, 0.0, 0.0, 100.0)];
    solve_contacts(&mut b, &mut w, &mut [], 30);
    assert!(
        b.v[1].abs() < 1e-9 && b.v[0].abs() < 1e-9 && b.omega.abs() < 1e-9,
        "{b:?}"
    );
    // With little grip the slide is only slowed, by exactly 2 mu N dt / m.
    let mut b = body();
    b.v = [0.0, 1.0];
    let mut w = [wheel(0.15, 0.0, 0.0, 0.2), wheel(-0.15, 0.0, 0.0, 0.2)];
    solve_contacts(&mut b, &mut w, &mut [], 30);
    assert!((b.v[1] - (1.0 - 0.4 / 4.0)).abs() < 1e-9, "{b:?}");
}

#[test]
fn caster_resistance_is_bounded() {
    let mut b = body();
    b.v = [1.0, 0.0];
    let mut c = [CasterContact {
        r: [-0.1, 0.0],
        max_impulse: 0.004,
        impulse: [0.0; 2],
    }];
    solve_contacts(&mut b, &mut [], &mut c, 10);
    assert!((b.v[0] - (1.0 - 0.004 / 4.0)).abs() < 1e-12, "{b:?}");
}
