//! Body-fixed or space-fixed: the one `Frame` type of the project, shared by
//! the engine and the runtime crate.

use core::fmt;

/// Whether a sequence rotates about axes fixed in the moving body (intrinsic)
/// or in the base (extrinsic, "fixed angles").
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Frame {
    /// Body-fixed (intrinsic): θ1 about axis A of the base frame, θ2 about
    /// axis B of the once-rotated frame, θ3 about axis C of the twice-rotated
    /// frame.
    Body,
    /// Space-fixed (extrinsic): θ1, θ2, θ3 about base axes A, B, C in turn.
    /// Space A-B-C is body C-B-A with the angles reversed.
    Space,
}

impl Frame {
    /// `"body"` or `"space"`.
    pub const fn name(self) -> &'static str {
        match self {
            Frame::Body => "body",
            Frame::Space => "space",
        }
    }

    /// Every word the spec language reads as this frame, its name first:
    /// `["body", "intrinsic"]` or `["space", "extrinsic"]` (any case).
    pub const fn words(self) -> &'static [&'static str] {
        match self {
            Frame::Body => &["body", "intrinsic"],
            Frame::Space => &["space", "extrinsic"],
        }
    }

    /// Both frames, body first.
    pub const ALL: [Frame; 2] = [Frame::Body, Frame::Space];

    /// The other frame.
    pub const fn other(self) -> Frame {
        match self {
            Frame::Body => Frame::Space,
            Frame::Space => Frame::Body,
        }
    }
}

/// `body` or `space`.
impl fmt::Display for Frame {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use alloc::string::ToString;

    #[test]
    fn names_and_the_other_frame() {
        assert_eq!(Frame::Body.to_string(), "body");
        assert_eq!(Frame::Space.to_string(), "space");
        assert_eq!(Frame::Body.other(), Frame::Space);
        assert_eq!(Frame::Space.other(), Frame::Body);
        for frame in Frame::ALL {
            assert_eq!(frame.words()[0], frame.name());
        }
    }
}
