//! The quantities a rotation sequence provides, declared once: each one's
//! method name, inputs, output shape, whether it can fail, its table labels
//! and its documentation.
//!
//! Every layer reads this table instead of listing the quantities again: the
//! engine derives and prints each entry of [`Quantity::ALL`], the `seq!`
//! expansion writes one inherent method per entry, the runtime trait
//! `RotationSequence`, the run-time `Sequence` dispatch and its batch and
//! column forms are expanded from it, and the Python package builds its
//! methods from the same table at import. Adding a quantity is one entry
//! here, its derivation in the engine's `derivation.rs`, and nothing else
//! that the compiler or a test does not ask for.
//!
//! ```
//! use kinematics_spec::{Along, Input, Quantity, Shape};
//! let q = Quantity::from_name("rates_from_omega_body").unwrap();
//! assert_eq!(q.inputs(), [Input::Angles, Input::Omega(Along::Body)]);
//! assert_eq!(q.inputs().iter().map(|i| i.name()).collect::<Vec<_>>(), ["angles", "omega"]);
//! assert!(q.is_fallible());
//! assert_eq!(q.shape().dims(), [3]);
//! assert_eq!(Quantity::ALL.iter().filter(|q| matches!(q.shape(), Shape::Matrix(_))).count(), 5);
//! ```

use crate::Along;
use alloc::format;
use alloc::string::String;

/// What a quantity's outputs are: their arrangement and what each entry is,
/// independent of any notation. Each printer spells the entries in its own.
///
/// Deliberately exhaustive: every printer matches on the shape with no
/// wildcard arm, so that a new shape is a compile error in each printer
/// rather than a silently wrong table.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Shape {
    /// Three components, named by the [`Component`].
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
    Omega(Along),
    /// The angle rates θ̇k.
    Rate,
    /// ω̇ along body axes (ω̇k) or base axes (Ω̇k).
    OmegaDot(Along),
    /// The angle accelerations θ̈k.
    Accel,
}

/// The matrices the quantities are or differentiate.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Matrix {
    /// Kamman's `[R]`: body components = `[R]` · base components.
    BaseToBody,
    /// `[R]ᵀ`: base components = `[R]ᵀ` · body components.
    BodyToBase,
    /// `W` with ω along body (or base) axes = `W` θ̇.
    OmegaMap(Along),
    /// `d[R]ᵀ/dt`.
    BodyToBaseDot,
}

impl Shape {
    /// The number of outputs: 3, 9, 4 or 27.
    pub const fn size(self) -> usize {
        match self {
            Shape::Vector(_) => 3,
            Shape::Matrix(_) => 9,
            Shape::Quaternion => 4,
            Shape::Partials(_) => 27,
        }
    }

    /// The dimensions of the outputs: `[3]`, `[3, 3]`, `[4]` or `[3, 3, 3]`.
    pub const fn dims(self) -> &'static [usize] {
        match self {
            Shape::Vector(_) => &[3],
            Shape::Matrix(_) => &[3, 3],
            Shape::Quaternion => &[4],
            Shape::Partials(_) => &[3, 3, 3],
        }
    }
}

/// One input array of a quantity: three components each.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Input {
    /// The angles θ1, θ2, θ3 (radians).
    Angles,
    /// Their rates θ̇.
    Rates,
    /// Their accelerations θ̈.
    Accels,
    /// The angular velocity ω along body or base axes.
    Omega(Along),
    /// The angular acceleration ω̇ along body or base axes.
    OmegaDot(Along),
}

impl Input {
    /// The parameter name: `angles`, `rates`, `accels`, `omega` or
    /// `omega_dot`.
    pub const fn name(self) -> &'static str {
        match self {
            Input::Angles => "angles",
            Input::Rates => "rates",
            Input::Accels => "accels",
            Input::Omega(_) => "omega",
            Input::OmegaDot(_) => "omega_dot",
        }
    }
}

