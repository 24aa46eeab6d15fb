//! A selectable creep-force law over one contact patch.
//!
//! Conventions for every law: the contact frame has x along the rolling direction, y
//! across it and z along the contact normal; creepages as in [`Creepage`] (ξx, ξy
//! dimensionless, spin φ [1/m]); the result is the tangential force [N] and spin moment
//! [N·m] that the rail exerts on the wheel, so that for small creepages all laws give
//! Kalker's linear law Fx = −f11 ξx, Fy = −f22 ξy − f23 φ.

use super::fastsim::{fastsim_with, FastsimParams};
use super::polach::{polach_with, PolachParams};
use super::{shen_hedrick_elkins, CreepForce, Creepage, KalkerCoefficients, KalkerLinear};
use std::fmt;
use std::str::FromStr;

/// The contact patch and the materials' data that the laws need.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Patch {
    /// Semi-axis along the rolling direction [m].
    pub a: f64,
    /// Semi-axis across the rolling direction [m].
    pub b: f64,
    /// Normal force [N].
    pub normal_force: f64,
    /// Friction coefficient (static μ0 for Polach's falling friction).
    pub mu: f64,
    /// Combined shear modulus G [Pa].
    pub shear_modulus: f64,
    /// Combined Poisson's ratio ν.
    pub poisson: f64,
    /// Rolling speed V [m/s] (Polach's slip velocity w = V sC).
    pub speed: f64,
}

impl Patch {
    /// Kalker's C11, C22, C23, C33 of the patch.
    pub fn coefficients(&self) -> KalkerCoefficients {
        KalkerCoefficients::new(self.a, self.b, self.poisson)
    }

    /// Kalker's linear law of the patch (no reduction factor).
    pub fn linear(&self) -> KalkerLinear {
        KalkerLinear::new(self.a, self.b, self.shear_modulus, self.poisson, 1.0)
    }
}

/// The creep-force laws.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Law {
    /// Kalker's linear theory, unbounded (Kalker 1967).
    Linear,
    /// Kalker's linear forces saturated at μN by Shen, Hedrick & Elkins (1983).
    ShenHedrickElkins,
    /// Polach (1999, 2005).
    Polach(PolachParams),
    /// Kalker's FASTSIM (1982).
    Fastsim(FastsimParams),
}

/// The names [`Law::parse`] accepts, in the order of [`Law`].
pub const LAW_NAMES: [&str; 4] = ["linear", "she", "polach", "fastsim"];

/// A name that is not one of [`LAW_NAMES`].
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct UnknownLaw(pub String);

impl fmt::Display for UnknownLaw {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "unknown creep force law '{}': expected one of {}", self.0, LAW_NAMES.join(", "))
    }
}

impl std::error::Error for UnknownLaw {}

impl Law {
    /// The law of a name (ASCII case and surrounding blanks ignored), with default
    /// parameters: Polach 1999 (kA = kS = 1, constant friction), FASTSIM 20 × 20 with
    /// Kalker's weighted flexibility.
    pub fn parse(name: &str) -> Result<Law, UnknownLaw> {
        match name.trim().to_ascii_lowercase().as_str() {
            "linear" => Ok(Law::Linear),
            "she" => Ok(Law::ShenHedrickElkins),
            "polach" => Ok(Law::Polach(PolachParams::default())),
            "fastsim" => Ok(Law::Fastsim(FastsimParams::default())),
            _ => Err(UnknownLaw(name.to_string())),
        }
    }

