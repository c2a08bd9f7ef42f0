//! Body or base components: the one axis type of the project for "along which
//! axes a vector is written", shared by the quantity descriptor, the engine's
//! symbols and the runtime's propagators.

use core::fmt;

/// Along which axes a vector's components are taken: the body's (moving)
/// axes or the base's (fixed) axes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Along {
    /// Body components: what a rate gyro strapped to the body measures.
    Body,
    /// Base components.
    Base,
}

impl Along {
    /// Both, body first.
    pub const ALL: [Along; 2] = [Along::Body, Along::Base];

    /// `"body"` or `"base"`, as the method names spell it.
    pub const fn name(self) -> &'static str {
        match self {
            Along::Body => "body",
            Along::Base => "base",
        }
    }
}

/// `body` or `base`.
impl fmt::Display for Along {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use alloc::string::ToString;

    #[test]
    fn names() {
        assert_eq!(Along::Body.to_string(), "body");
        assert_eq!(Along::Base.to_string(), "base");
        assert_eq!(Along::ALL.map(Along::name), ["body", "base"]);
    }
}
