//! The quantities a sequence provides, named as the runtime methods that
//! compute them, each with its [`Shape`]: what its outputs are and what they
//! are called, independent of any notation. Emitters and statistics iterate
//! over these lists and match on the shape, so every quantity is generated,
//! printed and counted the same way, and adding one is a change here plus
//! one arm per printer, which the compiler asks for.

use crate::cse::{Dag, OpCount};
use crate::derivation::Kinematics;
use crate::poly::Poly;
use crate::poly::Var;
use kinematics_spec::Frame;

/// What a quantity's outputs are: the arrangement and the names of its
/// entries. Each printer spells the names in its own notation.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Shape {
    /// Three components; component k (0-based) is the symbol
    /// `component.var(k)`, e.g. Ω2 for the base components of ω.
    Vector(Component),
    /// One 3×3 matrix, outputs row-major.
    Matrix(Matrix),
    /// The Euler parameters q0, q1, q2, q3 (scalar first).
    Quaternion,
    /// The three 3×3 matrices ∂M/∂θ1, ∂M/∂θ2, ∂M/∂θ3 of matrix M, each
    /// row-major, one after the other.
    Partials(Matrix),
}

/// The entries of a vector quantity.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Component {
    /// ω along body axes (ωk) or base axes (Ωk).
    Omega(Frame),
    /// The angle rates θ̇k.
    Rate,
    /// ω̇ along body axes (ω̇k) or base axes (Ω̇k).
    OmegaDot(Frame),
    /// The angle accelerations θ̈k.
    Accel,
}

impl Component {
    /// The symbol of component `k` (0-based), the one the engine writes for
    /// the same quantity when it is an input.
    pub fn var(self, k: u8) -> Var {
        match self {
            Component::Omega(Frame::Body) => Var::Omega(k),
            Component::Omega(Frame::Space) => Var::OmegaBase(k),
            Component::Rate => Var::Rate(k),
            Component::OmegaDot(Frame::Body) => Var::OmegaDot(k),
            Component::OmegaDot(Frame::Space) => Var::OmegaDotBase(k),
            Component::Accel => Var::Accel(k),
        }
    }
}

/// The matrices the quantities are or differentiate. `Frame::Space` stands
/// for the base frame here.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Matrix {
    /// Kamman's `[R]`: body components = `[R]` · base components.
    BaseToBody,
    /// `[R]ᵀ`: base components = `[R]ᵀ` · body components.
    BodyToBase,
    /// `W` with ω along body (or base) axes = `W` θ̇.
    OmegaMap(Frame),
    /// `d[R]ᵀ/dt`.
    BodyToBaseDot,
}

impl Shape {
    /// The number of outputs: 3, 9, 4 or 27.
    pub fn size(self) -> usize {
        match self {
            Shape::Vector(_) => 3,
            Shape::Matrix(_) => 9,
            Shape::Quaternion => 4,
            Shape::Partials(_) => 27,
        }
    }

    /// The dimensions of the outputs as an array: `[3]`, `[3, 3]`, `[4]` or
    /// `[3, 3, 3]`.
    pub fn dims(self) -> &'static [usize] {
        match self {
            Shape::Vector(_) => &[3],
            Shape::Matrix(_) => &[3, 3],
            Shape::Quaternion => &[4],
            Shape::Partials(_) => &[3, 3, 3],
        }
    }
}

/// One generated method of a sequence type.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Quantity {
    /// `base_to_body(&angles) -> Matrix3<T>`.
    BaseToBody,
    /// `body_to_base(&angles) -> Rotation3<T>`.
    BodyToBase,
    /// `omega_map_body(&angles) -> Matrix3<T>`.
    OmegaMapBody,
    /// `omega_map_base(&angles) -> Matrix3<T>`.
    OmegaMapBase,
    /// `omega_body(&angles, &rates) -> Vector3<T>`.
    OmegaBody,
    /// `omega_base(&angles, &rates) -> Vector3<T>`.
    OmegaBase,
    /// `rates_from_omega_body(&angles, &omega) -> Result<Vector3<T>, Singularity>`.
    RatesFromOmegaBody,
    /// `rates_from_omega_base(&angles, &omega) -> Result<Vector3<T>, Singularity>`.
    RatesFromOmegaBase,
    /// `omega_dot_body(&angles, &rates, &accels) -> Vector3<T>`.
    OmegaDotBody,
    /// `omega_dot_base(&angles, &rates, &accels) -> Vector3<T>`.
    OmegaDotBase,
    /// `quaternion(&angles) -> UnitQuaternion<T>`, from half angles.
    Quaternion,
    /// `body_to_base_dot(&angles, &rates) -> Matrix3<T>`.
    BodyToBaseDot,
    /// `body_to_base_partials(&angles) -> [Matrix3<T>; 3]`.
    BodyToBasePartials,
    /// `accels_from_omega_dot_body(&angles, &rates, &omega_dot) -> Result<Vector3<T>, Singularity>`.
    AccelsFromOmegaDotBody,
    /// `accels_from_omega_dot_base(&angles, &rates, &omega_dot) -> Result<Vector3<T>, Singularity>`.
    AccelsFromOmegaDotBase,
}

