//! The airframe as boxes in body axes, from what the aircraft file says about its size.
//!
//! helidyn has no surface geometry of the fuselage (its aerodynamic data are coefficients or
//! polynomials), so the hull is schematic, placed and sized from the aircraft's layout:
//!
//! * with a main rotor of radius R and hub h: a cabin under the hub, from 0.45 R behind to
//!   0.6 R ahead of it, 0.28 R wide, from 0.12 R to 0.42 R below the hub (ASSUMED proportions of
//!   a single-rotor utility helicopter, for the picture only), and a tail boom of 0.07 R square
//!   section from the cabin's rear to the tail rotor hub (or the aftmost surface);
//! * every lifting surface as a flat plate of its span and chord, 12 % thick;
//! * without a rotor, the uniform box of the aircraft's mass and principal inertias: a box of
//!   sides a, b, c and mass m has I_x = m(b² + c²)/12 and its cyclic forms, so
//!   a² = 6(I_y + I_z − I_x)/m, b² = 6(I_x + I_z − I_y)/m, c² = 6(I_x + I_y − I_z)/m.

use crate::component::Outline;
use crate::dynamics::MassProperties;
use nalgebra::{Rotation3, UnitQuaternion, Vector3};

/// Thickness of a lifting surface's plate as a fraction of its chord (a 12 %-thick section).
pub const SURFACE_THICKNESS_RATIO: f64 = 0.12;

/// A box of the hull, body axes.
#[derive(Debug, Clone, PartialEq)]
pub struct HullBox {
    /// Which part it is (`cabin`, `tail_boom`, a surface's component name, `body`).
    pub part: String,
    pub centre_m: Vector3<f64>,
    /// Edge lengths along the box's own x, y, z, m.
    pub size_m: Vector3<f64>,
    pub orientation: UnitQuaternion<f64>,
}

/// A main rotor's hub and radius, for placing the cabin.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MainRotorPlace {
    pub hub_body_m: Vector3<f64>,
    pub radius_m: f64,
}

/// The hull of an aircraft: its main rotor (if any), the tail rotor hub (if any), and the
/// outlines of its lifting surfaces.
pub fn hull(
    main: Option<MainRotorPlace>,
    tail_hub_body_m: Option<Vector3<f64>>,
    surfaces: &[(String, Outline)],
    mass: &MassProperties,
) -> Vec<HullBox> {
    let mut boxes = Vec::new();
    let mut aftmost_surface: Option<Vector3<f64>> = None;
    for (name, s) in surfaces {
        if let Outline::Surface {
            centre_body_m,
            span_m,
            chord_m,
            vertical,
        } = s
        {
            let thickness = SURFACE_THICKNESS_RATIO * chord_m;
            let size_m = if *vertical {
                Vector3::new(*chord_m, thickness, *span_m)
            } else {
                Vector3::new(*chord_m, *span_m, thickness)
            };
            boxes.push(HullBox {
                part: name.clone(),
                centre_m: *centre_body_m,
                size_m,
                orientation: UnitQuaternion::identity(),
            });
            if aftmost_surface.is_none_or(|a| centre_body_m.x < a.x) {
                aftmost_surface = Some(*centre_body_m);
            }
        }
    }
    match main {
        Some(MainRotorPlace {
            hub_body_m: h,
            radius_m: r,
        }) => {
            let (rear, front) = (h.x - 0.45 * r, h.x + 0.6 * r);
            let (top, bottom) = (h.z + 0.12 * r, h.z + 0.42 * r);
            boxes.insert(
                0,
                HullBox {
                    part: "cabin".into(),
                    centre_m: Vector3::new(0.5 * (rear + front), h.y, 0.5 * (top + bottom)),
                    size_m: Vector3::new(front - rear, 0.28 * r, bottom - top),
                    orientation: UnitQuaternion::identity(),
                },
            );
            let start = Vector3::new(rear, h.y, top + 0.1 * r);
            let end = tail_hub_body_m
                .or(aftmost_surface)
                .filter(|e| e.x < rear)
                .unwrap_or(Vector3::new(h.x - 1.15 * r, h.y, start.z));
            boxes.insert(1, beam("tail_boom", start, end, 0.07 * r));
        }
        None => boxes.insert(
            0,
            HullBox {
                part: "body".into(),
                centre_m: Vector3::zeros(),
                size_m: inertia_box(mass),
                orientation: UnitQuaternion::identity(),
            },
        ),
    }
    boxes
}

/// A square beam of side `side_m` from `start` to `end`.
fn beam(part: &str, start: Vector3<f64>, end: Vector3<f64>, side_m: f64) -> HullBox {
    let axis = end - start;
    let orientation = Rotation3::rotation_between(&Vector3::x(), &axis)
        .map(|r| UnitQuaternion::from_rotation_matrix(&r))
        .unwrap_or_else(UnitQuaternion::identity);
    HullBox {
        part: part.to_owned(),
        centre_m: 0.5 * (start + end),
        size_m: Vector3::new(axis.norm(), side_m, side_m),
        orientation,
    }
}

/// Sides (x, y, z) of the uniform box with the aircraft's mass and diagonal inertias, m. A
/// side whose square comes out below 1 % of the largest (an inertia no box has, or a point
/// mass) is drawn at a tenth of the largest side; with no usable inertia at all, a 1-m cube.
pub fn inertia_box(mass: &MassProperties) -> Vector3<f64> {
    let i = mass.inertia_kg_m2;
    let (ix, iy, iz) = (i[(0, 0)], i[(1, 1)], i[(2, 2)]);
    let m = mass.mass_kg;
    let squares = Vector3::new(iy + iz - ix, ix + iz - iy, ix + iy - iz) * (6.0 / m);
    let largest = squares.max();
    if !(largest > 0.0 && largest.is_finite()) {
        return Vector3::repeat(1.0);
    }
    let floor = 0.1 * largest.sqrt();
    squares.map(|s| if s > 0.01 * largest { s.sqrt() } else { floor })
}
