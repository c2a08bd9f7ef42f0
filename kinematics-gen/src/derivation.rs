//! The derivation: every quantity of a sequence from its simple rotations,
//! exact and simplified, held in [`Kinematics`].

use crate::cse::{Dag, Id, OpCount};
use crate::poly::{self, Index, Poly, PolyMatrix, PolyVector, Var};
use crate::{diff, inverse, model, recipe, simplify};
use kinematics_spec::{Along, Quantity, Spec};

/// Every quantity of one sequence, exact and simplified.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Kinematics {
    /// The sequence these formulas belong to.
    pub sequence: Spec,
    /// Kamman's `[R]`: body components = `[R]` · base components.
    pub base_to_body: PolyMatrix,
    /// `W_body` with `ω_body = W_body θ̇`.
    pub omega_map_body: PolyMatrix,
    /// `W_base` with `ω_base = W_base θ̇`.
    pub omega_map_base: PolyMatrix,
    /// ω along body axes, in θ and θ̇.
    pub omega_body: PolyVector,
    /// ω along base axes, in θ and θ̇.
    pub omega_base: PolyVector,
    /// `W_body⁻¹`; its entries divide by the singular factor.
    pub rates_map_body: PolyMatrix,
    /// `W_base⁻¹`.
    pub rates_map_base: PolyMatrix,
    /// θ̇ in θ and the body components ωk.
    pub rates_from_omega_body: PolyVector,
    /// θ̇ in θ and the base components Ωk.
    pub rates_from_omega_base: PolyVector,
    /// dω_body/dt in θ, θ̇, θ̈ (the body-frame and base-frame derivatives of ω
    /// coincide, so this is also the angular acceleration in body components).
    pub omega_dot_body: PolyVector,
    /// dω_base/dt in θ, θ̇, θ̈: the angular acceleration in base components.
    pub omega_dot_base: PolyVector,
    /// The Euler parameters `(q0, q1, q2, q3)` of `[R]ᵀ`, in the half-angle
    /// symbols [`Var::HalfSin`] and [`Var::HalfCos`].
    pub quaternion: [Poly; 4],
    /// `d/dt [R]ᵀ` in θ and θ̇.
    pub body_to_base_dot: PolyMatrix,
    /// `∂[R]ᵀ/∂θk`, k = 1, 2, 3.
    pub body_to_base_partials: [PolyMatrix; 3],
    /// θ̈ from θ, θ̇ and the body components ω̇k.
    pub accels_from_omega_dot_body: PolyVector,
    /// θ̈ from θ, θ̇ and the base components Ω̇k.
    pub accels_from_omega_dot_base: PolyVector,
    /// Which entries of `[R]` give each angle back.
    pub(crate) angle_recipe: recipe::Recipe,
}

/// Derives every quantity of a sequence: the matrix from simple rotations, ω
/// from `[ω×] = −Ṙ Rᵀ`, the rate maps by exact inversion, ω̇ by exact time
/// differentiation, the Euler parameters from half-angle quaternions, the
/// matrix rate and Jacobians by differentiation, θ̈ from ω̇ through the rate
/// maps, and the recipe that reads the angles back from `[R]`; each
/// simplified.
pub fn derive(spec: &Spec) -> Kinematics {
    let r = model::base_to_body(spec);
    let omega_body = model::omega_body(&r);
    let omega_base = model::omega_base(&r, &omega_body);
    let omega_map_body = model::omega_map(&omega_body);
    let omega_map_base = model::omega_map(&omega_base);
    // The inverse finds the factor it divides by in the determinant; the
    // spec states it from the symmetry rule. They must agree.
    let invert = |w: &PolyMatrix| {
        let (inverse, factor) = inverse::invert(w).unwrap_or_else(|| {
            panic!("the omega map of {spec} has a determinant other than ±sin θ2 or ±cos θ2")
        });
        assert_eq!(
            factor,
            spec.singular_factor(),
            "the omega map of {spec} divides by another factor than its spec says"
        );
        inverse
    };
    let rates_map_body = invert(&omega_map_body);
    let rates_map_base = invert(&omega_map_base);
    let rates = |m: &PolyMatrix, input: fn(Index) -> Var| {
        poly::matvec(m, &poly::symbols(input)).map(|e| simplify::simplify(&e))
    };
    let omega_dot = |w: &PolyVector| {
        w.clone()
            .map(|e| simplify::simplify(&diff::time_derivative(&e)))
    };
    let omega_dot_body = omega_dot(&omega_body);
    let omega_dot_base = omega_dot(&omega_base);
    Kinematics {
        sequence: *spec,
        rates_from_omega_body: rates(&rates_map_body, |k| Var::Omega(Along::Body, k)),
        rates_from_omega_base: rates(&rates_map_base, |k| Var::Omega(Along::Base, k)),
        accels_from_omega_dot_body: model::accels_from_omega_dot(
            &rates_map_body,
            &omega_dot_body,
            Along::Body,
        ),
        accels_from_omega_dot_base: model::accels_from_omega_dot(
            &rates_map_base,
            &omega_dot_base,
            Along::Base,
        ),
        omega_dot_body,
        omega_dot_base,
        quaternion: model::euler_parameters(spec),
        body_to_base_dot: model::body_to_base_dot(&r),
        body_to_base_partials: model::body_to_base_partials(&r),
        angle_recipe: recipe::Recipe::new(spec),
        base_to_body: r.map(|row| row.map(|e| simplify::simplify(&e))),
        omega_map_body,
        omega_map_base,
        rates_map_body,
        rates_map_base,
        omega_body,
        omega_base,
    }
}

