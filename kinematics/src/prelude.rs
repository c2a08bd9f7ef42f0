//! One import for everything the guide shows: `use kinematics::prelude::*;`.
//!
//! The generated types have their closed forms as inherent methods, but the
//! forms the trait provides (`_near`, `_series`, `_batch`, `_columns`, the
//! analytic Jacobians of a chain) are trait methods, and a trait method needs
//! its trait in scope. The prelude brings the traits into scope, and the
//! names a program using them writes next: the run-time [`Sequence`], the
//! rotation input [`Orientation`], the errors, and the two macros.
//!
//! ```
//! use kinematics::prelude::*;
//! use kinematics::nalgebra::Vector3;
//!
//! seq!(pub Aircraft = 3-2-1, body);
//! let angles = vec![Vector3::new(0.3, 0.2, 0.1); 10];
//! let mut out = vec![Default::default(); angles.len()];
//! Aircraft.base_to_body_batch(&angles, &mut out); // a trait method
//! let back = Aircraft.angles_from_base_to_body_near(&out[0], &angles[0]);
//! assert!((back - angles[0]).norm() < 1e-15);
//! ```

pub use crate::{
    Frame, NotARotation, Orientation, RotationSequence, Sequence, SerialChain, Singularity, Twist,
    chain, seq,
};
