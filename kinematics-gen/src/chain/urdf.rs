//! URDF as a third way to write a chain: the serial path from a base link to
//! a tip link, each joint's `<origin>` and motion written out in the chain
//! language, which then reads it like any other chain.
//!
//! A joint's transform in URDF is `T(xyz) · Rz(yaw) · Ry(pitch) · Rx(roll)`,
//! then the motion about (or along) its `<axis>`: the factors
//! `Tx Ty Tz Rz Ry Rx` and one joint factor. Angles within 1e-12 rad of a
//! multiple of 15° are written in degrees, so the quarter turns that URDF
//! files spell `1.5707963267948966` stay exact. The axis must be a
//! coordinate axis, either sign (a negative one negates the joint
//! variable); revolute and continuous joints rotate, prismatic ones
//! translate, fixed ones only place. Floating and planar joints, and mimic
//! joints, are refused with the joint's name.

use std::collections::HashMap;

struct Joint<'a> {
    name: &'a str,
    kind: &'a str,
    parent: &'a str,
    xyz: [f64; 3],
    rpy: [f64; 3],
    axis: [f64; 3],
    mimic: bool,
}

fn numbers(
    s: Option<&str>,
    default: [f64; 3],
    what: &str,
    joint: &str,
) -> Result<[f64; 3], String> {
    let Some(s) = s else { return Ok(default) };
    let parts: Vec<&str> = s.split_whitespace().collect();
    let values: Result<Vec<f64>, _> = parts.iter().map(|p| p.parse::<f64>()).collect();
    match values {
        Ok(v) if v.len() == 3 && v.iter().all(|x| x.is_finite()) => Ok([v[0], v[1], v[2]]),
        _ => Err(format!(
            "joint `{joint}`: {what}=\"{s}\" is not three finite numbers"
        )),
    }
}

/// An angle in the chain language: exact degrees where it is a multiple of
/// 15° to 1e-12 rad (the run-time chain's DH rows are written with it too).
pub fn angle(x: f64) -> String {
    let degrees = x.to_degrees();
    let fifteens = (degrees / 15.0).round();
    if (x - (fifteens * 15.0).to_radians()).abs() < 1e-12 {
        format!("{}°", fifteens * 15.0)
    } else {
        format!("{x}")
    }
}

/// The chain language for the path from `base` to `tip` in the URDF text
/// `xml`, or what is wrong, naming the joint or link.
pub fn chain_text(xml: &str, base: &str, tip: &str) -> Result<String, String> {
    let doc = roxmltree::Document::parse(xml).map_err(|e| format!("not a URDF file: {e}"))?;
    let robot = doc.root_element();
    if robot.tag_name().name() != "robot" {
        return Err(format!(
            "not a URDF file: the root element is <{}>, not <robot>",
            robot.tag_name().name()
        ));
    }
    let links: Vec<&str> = robot
        .children()
        .filter(|n| n.has_tag_name("link"))
        .filter_map(|n| n.attribute("name"))
        .collect();
    for (role, link) in [("base", base), ("tip", tip)] {
        if !links.contains(&link) {
            return Err(format!(
                "the {role} link `{link}` is not in the file; its links are {}",
                links.join(", ")
            ));
        }
    }
    let mut by_child: HashMap<&str, Joint> = HashMap::new();
    for j in robot.children().filter(|n| n.has_tag_name("joint")) {
        let name = j.attribute("name").unwrap_or("(unnamed)");
        let child_of = |tag: &str| {
            j.children()
                .find(|n| n.has_tag_name(tag))
                .and_then(|n| n.attribute("link"))
                .ok_or_else(|| format!("joint `{name}` has no <{tag} link=…>"))
        };
        let origin = j.children().find(|n| n.has_tag_name("origin"));
        let axis = j.children().find(|n| n.has_tag_name("axis"));
        let joint = Joint {
            name,
            kind: j.attribute("type").unwrap_or(""),
            parent: child_of("parent")?,
            xyz: numbers(
                origin.and_then(|o| o.attribute("xyz")),
                [0.0; 3],
                "xyz",
                name,
            )?,
            rpy: numbers(
                origin.and_then(|o| o.attribute("rpy")),
                [0.0; 3],
                "rpy",
                name,
            )?,
            axis: numbers(
                axis.and_then(|a| a.attribute("xyz")),
                [1.0, 0.0, 0.0],
                "axis",
                name,
            )?,
            mimic: j.children().any(|n| n.has_tag_name("mimic")),
        };
        by_child.insert(child_of("child")?, joint);
    }
    let mut path = Vec::new();
    let mut link = tip;
    while link != base {
        if path.len() > by_child.len() {
            return Err(format!(
                "the links above `{tip}` form a cycle that never reaches `{base}`"
            ));
        }
        let Some(j) = by_child.get(link) else {
            return Err(format!(
                "no serial path from `{base}` to `{tip}`: `{link}` has no parent joint"
            ));
        };
        path.push(j);
        link = j.parent;
    }
    path.reverse();
    let mut factors = Vec::new();
    let mut joint = 0;
    for j in path {
        for (axis, x) in ["Tx", "Ty", "Tz"].iter().zip(j.xyz) {
            if x != 0.0 {
                factors.push(format!("{axis}({x})"));
            }
        }
        for (axis, x) in [("Rz", j.rpy[2]), ("Ry", j.rpy[1]), ("Rx", j.rpy[0])] {
            if x != 0.0 {
                factors.push(format!("{axis}({})", angle(x)));
            }
        }
        let moves = match j.kind {
            "fixed" => continue,
            "revolute" | "continuous" => 'R',
            "prismatic" => 'T',
            other => {
                return Err(format!(
                    "joint `{}` is {other:?}: a chain's joints are revolute, continuous, \
                     prismatic or fixed",
                    j.name
                ));
            }
        };
        if j.mimic {
            return Err(format!(
                "joint `{}` mimics another: its variable is not its own, which a chain's \
                 joints must be",
                j.name
            ));
        }
        let norm = j.axis.iter().map(|x| x * x).sum::<f64>().sqrt();
        let unit = j.axis.map(|x| x / norm);
        let Some(k) = (0..3).find(|&k| (unit[k].abs() - 1.0).abs() < 1e-12) else {
            return Err(format!(
                "joint `{}` moves about the axis {:?}: only the coordinate axes (either sign) \
                 are elementary transforms",
                j.name, j.axis
            ));
        };
        joint += 1;
        let sign = if unit[k] < 0.0 { "-" } else { "" };
        factors.push(format!("{moves}{}({sign}q{joint})", ['x', 'y', 'z'][k]));
    }
    if joint == 0 {
        return Err(format!(
            "the path from `{base}` to `{tip}` has no moving joint"
        ));
    }
    Ok(factors.join(" "))
}

