//! One main-rotor and one tail-rotor evaluation (flapping + momentum inflow Newton solution and
//! steady hub loads) for UH-60A-like data at 160 kt (the GenHel data of TM-85890 Table 1, with
//! RTVIB's blade mass moments, ARL-TR-75 §A-2).

use criterion::{Criterion, criterion_group, criterion_main};
use helidyn::rotor::{
    Airfoil, Blade, HubMotion, InflowInput, LinearAirfoil, Orientation, Rotor, RotorControls,
    RotorData, ThrustSide,
};
use nalgebra::Vector3;
use std::hint::black_box;

const FT: f64 = 0.3048;
const RHO: f64 = 1.0; // 4000 ft, 95 °F: 0.001920 slug/ft³ ≈ 0.99 kg/m³

fn main_rotor() -> Rotor {
    let radius = 26.83 * FT;
    let chord = 1.73 * FT;
    let inertia = 1.225 * 5.73 * chord * radius.powi(4) / 8.1936; // Lock number 8.1936 at SL
    let blade = Blade {
        tip_radius_m: radius,
        root_cutout_m: 0.15 * radius,
        chord_m: chord,
        twist_rate_rad_per_m: -0.3142 / radius,
        airfoil: Airfoil::Linear(LinearAirfoil {
            lift_slope_per_rad: 5.73,
            drag_d0: 0.0074,
            drag_d1_per_rad: 0.00961,
            drag_d2_per_rad2: 0.29395,
        }),
        hinge_offset_m: 0.04659 * radius,
        flap_spring_nm_per_rad: 0.0,
        flap_damping_nm_s_per_rad: 0.0,
        mass_kg: 95.7,
        flap_first_moment_kg_m: 87.90 * 14.5939 * FT,
        flap_inertia_kg_m2: inertia,
        tip_loss_factor: 0.97,
        precone_rad: 0.0,
        pitch_offset_rad: 0.0,
        torsion: None,
    };
    Rotor::new(RotorData::identical_blades(
        4,
        blade,
        27.0,
        Orientation::shaft_forward(3f64.to_radians()),
    ))
    .unwrap()
}

fn tail_rotor() -> Rotor {
    let radius = 5.5 * FT;
    let chord = 0.1875 * std::f64::consts::PI * radius / 4.0;
    let inertia = 1.225 * 5.73 * chord * radius.powi(4) / 3.3783;
    let mass = 3.0 * inertia / radius.powi(2);
    let blade = Blade::uniform(
        radius,
        chord,
        Airfoil::Linear(LinearAirfoil::new(5.73, 0.01)),
        mass,
    )
    .with_root_cutout(0.2 * radius)
    .with_twist_rate(-0.3142 / radius)
    .with_flap_inertia(inertia)
    .with_tip_loss_factor(0.97);
    let mut data = RotorData::identical_blades(
        4,
        blade,
        124.62,
        Orientation::Tail {
            side: ThrustSide::Right,
            cant_rad: 20f64.to_radians(),
        },
    );
    data.delta3_rad = 0.70f64.atan();
    data.hub_position_body_m = Vector3::new(-9.44, 0.0, -1.97);
    Rotor::new(data).unwrap()
}

fn bench(c: &mut Criterion) {
    let speed = 160.0 * 0.514444;
    let main = main_rotor();
    // Fuselage 2° nose down at 160 kt: the shaft (tilted 3° forward) meets the wind at −5°.
    let v_body = Vector3::new(
        speed * (2f64.to_radians()).cos(),
        0.0,
        -speed * (2f64.to_radians()).sin(),
    );
    let motion = HubMotion {
        velocity_m_s: main.body_to_rotor() * v_body,
        omega_rad_s: Vector3::new(0.02, -0.01, 0.0),
        density_kg_m3: RHO,
        speed_of_sound_m_s: 346.0,
        hub_height_m: None,
    };
    let controls = RotorControls {
        collective_rad: 0.50,
        lon_cyclic_rad: 0.10,
        lat_cyclic_rad: -0.02,
    };
    let s = main.solve(&motion, &controls, InflowInput::Momentum);
    let f = main.blade_flap(&s, 0).unwrap();
    println!(
        "main rotor 160 kt: T {:.0} N, H {:.0} N, Q {:.0} N·m, P {:.0} kW, a0 {:.2}°, a1 {:.2}°, b1 {:.2}°, μ {:.3}, λ {:.4}, {} iterations, converged {}",
        s.thrust_n,
        s.h_force_n,
        s.torque_nm,
        s.power_w / 1e3,
        f.a0_rad().to_degrees(),
        f.a1_rad().to_degrees(),
        f.b1_rad().to_degrees(),
        s.advance_ratio,
        s.inflow_ratio,
        s.iterations,
        s.converged
    );
    c.bench_function("main_rotor_uh60a_160kt", |b| {
        b.iter(|| {
            let s = main.solve(
                black_box(&motion),
                black_box(&controls),
                InflowInput::Momentum,
            );
            black_box(main.wrench_at_cg(&s))
        })
    });

    let tail = tail_rotor();
    let tail_motion = HubMotion {
        velocity_m_s: tail.body_to_rotor() * v_body,
        omega_rad_s: Vector3::zeros(),
        density_kg_m3: RHO,
        speed_of_sound_m_s: 346.0,
        hub_height_m: None,
    };
    let tail_controls = RotorControls {
        collective_rad: 0.35,
        ..Default::default()
    };
    let s = tail.solve(&tail_motion, &tail_controls, InflowInput::Momentum);
    println!(
        "tail rotor 160 kt: T {:.0} N, Q {:.0} N·m, {} iterations, converged {}",
        s.thrust_n, s.torque_nm, s.iterations, s.converged
    );
    c.bench_function("tail_rotor_uh60a_160kt", |b| {
        b.iter(|| {
            let s = tail.solve(
                black_box(&tail_motion),
                black_box(&tail_controls),
                InflowInput::Momentum,
            );
            black_box(tail.wrench_at_cg(&s))
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
