//! Time integration of the catenary and its stepping interface.
//!
//! # Integrator
//! The generalised-α method in the form of Arnold & Brüls 2007
//! ([`crate::solver::GeneralizedAlpha`], its state a [`crate::solver::Motion`]):
//! equilibrium at the end of the step,
//! `M a_{n+1} + C v_{n+1} + f_int(q_{n+1}) = f_ext(t_{n+1})`, the contact force at
//! `t_{n+1}`, the pantograph stepped by the same method. `ρ∞ = 1` is the
//! trapezoidal rule. The constraint contact (a moving index-3 constraint) needs
//! `ρ∞ < 1`: under the trapezoidal rule its multiplier has an undamped alternating
//! mode that the moving contact point pumps up; how much damping it needs depends
//! on how far the contact point moves per step relative to the elements (ρ∞ = 0.5
//! holds at 80 m/s, 1 ms and 0.5 m, not at 83 m/s, 2 ms and 1 m; ρ∞ = 0 holds from
//! 0.25 m / 0.5 ms to 2 m / 2 ms at 250 and 300 km/h, the FMU's default for CCF).
//!
//! With `Options::nonlinear = false` the wires are linearised about the static state
//! (droppers along their static direction, still tension-only; the contact exact):
//! the step is then piecewise linear and one back-substitution is exact unless a
//! dropper changes state.
//!
//! # Linear part factorised once per step size
//! The effective matrix of the step,
//! `A₀ = (1−αm)/((1−αf)βh²) M + γ/(βh) C + K₀`, with `K₀` the tangent at the
//! static state (all droppers taut), is factorised once per step size (band
//! `LDLᵀ`; those of the last few sizes are kept, see [`Catenary::set_step`]). Each step
//! is a Newton iteration on the exact residual (the wires' nonlinear elastic forces,
//! the droppers' tension-only law) with `A₀` corrected exactly, by the
//! Sherman–Morrison–Woodbury identity, for what is not linear:
//! * a slack dropper removes its stiffness `k uuᵀ` (rank one per dropper, `A₀⁻¹u`
//!   computed once per dropper);
//! * the contact at the moving point `x`, `w(x) = nᵀq` with the Hermite shape
//!   functions, is one more unknown, the contact force: penalty spring in series with
//!   the pantograph's step compliance (elastic contact) or a Lagrange multiplier
//!   (constraint contact); `A₀⁻¹n` from columns `A₀⁻¹e_j` cached as the pantograph
//!   moves.
//!
//! The remaining error of `A₀` is the geometric nonlinearity of the wires around the
//! static state (and the droppers' small geometric stiffness), which the iteration
//! removes (modified Newton) in one or two more back-substitutions.

use super::design::CatenaryDesign;
use super::mesh::{dof, Layout, Mesh, Z};
use super::pantograph::Formulation;
use super::band::{BandCholesky, Local};
use super::sparse::{Assembly, Matrix, Pair};
use super::statics::{self, StaticState};
use crate::solver::{GeneralizedAlpha, Motion, StepCache};
use railfmu_fmi::state::{StateReader, StateWriter};
use std::fmt;
use std::sync::Arc;

/// Settings of the integrator.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Options {
    /// Time step [s].
    pub step: f64,
    /// Spectral radius at infinite frequency of the generalised-α method, in [0, 1].
    pub rho_inf: f64,
    /// Exact (nonlinear) elastic forces of the wires; `false` linearises the wires
    /// about the static state (droppers and contact stay exact).
    pub nonlinear: bool,
    /// Convergence: largest residual force [N] (default 0.01 N, 1e-4 of a contact force).
    pub force_tolerance: f64,
    /// Largest number of iterations per step.
    pub max_iterations: usize,
}

impl Default for Options {
    fn default() -> Self {
        Options { step: 1e-3, rho_inf: 1.0, nonlinear: true, force_tolerance: 1e-2, max_iterations: 40 }
    }
}

/// What the pantograph does to the contact wire over a step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ContactLoad {
    None,
    /// A given upward force [N] at `x` [m] along the line, at the end of the step.
    Force { x: f64, force: f64 },
    /// A pan-head at `x` whose height at the end of the step [m above rail] is
    /// `head_free − head_compliance · F` for contact force `F` (the pantograph's
    /// Newmark step, see `pantograph::Prediction`); the force follows from
    /// `formulation` (penalty `stiffness` [N/m] for the elastic one) and is solved
    /// together with the catenary.
    Head { x: f64, head_free: f64, head_compliance: f64, formulation: Formulation, stiffness: f64 },
}

