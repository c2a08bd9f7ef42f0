//! The derivation: every quantity of a sequence from its simple rotations,
//! exact and simplified, held in [`Kinematics`].

use crate::poly::{self, Poly, PolyMatrix, PolyVector, Var};
use crate::{diff, inverse, model, recipe, simplify};
use kinematics_spec::Spec;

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
    /// symbols `Sk = sin(θk/2)`, `Ck = cos(θk/2)`.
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
    let invert = |w: &PolyMatrix| {
        inverse::invert(w).unwrap_or_else(|| {
            panic!("the omega map of {spec} has a determinant other than ±sin θ2 or ±cos θ2")
        })
    };
    let rates_map_body = invert(&omega_map_body);
    let rates_map_base = invert(&omega_map_base);
    let rates = |m: &PolyMatrix, input: fn(u8) -> Var| {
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
        rates_from_omega_body: rates(&rates_map_body, Var::Omega),
        rates_from_omega_base: rates(&rates_map_base, Var::OmegaBase),
        accels_from_omega_dot_body: model::accels_from_omega_dot(
            &rates_map_body,
            &omega_dot_body,
            Var::OmegaDot,
        ),
        accels_from_omega_dot_base: model::accels_from_omega_dot(
            &rates_map_base,
            &omega_dot_base,
            Var::OmegaDotBase,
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
}
