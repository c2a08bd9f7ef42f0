//! Serial chains: the engine behind `kinematics::chain!`. A chain of the
//! language of `kinematics_spec::chain` becomes one shared expression graph
//! ([`expr`]) holding its pose, link poses, Jacobians, J̇ and tool motion
//! ([`derive`](mod@derive), on one pass over the factors, [`walk`], which
//! [`singular`] walks again for det J's factors); the Rust printer (`emit::rust::chain`) and the table printer
//! (`emit::chain_table`) write it out.

pub mod derive;
pub mod expr;
pub(crate) mod input;
pub mod program;
pub mod singular;
pub mod urdf;
pub mod walk;
