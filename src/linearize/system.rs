//! A continuous-time linear system ẋ = A x + B u with named states and controls, and the
//! operations that build larger systems from it: selecting a subsystem, residualizing fast
//! states, and closing a loop through a linear compensator (a SAS law with its own states).

use super::eigen::{EigenError, characteristic_polynomial, eigenvalues};
use super::polynomial::Polynomial;
use nalgebra::{Complex, DMatrix};
use std::fmt;

/// ẋ = A x + B u. Plain data: the matrices and the names of their rows and columns.
#[derive(Debug, Clone, PartialEq)]
pub struct LinearSystem {
    /// n × n state matrix, SI.
    pub a: DMatrix<f64>,
    /// n × m control matrix, SI.
    pub b: DMatrix<f64>,
    pub state_names: Vec<String>,
    pub control_names: Vec<String>,
}

/// A linear compensator that reads some of a plant's states and adds to some of its controls
/// (a stability augmentation law, a washout, an actuator lag):
/// ẋ_c = A_c x_c + B_c y,  δu = C_c x_c + D_c y,  with y the named plant states.
#[derive(Debug, Clone, PartialEq)]
pub struct Compensator {
    /// k × k.
    pub a: DMatrix<f64>,
    /// k × (number of measured states).
    pub b: DMatrix<f64>,
    /// (number of commanded controls) × k.
    pub c: DMatrix<f64>,
    /// (number of commanded controls) × (number of measured states).
    pub d: DMatrix<f64>,
    /// Names of the compensator's own states (appended to the plant's).
    pub state_names: Vec<String>,
    /// The plant states it measures, in the order of the columns of B_c and D_c; a name
    /// ending in `_dot` measures that state's rate (see [`LinearSystem::augment`]).
    pub measured_states: Vec<String>,
    /// The plant controls its output adds to, in the order of the rows of C_c and D_c.
    pub commanded_controls: Vec<String>,
}

/// A malformed system or an operation it does not allow.
#[derive(Debug, Clone, PartialEq)]
pub enum SystemError {
    /// A matrix has the wrong shape.
    Shape {
        matrix: &'static str,
        expected: (usize, usize),
        got: (usize, usize),
    },
    /// A name is not among the system's states or controls.
    UnknownName {
        name: String,
        among: &'static str,
    },
    /// A name appears twice.
    DuplicateName(String),
    /// The fast block of a residualization is singular.
    SingularResidual,
    /// The coefficients of the highest derivatives (mass and inertia terms of a handbook
    /// derivative set) form a singular matrix, so the rates cannot be solved for.
    SingularMassMatrix,
    /// A compensator fed back a rate that its own output drives, with loop gain exactly one:
    /// I − D_c D_y E is singular and the loop has no solution.
    AlgebraicLoop,
    Eigen(EigenError),
}

