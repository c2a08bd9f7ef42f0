//! Body-fixed or space-fixed.

use core::fmt;

/// Whether a sequence rotates about axes fixed in the moving body (intrinsic)
/// or in the base (extrinsic, "fixed angles").
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Frame {
    /// θ1 about base axis A, θ2 about axis B of the once-rotated frame, θ3 about
    /// axis C of the twice-rotated frame.
    Body,
    /// θ1, θ2, θ3 about base axes A, B, C in turn. Space A-B-C is body C-B-A with
    /// the angles reversed.
    Space,
}

/// `body` or `space`.
impl fmt::Display for Frame {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Frame::Body => "body",
            Frame::Space => "space",
        })
    }
}