#[cfg(test)]
mod tests {
    use super::*;

    const ARM: &str = r#"<robot name="arm">
      <link name="base"/><link name="upper"/><link name="fore"/><link name="hand"/>
      <joint name="shoulder" type="revolute">
        <parent link="base"/><child link="upper"/>
        <origin xyz="0 0 0.3" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
      </joint>
      <joint name="slide" type="prismatic">
        <parent link="upper"/><child link="fore"/>
        <origin xyz="0.2 0 0" rpy="0 0 0.25"/><axis xyz="0 -1 0"/>
      </joint>
      <joint name="mount" type="fixed">
        <parent link="fore"/><child link="hand"/><origin xyz="0 0 0.05"/>
      </joint>
    </robot>"#;

    #[test]
    fn the_path_becomes_elementary_transforms() {
        assert_eq!(
            chain_text(ARM, "base", "hand").unwrap(),
            "Tz(0.3) Rx(90°) Rz(q1) Tx(0.2) Rz(0.25) Ty(-q2) Tz(0.05)"
        );
        assert_eq!(
            chain_text(ARM, "upper", "fore").unwrap(),
            "Tx(0.2) Rz(0.25) Ty(-q1)"
        );
        // An axis need not be a unit vector.
        let scaled = ARM.replace("<axis xyz=\"0 0 1\"/>", "<axis xyz=\"0 0 2.5\"/>");
        assert_eq!(
            chain_text(&scaled, "base", "hand").unwrap(),
            chain_text(ARM, "base", "hand").unwrap()
        );
    }

    #[test]
    fn what_is_wrong_is_named() {
        let e = |xml: &str, base, tip| chain_text(xml, base, tip).unwrap_err();
        assert!(e(ARM, "base", "wrist").contains("the tip link `wrist` is not in the file"));
        assert!(e(ARM, "hand", "base").contains("no serial path from `hand` to `base`"));
        // Every joint on the way up and still not at the base: not a cycle.
        let apart = ARM.replace(
            "<link name=\"hand\"/>",
            "<link name=\"hand\"/><link name=\"camera\"/>",
        );
        assert!(
            e(&apart, "camera", "hand")
                .contains("no serial path from `camera` to `hand`: `base` has no parent joint")
        );
        assert!(e(ARM, "fore", "hand").contains("no moving joint"));
        let skew = ARM.replace("0 -1 0", "0 1 1");
        assert!(e(&skew, "base", "hand").contains("joint `slide` moves about the axis"));
        let cycle = ARM.replace(
            "<parent link=\"base\"/><child link=\"upper\"/>",
            "<parent link=\"fore\"/><child link=\"upper\"/>",
        );
        assert!(e(&cycle, "base", "hand").contains("form a cycle"));
        let floating = ARM.replace("\"prismatic\"", "\"floating\"");
        assert!(e(&floating, "base", "hand").contains("joint `slide` is \"floating\""));
        assert!(e("<robot", "a", "b").starts_with("not a URDF file"));
        let bad = ARM.replace("0.2 0 0", "0.2 0");
        assert!(e(&bad, "base", "hand").contains("xyz=\"0.2 0\" is not three finite numbers"));
    }
}
