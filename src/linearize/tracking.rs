//! Following each mode through a speed sweep, so that a mode keeps one name from speed to
//! speed and its root-locus line is unbroken.
//!
//! [`super::modes::name_modes`] names a root from its eigenvector at one speed. For slow,
//! strongly coupled modes that name is not stable: heading, the integral of yaw rate, leads
//! the eigenvector of every slow root (ψ = r/λ grows as λ → 0), and the longitudinal and
//! lateral groups of a helicopter's slow modes are of similar size, so a phugoid at one speed
//! can read as a Dutch roll at the next, and in the transition from hover two roots can both
//! read as heave. Classification alone then breaks the locus lines.
//!
//! A sweep therefore **tracks** the roots: the modes of each speed are matched to the tracks
//! of the previous speed by the smallest cost
//!
//! cost = |λ − λ_track| / max(|λ|, |λ_track|, 0.1 /s) + (1 − cos∠(shape, shape_track)),
//!
//! the relative distance of the roots plus the angle between the eigenvector shapes (the
//! normalised magnitudes of u, v, w, φ, θ, ψ that named the mode), taken greedily from the
//! cheapest pair, a pair accepted below [`MATCH_COST_LIMIT`]; an unmatched mode starts a new
//! track. The root locus is the usual continuous-parameter picture (Padfield, *Helicopter
//! Flight Dynamics*, 2nd ed., §4.4: roots traced against speed), and following a root by
//! continuity with its eigenvector is what makes a line of it. Each track then takes the
//! group (longitudinal or lateral) most of its speeds gave it, and of that group the kind most
//! of its speeds gave it; where two tracks overlapping in speed would take the same kind, the
//! one with more votes keeps it and the other takes its next most frequent kind of its group
//! not taken (of the other group if none is left). So a mode may carry the name it has over most of the sweep at a speed where its
//! eigenvector alone would read otherwise: the BO-105's hover heave subsidence, which becomes
//! the forward-flight pitch subsidence, is named pitch throughout (the heave name goes to the
//! hover pitch subsidence, which becomes the cruise heave mode), and its hover yaw subsidence,
//! which becomes the spiral, is named spiral. The heading (zero) root is left as it is.

use super::modes::{Mode, ModeKind, label};
use nalgebra::Complex;

/// A match costing more than this starts a new track (a relative root distance of 1 alone,
/// or orthogonal shapes alone).
pub const MATCH_COST_LIMIT: f64 = 1.0;

/// Root distances are relative to the larger root, but not below this, 1/s: slow roots near
/// the origin move by a few hundredths of 1/s per step and would otherwise never match.
const ROOT_SCALE_FLOOR: f64 = 0.1;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Group {
    Longitudinal,
    Lateral,
    Neither,
}

fn group(kind: ModeKind) -> Group {
    match kind {
        ModeKind::Pitch | ModeKind::Heave | ModeKind::Phugoid | ModeKind::ShortPeriod => {
            Group::Longitudinal
        }
        ModeKind::Roll | ModeKind::Spiral | ModeKind::Yaw | ModeKind::DutchRoll => Group::Lateral,
        _ => Group::Neither,
    }
}

const SHAPE_STATES: [&str; 6] = ["u", "v", "w", "phi", "theta", "psi"];

fn shape(mode: &Mode) -> [f64; 6] {
    let mut s = [0.0; 6];
    for (name, weight) in &mode.dominant {
        if let Some(i) = SHAPE_STATES.iter().position(|n| n == name) {
            s[i] = *weight;
        }
    }
    s
}

fn root(mode: &Mode) -> Complex<f64> {
    Complex::new(mode.real_per_s, mode.imag_rad_s)
}

fn cost(a: &Mode, b: &Mode) -> f64 {
    let (ra, rb) = (root(a), root(b));
    let distance = (ra - rb).norm() / ra.norm().max(rb.norm()).max(ROOT_SCALE_FLOOR);
    let (sa, sb) = (shape(a), shape(b));
    let dot: f64 = sa.iter().zip(&sb).map(|(x, y)| x * y).sum();
    let norms =
        sa.iter().map(|x| x * x).sum::<f64>().sqrt() * sb.iter().map(|x| x * x).sum::<f64>().sqrt();
    let cosine = if norms > 0.0 { dot / norms } else { 0.0 };
    distance + (1.0 - cosine)
}