/// Everything the layers need to know of one quantity.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Descriptor {
    /// The method name, e.g. `"rates_from_omega_body"`.
    pub name: &'static str,
    /// The input arrays, in parameter order.
    pub inputs: &'static [Input],
    /// What the outputs are.
    pub shape: Shape,
    /// Whether the method can meet the singularity and returns a `Result`.
    pub fallible: bool,
    /// The symbol the tables write a matrix quantity with (`[R]`, `W_body`).
    pub symbol: Option<&'static str>,
    /// What it gives, in plain text with the tables' symbols: the label each
    /// printer heads its section with.
    pub meaning: &'static str,
    /// The first paragraph of its Rust documentation (Markdown): what it
    /// maps, in which convention.
    pub summary: &'static str,
    /// A runnable Rust example for the trait method's documentation.
    pub example: Option<&'static str>,
}

use Input::{Accels, Angles, Rates};

/// One generated method of a sequence type.
///
/// `#[non_exhaustive]`: quantities will be added. Code outside this crate
/// reads the [`Descriptor`] of each entry of [`Quantity::ALL`] rather than
/// matching on the variants.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
#[non_exhaustive]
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

const fn omega_map(along: Along) -> Descriptor {
    let (symbol, meaning, summary) = match along {
        Along::Body => (
            "W_body",
            "ω along body axes = W_body θ̇",
            "`W_body`, with ω along body axes = `W_body` · (θ̇1, θ̇2, θ̇3).",
        ),
        Along::Base => (
            "W_base",
            "ω along base axes = W_base θ̇",
            "`W_base`, with ω along base axes = `W_base` · (θ̇1, θ̇2, θ̇3).",
        ),
    };
    Descriptor {
        name: match along {
            Along::Body => "omega_map_body",
            Along::Base => "omega_map_base",
        },
        inputs: &[Angles],
        shape: Shape::Matrix(Matrix::OmegaMap(along)),
        fallible: false,
        symbol: Some(symbol),
        meaning,
        summary,
        example: None,
    }
}

