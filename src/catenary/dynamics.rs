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

use super::band::{BandCholesky, Local};
use super::design::CatenaryDesign;
use super::mesh::{dof, Layout, Mesh, Z};
use super::pantograph::Formulation;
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
    Force {
        x: f64,
        force: f64,
    },
    /// A pan-head at `x` whose height at the end of the step [m above rail] is
    /// `head_free − head_compliance · F` for contact force `F` (the pantograph's
    /// Newmark step, see `pantograph::Prediction`); the force follows from
    /// `formulation` (penalty `stiffness` [N/m] for the elastic one) and is solved
    /// together with the catenary.
    Head {
        x: f64,
        head_free: f64,
        head_compliance: f64,
        formulation: Formulation,
        stiffness: f64,
    },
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
    /// The anchored coordinates (`mesh.fixed`), whose residual is zero.
    fixed_dofs: Vec<usize>,
    // State.
    t: f64,
    /// Coordinates, velocities and the integrator's memory.
    motion: Motion,
    /// The force of each load at the end of the last step (the next step's first
    /// guess of the pan-heads' contact forces).
    last_forces: Vec<f64>,
    // Scratch.
    q1: Vec<f64>,
    work: [Vec<f64>; 4],
    r: Vec<f64>,
    slack: Vec<usize>,
}

/// Columns `A₀⁻¹e_j` kept per pan-head: those of the elements it ran over last.
const COLUMN_CACHE: usize = 12;