/// Assigns `track` ids to the modes of `speeds` (one list per speed, in speed order; an
/// empty list, a speed that did not trim, is skipped over) and gives each track one kind and
/// name, as the module doc describes.
pub fn track_modes(speeds: &mut [Vec<Mode>]) {
    // (speed index, mode index) of each track's members, in speed order.
    let mut tracks: Vec<Vec<(usize, usize)>> = Vec::new();
    let mut open: Vec<usize> = Vec::new();
    for s in 0..speeds.len() {
        if speeds[s].is_empty() {
            continue;
        }
        let candidates: Vec<usize> = (0..speeds[s].len())
            .filter(|&j| speeds[s][j].kind != ModeKind::Heading)
            .collect();
        let mut pairs: Vec<(f64, usize, usize)> = Vec::new();
        for &t in &open {
            let &(ps, pj) = tracks[t].last().expect("a track has a member");
            for &j in &candidates {
                let c = cost(&speeds[ps][pj], &speeds[s][j]);
                if c < MATCH_COST_LIMIT {
                    pairs.push((c, t, j));
                }
            }
        }
        pairs.sort_by(|x, y| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)).then(x.2.cmp(&y.2)));
        let mut matched_track = vec![false; tracks.len()];
        let mut matched_mode = vec![false; speeds[s].len()];
        for (_, t, j) in pairs {
            if !matched_track[t] && !matched_mode[j] {
                matched_track[t] = true;
                matched_mode[j] = true;
                tracks[t].push((s, j));
            }
        }
        for &j in &candidates {
            if !matched_mode[j] {
                tracks.push(vec![(s, j)]);
                matched_track.push(true);
            }
        }
        open = (0..tracks.len()).filter(|&t| matched_track[t]).collect();
    }

    // Votes per track, most frequent kind first (ties: the kind met first along the track).
    let votes: Vec<Vec<(ModeKind, usize)>> = tracks
        .iter()
        .map(|members| {
            let mut v: Vec<(ModeKind, usize)> = Vec::new();
            for &(s, j) in members {
                let k = speeds[s][j].kind;
                match v.iter_mut().find(|x| x.0 == k) {
                    Some(x) => x.1 += 1,
                    None => v.push((k, 1)),
                }
            }
            v.sort_by_key(|x| std::cmp::Reverse(x.1));
            v
        })
        .collect();
    let mut order: Vec<usize> = (0..tracks.len()).collect();
    order.sort_by(|&a, &b| votes[b][0].1.cmp(&votes[a][0].1).then(a.cmp(&b)));
    let mut chosen: Vec<Option<ModeKind>> = vec![None; tracks.len()];
    let speeds_of = |t: usize| tracks[t].iter().map(|m| m.0).collect::<Vec<_>>();
    for &t in &order {
        let mine = speeds_of(t);
        let taken = |k: ModeKind| {
            (0..tracks.len())
                .any(|o| chosen[o] == Some(k) && speeds_of(o).iter().any(|s| mine.contains(s)))
        };
        // The track's group (longitudinal or lateral) by the votes, then its most frequent
        // kind of that group not taken; if all are, the other group's.
        let group_votes = |g: Group| {
            votes[t]
                .iter()
                .filter(|v| group(v.0) == g)
                .map(|v| v.1)
                .sum::<usize>()
        };
        let mut groups = [Group::Longitudinal, Group::Lateral, Group::Neither];
        groups.sort_by_key(|&g| std::cmp::Reverse(group_votes(g)));
        let kind = groups
            .iter()
            .flat_map(|&g| votes[t].iter().map(|v| v.0).filter(move |&k| group(k) == g))
            .find(|&k| k == ModeKind::Other || !taken(k))
            .unwrap_or(votes[t][0].0);
        chosen[t] = Some(kind);
    }
    for (t, members) in tracks.iter().enumerate() {
        for &(s, j) in members {
            let m = &mut speeds[s][j];
            m.kind = chosen[t].expect("every track is given a kind");
            m.track = Some(t);
            m.name = label(m);
        }
    }
}
