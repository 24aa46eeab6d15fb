//! Physical quantities, their SI units (as exponents of the SI base units, the way
//! FMI 2.0 `BaseUnit` states them) and the display units engineers read.

/// A display unit: `display = factor * value + offset`.
#[derive(Clone, Copy, Debug)]
pub struct DisplayUnit {
    pub name: &'static str,
    pub factor: f64,
    pub offset: f64,
}

/// An SI unit: exponents of kg, m, s, A, K, mol, cd, rad.
#[derive(Clone, Copy, Debug)]
pub struct Unit {
    pub name: &'static str,
    pub kg: i32,
    pub m: i32,
    pub s: i32,
    pub rad: i32,
    pub display: &'static [DisplayUnit],
}

const fn du(name: &'static str, factor: f64) -> DisplayUnit {
    DisplayUnit { name, factor, offset: 0.0 }
}

/// Quantities used by the models; each becomes a `SimpleType` of the same name.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Quantity {
    Length,
    Velocity,
    Acceleration,
    Angle,
    AngularVelocity,
    Mass,
    MomentOfInertia,
    Force,
    Torque,
    TranslationalStiffness,
    TranslationalDamping,
    Pressure,
    Time,
    /// Force per unit creepage (Kalker's creep coefficient f11, f22).
    CreepCoefficient,
    /// Moment per unit creepage, or force per unit spin (f23), N·m.
    CreepMomentCoefficient,
    /// Spin creepage, 1/m.
    Spin,
    /// Curvature of a track or a line, 1/m.
    Curvature,
    /// Coefficient c of an aerodynamic force c V², N·s²/m².
    AerodynamicCoefficient,
    /// Dimensionless ratio (conicity, Y/Q, creepage).
    Ratio,
    /// Mass per unit length of a wire, kg/m.
    MassPerLength,
    /// Bending stiffness E·I, N·m².
    BendingStiffness,
    /// A rate (Rayleigh's mass-proportional damping coefficient), 1/s.
    Rate,
}

impl Quantity {
    pub const ALL: [Quantity; 22] = [
        Quantity::Length,
        Quantity::Velocity,
        Quantity::Acceleration,
        Quantity::Angle,
        Quantity::AngularVelocity,
        Quantity::Mass,
        Quantity::MomentOfInertia,
        Quantity::Force,
        Quantity::Torque,
        Quantity::TranslationalStiffness,
        Quantity::TranslationalDamping,
        Quantity::Pressure,
        Quantity::Time,
        Quantity::CreepCoefficient,
        Quantity::CreepMomentCoefficient,
        Quantity::Spin,
        Quantity::Curvature,
        Quantity::AerodynamicCoefficient,
        Quantity::Ratio,
        Quantity::MassPerLength,
        Quantity::BendingStiffness,
        Quantity::Rate,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Quantity::Length => "Length",
            Quantity::Velocity => "Velocity",
            Quantity::Acceleration => "Acceleration",
            Quantity::Angle => "Angle",
            Quantity::AngularVelocity => "AngularVelocity",
            Quantity::Mass => "Mass",
            Quantity::MomentOfInertia => "MomentOfInertia",
            Quantity::Force => "Force",
            Quantity::Torque => "Torque",
            Quantity::TranslationalStiffness => "TranslationalStiffness",
            Quantity::TranslationalDamping => "TranslationalDamping",
            Quantity::Pressure => "Pressure",
            Quantity::Time => "Time",
            Quantity::CreepCoefficient => "CreepCoefficient",
            Quantity::CreepMomentCoefficient => "CreepMomentCoefficient",
            Quantity::Spin => "SpinCreepage",
            Quantity::Curvature => "Curvature",
            Quantity::AerodynamicCoefficient => "AerodynamicCoefficient",
            Quantity::Ratio => "Ratio",
            Quantity::MassPerLength => "MassPerLength",
            Quantity::BendingStiffness => "BendingStiffness",
            Quantity::Rate => "Rate",
        }
    }

    pub fn unit(self) -> Unit {
        fn u(name: &'static str, kg: i32, m: i32, s: i32, rad: i32, display: &'static [DisplayUnit]) -> Unit {
            Unit { name, kg, m, s, rad, display }
        }
        match self {
            Quantity::Length => u("m", 0, 1, 0, 0, const { &[du("mm", 1000.0), du("km", 0.001)] }),
            Quantity::Velocity => u("m/s", 0, 1, -1, 0, const { &[du("km/h", 3.6)] }),
            Quantity::Acceleration => u("m/s2", 0, 1, -2, 0, const { &[] }),
            Quantity::Angle => u("rad", 0, 0, 0, 1, const { &[du("mrad", 1000.0), du("deg", 180.0 / std::f64::consts::PI)] }),
            Quantity::AngularVelocity => u("rad/s", 0, 0, -1, 1, const { &[du("rpm", 30.0 / std::f64::consts::PI)] }),
            Quantity::Mass => u("kg", 1, 0, 0, 0, const { &[du("t", 0.001)] }),
            Quantity::MomentOfInertia => u("kg.m2", 1, 2, 0, 0, const { &[] }),
            Quantity::Force => u("N", 1, 1, -2, 0, const { &[du("kN", 0.001)] }),
            Quantity::Torque => u("N.m", 1, 2, -2, 0, const { &[du("kN.m", 0.001)] }),
            Quantity::TranslationalStiffness => u("N/m", 1, 0, -2, 0, const { &[du("kN/mm", 1e-6), du("MN/m", 1e-6)] }),
            Quantity::TranslationalDamping => u("N.s/m", 1, 0, -1, 0, const { &[du("kN.s/m", 0.001)] }),
            Quantity::Pressure => u("Pa", 1, -1, -2, 0, const { &[du("MPa", 1e-6), du("GPa", 1e-9)] }),
            Quantity::Time => u("s", 0, 0, 1, 0, const { &[du("ms", 1000.0)] }),
            Quantity::CreepCoefficient => u("N", 1, 1, -2, 0, const { &[du("MN", 1e-6)] }),
            Quantity::CreepMomentCoefficient => u("N.m", 1, 2, -2, 0, const { &[du("kN.m", 0.001)] }),
            Quantity::Spin => u("1/m", 0, -1, 0, 0, const { &[] }),
            Quantity::Curvature => u("1/m", 0, -1, 0, 0, const { &[du("1/km", 1000.0)] }),
            // N·s²/m² = kg/m in base units; named as the force law reads.
            Quantity::AerodynamicCoefficient => u("N.s2/m2", 1, -1, 0, 0, const { &[] }),
            Quantity::Ratio => u("1", 0, 0, 0, 0, const { &[du("%", 100.0)] }),
            Quantity::MassPerLength => u("kg/m", 1, -1, 0, 0, const { &[] }),
            Quantity::BendingStiffness => u("N.m2", 1, 3, -2, 0, const { &[] }),
            Quantity::Rate => u("1/s", 0, 0, -1, 0, const { &[] }),
        }
    }

    /// The display unit shown by default (the first one), if any.
    pub fn display_unit(self) -> Option<&'static str> {
        match self {
            // Angles and ratios read best in their own unit by default.
            Quantity::Angle | Quantity::Ratio | Quantity::AngularVelocity | Quantity::Time => None,
            Quantity::Mass | Quantity::MomentOfInertia => None,
            Quantity::MassPerLength | Quantity::BendingStiffness | Quantity::Rate => None,
            Quantity::Curvature | Quantity::AerodynamicCoefficient => None,
            q => q.unit().display.first().map(|d| d.name),
        }
    }
}