impl Kinematics {
    /// `[R]ᵀ`, the body-to-base matrix (columns: body axes in base components).
    pub fn body_to_base(&self) -> PolyMatrix {
        poly::transpose(&self.base_to_body)
    }

    /// The output expressions of a quantity, in the order of its
    /// [`Shape`](kinematics_spec::Shape) (row-major for matrices).
    pub fn outputs(&self, q: Quantity) -> Vec<Poly> {
        fn flat(m: &PolyMatrix) -> Vec<Poly> {
            m.iter().flatten().cloned().collect()
        }
        type Outputs = fn(&Kinematics) -> Vec<Poly>;
        const TABLE: [(Quantity, Outputs); 15] = [
            (Quantity::BaseToBody, |k| flat(&k.base_to_body)),
            (Quantity::BodyToBase, |k| flat(&k.body_to_base())),
            (Quantity::OmegaMapBody, |k| flat(&k.omega_map_body)),
            (Quantity::OmegaMapBase, |k| flat(&k.omega_map_base)),
            (Quantity::OmegaBody, |k| k.omega_body.to_vec()),
            (Quantity::OmegaBase, |k| k.omega_base.to_vec()),
            (Quantity::RatesFromOmegaBody, |k| {
                k.rates_from_omega_body.to_vec()
            }),
            (Quantity::RatesFromOmegaBase, |k| {
                k.rates_from_omega_base.to_vec()
            }),
            (Quantity::OmegaDotBody, |k| k.omega_dot_body.to_vec()),
            (Quantity::OmegaDotBase, |k| k.omega_dot_base.to_vec()),
            (Quantity::Quaternion, |k| k.quaternion.to_vec()),
            (Quantity::BodyToBaseDot, |k| flat(&k.body_to_base_dot)),
            (Quantity::BodyToBasePartials, |k| {
                k.body_to_base_partials.iter().flat_map(flat).collect()
            }),
            (Quantity::AccelsFromOmegaDotBody, |k| {
                k.accels_from_omega_dot_body.to_vec()
            }),
            (Quantity::AccelsFromOmegaDotBase, |k| {
                k.accels_from_omega_dot_base.to_vec()
            }),
        ];
        let (_, outputs) = TABLE
            .iter()
            .find(|(derived, _)| *derived == q)
            .expect("every quantity of the descriptor is derived");
        outputs(self)
    }

    /// A quantity's outputs as one shared DAG, with their root nodes.
    pub(crate) fn dag(&self, q: Quantity) -> (Dag, Vec<Id>) {
        Dag::shared(&self.outputs(q))
    }

    /// The operation count of a quantity's emitted code, after sharing.
    pub fn op_count(&self, q: Quantity) -> OpCount {
        let (dag, roots) = self.dag(q);
        dag.count(&roots)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use kinematics_spec::Spec;
    use kinematics_spec::{Input, Shape};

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
                    let n = k.op_count(q);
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
                assert_eq!(k.outputs(q).len(), q.shape().size(), "{q:?}");
                assert_eq!(q.shape().dims().iter().product::<usize>(), q.shape().size());
            }
        }
    }

    #[test]
    fn components_name_their_frame() {
        let vars = |q: Quantity| match q.shape() {
            Shape::Vector(c) => [0, 1, 2].map(|k| Var::component(c, Index::new(k))),
            other => panic!("{q:?} is {other:?}"),
        };
        let k = Index::new;
        assert_eq!(vars(Quantity::OmegaBody)[1], Var::Omega(Along::Body, k(1)));
        assert_eq!(vars(Quantity::OmegaBase)[1], Var::Omega(Along::Base, k(1)));
        assert_eq!(
            vars(Quantity::OmegaDotBase)[2],
            Var::OmegaDot(Along::Base, k(2))
        );
        assert_eq!(vars(Quantity::RatesFromOmegaBase)[0], Var::Rate(k(0)));
        assert_eq!(vars(Quantity::AccelsFromOmegaDotBody)[0], Var::Accel(k(0)));
    }

    /// Every quantity's outputs are written in the symbols its inputs name,
    /// and the trigonometric ones of its own angles.
    #[test]
    fn outputs_use_only_the_symbols_of_their_inputs() {
        let k = derive(&Spec::new([3, 1, 3], kinematics_spec::Frame::Space).unwrap());
        for q in Quantity::ALL {
            for p in k.outputs(q) {
                for (m, _) in p.terms() {
                    for (v, _) in m.factors() {
                        let ok = match v {
                            Var::Sin(_) | Var::Cos(_) => q != Quantity::Quaternion,
                            Var::HalfSin(_) | Var::HalfCos(_) => q == Quantity::Quaternion,
                            Var::Rate(_) => q.inputs().contains(&Input::Rates),
                            Var::Accel(_) => q.inputs().contains(&Input::Accels),
                            Var::Omega(a, _) => q.inputs().contains(&Input::Omega(a)),
                            Var::OmegaDot(a, _) => q.inputs().contains(&Input::OmegaDot(a)),
                        };
                        assert!(ok && v.index().get() < 3, "{q:?} uses {v:?}");
                    }
                }
            }
        }
    }
}