/// Result of a step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepOutcome {
    /// Contact force at the end of the step, upwards on the wire [N].
    pub force: f64,
    /// Contact-wire height at the contact point [m] (0 without contact load).
    pub wire_z: f64,
    pub in_contact: bool,
    pub iterations: usize,
}

#[derive(Clone, Debug, PartialEq)]
pub enum CatenaryError {
    /// The design or the options cannot be built.
    Invalid(String),
    /// No static state.
    Static(String),
    /// The contact point lies outside the modelled contact wire.
    OffCatenary { x: f64, start: f64, end: f64 },
    /// A step did not converge.
    NoConvergence { time: f64, residual: f64 },
    /// A state vector of the wrong size.
    State(String),
}

impl fmt::Display for CatenaryError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CatenaryError::Invalid(m) | CatenaryError::Static(m) | CatenaryError::State(m) => f.write_str(m),
            CatenaryError::OffCatenary { x, start, end } => {
                write!(f, "the contact point x = {x:.3} m is off the modelled catenary ({start:.3} m to {end:.3} m)")
            }
            CatenaryError::NoConvergence { time, residual } => {
                write!(f, "catenary step at t = {time:.6} s did not converge (residual {residual:.3e} N)")
            }
        }
    }
}

impl std::error::Error for CatenaryError {}

impl From<CatenaryError> for String {
    fn from(e: CatenaryError) -> String {
        e.to_string()
    }
}

/// A vector with four non-zeros (a dropper's direction, a contact point's shape).
type Sparse4 = [(usize, f64); 4];

#[inline]
fn dot4(u: &Sparse4, x: &[f64]) -> f64 {
    u.iter().map(|&(i, v)| v * x[i]).sum()
}

#[inline]
fn dot4_local(u: &Sparse4, x: &Local) -> f64 {
    u.iter().map(|&(i, v)| v * x.get(i)).sum()
}

/// Solves the small dense system `a x = b` (row-major `n×n`) in place, partial pivoting.
fn dense_solve(a: &mut [f64], b: &mut [f64], n: usize) -> bool {
    for c in 0..n {
        let p = (c..n).max_by(|&i, &j| a[i * n + c].abs().total_cmp(&a[j * n + c].abs())).unwrap();
        if a[p * n + c] == 0.0 {
            return false;
        }
        if p != c {
            for j in 0..n {
                a.swap(c * n + j, p * n + j);
            }
            b.swap(c, p);
        }
        for i in c + 1..n {
            let f = a[i * n + c] / a[c * n + c];
            if f != 0.0 {
                for j in c..n {
                    a[i * n + j] -= f * a[c * n + j];
                }
                b[i] -= f * b[c];
            }
        }
    }
    for c in (0..n).rev() {
        let s: f64 = (c + 1..n).map(|j| a[c * n + j] * b[j]).sum();
        b[c] = (b[c] - s) / a[c * n + c];
    }
    true
}

/// The catenary: its model, static state, factorised step matrix and dynamic state.
/// A clone shares the factorisation (cheap for FMI get/set FMU state).
#[derive(Clone)]
pub struct Catenary {
    mesh: Mesh,
    layout: Option<Layout>,
    statics: StaticState,
    options: Options,
    mass: Matrix,
    /// Tangent of the wires and supports at the static state (no droppers).
    k_structure: Matrix,
    /// Internal force of the wires and supports at the static state.
    f_structure: Vec<f64>,
    gravity: Vec<f64>,
    /// The step matrices of the step sizes met most recently, the current one
    /// (`options.step`) last.
    steps: StepCache<StepMatrix>,
    /// Per dropper: its direction `u` (messenger +n, contact wire −n).
    dropper_u: Vec<Sparse4>,
    /// Static elongation `d − L` of each dropper [m].
    dropper_elongation: Vec<f64>,
    /// Mass and structure stiffness on one pattern, for the residual.
    mk: Pair,
    // State.
    t: f64,
    /// Coordinates, velocities and the integrator's memory.
    motion: Motion,
    /// Contact at the end of the last step: position and force.
    last_contact: Option<(f64, f64)>,
    // Scratch.
    q1: Vec<f64>,
    work: [Vec<f64>; 4],
    r: Vec<f64>,
    slack: Vec<usize>,
}

const COLUMN_CACHE: usize = 12;

/// Step sizes whose step matrix is kept: a master alternating two or three
/// communication steps (and the substeps they give) finds them all.
const STEP_CACHE: usize = 4;