/// The most contact loads of one step (pan-heads of a train).
pub const MAX_CONTACTS: usize = 8;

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
        let fixed_dofs = (0..n).filter(|&i| mesh.fixed[i]).collect();
        let mut cat = Catenary {
            mass,
            k_structure,
            dropper_elongation,
            mk,
            fixed_dofs,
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
            last_forces: Vec::new(),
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

    /// The cached columns `A₀⁻¹e_j` for the free coordinates of each contact vector of
    /// `ns`, as (index into `columns`, weight) per contact; anchored coordinates take
    /// no load and do not move. The cache keeps [`COLUMN_CACHE`] per contact and
    /// evicts the oldest column that none of them uses.
    fn contact_columns(&mut self, ns: &[Sparse4]) -> Vec<Vec<(usize, f64)>> {
        let needed: Vec<Vec<(usize, f64)>> = ns.iter().map(|n| n.iter().copied().filter(|&(j, w)| !self.mesh.fixed[j] && w != 0.0).collect()).collect();
        let capacity = COLUMN_CACHE * ns.len().max(1);
        let m = self.steps.current_mut();
        for &(j, _) in needed.iter().flatten() {
            if m.columns.iter().any(|(c, _)| *c == j) {
                continue;
            }
            if m.columns.len() >= capacity {
                if let Some(k) = m.columns.iter().position(|(c, _)| !needed.iter().flatten().any(|(d, _)| d == c)) {
                    m.columns.remove(k);
                }
            }
            let column = m.factor.solve_local(&[(j, 1.0)]);
            m.columns.push((j, column));
        }
        needed.into_iter().map(|n| n.into_iter().map(|(j, w)| (m.columns.iter().position(|(c, _)| *c == j).unwrap(), w)).collect()).collect()
    }

    /// `xᵀ A₀⁻¹ n` for a sparse `x`, from the columns of `n`.
    #[inline]
    fn dot_columns(&self, x: &Sparse4, cols: &[(usize, f64)]) -> f64 {
        let columns = &self.steps.current().columns;
        cols.iter().map(|&(k, w)| w * dot4_local(x, &columns[k].1)).sum()
    }

    /// Residual `f_ext − M a − C v − f_int` at the end of the step for the end-of-step
    /// coordinates `q1`, with the end-of-step contact forces `extra` (shape, force),
    /// into `r`; the slack droppers into `slack`. `rates_current`: the end-of-step
    /// velocities and accelerations for `q1` are in `work[1]`, `work[2]` already
    /// (the predictor's pass computed them).
    fn residual(&mut self, r: &mut [f64], extra: &[(Sparse4, f64)], rates_current: bool) {
        let n = self.motion.len();
        let (ra, rb) = self.mesh.rayleigh;
        let [qa, va, aa, dq] = &mut self.work;
        let linear = !self.options.nonlinear;
        // va, aa: velocities and accelerations at n+1.
        if !rates_current {
            self.motion.end_of_step(self.options.step, &self.q1, va, aa);
        }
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
            }
            qa[..n].copy_from_slice(&q1[..n]);
            r[..n].copy_from_slice(&g[..n]);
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
        // The contact forces at the end of the step.
        for (nv, f) in extra {
            for &(i, w) in nv {
                r[i] += f * w;
            }
        }
        for &i in &self.fixed_dofs {
            r[i] = 0.0;
        }
    }

    /// Whether the linearised droppers' slack set at `q1` is `used`.
    fn slack_set_holds(&self, used: &[usize]) -> bool {
        let mut k = 0;
        for (i, u) in self.dropper_u.iter().enumerate() {
            let e = self.dropper_elongation[i] + u.iter().map(|&(j, w)| w * (self.q1[j] - self.statics.q[j])).sum::<f64>();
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
        Ok(self.step_loads(std::slice::from_ref(load))?[0])
    }

    /// Advances the catenary by one step under several loads (the pan-heads of a
    /// train's pantographs), solved together: one outcome per load, in order.
    ///
    /// The pan-heads' contact forces are unknowns of one small Woodbury system with
    /// the slack droppers (the wire's step compliance couples them through
    /// `n_aᵀ A₀⁻¹ n_b`). An elastic contact whose force comes out negative is released
    /// and the rest solved again, until no released one pulls; a contact released
    /// in one iteration takes part again in the next, whose residual decides anew.
    pub fn step_loads(&mut self, loads: &[ContactLoad]) -> Result<Vec<StepOutcome>, CatenaryError> {
        if loads.len() > MAX_CONTACTS {
            return Err(CatenaryError::Invalid(format!("{} contact loads, more than {MAX_CONTACTS}", loads.len())));
        }
        let h = self.options.step;
        // Weight of the end-of-step forces in the step's equation (Arnold & Brüls: 1).
        let c = 1.0;
        let mut nvs: Vec<Option<Sparse4>> = Vec::with_capacity(loads.len());
        for load in loads {
            nvs.push(match *load {
                ContactLoad::None => None,
                ContactLoad::Force { x, .. } | ContactLoad::Head { x, .. } => Some(self.contact_vector(x)?),
            });
        }
        // The pan-heads: (load index, free height, series compliance, formulation).
        let mut heads: Vec<(usize, f64, f64, Formulation)> = Vec::new();
        for (i, load) in loads.iter().enumerate() {
            if let ContactLoad::Head { head_free, head_compliance, formulation, stiffness, .. } = *load {
                if formulation == Formulation::Elastic && !(stiffness.is_finite() && stiffness > 0.0) {
                    return Err(CatenaryError::Invalid(format!("contact stiffness must be positive (got {stiffness})")));
                }
                let flex = match formulation {
                    Formulation::Elastic => 1.0 / stiffness,
                    Formulation::Constraint => 0.0,
                };
                heads.push((i, head_free, head_compliance + flex, formulation));
            }
        }
        let head_n: Vec<Sparse4> = heads.iter().map(|&(i, ..)| nvs[i].unwrap()).collect();
        // Predictor: constant pseudo-acceleration.
        {
            let [_, va, aa, _] = &mut self.work;
            self.motion.predict_with_rates(h, &mut self.q1, va, aa);
        }
        let cols = self.contact_columns(&head_n);
        let nh = heads.len();
        // n_aᵀ A₀⁻¹ n_b of the pan-heads.
        let mut coupling = vec![0.0; nh * nh];
        for a in 0..nh {
            for b in 0..nh {
                coupling[a * nh + b] = self.dot_columns(&head_n[a], &cols[b]);
            }
        }
        let mut r = std::mem::take(&mut self.r);
        let mut lambda: Vec<f64> = heads.iter().map(|&(i, ..)| self.last_forces.get(i).copied().unwrap_or(0.0)).collect();
        let mut in_contact = vec![false; nh];
        let mut iterations = 0;
        let mut extra: Vec<(Sparse4, f64)> = Vec::with_capacity(loads.len());
        let result = loop {
            extra.clear();
            for (load, nv) in loads.iter().zip(&nvs) {
                if let (ContactLoad::Force { force, .. }, Some(nv)) = (*load, nv) {
                    extra.push((*nv, force));
                }
            }
            extra.extend(head_n.iter().zip(&lambda).map(|(nv, &l)| (*nv, l)));
            self.residual(&mut r, &extra, iterations == 0);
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
            // The contact forces are unknowns of the linear system: take them out of r.
            for (nv, &l) in head_n.iter().zip(&lambda) {
                for &(i, w) in nv {
                    if !self.mesh.fixed[i] {
                        r[i] -= c * l * w;
                    }
                }
            }
            let m = self.steps.current();
            m.factor.solve_in_place(&mut r);
            let y = &r;
            let dz = &m.dropper_z;
            // Small system (Woodbury): μ for the slack droppers, then λ for each
            // pan-head in contact.
            let ns = slack.len();
            let solve_small = |active: &[bool]| -> Option<Vec<f64>> {
                let heads_in: Vec<usize> = (0..nh).filter(|&a| active[a]).collect();
                let m = ns + heads_in.len();
                let mut a = vec![0.0; m * m];
                let mut b = vec![0.0; m];
                for (p, &i) in slack.iter().enumerate() {
                    let k = self.mesh.droppers[i].stiffness;
                    for (s, &j) in slack.iter().enumerate() {
                        a[p * m + s] = dot4_local(&self.dropper_u[i], &dz[j]);
                    }
                    a[p * m + p] -= 1.0 / (c * k);
                    b[p] = dot4(&self.dropper_u[i], y);
                    for (e, &h) in heads_in.iter().enumerate() {
                        a[p * m + ns + e] = -c * self.dot_columns(&self.dropper_u[i], &cols[h]);
                    }
                }
                for (e, &h) in heads_in.iter().enumerate() {
                    let (row, nv, (_, free, flex, _)) = (ns + e, &head_n[h], heads[h]);
                    for (s, &j) in slack.iter().enumerate() {
                        a[row * m + s] = -dot4_local(nv, &dz[j]);
                    }
                    for (f, &g) in heads_in.iter().enumerate() {
                        a[row * m + ns + f] = c * coupling[h * nh + g];
                    }
                    a[row * m + row] += flex;
                    b[row] = free - dot4(nv, &self.q1) - dot4(nv, y);
                }
                if !dense_solve(&mut a, &mut b, m) {
                    return None;
                }
                // Back to one entry per pan-head (0 for those released).
                let mut sol = b[..ns].to_vec();
                let mut e = 0;
                for &on in active {
                    sol.push(if on {
                        e += 1;
                        b[ns + e - 1]
                    } else {
                        0.0
                    });
                }
                Some(sol)
            };
            let mut active = vec![true; nh];
            let sol = loop {
                let Some(sol) = solve_small(&active) else { break None };
                let mut released = false;
                for (a, &(_, _, _, formulation)) in heads.iter().enumerate() {
                    if active[a] && formulation == Formulation::Elastic && sol[ns + a] < 0.0 {
                        active[a] = false;
                        released = true;
                    }
                }
                if !released {
                    break Some(sol);
                }
            };
            let Some(sol) = sol else {
                break Err(CatenaryError::Invalid("singular contact/dropper system".into()));
            };
            in_contact.copy_from_slice(&active);
            lambda.copy_from_slice(&sol[ns..]);
            // Δq = y − Z_S μ + c Σ A₀⁻¹n λ.
            for (q1, y) in self.q1.iter_mut().zip(y.iter()) {
                *q1 += y;
            }
            let m = self.steps.current();
            for (p, &j) in slack.iter().enumerate() {
                m.dropper_z[j].add_scaled_to(-sol[p], &mut self.q1);
            }
            for a in (0..nh).filter(|&a| in_contact[a]) {
                for &(k, w) in &cols[a] {
                    m.columns[k].1.add_scaled_to(c * w * lambda[a], &mut self.q1);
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
        let mut outcomes = Vec::with_capacity(loads.len());
        let mut next = heads.iter().map(|&(i, ..)| i).zip(lambda.iter().zip(&in_contact)).peekable();
        for (i, (load, nv)) in loads.iter().zip(&nvs).enumerate() {
            let (force, in_contact) = match *load {
                ContactLoad::None => (0.0, false),
                ContactLoad::Force { force, .. } => (force, force != 0.0),
                ContactLoad::Head { .. } => {
                    let (j, (&l, &on)) = next.next().unwrap();
                    debug_assert_eq!(i, j);
                    (l, on)
                }
            };
            let wire_z = nv.map_or(0.0, |nv| dot4(&nv, self.motion.q()));
            outcomes.push(StepOutcome { force, wire_z, in_contact, iterations });
        }
        self.last_forces = outcomes.iter().map(|o| o.force).collect();
        Ok(outcomes)
    }

    /// Writes the dynamic state (FMI get/set state): time, the loads' last forces,
    /// and the integrator's state. The step size is an option, set again by whoever
    /// steps (the FMU before every step).
    pub fn write(&self, w: &mut StateWriter) {
        w.f64(self.t);
        w.u32(self.last_forces.len() as u32);
        w.f64s(&self.last_forces);
        self.motion.write(w);
    }

    /// Restores what [`Catenary::write`] wrote; on an error nothing changes.
    pub fn read(&mut self, r: &mut StateReader) -> Result<(), CatenaryError> {
        let state = |e: String| CatenaryError::State(format!("catenary state: {e}"));
        let t = r.f64().map_err(state)?;
        let loads = r.u32().map_err(state)? as usize;
        if loads > MAX_CONTACTS {
            return Err(state(format!("{loads} contact loads, more than {MAX_CONTACTS}")));
        }
        let mut forces = vec![0.0; loads];
        r.f64s_into(&mut forces).map_err(state)?;
        let mut motion = self.motion.clone();
        motion.read(r).map_err(state)?;
        self.t = t;
        self.last_forces = forces;
        self.motion = motion;
        Ok(())
    }

    /// Back to the static state at t = 0.
    pub fn reset(&mut self) {
        self.t = 0.0;
        self.motion.rest_at(&self.statics.q);
        self.last_forces.clear();
    }

    /// Sets the coordinates and velocities (initial conditions) and the accelerations
    /// that the equations of motion give for them without contact,
    /// `M a = f_ext − C v − f_int`.
    pub fn set_motion(&mut self, q: &[f64], v: &[f64]) -> Result<(), CatenaryError> {
        self.motion.set_position(q, v);
        self.last_forces.clear();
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

    /// Two pan-heads standing 12 m apart in one span (a train at rest with two
    /// pantographs raised), the line damped to its static state: their contact
    /// forces and the wire's uplift under each are those of the static elasticities
    /// superposed, `w_a = e_aa F_a + e_ab F_b`, with `F_a = F₀ − w_a / G` for each
    /// head's series compliance `G` (head and penalty spring), within 1 %. The
    /// elasticities come from the nonlinear statics (Newton on the static
    /// equilibrium, [`statics::solve`]) under 100 N at one point at a time, not from
    /// the integrator; the cross elasticity is a third of the direct one, so a step
    /// that ignored the heads' coupling through the wire would miss by far more.
    #[test]
    fn two_static_heads_superpose_the_elasticities() {
        let mut d = en50318_2018_simple_catenary();
        d.set_span_count(2).unwrap();
        d.evaluated_spans = 0..2;
        // Mass-proportional damping (about critical in the lowest modes) changes no
        // static state.
        d.rayleigh_alpha = 8.0;
        let mut cat = Catenary::new(&d, Options { step: 2e-3, nonlinear: false, ..Options::default() }).unwrap();
        let (mesh, qs, wire) = (cat.mesh().clone(), cat.static_state().q.clone(), cat.layout().unwrap().contact);
        let shape = |x: f64| mesh.vertical_shape(wire, x).unwrap();
        // e(at, by): uplift at `at` per newton at `by`.
        let e = |at: f64, by: f64| {
            let mut load = vec![0.0; mesh.ndof()];
            for (i, s) in shape(by) {
                load[i] += 100.0 * s;
            }
            let q = statics::solve(&mesh, &qs, &load, &[]).unwrap().q;
            shape(at).iter().map(|&(i, s)| s * (q[i] - qs[i])).sum::<f64>() / 100.0
        };
        let (xa, xb) = (20.0, 32.0);
        let (f0, k) = (60.0, 5e4);
        let g = 5e-4 + 1.0 / k;
        let (eaa, eab, eba, ebb) = (e(xa, xa), e(xa, xb), e(xb, xa), e(xb, xb));
        assert!(eab > 0.3 * eaa && eba > 0.3 * ebb, "{eaa} {eab} {eba} {ebb}");
        // (E + G I) F = F₀ G.
        let det = (eaa + g) * (ebb + g) - eab * eba;
        let fa = f0 * g * (ebb + g - eab) / det;
        let fb = f0 * g * (eaa + g - eba) / det;
        let (wa, wb) = (eaa * fa + eab * fb, eba * fa + ebb * fb);
        let head = |x: f64, cat: &Catenary| ContactLoad::Head {
            x,
            head_free: cat.contact_wire_height(x).unwrap() + f0 * g,
            head_compliance: 5e-4,
            formulation: Formulation::Elastic,
            stiffness: k,
        };
        let loads = [head(xa, &cat), head(xb, &cat)];
        let mut out = Vec::new();
        for _ in 0..1500 {
            out = cat.step_loads(&loads).unwrap();
        }
        let close = |a: f64, b: f64| (a / b - 1.0).abs() < 0.01;
        assert!(close(out[0].force, fa) && close(out[1].force, fb), "forces {} {} vs {fa} {fb}", out[0].force, out[1].force);
        let (ua, ub) = (cat.uplift_at(xa).unwrap(), cat.uplift_at(xb).unwrap());
        assert!(close(ua, wa) && close(ub, wb), "uplifts {ua} {ub} vs {wa} {wb}");
    }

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
