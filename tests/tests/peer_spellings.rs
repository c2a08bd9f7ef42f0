//! The peer libraries' spellings of a sequence give the sequence the
//! guide's "coming from" table says, for all 24: SciPy's `from_euler`
//! strings (case: intrinsic or extrinsic), transforms3d's axes strings, and
//! glam's `EulerRot` (checked against glam's own matrices); and the crate's
//! own parser, given one of those spellings, names the constructor.

use glam::{DMat3, EulerRot};
use kinematics::nalgebra::Vector3;
use kinematics::{Frame, Sequence};

fn letters(s: Sequence) -> String {
    s.axes()
        .iter()
        .map(|a| ['x', 'y', 'z'][usize::from(*a) - 1])
        .collect()
}

#[test]
fn scipy_and_transforms3d_strings_for_all_24() {
    for s in Sequence::ALL {
        let (scipy, prefix) = match s.frame() {
            Frame::Body => (letters(s).to_uppercase(), 'r'),
            Frame::Space => (letters(s), 's'),
        };
        assert_eq!(Sequence::from_scipy(&scipy).unwrap(), s, "{scipy}");
        let t3d = format!("{prefix}{}", letters(s));
        assert_eq!(Sequence::from_transforms3d(&t3d).unwrap(), s, "{t3d}");
    }
    for bad in ["Zyx", "ZY", "ZYXZ", "zxx", "abc", ""] {
        assert!(Sequence::from_scipy(bad).is_err(), "{bad}");
    }
    for bad in ["zyx", "rzy", "rzyxx", "rZYX", "qxyz", "rxxy", ""] {
        assert!(Sequence::from_transforms3d(bad).is_err(), "{bad}");
    }
    let e = Sequence::from_scipy("Zyx").unwrap_err();
    assert!(
        e.to_string()
            .contains("all uppercase (intrinsic: body) or all lowercase"),
        "{e}"
    );
    let e = Sequence::from_transforms3d("rxxy").unwrap_err();
    assert!(e.to_string().contains("rotates twice about axis 1"), "{e}");
}

#[test]
fn the_parser_names_the_constructor() {
    let message = |s: &str| s.parse::<Sequence>().unwrap_err().to_string();
    assert_eq!(
        message("ZYX"),
        "expected a frame after the axes: `body` (or `intrinsic`) or `space` (or `extrinsic`); \
         SciPy reads uppercase `ZYX` as intrinsic: write `ZYX intrinsic`, or use \
         `Sequence::from_scipy(\"ZYX\")` (in `ZYX`)"
    );
    assert!(
        message("xyz").contains("SciPy reads lowercase `xyz` as extrinsic: write `xyz extrinsic`")
    );
    assert_eq!(
        message("rzyx"),
        "`rzyx` is a transforms3d axes string (rotating axes): write `zyx body`, or use \
         `Sequence::from_transforms3d(\"rzyx\")` (in `rzyx`)"
    );
    assert!(message("sxyz").contains("(static axes): write `xyz space`"));
    // Mixed case is neither: the plain message.
    assert!(!message("Zyx").contains("SciPy"));
    // An `r` or `s` before three characters that are not x, y, z is not
    // transforms3d's: the plain count of characters.
    for word in ["r321", "sabc"] {
        assert_eq!(
            message(word),
            format!(
                "a rotation sequence has three axes, such as `3-2-1` or `zyx`; `{word}` has 4 \
                 characters (in `{word}`)"
            )
        );
    }
    // Read as the message says, each gives the same sequence.
    assert_eq!(
        "ZYX intrinsic".parse::<Sequence>().unwrap(),
        Sequence::from_scipy("ZYX").unwrap()
    );
    assert_eq!(
        "zyx body".parse::<Sequence>().unwrap(),
        Sequence::from_transforms3d("rzyx").unwrap()
    );
}

#[test]
fn glam_orders_for_all_24() {
    use EulerRot::*;
    let orders = [
        ZYX, ZXY, YXZ, YZX, XYZ, XZY, ZYZ, ZXZ, YXY, YZY, XYX, XZX, ZYXEx, ZXYEx, YXZEx, YZXEx,
        XYZEx, XZYEx, ZYZEx, ZXZEx, YXYEx, YZYEx, XYXEx, XZXEx,
    ];
    let mut seen = std::collections::BTreeSet::new();
    for order in orders {
        let s = Sequence::from(order);
        seen.insert(s.name());
        let (a, b, c) = (0.3, -0.5, 1.1);
        let theirs = DMat3::from_euler(order, a, b, c);
        let ours = s.body_to_base(&Vector3::new(a, b, c));
        for i in 0..3 {
            for j in 0..3 {
                assert!((theirs.col(j)[i] - ours[(i, j)]).abs() < 1e-15, "{order:?}");
            }
        }
    }
    assert_eq!(seen.len(), 24);
}