impl Quantity {
    /// Every generated method: [`Quantity::MAPS`] then
    /// [`Quantity::SUPPLEMENTARY`].
    pub const ALL: [Quantity; 15] = {
        let mut all = [Quantity::BaseToBody; 15];
        let mut i = 0;
        while i < 15 {
            all[i] = if i < 10 {
                Quantity::MAPS[i]
            } else {
                Quantity::SUPPLEMENTARY[i - 10]
            };
            i += 1;
        }
        all
    };

    /// The kinematic maps, in the order of the runtime API: what the output
    /// formats print by default.
    pub const MAPS: [Quantity; 10] = [
        Quantity::BaseToBody,
        Quantity::BodyToBase,
        Quantity::OmegaMapBody,
        Quantity::OmegaMapBase,
        Quantity::OmegaBody,
        Quantity::OmegaBase,
        Quantity::RatesFromOmegaBody,
        Quantity::RatesFromOmegaBase,
        Quantity::OmegaDotBody,
        Quantity::OmegaDotBase,
    ];

    /// The closed forms beyond the kinematic maps: the Euler parameters, the
    /// matrix rate and Jacobians, and the second-order inverse maps. The text
    /// table prints them after the angle-recovery recipe
    /// (`--quantity supplementary`).
    pub const SUPPLEMENTARY: [Quantity; 5] = [
        Quantity::Quaternion,
        Quantity::BodyToBaseDot,
        Quantity::BodyToBasePartials,
        Quantity::AccelsFromOmegaDotBody,
        Quantity::AccelsFromOmegaDotBase,
    ];

    /// What the outputs are and what they are called.
    pub fn shape(self) -> Shape {
        match self {
            Quantity::BaseToBody => Shape::Matrix(Matrix::BaseToBody),
            Quantity::BodyToBase => Shape::Matrix(Matrix::BodyToBase),
            Quantity::OmegaMapBody => Shape::Matrix(Matrix::OmegaMap(Frame::Body)),
            Quantity::OmegaMapBase => Shape::Matrix(Matrix::OmegaMap(Frame::Space)),
            Quantity::OmegaBody => Shape::Vector(Component::Omega(Frame::Body)),
            Quantity::OmegaBase => Shape::Vector(Component::Omega(Frame::Space)),
            Quantity::RatesFromOmegaBody | Quantity::RatesFromOmegaBase => {
                Shape::Vector(Component::Rate)
            }
            Quantity::OmegaDotBody => Shape::Vector(Component::OmegaDot(Frame::Body)),
            Quantity::OmegaDotBase => Shape::Vector(Component::OmegaDot(Frame::Space)),
            Quantity::Quaternion => Shape::Quaternion,
            Quantity::BodyToBaseDot => Shape::Matrix(Matrix::BodyToBaseDot),
            Quantity::BodyToBasePartials => Shape::Partials(Matrix::BodyToBase),
            Quantity::AccelsFromOmegaDotBody | Quantity::AccelsFromOmegaDotBase => {
                Shape::Vector(Component::Accel)
            }
        }
    }