/// The step matrix `A₀` of one step size factorised, and the responses to it that
/// the steps reuse. Its parts never change once made, so that clones (FMI get/set
/// FMU state) share them; only the contact columns grow as the pantograph moves.
#[derive(Clone)]
struct StepMatrix {
    factor: Arc<BandCholesky>,
    /// Per dropper `A₀⁻¹u`.
    dropper_z: Arc<[Local]>,
    /// Columns `A₀⁻¹e_j` of the contact wire's vertical coordinates, most recent last.
    columns: Vec<(usize, Local)>,
}

impl Catenary {
    /// The catenary of a design: mesh, form finding, step matrix.
    pub fn new(design: &CatenaryDesign, options: Options) -> Result<Catenary, CatenaryError> {
        let (mut mesh, layout) = Mesh::from_design(design).map_err(CatenaryError::Invalid)?;
        let statics = statics::form_find(&mut mesh, &layout, design).map_err(CatenaryError::Static)?;
        Self::assemble(mesh, Some(layout), statics, options)
    }

    /// A catenary of any mesh (the verification tests' single wires): its static state
    /// is the unconstrained equilibrium from `mesh.initial`.
    pub fn from_mesh(mesh: Mesh, options: Options) -> Result<Catenary, CatenaryError> {
        let eq = statics::solve(&mesh, &mesh.initial, &[], &[]).map_err(CatenaryError::Static)?;
        let dropper_forces = (0..mesh.droppers.len()).map(|i| mesh.dropper_tension(i, &eq.q)).collect();
        let spring_forces = mesh.springs.iter().map(|s| s.preload - s.stiffness * (eq.q[dof(s.node, Z)] - s.reference)).collect();
        let st = StaticState { q: eq.q, dropper_forces, spring_forces, passes: 1 };
        Self::assemble(mesh, None, st, options)
    }

