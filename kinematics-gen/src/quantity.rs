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
}

impl Quantity {
    /// Every quantity, in the order of the runtime API.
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
        }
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
        }
    }

    /// Whether the method can hit the singularity and returns a `Result`.
    pub fn is_fallible(self) -> bool {
        matches!(
            self,
            Quantity::RatesFromOmegaBody | Quantity::RatesFromOmegaBase
        )
    }

    /// The outputs as one shared DAG, with their root nodes.
    pub fn dag(self, k: &Kinematics) -> (Dag, Vec<crate::cse::Id>) {
        let mut dag = Dag::default();
        let roots = self.outputs(k).iter().map(|p| dag.poly(p)).collect();
        (dag, roots)
    }

    /// The operation count of the emitted code, after sharing.
    pub fn op_count(self, k: &Kinematics) -> OpCount {
        let (dag, roots) = self.dag(k);
        dag.count(&roots)
    }
}