    /// The method name, e.g. `"rates_from_omega_body"`.
    pub fn name(self) -> &'static str {
        match self {
            Quantity::BaseToBody => "base_to_body",
            Quantity::BodyToBase => "body_to_base",
            Quantity::OmegaMapBody => "omega_map_body",
            Quantity::OmegaMapBase => "omega_map_base",
            Quantity::OmegaBody => "omega_body",
            Quantity::OmegaBase => "omega_base",
            Quantity::RatesFromOmegaBody => "rates_from_omega_body",
            Quantity::RatesFromOmegaBase => "rates_from_omega_base",
            Quantity::OmegaDotBody => "omega_dot_body",
            Quantity::OmegaDotBase => "omega_dot_base",
            Quantity::Quaternion => "quaternion",
            Quantity::BodyToBaseDot => "body_to_base_dot",
            Quantity::BodyToBasePartials => "body_to_base_partials",
            Quantity::AccelsFromOmegaDotBody => "accels_from_omega_dot_body",
            Quantity::AccelsFromOmegaDotBase => "accels_from_omega_dot_base",
        }
    }

    /// The symbol the tables write a matrix quantity with: `[R]`, `[R]ᵀ`,
    /// `W_body` or `W_base`; `None` for the others, whose entries carry
    /// their own symbols (see [`Shape`]).
    pub fn symbol(self) -> Option<&'static str> {
        match self {
            Quantity::BaseToBody => Some("[R]"),
            Quantity::BodyToBase => Some("[R]ᵀ"),
            Quantity::OmegaMapBody => Some("W_body"),
            Quantity::OmegaMapBase => Some("W_base"),
            Quantity::OmegaBody
            | Quantity::OmegaBase
            | Quantity::RatesFromOmegaBody
            | Quantity::RatesFromOmegaBase
            | Quantity::OmegaDotBody
            | Quantity::OmegaDotBase
            | Quantity::Quaternion
            | Quantity::BodyToBaseDot
            | Quantity::BodyToBasePartials
            | Quantity::AccelsFromOmegaDotBody
            | Quantity::AccelsFromOmegaDotBase => None,
        }
    }

    /// What the quantity gives, in plain text with the tables' symbols
    /// (ωk along body axes, Ωk along base axes): the label every printer
    /// heads its section with, after the name and symbol.
    pub fn meaning(self) -> &'static str {
        match self {
            Quantity::BaseToBody => "body components = [R] · base components",
            Quantity::BodyToBase => "base components = [R]ᵀ · body components",
            Quantity::OmegaMapBody => "ω along body axes = W_body θ̇",
            Quantity::OmegaMapBase => "ω along base axes = W_base θ̇",
            Quantity::OmegaBody => "ω along body axes (ωk)",
            Quantity::OmegaBase => "ω along base axes (Ωk)",
            Quantity::RatesFromOmegaBody => "θ̇ from ωk along body axes",
            Quantity::RatesFromOmegaBase => "θ̇ from Ωk along base axes",
            Quantity::OmegaDotBody => "ω̇ along body axes (ω̇k)",
            Quantity::OmegaDotBase => "ω̇ along base axes (Ω̇k)",
            Quantity::Quaternion => {
                "Euler parameters of [R]ᵀ (here Sk = sin(θk/2), Ck = cos(θk/2))"
            }
            Quantity::BodyToBaseDot => "d[R]ᵀ/dt",
            Quantity::BodyToBasePartials => "∂[R]ᵀ/∂θk",
            Quantity::AccelsFromOmegaDotBody => "θ̈ from θ̇ and ω̇k along body axes",
            Quantity::AccelsFromOmegaDotBase => "θ̈ from θ̇ and Ω̇k along base axes",
        }
    }

    /// The section heading of the tables: name, symbol and meaning, e.g.
    /// `"base_to_body [R], body components = [R] · base components"`.
    pub fn heading(self) -> String {
        match self.symbol() {
            Some(symbol) => format!("{} {symbol}, {}", self.name(), self.meaning()),
            None => format!("{}, {}", self.name(), self.meaning()),
        }
    }

    /// The input arrays the method reads, in parameter order.
    pub fn inputs(self) -> &'static [&'static str] {
        match self {
            Quantity::BaseToBody
            | Quantity::BodyToBase
            | Quantity::OmegaMapBody
            | Quantity::OmegaMapBase
            | Quantity::Quaternion
            | Quantity::BodyToBasePartials => &["angles"],
            Quantity::OmegaBody | Quantity::OmegaBase | Quantity::BodyToBaseDot => {
                &["angles", "rates"]
            }
            Quantity::RatesFromOmegaBody | Quantity::RatesFromOmegaBase => &["angles", "omega"],
            Quantity::OmegaDotBody | Quantity::OmegaDotBase => &["angles", "rates", "accels"],
            Quantity::AccelsFromOmegaDotBody | Quantity::AccelsFromOmegaDotBase => {
                &["angles", "rates", "omega_dot"]
            }
        }
    }

    /// Whether `Sk`, `Ck` stand for the sine and cosine of half the angle.
    pub fn half_angles(self) -> bool {
        self == Quantity::Quaternion
    }

    /// The output expressions, row-major for matrices.
    pub fn outputs(self, k: &Kinematics) -> Vec<Poly> {
        let flat = |m: &[[Poly; 3]; 3]| m.iter().flatten().cloned().collect();
        match self {
            Quantity::BaseToBody => flat(&k.base_to_body),
            Quantity::BodyToBase => flat(&k.body_to_base()),
            Quantity::OmegaMapBody => flat(&k.omega_map_body),
            Quantity::OmegaMapBase => flat(&k.omega_map_base),
            Quantity::OmegaBody => k.omega_body.to_vec(),
            Quantity::OmegaBase => k.omega_base.to_vec(),
            Quantity::RatesFromOmegaBody => k.rates_from_omega_body.to_vec(),
            Quantity::RatesFromOmegaBase => k.rates_from_omega_base.to_vec(),
            Quantity::OmegaDotBody => k.omega_dot_body.to_vec(),
            Quantity::OmegaDotBase => k.omega_dot_base.to_vec(),
            Quantity::Quaternion => k.quaternion.to_vec(),
            Quantity::BodyToBaseDot => flat(&k.body_to_base_dot),
            Quantity::BodyToBasePartials => k.body_to_base_partials.iter().flat_map(flat).collect(),
            Quantity::AccelsFromOmegaDotBody => k.accels_from_omega_dot_body.to_vec(),
            Quantity::AccelsFromOmegaDotBase => k.accels_from_omega_dot_base.to_vec(),
        }
    }

    /// Whether the method can hit the singularity and returns a `Result`.
    pub fn is_fallible(self) -> bool {
        matches!(
            self,
            Quantity::RatesFromOmegaBody
                | Quantity::RatesFromOmegaBase
                | Quantity::AccelsFromOmegaDotBody
                | Quantity::AccelsFromOmegaDotBase
        )
    }

    /// The outputs as one shared DAG, with their root nodes.
    pub(crate) fn dag(self, k: &Kinematics) -> (Dag, Vec<crate::cse::Id>) {
        Dag::shared(&self.outputs(k))
    }

    /// The operation count of the emitted code, after sharing.
    pub fn op_count(self, k: &Kinematics) -> OpCount {
        let (dag, roots) = self.dag(k);
        dag.count(&roots)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::derivation::derive;
    use kinematics_spec::Spec;

    /// The cost of every quantity summed over the 24 sequences (arithmetic
    /// and divisions, after sharing): pinned, so a change to factoring or
    /// sharing shows here, for every sequence and not only the snapshotted
    /// body 3-2-1. These are regression pins; `tests/tests/generated.rs`
    /// holds the kinematic maps against SymPy's counts, and the numeric tests
    /// check what the code computes.
    #[test]
    fn totals_over_the_24_sequences() {
        let ks: Vec<Kinematics> = Spec::all().map(|s| derive(&s)).collect();
        let total = |q: Quantity| -> usize {
            ks.iter()
                .map(|k| {
                    let n = q.op_count(k);
                    n.arithmetic() + n.div
                })
                .sum()
        };
        let got: Vec<(&str, usize)> = Quantity::ALL
            .into_iter()
            .map(|q| (q.name(), total(q)))
            .collect();
        assert_eq!(
            got,
            [
                ("base_to_body", 426),
                ("body_to_base", 426),
                ("omega_map_body", 78),
                ("omega_map_base", 78),
                ("omega_body", 216),
                ("omega_base", 216),
                ("rates_from_omega_body", 246),
                ("rates_from_omega_base", 246),
                ("omega_dot_body", 444),
                ("omega_dot_base", 444),
                ("quaternion", 336),
                ("body_to_base_dot", 1122),
                ("body_to_base_partials", 804),
                ("accels_from_omega_dot_body", 555),
                ("accels_from_omega_dot_base", 555),
            ]
        );
    }

    #[test]
    fn every_shape_fits_its_outputs() {
        let ks: Vec<Kinematics> = Spec::all().map(|s| derive(&s)).collect();
        for k in &ks {
            for q in Quantity::ALL {
                assert_eq!(q.outputs(k).len(), q.shape().size(), "{q:?}");
                assert_eq!(q.shape().dims().iter().product::<usize>(), q.shape().size());
            }
        }
        let mut names: Vec<&str> = Quantity::ALL.iter().map(|q| q.name()).collect();
        names.sort();
        names.dedup();
        assert_eq!(names.len(), 15);
        assert_eq!(
            [
                Quantity::MAPS.as_slice(),
                Quantity::SUPPLEMENTARY.as_slice()
            ]
            .concat(),
            Quantity::ALL
        );
    }

    #[test]
    fn components_name_their_frame() {
        let vars = |q: Quantity| match q.shape() {
            Shape::Vector(c) => [0, 1, 2].map(|k| c.var(k)),
            other => panic!("{q:?} is {other:?}"),
        };
        assert_eq!(vars(Quantity::OmegaBody)[1], Var::Omega(1));
        assert_eq!(vars(Quantity::OmegaBase)[1], Var::OmegaBase(1));
        assert_eq!(vars(Quantity::OmegaDotBase)[2], Var::OmegaDotBase(2));
        assert_eq!(vars(Quantity::RatesFromOmegaBase)[0], Var::Rate(0));
        assert_eq!(vars(Quantity::AccelsFromOmegaDotBody)[0], Var::Accel(0));
    }
}