    /// The name [`Law::parse`] reads back.
    pub fn name(&self) -> &'static str {
        match self {
            Law::Linear => LAW_NAMES[0],
            Law::ShenHedrickElkins => LAW_NAMES[1],
            Law::Polach(_) => LAW_NAMES[2],
            Law::Fastsim(_) => LAW_NAMES[3],
        }
    }

    /// The force and spin moment of the rail on the wheel at this patch and creepage.
    pub fn forces(&self, patch: &Patch, creepage: &Creepage) -> CreepForce {
        self.forces_with(patch, &patch.coefficients(), creepage)
    }

    /// As [`Law::forces`] with Kalker's coefficients of the patch given: they depend
    /// on a/b and ν only, which stay fixed while a Hertz ellipse grows with the load
    /// (a, b ∝ N^(1/3)), so a caller iterating on the load computes them once.
    pub fn forces_with(&self, patch: &Patch, k: &KalkerCoefficients, creepage: &Creepage) -> CreepForce {
        let k = *k;
        match self {
            Law::Linear => linear_of(patch, &k).forces(creepage),
            Law::ShenHedrickElkins => shen_hedrick_elkins(linear_of(patch, &k).forces(creepage), patch.mu * patch.normal_force.max(0.0)),
            Law::Polach(p) => polach_with(patch, &k, creepage, p),
            Law::Fastsim(p) => fastsim_with(patch, &k, creepage, p, None).force,
        }
    }
}

fn linear_of(p: &Patch, k: &KalkerCoefficients) -> KalkerLinear {
    let g = p.shear_modulus;
    let ab = p.a * p.b;
    KalkerLinear { f11: g * ab * k.c11, f22: g * ab * k.c22, f23: g * ab * ab.sqrt() * k.c23, f33: g * ab * ab * k.c33 }
}

impl FromStr for Law {
    type Err = UnknownLaw;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Law::parse(s)
    }
}

impl fmt::Display for Law {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::creep::fastsim::fastsim;
    use crate::creep::polach::polach;

    fn patch() -> Patch {
        Patch { a: 0.006, b: 0.0045, normal_force: 9.0e4, mu: 0.3, shear_modulus: 8.0e10, poisson: 0.28, speed: 30.0 }
    }

    #[test]
    fn parse_names() {
        for name in LAW_NAMES {
            let law = Law::parse(name).unwrap();
            assert_eq!(law.name(), name);
            assert_eq!(law.to_string().parse::<Law>().unwrap(), law);
        }
        assert_eq!(Law::parse(" Polach ").unwrap(), Law::Polach(PolachParams::default()));
        let e = Law::parse("kalker").unwrap_err();
        assert_eq!(e.to_string(), "unknown creep force law 'kalker': expected one of linear, she, polach, fastsim");
    }

    #[test]
    fn dispatch() {
        let p = patch();
        let c = Creepage { x: 2e-3, y: -1e-3, spin: 0.3 };
        let lin = p.linear().forces(&c);
        assert_eq!(Law::Linear.forces(&p, &c), lin);
        // SHE is the existing saturation of the linear forces, unchanged.
        assert_eq!(Law::ShenHedrickElkins.forces(&p, &c), shen_hedrick_elkins(lin, p.mu * p.normal_force));
        let pp = PolachParams::default();
        assert_eq!(Law::Polach(pp).forces(&p, &c), polach(&p, &c, &pp));
        let fp = FastsimParams::default();
        assert_eq!(Law::Fastsim(fp).forces(&p, &c), fastsim(&p, &c, &fp, None).force);
    }

    #[test]
    fn every_law_starts_linear_and_the_bounded_ones_saturate() {
        let p = patch();
        let small = Creepage { x: 1e-6, y: 0.0, spin: 0.0 };
        let lin = p.linear().forces(&small).fx;
        let mu_n = p.mu * p.normal_force;
        for name in LAW_NAMES {
            let law = Law::parse(name).unwrap();
            let f = law.forces(&p, &small).fx;
            assert!((f - lin).abs() < 0.05 * lin.abs(), "{name}: {f} vs {lin}");
            if law != Law::Linear {
                let big = law.forces(&p, &Creepage { x: 0.2, y: 0.0, spin: 0.0 });
                assert!((big.fx.hypot(big.fy) - mu_n).abs() < 0.01 * mu_n, "{name}: {big:?}");
            }
        }
    }

    #[test]
    fn unloaded_patch_gives_no_force() {
        // Hertz gives a = b = 0 without load; no law may panic or return NaN.
        let p = Patch { a: 0.0, b: 0.0, normal_force: 0.0, ..patch() };
        let c = Creepage { x: 1e-3, y: -1e-3, spin: 0.1 };
        for name in LAW_NAMES {
            assert_eq!(Law::parse(name).unwrap().forces(&p, &c), CreepForce::default(), "{name}");
        }
    }
}
