#![doc = include_str!("../README.md")]
// `deny`, not `forbid`: the one exception is `batch/avx2.rs`, whose safe
// entry points call `#[target_feature]` functions after the processor was
// found to have the feature.
#![deny(unsafe_code)]
#![no_std]

extern crate alloc;
extern crate self as kinematics;
#[cfg(feature = "std")]
extern crate std;

pub mod batch;
pub mod chain;
pub mod continuous;
mod dynamic;
#[cfg(feature = "chains")]
mod dynamic_chain;
mod error;
mod euler;
#[cfg(feature = "chains")]
mod interpreter;
pub mod motion;
mod orientation;
pub mod prelude;
pub mod propagate;
pub mod quaternion;
mod rotation_sequence;
mod sequence;
pub mod sequences;
pub mod sin_cos;

/// The equation map: every numbered equation and worked example of the three
/// references, with the API item that implements it and runnable examples
/// (`REFERENCES.md` in this crate).
#[doc = include_str!("../REFERENCES.md")]
pub mod references {}

pub use chain::{Joint, SerialChain, Twist};
#[cfg(feature = "chains")]
pub use dynamic_chain::{Chain, ChainError, ChainQuantity, DhRow};
pub use error::{
    NotARotation, Singularity, gimbal_lock_threshold, rotation_tolerance, singularity_threshold,
};
/// The written languages that the macros, the run-time types and the
/// `kinematics-gen` tool share: sequences (`"3-2-1 body"`, `"zyx,
/// intrinsic"`, read by [`Sequence::from_str`](core::str::FromStr) and
/// `seq!`) and chains ([`spec::chain`], read by `chain!`), with their grammars
/// and messages.
///
/// A module of this crate (the items of `kinematics-spec`, re-exported) so
/// that its pages are part of this crate's documentation, and the links to
/// it resolve in a build of this crate's documentation alone.
pub mod spec {
    pub use kinematics_spec::*;
}
pub use kinematics_spec::{Frame, SingularFactor};
pub use nalgebra;
pub use orientation::Orientation;
pub use rotation_sequence::RotationSequence;
pub use sequence::{ParseSequenceError, Sequence};

/// Generates closed-form kinematics for a rotation sequence at compile time.
///
/// Two forms:
///
/// - `kinematics::seq!(3-2-1, body)` is a value: the pre-generated unit
///   struct [`sequences::Body321`].
/// - `kinematics::seq!(pub Aircraft = 3-2-1, body);` declares `pub struct
///   Aircraft;` with the inherent consts and methods below, and implements
///   [`RotationSequence`]. Outer attributes before the visibility go on the
///   struct.
///
/// The spec is the language [`Sequence::from_str`](core::str::FromStr) and
/// the `kinematics-gen` tool read too, defined once in [`spec`]: three axes,
/// as digits `3-2-1` or `321` or letters `z-y-x`, `zyx`, `ZYX` (all dashed or
/// none, digits or letters, consecutive axes different), and a frame, `body`
/// (alias `intrinsic`) or `space` (alias `extrinsic`), before or after the
/// axes, the comma between them optional; letters in any case. A malformed
/// spec is a compile error on the offending token that says what is valid.
/// The item form must stand where an item can. A macro cannot see where it
/// is expanded, so the item form opens with a do-nothing macro whose name is
/// the advice: `let s = seq!(A = 3-2-1, body)` fails with "expected one of
/// `(`, `[`, or `{`, found
/// `seq_with_a_name_declares_a_type_drop_the_name_to_get_a_value`", pointing
/// at `A`. Drop the name there.
///
/// ```
/// use kinematics::nalgebra::Vector3;
///
/// kinematics::seq!(pub Aircraft = z-y-x, intrinsic);
///
/// let angles = Vector3::new(0.3, -0.2, 0.1); // yaw, pitch, roll
/// let r = Aircraft.base_to_body(&angles);
/// assert_eq!(r, kinematics::seq!(3-2-1, body).base_to_body(&angles));
/// assert_eq!(Aircraft::NAME, "body 3-2-1");
/// assert_eq!(Aircraft::SINGULARITY, "cos θ2 = 0");
/// ```
///
/// Expands to (item form, abridged):
///
/// ```text
/// pub struct Aircraft;
/// impl Aircraft {
///     pub const NAME: &'static str = "body 3-2-1";
///     pub const AXES: [u8; 3] = [3, 2, 1];
///     pub const FRAME: Frame = Frame::Body;
///     pub const SINGULARITY: &'static str = "cos θ2 = 0";
///     pub const SINGULAR_FACTOR: SingularFactor = SingularFactor::CosTheta2;
///     pub const FORMULAS: &'static str = "…the textbook table…";
///     pub fn base_to_body<T: SimdRealField + Copy>(&self, angles: &Vector3<T>) -> Matrix3<T> {
///         let [(s1, c1), (s2, c2), (s3, c3)] =
///             kinematics::sin_cos::packed([angles[0], angles[1], angles[2]]);
///         Matrix3::new(t1, t2, t3, …)
///     }
///     // body_to_base, omega_map_body, omega_map_base, omega_body, omega_base,
///     // rates_from_omega_body, rates_from_omega_base, omega_dot_body, omega_dot_base
/// }
/// impl RotationSequence for Aircraft { … }
/// impl From<Aircraft> for Sequence { … } // Sequence::Body321
/// ```
///
/// A declared type converts into the run-time [`Sequence`] of the same axes
/// and frame, as the prebuilt ones do, so it works wherever a `Sequence` or
/// an `impl Into<Sequence>` is taken (the propagators, for one):
///
/// ```
/// kinematics::seq!(pub Gimbal = 3-1-3, body);
/// assert_eq!(kinematics::Sequence::from(Gimbal), kinematics::Sequence::Body313);
/// assert_eq!(Gimbal::SINGULAR_FACTOR, kinematics::SingularFactor::SinTheta2);
/// ```
pub use kinematics_macros::seq;

