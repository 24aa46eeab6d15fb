//! The choice of implicit integrator of a first-order model (parameter
//! `solver.method`): TR-BDF2 (two stages per step, L-stable, one-step) or BDF2 (one
//! stage per step, a two-step method), behind one interface.

use super::bdf2::Bdf2;
use super::newton::Statistics;
use super::tr_bdf2::{Settings, StepFailure, TrBdf2};
use super::OdeSystem;
use nalgebra::allocator::Allocator;
use nalgebra::{DefaultAllocator, Dim, OVector};
use railfmu_fmi::state::{StateReader, StateWriter};

/// The integration method.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    TrBdf2,
    Bdf2,
}

impl Method {
    /// The names of the parameter's values.
    pub const NAMES: [&'static str; 2] = ["TR-BDF2", "BDF2"];

    pub fn parse(s: &str) -> Result<Self, String> {
        match s.trim() {
            x if x.eq_ignore_ascii_case("TR-BDF2") => Ok(Method::TrBdf2),
            x if x.eq_ignore_ascii_case("BDF2") => Ok(Method::Bdf2),
            other => Err(format!("solver.method '{other}' is not one of {}", Method::NAMES.join(", "))),
        }
    }
}

/// An implicit integrator of either method.
#[derive(Clone, Debug)]
pub enum Implicit<Dm: Dim>
where
    DefaultAllocator: Allocator<Dm> + Allocator<Dm, Dm>,
{
    TrBdf2(TrBdf2<Dm>),
    Bdf2(Bdf2<Dm>),
}

impl<Dm: Dim> Implicit<Dm>
where
    DefaultAllocator: Allocator<Dm> + Allocator<Dm, Dm>,
{
    pub fn new(method: Method, scale: OVector<f64, Dm>, h0: f64) -> Self {
        match method {
            Method::TrBdf2 => Implicit::TrBdf2(TrBdf2::new(scale, h0)),
            Method::Bdf2 => Implicit::Bdf2(Bdf2::new(scale, h0)),
        }
    }

    pub fn method(&self) -> Method {
        match self {
            Implicit::TrBdf2(_) => Method::TrBdf2,
            Implicit::Bdf2(_) => Method::Bdf2,
        }
    }

    pub fn statistics(&self) -> Statistics {
        match self {
            Implicit::TrBdf2(s) => s.statistics(),
            Implicit::Bdf2(s) => s.statistics(),
        }
    }

    /// The inputs changed: TR-BDF2 forgets f(x); BDF2 renews its slope and moves its
    /// history onto the new inputs' trajectory.
    pub fn inputs_changed(&mut self) {
        match self {
            Implicit::TrBdf2(s) => s.forget_derivative(),
            Implicit::Bdf2(s) => s.inputs_changed(),
        }
    }

    /// The caller moved the state: every memory of the trajectory goes.
    pub fn state_moved(&mut self) {
        match self {
            Implicit::TrBdf2(s) => s.forget_derivative(),
            Implicit::Bdf2(s) => s.restart(),
        }
    }

    /// The parameters changed: the Jacobian goes.
    pub fn forget_jacobian(&mut self) {
        match self {
            Implicit::TrBdf2(s) => s.forget_jacobian(),
            Implicit::Bdf2(s) => s.forget_jacobian(),
        }
    }

    /// Writes the method, then its memory.
    pub fn write(&self, w: &mut StateWriter) {
        match self {
            Implicit::TrBdf2(s) => {
                w.u32(0);
                s.write(w);
            }
            Implicit::Bdf2(s) => {
                w.u32(1);
                s.write(w);
            }
        }
    }

    /// Restores what [`Self::write`] wrote.
    pub fn read(scale: OVector<f64, Dm>, r: &mut StateReader) -> Result<Self, String> {
        match r.u32()? {
            0 => Ok(Implicit::TrBdf2(TrBdf2::read(scale, r)?)),
            1 => Ok(Implicit::Bdf2(Bdf2::read(scale, r)?)),
            k => Err(format!("the FMU state names integration method {k}, which does not exist")),
        }
    }

    /// Advances `x` from `t` by exactly `span` (see [`TrBdf2::advance`]).
    pub fn advance<S: OdeSystem<Dm>>(
        &mut self,
        sys: &S,
        x: &mut OVector<f64, Dm>,
        t: &mut f64,
        span: f64,
        settings: &Settings,
        check: impl Fn(&OVector<f64, Dm>) -> Result<(), String>,
    ) -> Result<(), StepFailure> {
        match self {
            Implicit::TrBdf2(s) => s.advance(sys, x, t, span, settings, check),
            Implicit::Bdf2(s) => s.advance(sys, x, t, span, settings, check),
        }
    }
}
