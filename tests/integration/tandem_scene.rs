//! The 3D scene of a tandem run draws both rotors, each on its own hub frame at its hub and
//! shaft incidence (TR 67-63 §10.2.1 Table I: hubs at x 20 ft / −18.92 ft, z −6.1 ft / −10.7 ft,
//! shafts tilted forward 9° and 4°), and the shipped pulse scenario flies.

use crate::common::{repo_path, start_of};
use helidyn::log::proto::foxglove::{FrameTransform, SceneUpdate};
use helidyn::log::read_topic;
use helidyn::scenario::Scenario;
use helidyn::units::FT_M;
use nalgebra::{Quaternion, UnitQuaternion, Vector3};

/// The first message on `topic` of the log at `log`.
fn first_message<M: prost::Message + prost::Name + Default>(
    log: &std::path::Path,
    topic: &str,
) -> M {
    read_topic(log, topic)
        .unwrap()
        .next()
        .unwrap_or_else(|| panic!("no message on {topic}"))
        .unwrap()
        .decode()
        .unwrap()
}

#[test]
fn the_scene_draws_both_rotors_at_their_hubs() {
    let dir = tempfile::tempdir().unwrap();
    let mut scenario = Scenario::load(&repo_path("scenarios/handbook-tandem-pulse.toml"))
        .unwrap_or_else(|e| panic!("{e}"));
    scenario.steps = 200; // 0.2 s: the scene's first frames
    let log = dir.path().join("tandem.mcap");
    helidyn::record::record_run(&scenario, &start_of(&scenario), &log, &mut |_| {})
        .unwrap_or_else(|(_, e)| panic!("{e}"));
    let update: SceneUpdate = first_message(&log, "/scene");
    let frame_of = |id: &str| {
        update
            .entities
            .iter()
            .find(|e| e.id == id)
            .unwrap_or_else(|| panic!("no scene entity `{id}`"))
            .frame_id
            .clone()
    };
    let expected = [
        ("front", Vector3::new(20.0, 0.0, -6.1) * FT_M, 9.0_f64),
        ("rear", Vector3::new(-18.92, 0.0, -10.7) * FT_M, 4.0),
    ];
    for (rotor, hub_m, tilt_deg) in expected {
        let frame = frame_of(rotor);
        let tf: FrameTransform = first_message(&log, &format!("/tf/{frame}"));
        let t = tf.translation.unwrap();
        let at = Vector3::new(t.x, t.y, t.z);
        assert!(
            (at - hub_m).norm() < 1e-9,
            "{rotor}: hub frame at {at}, expected {hub_m}"
        );
        let r = tf.rotation.unwrap();
        let q = UnitQuaternion::from_quaternion(Quaternion::new(r.w, r.x, r.y, r.z));
        assert!(
            (q.angle().to_degrees() - tilt_deg).abs() < 1e-9,
            "{rotor}: hub frame tilted {}°, expected {tilt_deg}°",
            q.angle().to_degrees()
        );
    }
    assert_ne!(frame_of("front"), frame_of("rear"));
}