/// Generates closed-form kinematics for a serial chain (a robot arm, a
/// wrist, a gimbal stack) at compile time.
///
/// `kinematics::chain!(pub Arm = …);` declares `pub struct Arm` (with one
/// `f64` field per named dimension) whose methods compute, in closed form and
/// straight-line code shared across methods: `tool_to_base` (an
/// `Isometry3`, the active pose), `tool_to_base_matrix` (4×4), `base_to_tool`,
/// `link_to_base` (every link's frame), `jacobian_base` and `jacobian_tool`
/// (6×n, rows (v, ω)), `jacobian_base_dot` (J̇), `tool_velocity` and
/// `tool_acceleration` ([`Twist`]s). The consts `DOF`, `JOINTS`, `CHAIN` and
/// `FORMULAS` describe it.
///
/// The chain is the language of [`spec::chain`]: elementary transforms
/// `Rx Ry Rz Tx Ty Tz` from base to tool, each of a joint variable
/// (`q1` … `qn`, in order, each once, possibly negated and offset), a constant
/// or a named length, and `DH(...)` / `MDH(...)` rows with named parameters,
/// each four elementary transforms, or `urdf("file.urdf", base = "link", tip =
/// "link")`, a URDF file (its path relative to the crate's `Cargo.toml`) read
/// when the macro expands. As tokens, degrees are written `deg`
/// (`Rx(-90 deg)`, `Rx(-90deg)`); as one string literal, `°` may stand
/// (`"Rx(-90°)"`). A malformed chain is a compile error on the offending
/// token.
///
/// ```
/// use kinematics::nalgebra::{Vector2, Vector3};
/// // The planar two-link arm: link lengths as named dimensions.
/// kinematics::chain!(pub TwoLink = Rz(q1) Tx(l1) Rz(q2) Tx(l2));
/// let arm = TwoLink { l1: 1.0, l2: 0.5 };
/// let q = Vector2::new(0.3, 0.4);
/// let p = arm.tool_to_base(&q).translation.vector;
/// let x = 1.0 * 0.3f64.cos() + 0.5 * 0.7f64.cos();
/// let y = 1.0 * 0.3f64.sin() + 0.5 * 0.7f64.sin();
/// assert!((p - Vector3::new(x, y, 0.0)).norm() < 1e-15);
/// let j = arm.jacobian_base(&q);
/// assert!((j[(0, 1)] + 0.5 * 0.7f64.sin()).abs() < 1e-15);
/// assert_eq!(TwoLink::DOF, 2);
/// assert!(TwoLink::FORMULAS.contains("C12 = cos(q1 + q2)"));
/// ```
pub use kinematics_macros::chain;

#[doc(hidden)]
pub mod __private {
    pub use crate::batch::matrices as chain_batch;
    pub use crate::batch::matrix_columns as chain_columns;
    pub use crate::error::singularity;
    pub use crate::euler::{angles_from_quaternion, atan2_half_open, lanes_atan2_half_open};
    pub use crate::orientation::{angles_base_to_body, angles_body_to_base};
    pub use nalgebra;
}
