//! The quantities a sequence provides, named as the runtime methods that
//! compute them. Emitters and statistics iterate over this list, so every
//! quantity is generated, printed and counted the same way.

use crate::cse::{Dag, OpCount};
use crate::{Kinematics, Poly};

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
    /// The kinematic maps, in the order of the runtime API: what every output
    /// format prints.
    pub const ALL: [Quantity; 10] = [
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

    /// The closed forms of the orientation toolkit, which the Rust printer
    /// generates and the text table shows after the kinematic maps.
    pub const TOOLKIT: [Quantity; 5] = [
        Quantity::Quaternion,
        Quantity::BodyToBaseDot,
        Quantity::BodyToBasePartials,
        Quantity::AccelsFromOmegaDotBody,
        Quantity::AccelsFromOmegaDotBase,
    ];

    /// [`Quantity::ALL`] then [`Quantity::TOOLKIT`]: every generated method.
    pub fn generated() -> impl Iterator<Item = Quantity> {
        Quantity::ALL.into_iter().chain(Quantity::TOOLKIT)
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
            Quantity::RatesFromOmegaBody => k.rates_body.to_vec(),
            Quantity::RatesFromOmegaBase => k.rates_base.to_vec(),
            Quantity::OmegaDotBody => k.omega_dot_body.to_vec(),
            Quantity::OmegaDotBase => k.omega_dot_base.to_vec(),
            Quantity::Quaternion => k.quaternion.to_vec(),
            Quantity::BodyToBaseDot => flat(&k.body_to_base_dot),
            Quantity::BodyToBasePartials => k.body_to_base_partials.iter().flat_map(flat).collect(),
            Quantity::AccelsFromOmegaDotBody => k.accels_body.to_vec(),
            Quantity::AccelsFromOmegaDotBase => k.accels_base.to_vec(),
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
    pub fn dag(self, k: &Kinematics) -> (Dag, Vec<crate::cse::Id>) {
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
    use crate::Sequence;

    /// The cost of every quantity summed over the 24 sequences (arithmetic
    /// and divisions, after sharing): pinned, so a change to factoring or
    /// sharing shows here, for every sequence and not only the snapshotted
    /// body 3-2-1. These are regression pins; `tests/tests/generated.rs`
    /// holds the kinematic maps against SymPy's counts, and the numeric tests
    /// check what the code computes.
    #[test]
    fn totals_over_the_24_sequences() {
        let ks: Vec<Kinematics> = Sequence::all().map(|s| s.derive()).collect();
        let total = |q: Quantity| -> usize {
            ks.iter()
                .map(|k| {
                    let n = q.op_count(k);
                    n.arithmetic() + n.div
                })
                .sum()
        };
        let got: Vec<(&str, usize)> = Quantity::generated()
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
}