const DESCRIPTORS: [Descriptor; 15] = [
    Descriptor {
        name: "base_to_body",
        inputs: &[Angles],
        shape: Shape::Matrix(Matrix::BaseToBody),
        fallible: false,
        symbol: Some("[R]"),
        meaning: "body components = [R] · base components",
        summary: "Kamman's `[R]`, the base-to-body matrix: body components = `[R]` · base \
                  components. A plain `Matrix3`, as the reference writes it: nalgebra's \
                  `Rotation3` is an active rotation, and the passive `[R]` is one only as its \
                  inverse (`body_to_base(…).inverse()`, the same numbers).",
        example: None,
    },
    Descriptor {
        name: "body_to_base",
        inputs: &[Angles],
        shape: Shape::Matrix(Matrix::BodyToBase),
        fallible: false,
        symbol: Some("[R]ᵀ"),
        meaning: "base components = [R]ᵀ · body components",
        summary: "`[R]ᵀ`, the body-to-base rotation (the robotics texts' ᴺ_B R): base \
                  components = `[R]ᵀ` · body components; its columns are the body axes in base \
                  components. A `Rotation3`, nalgebra's active rotation, which composes with \
                  `Isometry3` and `UnitQuaternion` (`*matrix()` gives the plain matrix).",
        example: None,
    },
    omega_map(Along::Body),
    omega_map(Along::Base),
    Descriptor {
        name: "omega_body",
        inputs: &[Angles, Rates],
        shape: Shape::Vector(Component::Omega(Along::Body)),
        fallible: false,
        symbol: None,
        meaning: "ω along body axes (ωk)",
        summary: "The angular velocity ω of the body relative to the base, along body axes, \
                  from the angles and their rates θ̇ (rad/s when the rates are).",
        example: None,
    },
    Descriptor {
        name: "omega_base",
        inputs: &[Angles, Rates],
        shape: Shape::Vector(Component::Omega(Along::Base)),
        fallible: false,
        symbol: None,
        meaning: "ω along base axes (Ωk)",
        summary: "The angular velocity ω of the body relative to the base, along base axes, \
                  from the angles and their rates θ̇ (rad/s when the rates are).",
        example: None,
    },
    Descriptor {
        name: "rates_from_omega_body",
        inputs: &[Angles, Input::Omega(Along::Body)],
        shape: Shape::Vector(Component::Rate),
        fallible: true,
        symbol: None,
        meaning: "θ̇ from ωk along body axes",
        summary: "The angle rates θ̇ from ω given along body axes (the kinematic equations).",
        example: None,
    },
    Descriptor {
        name: "rates_from_omega_base",
        inputs: &[Angles, Input::Omega(Along::Base)],
        shape: Shape::Vector(Component::Rate),
        fallible: true,
        symbol: None,
        meaning: "θ̇ from Ωk along base axes",
        summary: "The angle rates θ̇ from ω given along base axes (the kinematic equations).",
        example: None,
    },
    Descriptor {
        name: "omega_dot_body",
        inputs: &[Angles, Rates, Accels],
        shape: Shape::Vector(Component::OmegaDot(Along::Body)),
        fallible: false,
        symbol: None,
        meaning: "ω̇ along body axes (ω̇k)",
        summary: "The angular acceleration ω̇ along body axes: d/dt of the body components of \
                  ω, which equals the base-frame derivative of ω written along body axes, from \
                  the angles, their rates θ̇ and accelerations θ̈.",
        example: None,
    },
    Descriptor {
        name: "omega_dot_base",
        inputs: &[Angles, Rates, Accels],
        shape: Shape::Vector(Component::OmegaDot(Along::Base)),
        fallible: false,
        symbol: None,
        meaning: "ω̇ along base axes (Ω̇k)",
        summary: "The angular acceleration ω̇ along base axes: d/dt of the base components of \
                  ω, from the angles, their rates θ̇ and accelerations θ̈.",
        example: None,
    },
    Descriptor {
        name: "quaternion",
        inputs: &[Angles],
        shape: Shape::Quaternion,
        fallible: false,
        symbol: None,
        meaning: "Euler parameters of [R]ᵀ (here Sk = sin(θk/2), Ck = cos(θk/2))",
        summary: "The Euler parameters of the body-to-base rotation `[R]ᵀ` (reference 002, \
                  7.57), in closed form from half angles: `q0 + q1 i + q2 j + q3 k`, the \
                  product of the three simple rotations' quaternions. Its rotation matrix is \
                  `body_to_base`; the sign is the one the product gives (q0 may be negative).",
        example: Some(
            "use kinematics::{RotationSequence, sequences::Body321, nalgebra::Vector3};\n\
             let a = Vector3::new(0.3, -0.2, 0.1);\n\
             let q = Body321.quaternion(&a);\n\
             assert!((q.to_rotation_matrix().matrix() - Body321.body_to_base(&a).matrix()).norm() < 1e-15);",
        ),
    },
    Descriptor {
        name: "body_to_base_dot",
        inputs: &[Angles, Rates],
        shape: Shape::Matrix(Matrix::BodyToBaseDot),
        fallible: false,
        symbol: None,
        meaning: "d[R]ᵀ/dt",
        summary: "The rate of the body-to-base matrix, `d[R]ᵀ/dt = S(ω_base) [R]ᵀ` (reference \
                  002, 7.38), in closed form from the angles and their rates θ̇.",
        example: Some(
            "use kinematics::{RotationSequence, sequences::Body313, nalgebra::Vector3};\n\
             let (a, d) = (Vector3::new(0.3, 0.7, 0.1), Vector3::new(0.2, -0.4, 0.6));\n\
             let r = *Body313.body_to_base(&a).matrix();\n\
             let s = Body313.body_to_base_dot(&a, &d) * r.transpose(); // S(ω_base)\n\
             let w = Body313.omega_base(&a, &d);\n\
             assert!((Vector3::new(s[(2, 1)], s[(0, 2)], s[(1, 0)]) - w).norm() < 1e-15);",
        ),
    },
    Descriptor {
        name: "body_to_base_partials",
        inputs: &[Angles],
        shape: Shape::Partials(Matrix::BodyToBase),
        fallible: false,
        symbol: None,
        meaning: "∂[R]ᵀ/∂θk",
        summary: "The Jacobians of the body-to-base matrix: `[∂[R]ᵀ/∂θ1, ∂[R]ᵀ/∂θ2, \
                  ∂[R]ᵀ/∂θ3]`, in closed form, for optimisers and Kalman filters.",
        example: Some(
            "use kinematics::{RotationSequence, sequences::Space123, nalgebra::Vector3};\n\
             let a = Vector3::new(0.3, -0.2, 0.1);\n\
             let h = 1e-6;\n\
             let step = Space123.body_to_base(&(a + Vector3::new(0.0, h, 0.0))).matrix()\n\
             \x20   - Space123.body_to_base(&(a - Vector3::new(0.0, h, 0.0))).matrix();\n\
             assert!((Space123.body_to_base_partials(&a)[1] - step / (2.0 * h)).norm() < 1e-9);",
        ),
    },
    Descriptor {
        name: "accels_from_omega_dot_body",
        inputs: &[Angles, Rates, Input::OmegaDot(Along::Body)],
        shape: Shape::Vector(Component::Accel),
        fallible: true,
        symbol: None,
        meaning: "θ̈ from θ̇ and ω̇k along body axes",
        summary: "The angle accelerations θ̈ from the rates θ̇ and the angular acceleration ω̇ \
                  given along body axes: θ̈ = W⁻¹ (ω̇ − Ẇ θ̇), the inverse of `omega_dot_body`, \
                  simplified in closed form.",
        example: Some(
            "use kinematics::{RotationSequence, sequences::Body321, nalgebra::Vector3};\n\
             let (a, d, dd) = (Vector3::new(0.3, -0.2, 0.1), Vector3::new(0.5, 0.1, -0.2), Vector3::new(1.0, 2.0, 3.0));\n\
             let wd = Body321.omega_dot_body(&a, &d, &dd);\n\
             assert!((Body321.accels_from_omega_dot_body(&a, &d, &wd).unwrap() - dd).norm() < 1e-14);",
        ),
    },
    Descriptor {
        name: "accels_from_omega_dot_base",
        inputs: &[Angles, Rates, Input::OmegaDot(Along::Base)],
        shape: Shape::Vector(Component::Accel),
        fallible: true,
        symbol: None,
        meaning: "θ̈ from θ̇ and Ω̇k along base axes",
        summary: "The angle accelerations θ̈ from the rates θ̇ and the angular acceleration ω̇ \
                  given along base axes: θ̈ = W⁻¹ (ω̇ − Ẇ θ̇), the inverse of `omega_dot_base`, \
                  simplified in closed form.",
        example: None,
    },
];