impl fmt::Display for SystemError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SystemError::Shape {
                matrix,
                expected,
                got,
            } => write!(
                f,
                "matrix {matrix} is {}x{}, expected {}x{}",
                got.0, got.1, expected.0, expected.1
            ),
            SystemError::UnknownName { name, among } => {
                write!(f, "`{name}` is not one of the {among}")
            }
            SystemError::DuplicateName(n) => write!(f, "`{n}` is named twice"),
            SystemError::SingularResidual => write!(
                f,
                "the residualized states' block of A is singular (a state has no dynamics of its own)"
            ),
            SystemError::SingularMassMatrix => write!(
                f,
                "the inertia coefficients (X_u_dot, Z_w_dot, M_theta_ddot, ...) form a singular matrix"
            ),
            SystemError::AlgebraicLoop => write!(
                f,
                "the compensator feeds back a rate its own output drives with unit loop gain (I - D_c D_y E is singular)"
            ),
            SystemError::Eigen(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for SystemError {}

impl From<EigenError> for SystemError {
    fn from(e: EigenError) -> Self {
        SystemError::Eigen(e)
    }
}

/// The suffix that names a state's rate among a compensator's measurements (`q_dot`).
pub const RATE_SUFFIX: &str = "_dot";

fn shape(
    matrix: &'static str,
    m: &DMatrix<f64>,
    expected: (usize, usize),
) -> Result<(), SystemError> {
    if m.shape() != expected {
        return Err(SystemError::Shape {
            matrix,
            expected,
            got: m.shape(),
        });
    }
    Ok(())
}

fn unique(names: &[String]) -> Result<(), SystemError> {
    let mut seen = std::collections::HashSet::new();
    for n in names {
        if !seen.insert(n.as_str()) {
            return Err(SystemError::DuplicateName(n.clone()));
        }
    }
    Ok(())
}

fn indices(
    names: &[String],
    wanted: &[impl AsRef<str>],
    among: &'static str,
) -> Result<Vec<usize>, SystemError> {
    wanted
        .iter()
        .map(|w| {
            names
                .iter()
                .position(|n| n == w.as_ref())
                .ok_or_else(|| SystemError::UnknownName {
                    name: w.as_ref().to_string(),
                    among,
                })
        })
        .collect()
}

impl LinearSystem {
    /// Checks the shapes against the names.
    pub fn new(
        a: DMatrix<f64>,
        b: DMatrix<f64>,
        state_names: Vec<String>,
        control_names: Vec<String>,
    ) -> Result<Self, SystemError> {
        let (n, m) = (state_names.len(), control_names.len());
        shape("A", &a, (n, n))?;
        shape("B", &b, (n, m))?;
        unique(&state_names)?;
        unique(&control_names)?;
        Ok(Self {
            a,
            b,
            state_names,
            control_names,
        })
    }

    pub fn state_index(&self, name: &str) -> Option<usize> {
        self.state_names.iter().position(|n| n == name)
    }

    pub fn control_index(&self, name: &str) -> Option<usize> {
        self.control_names.iter().position(|n| n == name)
    }

    /// A[state, of], by names.
    pub fn a_entry(&self, state: &str, of: &str) -> Option<f64> {
        Some(self.a[(self.state_index(state)?, self.state_index(of)?)])
    }

    /// B[state, control], by names.
    pub fn b_entry(&self, state: &str, control: &str) -> Option<f64> {
        Some(self.b[(self.state_index(state)?, self.control_index(control)?)])
    }

    /// The rows and columns of `states` (in that order), all controls: the uncoupled
    /// subsystem obtained by setting every other state to zero (handbook §8.2, §8.3: the
    /// longitudinal and lateral 3-DOF sets).
    pub fn subsystem(&self, states: &[impl AsRef<str>]) -> Result<LinearSystem, SystemError> {
        let idx = indices(&self.state_names, states, "states")?;
        let a = DMatrix::from_fn(idx.len(), idx.len(), |i, j| self.a[(idx[i], idx[j])]);
        let b = DMatrix::from_fn(idx.len(), self.b.ncols(), |i, j| self.b[(idx[i], j)]);
        LinearSystem::new(
            a,
            b,
            idx.iter().map(|&i| self.state_names[i].clone()).collect(),
            self.control_names.clone(),
        )
    }

    /// Eliminates `fast` states by taking them as always in equilibrium (ẋ_f = 0, singular
    /// perturbation / quasi-static approximation): with x = (x_s, x_f),
    /// A′ = A_ss − A_sf A_ff⁻¹ A_fs and B′ = B_s − A_sf A_ff⁻¹ B_f. Used to reduce dynamic
    /// inflow to its quasi-static effect before forming the handbook's 3-DOF subsystems.
    pub fn residualize(&self, fast: &[impl AsRef<str>]) -> Result<LinearSystem, SystemError> {
        let f = indices(&self.state_names, fast, "states")?;
        let s: Vec<usize> = (0..self.state_names.len())
            .filter(|i| !f.contains(i))
            .collect();
        if f.is_empty() {
            return Ok(self.clone());
        }
        let pick = |m: &DMatrix<f64>, rows: &[usize], cols: &[usize]| {
            DMatrix::from_fn(rows.len(), cols.len(), |i, j| m[(rows[i], cols[j])])
        };
        let all_controls: Vec<usize> = (0..self.b.ncols()).collect();
        let a_ff = pick(&self.a, &f, &f);
        let lu = a_ff.lu();
        let a_fs = pick(&self.a, &f, &s);
        let b_f = pick(&self.b, &f, &all_controls);
        let (Some(x_a), Some(x_b)) = (lu.solve(&a_fs), lu.solve(&b_f)) else {
            return Err(SystemError::SingularResidual);
        };
        let a_sf = pick(&self.a, &s, &f);
        let a = pick(&self.a, &s, &s) - &a_sf * x_a;
        let b = pick(&self.b, &s, &all_controls) - &a_sf * x_b;
        LinearSystem::new(
            a,
            b,
            s.iter().map(|&i| self.state_names[i].clone()).collect(),
            self.control_names.clone(),
        )
    }

    /// Closes the loop through `k`: with y the measured plant quantities and δu the
    /// compensator's output added to the commanded plant controls (u = u_pilot + δu).
    ///
    /// A measured name is a plant state (`q`) or, with the suffix `_dot`, its rate (`q_dot`,
    /// row q of A x + B u): y = C_y x + D_y u, where a state's row of C_y is a unit row and a
    /// rate's rows of (C_y, D_y) are the plant's rows of (A, B). With E placing δu among the
    /// controls, δu = C_c x_c + D_c (C_y x + D_y (u_pilot + E δu)) is solved for δu,
    ///
    /// ```text
    /// δu = Q (C_c x_c + D_c C_y x + D_c D_y u_pilot),   Q = (I − D_c D_y E)⁻¹,
    /// ẋ   = A x + B u_pilot + B E δu,
    /// ẋ_c = A_c x_c + B_c (C_y x + D_y u_pilot + D_y E δu),
    /// ```
    ///
    /// which without measured rates (D_y = 0, Q = I) is the familiar
    ///
    /// ```text
    /// d/dt [x  ]   [A + B_k D_c C_y   B_k C_c] [x  ]   [B]
    ///      [x_c] = [B_c C_y           A_c    ] [x_c] + [0] u_pilot
    /// ```
    ///
    /// with B_k = B E the commanded columns of B. A measured rate that the compensator's own
    /// output drives is an algebraic loop; Q solves it exactly (the continuous-time limit of
    /// the simulation, which hands the SAS the previous step's accelerations), and a loop with
    /// I − D_c D_y E singular is an error. The result has the plant's controls (now the
    /// pilot's) and the plant's states followed by the compensator's. Sign convention: δu
    /// adds; a damper δB₁ = −K q has D_c = −K.
    pub fn augment(&self, k: &Compensator) -> Result<LinearSystem, SystemError> {
        let (n, m) = (self.state_names.len(), self.control_names.len());
        let nc = k.state_names.len();
        let ny = k.measured_states.len();
        let nu = k.commanded_controls.len();
        shape("A_c", &k.a, (nc, nc))?;
        shape("B_c", &k.b, (nc, ny))?;
        shape("C_c", &k.c, (nu, nc))?;
        shape("D_c", &k.d, (nu, ny))?;
        let mut c_y = DMatrix::zeros(ny, n);
        let mut d_y = DMatrix::zeros(ny, m);
        for (i, name) in k.measured_states.iter().enumerate() {
            if let Some(j) = self.state_index(name) {
                c_y[(i, j)] = 1.0;
                continue;
            }
            let rate_of = name
                .strip_suffix(RATE_SUFFIX)
                .and_then(|s| self.state_index(s));
            let Some(j) = rate_of else {
                return Err(SystemError::UnknownName {
                    name: name.clone(),
                    among: "states or their rates",
                });
            };
            c_y.row_mut(i).copy_from(&self.a.row(j));
            d_y.row_mut(i).copy_from(&self.b.row(j));
        }
        let cmd = indices(&self.control_names, &k.commanded_controls, "controls")?;
        let e = DMatrix::from_fn(m, nu, |i, j| if cmd[j] == i { 1.0 } else { 0.0 });
        let loop_matrix = DMatrix::identity(nu, nu) - &k.d * &d_y * &e;
        let Some(q) = loop_matrix.try_inverse() else {
            return Err(SystemError::AlgebraicLoop);
        };
        // δu = G_x x + G_c x_c + G_u u_pilot.
        let g_x = &q * &k.d * &c_y;
        let g_c = &q * &k.c;
        let g_u = &q * &k.d * &d_y;
        let b_k = &self.b * &e;
        let mut a = DMatrix::zeros(n + nc, n + nc);
        a.view_mut((0, 0), (n, n))
            .copy_from(&(&self.a + &b_k * &g_x));
        a.view_mut((0, n), (n, nc)).copy_from(&(&b_k * &g_c));
        let y_e = &d_y * &e;
        a.view_mut((n, 0), (nc, n))
            .copy_from(&(&k.b * (&c_y + &y_e * &g_x)));
        a.view_mut((n, n), (nc, nc))
            .copy_from(&(&k.a + &k.b * &y_e * &g_c));
        let mut b = DMatrix::zeros(n + nc, m);
        b.view_mut((0, 0), (n, m))
            .copy_from(&(&self.b + &b_k * &g_u));
        b.view_mut((n, 0), (nc, m))
            .copy_from(&(&k.b * (&d_y + &y_e * &g_u)));
        let mut names = self.state_names.clone();
        names.extend(k.state_names.iter().cloned());
        LinearSystem::new(a, b, names, self.control_names.clone())
    }

    /// Static state feedback δu = G y (y the measured states, δu added to the commanded
    /// controls): [`LinearSystem::augment`] with a stateless compensator, A + B_k G C_y.
    pub fn feedback(
        &self,
        gain: DMatrix<f64>,
        measured_states: &[impl AsRef<str>],
        commanded_controls: &[impl AsRef<str>],
    ) -> Result<LinearSystem, SystemError> {
        let (ny, nu) = (measured_states.len(), commanded_controls.len());
        self.augment(&Compensator {
            a: DMatrix::zeros(0, 0),
            b: DMatrix::zeros(0, ny),
            c: DMatrix::zeros(nu, 0),
            d: gain,
            state_names: Vec::new(),
            measured_states: measured_states
                .iter()
                .map(|s| s.as_ref().to_string())
                .collect(),
            commanded_controls: commanded_controls
                .iter()
                .map(|s| s.as_ref().to_string())
                .collect(),
        })
    }

    /// Eigenvalues of A (the characteristic roots), sorted as [`eigenvalues`] sorts them.
    pub fn eigenvalues(&self) -> Result<Vec<Complex<f64>>, SystemError> {
        Ok(eigenvalues(&self.a)?)
    }

    /// det(λI − A), monic.
    pub fn characteristic_polynomial(&self) -> Result<Polynomial, SystemError> {
        Ok(characteristic_polynomial(&self.a)?)
    }
}