    fn assemble(mesh: Mesh, layout: Option<Layout>, statics: StaticState, options: Options) -> Result<Catenary, CatenaryError> {
        if !(options.step.is_finite() && options.step > 0.0) {
            return Err(CatenaryError::Invalid(format!("catenary time step must be positive (got {})", options.step)));
        }
        if !(0.0..=1.0).contains(&options.rho_inf) {
            return Err(CatenaryError::Invalid(format!("rho_inf must lie in [0, 1] (got {})", options.rho_inf)));
        }
        let n = mesh.ndof();
        let qs = statics.q.clone();
        let mut ma = mesh.assemble_mass();
        ma.constrain(&mesh.fixed);
        let mut ks = Assembly::new(n);
        mesh.assemble_structure_tangent(&qs, &mut ks);
        ks.constrain(&mesh.fixed);
        let mut f_structure = vec![0.0; n];
        mesh.add_wire_force(&qs, &mut f_structure);
        mesh.add_spring_force(&qs, &mut f_structure);
        let gravity = mesh.gravity_load();
        let dropper_u = (0..mesh.droppers.len())
            .map(|i| {
                let (_, nv) = mesh.dropper_geometry(i, &qs);
                let d = &mesh.droppers[i];
                [(dof(d.messenger, 0), nv[0]), (dof(d.messenger, Z), nv[Z]), (dof(d.contact, 0), -nv[0]), (dof(d.contact, Z), -nv[Z])]
            })
            .collect();
        let dropper_elongation = (0..mesh.droppers.len()).map(|i| mesh.dropper_geometry(i, &qs).0 - mesh.droppers[i].length).collect();
        let (mass, k_structure) = (ma.build(), ks.build());
        let mk = Pair::new(&mass, &k_structure);
        let mut cat = Catenary {
            mass,
            k_structure,
            dropper_elongation,
            mk,
            f_structure,
            gravity,
            // A placeholder until `factorise` below.
            steps: StepCache::new(
                STEP_CACHE,
                f64::NAN,
                StepMatrix { factor: Arc::new(BandCholesky::identity(n)), dropper_z: Arc::from(Vec::new()), columns: Vec::new() },
            ),
            dropper_u,
            t: 0.0,
            motion: Motion::at_rest(GeneralizedAlpha::new(options.rho_inf), &qs),
            last_contact: None,
            q1: vec![0.0; n],
            work: [vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]],
            r: vec![0.0; n],
            slack: Vec::new(),
            mesh,
            layout,
            statics,
            options,
        };
        let first = cat.factorise(options.step)?;
        cat.steps = StepCache::new(STEP_CACHE, options.step, first);
        Ok(cat)
    }

    /// Builds and factorises `A₀` for step `h` and the method's coefficients.
    fn factorise(&self, h: f64) -> Result<StepMatrix, CatenaryError> {
        let n = self.mesh.ndof();
        let (ra, rb) = self.mesh.rayleigh;
        let alpha = self.motion.method();
        let (mw, cw) = (alpha.mass_weight(h), alpha.damping_weight(h));
        let cm = mw + cw * ra;
        let ck = cw * rb + 1.0;
        let mut a = Assembly::new(n);
        let mut m = self.mesh.assemble_mass();
        let mut k = Assembly::new(n);
        self.mesh.assemble_structure_tangent(&self.statics.q, &mut k);
        // Droppers: k u uᵀ along their static direction (their pendulum stiffness
        // T/d, three orders smaller, is left to the iteration).
        let mut kd = Assembly::new(n);
        for (u, d) in self.dropper_u.iter().zip(&self.mesh.droppers) {
            for &(i, wi) in u {
                for &(j, wj) in u {
                    kd.add(i, j, d.stiffness * wi * wj);
                }
            }
        }
        m.constrain(&self.mesh.fixed);
        a.add_scaled(&m, cm);
        a.add_scaled(&k, ck);
        a.add_scaled(&kd, 1.0);
        a.constrain(&self.mesh.fixed);
        let factor = BandCholesky::new(&a.build()).map_err(CatenaryError::Invalid)?;
        let dropper_z = self.dropper_u.iter().map(|u| factor.solve_local(u)).collect();
        Ok(StepMatrix { factor: Arc::new(factor), dropper_z, columns: Vec::new() })
    }

    /// Changes the time step: the generalised-α update holds for any step sequence
    /// (its memory is the end of the last step), only `A₀` depends on `h`. The step
    /// matrices of the last few step sizes are kept, so that returning to one costs
    /// nothing; a new one is factorised. Step sizes are told apart by their bits. On
    /// an error the step stays.
    pub fn set_step(&mut self, step: f64) -> Result<(), CatenaryError> {
        if !(step.is_finite() && step > 0.0) {
            return Err(CatenaryError::Invalid(format!("catenary time step must be positive (got {step})")));
        }
        if step.to_bits() == self.options.step.to_bits() {
            return Ok(());
        }
        if !self.steps.select(step) {
            let m = self.factorise(step)?;
            self.steps.insert(step, m);
        }
        self.options.step = step;
        Ok(())
    }

    pub fn options(&self) -> &Options {
        &self.options
    }

    /// The integrator's coefficients, for a pantograph stepped alongside.
    pub fn integrator(&self) -> GeneralizedAlpha {
        self.motion.method()
    }

    pub fn mesh(&self) -> &Mesh {
        &self.mesh
    }

    pub fn layout(&self) -> Option<&Layout> {
        self.layout.as_ref()
    }

    pub fn static_state(&self) -> &StaticState {
        &self.statics
    }

    /// Static tension of each dropper [N].
    pub fn static_dropper_forces(&self) -> &[f64] {
        &self.statics.dropper_forces
    }

    /// Unstretched dropper lengths found by the form finding [m].
    pub fn dropper_lengths(&self) -> Vec<f64> {
        self.mesh.droppers.iter().map(|d| d.length).collect()
    }

    pub fn time(&self) -> f64 {
        self.t
    }

    /// Nodal coordinates now.
    pub fn coordinates(&self) -> &[f64] {
        self.motion.q()
    }

    pub fn velocities(&self) -> &[f64] {
        self.motion.v()
    }

    /// Start and end of the contact wire [m].
    pub fn extent(&self) -> (f64, f64) {
        let x = &self.mesh.wires[0].x;
        (x[0], x[x.len() - 1])
    }

    /// The contact wire's vertical shape vector at `x`: `w(x) = nᵀq`.
    fn contact_vector(&self, x: f64) -> Result<Sparse4, CatenaryError> {
        self.mesh.vertical_shape(self.layout.as_ref().map_or(0, |l| l.contact), x).ok_or_else(|| {
            let (start, end) = self.extent();
            CatenaryError::OffCatenary { x, start, end }
        })
    }

    fn wire_height(&self, q: &[f64], x: f64) -> Result<f64, CatenaryError> {
        Ok(dot4(&self.contact_vector(x)?, q))
    }

    /// Contact-wire height at `x` now [m].
    pub fn contact_wire_height(&self, x: f64) -> Result<f64, CatenaryError> {
        self.wire_height(self.motion.q(), x)
    }

    /// Contact-wire vertical velocity at `x` now [m/s].
    pub fn contact_wire_velocity(&self, x: f64) -> Result<f64, CatenaryError> {
        Ok(dot4(&self.contact_vector(x)?, self.motion.v()))
    }

    /// Uplift of the contact wire at `x` from its static position [m].
    pub fn uplift_at(&self, x: f64) -> Result<f64, CatenaryError> {
        let n = self.contact_vector(x)?;
        Ok(dot4(&n, self.motion.q()) - dot4(&n, &self.statics.q))
    }

    /// Uplift of the contact wire at each support (steady arm) from its static position
    /// [m], supports in order (the anchors at both ends included, always 0).
    pub fn support_uplift(&self) -> Vec<f64> {
        let Some(l) = &self.layout else { return Vec::new() };
        let q = self.motion.q();
        l.support_contact_nodes.iter().map(|&node| q[dof(node, Z)] - self.statics.q[dof(node, Z)]).collect()
    }

    /// Current dropper tensions [N] (0: slack).
    pub fn dropper_forces(&self) -> Vec<f64> {
        (0..self.mesh.droppers.len()).map(|i| self.mesh.dropper_tension(i, self.motion.q())).collect()
    }

    /// Vertical compliance of the contact wire at `x` over one step, dw/dF [m/N]
    /// (the wire's part of the contact's series compliance).
    pub fn step_compliance(&mut self, x: f64) -> Result<f64, CatenaryError> {
        let n = self.contact_vector(x)?;
        let cols = self.contact_columns(&n);
        Ok(self.dot_columns(&n, &cols))
    }

    /// The cached columns `A₀⁻¹e_j` for the free coordinates of `n`, as (index into
    /// `columns`, weight); anchored coordinates take no load and do not move.
    fn contact_columns(&mut self, n: &Sparse4) -> Vec<(usize, f64)> {
        let needed: Vec<(usize, f64)> = n.iter().copied().filter(|&(j, w)| !self.mesh.fixed[j] && w != 0.0).collect();
        let m = self.steps.current_mut();
        for &(j, _) in &needed {
            if m.columns.iter().any(|(c, _)| *c == j) {
                continue;
            }
            // Evict the oldest column that this contact point does not use.
            if m.columns.len() >= COLUMN_CACHE {
                if let Some(k) = m.columns.iter().position(|(c, _)| !needed.iter().any(|(d, _)| d == c)) {
                    m.columns.remove(k);
                }
            }
            let column = m.factor.solve_local(&[(j, 1.0)]);
            m.columns.push((j, column));
        }
        needed.into_iter().map(|(j, w)| (m.columns.iter().position(|(c, _)| *c == j).unwrap(), w)).collect()
    }

    /// `xᵀ A₀⁻¹ n` for a sparse `x`, from the columns of `n`.
    #[inline]
    fn dot_columns(&self, x: &Sparse4, cols: &[(usize, f64)]) -> f64 {
        let columns = &self.steps.current().columns;
        cols.iter().map(|&(k, w)| w * dot4_local(x, &columns[k].1)).sum()
    }

    /// Residual `f_ext − M a − C v − f_int` at the end of the step for the end-of-step
    /// coordinates `q1`, with the end-of-step contact force `extra`, into `r`; the slack
    /// droppers into `slack`.
    fn residual(&mut self, r: &mut [f64], extra: Option<(&Sparse4, f64)>) {
        let n = self.motion.len();
        let (ra, rb) = self.mesh.rayleigh;
        let [qa, va, aa, dq] = &mut self.work;
        let linear = !self.options.nonlinear;
        // va, aa: velocities and accelerations at n+1.
        self.motion.end_of_step(self.options.step, &self.q1, va, aa);
        let (q1, g, fs, qs) = (&self.q1[..n], &self.gravity[..n], &self.f_structure[..n], &self.statics.q[..n]);
        let (qa, va, aa, dq, r) = (&mut qa[..n], &mut va[..n], &mut aa[..n], &mut dq[..n], &mut r[..n]);
        // qa: coordinates at n+1; aa becomes the acceleration plus α·va (the
        // mass-proportional damping); dq: q − q_s + β v for the linearised wires.
        // (Two branch-free loops, so that each vectorises.)
        if linear {
            for i in 0..n {
                aa[i] += ra * va[i];
                dq[i] = q1[i] - qs[i] + rb * va[i];
                r[i] = g[i] - fs[i];
            }
        } else {
            for i in 0..n {
                aa[i] += ra * va[i];
                qa[i] = q1[i];
                r[i] = g[i];
            }
        }
        self.slack.clear();
        if self.options.nonlinear {
            // −M (a + α v) − β K_s v, exact elastic forces and droppers.
            self.mk.mul_add(aa, -1.0, va, -rb, r);
            dq.iter_mut().for_each(|v| *v = 0.0);
            self.mesh.add_wire_force(qa, dq);
            self.mesh.add_spring_force(qa, dq);
            self.mesh.add_dropper_force(qa, dq);
            for i in 0..n {
                r[i] -= dq[i];
            }
            for (i, dr) in self.mesh.droppers.iter().enumerate() {
                if dr.is_slack(self.mesh.dropper_geometry(i, qa).0 - dr.length) {
                    self.slack.push(i);
                }
            }
        } else {
            // −M (a + α v) − f_s − K_s (q − q_s + β v); droppers along their static
            // direction u with elongation e_s + uᵀ(q − q_s), tension-only.
            self.mk.mul_add(aa, -1.0, dq, -1.0, r);
            for (i, u) in self.dropper_u.iter().enumerate() {
                let e = self.dropper_elongation[i] + u.iter().map(|&(j, w)| w * (q1[j] - qs[j])).sum::<f64>();
                if !self.mesh.droppers[i].is_slack(e) {
                    let f = self.mesh.droppers[i].stiffness * e;
                    for &(j, w) in u {
                        r[j] -= f * w;
                    }
                } else {
                    self.slack.push(i);
                }
            }
        }
        // The contact force at the end of the step.
        if let Some((nv, f)) = extra {
            for &(i, w) in nv {
                r[i] += f * w;
            }
        }
        for (ri, &fx) in r.iter_mut().zip(&self.mesh.fixed) {
            if fx {
                *ri = 0.0;
            }
        }
    }

    /// Whether the linearised droppers' slack set at `q1` is `used`.
    fn slack_set_holds(&self, used: &[usize]) -> bool {
        let mut k = 0;
        for (i, u) in self.dropper_u.iter().enumerate() {
            let e = self.dropper_elongation[i]
                + u.iter().map(|&(j, w)| w * (self.q1[j] - self.statics.q[j])).sum::<f64>();
            let slack = self.mesh.droppers[i].is_slack(e);
            let listed = used.get(k) == Some(&i);
            if listed {
                k += 1;
            }
            if slack != listed {
                return false;
            }
        }
        k == used.len()
    }

    /// Advances the catenary by one step under `load`.
    pub fn step(&mut self, load: &ContactLoad) -> Result<StepOutcome, CatenaryError> {
        let h = self.options.step;
        // Weight of the end-of-step forces in the step's equation (Arnold & Brüls: 1).
        let c = 1.0;
        let (x, nv) = match *load {
            ContactLoad::None => (None, None),
            ContactLoad::Force { x, .. } | ContactLoad::Head { x, .. } => (Some(x), Some(self.contact_vector(x)?)),
        };
        let head = match *load {
            ContactLoad::Head { head_free, head_compliance, formulation, stiffness, .. } => {
                if formulation == Formulation::Elastic && !(stiffness.is_finite() && stiffness > 0.0) {
                    return Err(CatenaryError::Invalid(format!("contact stiffness must be positive (got {stiffness})")));
                }
                let flex = match formulation {
                    Formulation::Elastic => 1.0 / stiffness,
                    Formulation::Constraint => 0.0,
                };
                Some((head_free, head_compliance + flex, formulation))
            }
            _ => None,
        };
        // Predictor: constant pseudo-acceleration.
        self.motion.predict(h, &mut self.q1);
        let cols = match (head, &nv) {
            (Some(_), Some(nv)) => self.contact_columns(nv),
            _ => Vec::new(),
        };
        let ntzn = nv.map_or(0.0, |nv| self.dot_columns(&nv, &cols));
        let mut r = std::mem::take(&mut self.r);
        let mut lambda = self.last_contact.map_or(0.0, |l| l.1);
        let mut in_contact = false;
        let mut iterations = 0;
        let result = loop {
            let extra = match (*load, &nv) {
                (ContactLoad::Force { force, .. }, Some(nv)) => Some((nv, force)),
                (ContactLoad::Head { .. }, Some(nv)) => Some((nv, lambda)),
                _ => None,
            };
            self.residual(&mut r, extra);
            // (The first residual needs no norm: a solve follows anyway.)
            let residual_norm = if iterations > 0 { r.iter().fold(0.0f64, |m, v| m.max(v.abs())) } else { f64::INFINITY };
            if iterations > 0 && residual_norm < self.options.force_tolerance {
                break Ok(());
            }
            if iterations >= self.options.max_iterations {
                break Err(CatenaryError::NoConvergence { time: self.t + h, residual: residual_norm });
            }
            iterations += 1;
            let slack = std::mem::take(&mut self.slack);
            // The contact force is an unknown of the linear system: take it out of r.
            if let (Some(_), Some(nv)) = (head, &nv) {
                for &(i, w) in nv {
                    if !self.mesh.fixed[i] {
                        r[i] -= c * lambda * w;
                    }
                }
            }
            let m = self.steps.current();
            m.factor.solve_in_place(&mut r);
            let y = &r;
            let dz = &m.dropper_z;
            // Small system (Woodbury): μ for the slack droppers, then λ for the contact.
            let ns = slack.len();
            let solve_small = |with_contact: bool| -> Option<Vec<f64>> {
                let m = ns + usize::from(with_contact);
                let mut a = vec![0.0; m * m];
                let mut b = vec![0.0; m];
                for (p, &i) in slack.iter().enumerate() {
                    let k = self.mesh.droppers[i].stiffness;
                    for (s, &j) in slack.iter().enumerate() {
                        a[p * m + s] = dot4_local(&self.dropper_u[i], &dz[j]);
                    }
                    a[p * m + p] -= 1.0 / (c * k);
                    b[p] = dot4(&self.dropper_u[i], y);
                    if with_contact {
                        a[p * m + ns] = -c * self.dot_columns(&self.dropper_u[i], &cols);
                    }
                }
                if let (true, Some((free, flex, _)), Some(nv)) = (with_contact, head, &nv) {
                    for (s, &j) in slack.iter().enumerate() {
                        a[ns * m + s] = -dot4_local(nv, &dz[j]);
                    }
                    a[ns * m + ns] = c * ntzn + flex;
                    b[ns] = free - dot4(nv, &self.q1) - dot4(nv, y);
                }
                dense_solve(&mut a, &mut b, m).then_some(b)
            };
            let Some(mut sol) = solve_small(head.is_some()) else {
                break Err(CatenaryError::Invalid("singular contact/dropper system".into()));
            };
            in_contact = false;
            if let Some((_, _, formulation)) = head {
                lambda = sol[ns];
                in_contact = true;
                if formulation == Formulation::Elastic && lambda < 0.0 {
                    lambda = 0.0;
                    in_contact = false;
                    match solve_small(false) {
                        Some(s) => sol = s,
                        None => break Err(CatenaryError::Invalid("singular dropper system".into())),
                    }
                }
            }
            // Δq = y − Z_S μ + c A₀⁻¹n λ.
            for (q1, y) in self.q1.iter_mut().zip(y.iter()) {
                *q1 += y;
            }
            let m = self.steps.current();
            for (p, &j) in slack.iter().enumerate() {
                m.dropper_z[j].add_scaled_to(-sol[p], &mut self.q1);
            }
            if in_contact {
                for &(k, w) in &cols {
                    m.columns[k].1.add_scaled_to(c * w * lambda, &mut self.q1);
                }
            }
            // Linearised wires: the update is exact unless a dropper changed state.
            let done = !self.options.nonlinear && self.slack_set_holds(&slack);
            self.slack = slack;
            if done {
                break Ok(());
            }
        };
        self.r = r;
        result?;
        // Finish: velocities and accelerations at n+1.
        self.motion.advance(h, &mut self.q1);
        self.t += h;
        let force = match *load {
            ContactLoad::None => 0.0,
            ContactLoad::Force { force, .. } => force,
            ContactLoad::Head { .. } => lambda,
        };
        self.last_contact = x.map(|x| (x, force));
        let wire_z = nv.map_or(0.0, |nv| dot4(&nv, self.motion.q()));
        let in_contact = match *load {
            ContactLoad::Head { .. } => in_contact,
            _ => force != 0.0,
        };
        Ok(StepOutcome { force, wire_z, in_contact, iterations })
    }

    /// Writes the dynamic state (FMI get/set state): time, last contact (position
    /// and force), and the integrator's state. The step size is an option, set again
    /// by whoever steps (the FMU before every step).
    pub fn write(&self, w: &mut StateWriter) {
        w.f64(self.t);
        w.bool(self.last_contact.is_some());
        let (x, f) = self.last_contact.unwrap_or((0.0, 0.0));
        w.f64s(&[x, f]);
        self.motion.write(w);
    }

    /// Restores what [`Catenary::write`] wrote; on an error nothing changes.
    pub fn read(&mut self, r: &mut StateReader) -> Result<(), CatenaryError> {
        let state = |e: String| CatenaryError::State(format!("catenary state: {e}"));
        let t = r.f64().map_err(state)?;
        let in_contact = r.bool().map_err(state)?;
        let mut contact = [0.0; 2];
        r.f64s_into(&mut contact).map_err(state)?;
        let mut motion = self.motion.clone();
        motion.read(r).map_err(state)?;
        self.t = t;
        self.last_contact = in_contact.then_some((contact[0], contact[1]));
        self.motion = motion;
        Ok(())
    }

    /// Back to the static state at t = 0.
    pub fn reset(&mut self) {
        self.t = 0.0;
        self.motion.rest_at(&self.statics.q);
        self.last_contact = None;
    }

    /// Sets the coordinates and velocities (initial conditions) and the accelerations
    /// that the equations of motion give for them without contact,
    /// `M a = f_ext − C v − f_int`.
    pub fn set_motion(&mut self, q: &[f64], v: &[f64]) -> Result<(), CatenaryError> {
        self.motion.set_position(q, v);
        self.last_contact = None;
        let n = q.len();
        let (ra, rb) = self.mesh.rayleigh;
        let mut r = self.gravity.clone();
        let mut f = vec![0.0; n];
        self.mesh.add_internal_force(q, &mut f);
        self.mass.mul_add(v, -ra, &mut r);
        self.k_structure.mul_add(v, -rb, &mut r);
        for i in 0..n {
            r[i] = if self.mesh.fixed[i] { 0.0 } else { r[i] - f[i] };
        }
        BandCholesky::new(&self.mass).map_err(CatenaryError::Invalid)?.solve_in_place(&mut r);
        self.motion.set_acceleration(&r);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::catenary::design::en50318_2018_simple_catenary;

    /// A pan-head running over two spans with steps alternating between 1 ms, 1.5 ms
    /// and 0.5 ms: each size is factorised once (coming back to it finds the same
    /// factor), and a catenary restored from the state halfway, whose cache holds
    /// only its construction step, continues bit-identically.
    #[test]
    fn alternating_steps_reuse_their_factorisation() {
        let mut d = en50318_2018_simple_catenary();
        d.set_span_count(2).unwrap();
        d.evaluated_spans = 0..2;
        let options = Options { step: 1e-3, nonlinear: false, ..Options::default() };
        let mut a = Catenary::new(&d, options).unwrap();
        let mut b = Catenary::new(&d, options).unwrap();
        let head = a.contact_wire_height(30.0).unwrap() + 120.0 / 5e4;
        let load = |x: f64| ContactLoad::Head { x, head_free: head, head_compliance: 1e-4, formulation: Formulation::Elastic, stiffness: 5e4 };
        let steps = [1e-3, 1.5e-3, 5e-4, 1.5e-3];
        let mut seen: Vec<(f64, *const BandCholesky)> = Vec::new();
        let (mut x, mut saved, mut after) = (30.0, Vec::new(), Vec::new());
        for k in 0..60 {
            let h = steps[k % steps.len()];
            a.set_step(h).unwrap();
            let factor = Arc::as_ptr(&a.steps.current().factor);
            match seen.iter().find(|(s, _)| *s == h) {
                Some(&(_, f)) => assert_eq!(f, factor, "step {h} was factorised again"),
                None => seen.push((h, factor)),
            }
            x += 80.0 * h;
            let force = a.step(&load(x)).unwrap().force;
            if k == 29 {
                let mut w = StateWriter::new();
                a.write(&mut w);
                saved = w.into_inner();
            } else if k > 29 {
                after.push((force, a.coordinates().to_vec()));
            }
        }
        assert_eq!((seen.len(), a.steps.len()), (3, 3));
        b.read(&mut StateReader::new(&saved)).unwrap();
        let mut x = 30.0 + (0..30).map(|k| 80.0 * steps[k % steps.len()]).sum::<f64>();
        for (k, (force, q)) in (30..60).zip(after) {
            let h = steps[k % steps.len()];
            b.set_step(h).unwrap();
            x += 80.0 * h;
            assert_eq!(b.step(&load(x)).unwrap().force, force, "step {k}");
            assert_eq!(b.coordinates(), &q[..], "step {k}");
        }
    }
}