impl Quantity {
    /// Every quantity, in the order of the runtime API: the kinematic maps,
    /// then the supplementary closed forms.
    pub const ALL: [Quantity; 15] = [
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
        Quantity::Quaternion,
        Quantity::BodyToBaseDot,
        Quantity::BodyToBasePartials,
        Quantity::AccelsFromOmegaDotBody,
        Quantity::AccelsFromOmegaDotBase,
    ];

    /// The position in [`Quantity::ALL`].
    pub const fn index(self) -> usize {
        self as usize
    }

    /// Everything known of the quantity.
    pub const fn describe(self) -> &'static Descriptor {
        &DESCRIPTORS[self.index()]
    }

    /// The quantity with this method name.
    pub fn from_name(name: &str) -> Option<Quantity> {
        Quantity::ALL.into_iter().find(|q| q.name() == name)
    }

    /// The kinematic maps, in API order: what the output formats print by
    /// default.
    pub const MAPS: &'static [Quantity] = Quantity::ALL.as_slice().split_at(10).0;

    /// The closed forms beyond the kinematic maps: the Euler parameters, the
    /// matrix rate and Jacobians, and the second-order inverse maps. The text
    /// table prints them after the angle-recovery recipe.
    pub const SUPPLEMENTARY: &'static [Quantity] = Quantity::ALL.as_slice().split_at(10).1;

    /// The method name, e.g. `"rates_from_omega_body"`.
    pub const fn name(self) -> &'static str {
        self.describe().name
    }

    /// The input arrays the method reads, in parameter order.
    pub const fn inputs(self) -> &'static [Input] {
        self.describe().inputs
    }

    /// What the outputs are and what they are called.
    pub const fn shape(self) -> Shape {
        self.describe().shape
    }

    /// Whether the method can hit the singularity and returns a `Result`.
    pub const fn is_fallible(self) -> bool {
        self.describe().fallible
    }

    /// The symbol of a matrix quantity in the tables (`[R]`, `W_body`).
    pub const fn symbol(self) -> Option<&'static str> {
        self.describe().symbol
    }

    /// What the quantity gives, in plain text with the tables' symbols.
    pub const fn meaning(self) -> &'static str {
        self.describe().meaning
    }

    /// The section heading of the tables: name, symbol and meaning, e.g.
    /// `"base_to_body [R], body components = [R] · base components"`.
    pub fn heading(self) -> String {
        match self.symbol() {
            Some(symbol) => format!("{} {symbol}, {}", self.name(), self.meaning()),
            None => format!("{}, {}", self.name(), self.meaning()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use alloc::vec::Vec;

    #[test]
    fn the_table_is_in_the_order_of_the_enum() {
        for (i, q) in Quantity::ALL.into_iter().enumerate() {
            assert_eq!(q.index(), i);
            assert_eq!(Quantity::from_name(q.name()), Some(q));
        }
        assert_eq!(Quantity::from_name("omega"), None);
        let mut names: Vec<&str> = Quantity::ALL.iter().map(|q| q.name()).collect();
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), Quantity::ALL.len());
    }

    #[test]
    fn maps_come_first() {
        assert_eq!(Quantity::MAPS.last(), Some(&Quantity::OmegaDotBase));
        assert_eq!(Quantity::SUPPLEMENTARY[0], Quantity::Quaternion);
        assert_eq!(
            [Quantity::MAPS, Quantity::SUPPLEMENTARY].concat(),
            Quantity::ALL
        );
    }

    #[test]
    fn names_say_the_inputs_and_the_frame() {
        for q in Quantity::ALL {
            let name = q.name();
            for input in q.inputs() {
                if let Input::Omega(a) | Input::OmegaDot(a) = input {
                    assert!(name.ends_with(a.name()), "{name}");
                }
            }
            assert_eq!(q.inputs()[0], Input::Angles, "{name}");
            assert_eq!(q.is_fallible(), name.contains("_from_"), "{name}");
            assert_eq!(q.shape().dims().iter().product::<usize>(), q.shape().size());
            match q.shape() {
                Shape::Vector(Component::Omega(a) | Component::OmegaDot(a))
                | Shape::Matrix(Matrix::OmegaMap(a)) => {
                    assert!(name.ends_with(a.name()), "{name}")
                }
                Shape::Vector(Component::Rate) => assert!(name.starts_with("rates_")),
                Shape::Vector(Component::Accel) => assert!(name.starts_with("accels_")),
                Shape::Matrix(Matrix::BaseToBody) => assert_eq!(name, "base_to_body"),
                Shape::Matrix(Matrix::BodyToBase) => assert_eq!(name, "body_to_base"),
                Shape::Matrix(Matrix::BodyToBaseDot) => assert_eq!(name, "body_to_base_dot"),
                Shape::Partials(m) => assert_eq!(m, Matrix::BodyToBase),
                Shape::Quaternion => assert_eq!(name, "quaternion"),
            }
        }
    }

    #[test]
    fn headings() {
        assert_eq!(
            Quantity::BaseToBody.heading(),
            "base_to_body [R], body components = [R] · base components"
        );
        assert_eq!(
            Quantity::OmegaBase.heading(),
            "omega_base, ω along base axes (Ωk)"
        );
    }
}
