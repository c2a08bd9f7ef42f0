//! An SVG figure of a sequence, like those in Kamman's unit (reference 000):
//! four panels, the base frame and then the frame after each rotation, each
//! labelled with the axis and angle of the rotation that produced it, the
//! base axes dashed behind for comparison. Drawn with the `svg` crate in a
//! fixed orthographic view (z up, x toward the viewer's lower left).

use kinematics_spec::Frame;
use kinematics_spec::Spec;
use svg::Document;
use svg::node::element::{Group, Line, Text as TextElement, Title};

type M3 = [[f64; 3]; 3];

/// The active rotation by `t` radians about axis 1, 2 or 3.
fn rotation(axis: u8, t: f64) -> M3 {
    let (s, c) = t.sin_cos();
    match axis {
        1 => [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]],
        2 => [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]],
        _ => [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]],
    }
}

fn mul(a: &M3, b: &M3) -> M3 {
    std::array::from_fn(|i| std::array::from_fn(|j| (0..3).map(|k| a[i][k] * b[k][j]).sum()))
}

/// The body-to-base matrices of the base frame and of the frames after one,
/// two and three rotations: their columns are the frames' axes in base
/// components.
pub(crate) fn frames(seq: &Spec, angles: [f64; 3]) -> [M3; 4] {
    let [a, b, c] = seq.axes();
    let q = [
        rotation(a, angles[0]),
        rotation(b, angles[1]),
        rotation(c, angles[2]),
    ];
    let identity = rotation(1, 0.0);
    let mut out = [identity; 4];
    for k in 0..3 {
        out[k + 1] = match seq.frame() {
            Frame::Body => mul(&out[k], &q[k]),
            Frame::Space => mul(&q[k], &out[k]),
        };
    }
    out
}

/// The view: screen coordinates (right, up) of a vector in base components.
pub(crate) fn project(v: [f64; 3]) -> (f64, f64) {
    let (azimuth, elevation) = (40f64.to_radians(), 20f64.to_radians());
    let right = [-azimuth.sin(), azimuth.cos(), 0.0];
    let up = [
        -elevation.sin() * azimuth.cos(),
        -elevation.sin() * azimuth.sin(),
        elevation.cos(),
    ];
    let dot = |a: [f64; 3]| a.iter().zip(v).map(|(x, y)| x * y).sum::<f64>();
    (dot(right), dot(up))
}

/// Panel size and axis length, in SVG user units.
pub(crate) const PANEL: f64 = 220.0;
/// Length of a drawn unit axis.
pub(crate) const SCALE: f64 = 80.0;
const TOP: f64 = 150.0;
const COLOURS: [&str; 3] = ["#c0392b", "#27ae60", "#2e6fd8"];
const NAMES: [&str; 4] = ["n", "a", "b", "e"];

/// Where panel `p` draws the tip of unit vector `v`.
pub fn tip(p: usize, v: [f64; 3]) -> (f64, f64) {
    let (x, y) = project(v);
    (PANEL * p as f64 + PANEL / 2.0 + SCALE * x, TOP - SCALE * y)
}

fn axis_line(p: usize, v: [f64; 3], colour: &str, dashed: bool) -> Line {
    let (x0, y0) = tip(p, [0.0; 3]);
    let (x1, y1) = tip(p, v);
    let line = Line::new()
        .set("x1", x0)
        .set("y1", y0)
        .set("x2", x1)
        .set("y2", y1)
        .set("stroke", colour)
        .set("stroke-width", if dashed { 1 } else { 2 });
    if dashed {
        line.set("stroke-dasharray", "4 3")
    } else {
        line
    }
}

fn label(x: f64, y: f64, text: String) -> TextElement {
    TextElement::new(text)
        .set("x", x)
        .set("y", y)
        .set("font-family", "sans-serif")
        .set("font-size", 13)
        .set("text-anchor", "middle")
}

/// The captions of the four panels.
pub(crate) fn captions(seq: &Spec, degrees: [f64; 3]) -> [String; 4] {
    let axes = seq.axes();
    std::array::from_fn(|p| match p {
        0 => "N: base frame".to_owned(),
        _ => {
            let k = p - 1;
            let about = match seq.frame() {
                Frame::Body => format!("{}{}", NAMES[k], axes[k]),
                Frame::Space => format!("n{}", axes[k]),
            };
            let frame = ["A", "B", "E: body"][k];
            format!("{frame}: θ{} = {}° about {about}", p, degrees[k])
        }
    })
}

/// The figure for angles given in degrees.
pub fn figure(seq: &Spec, degrees: [f64; 3]) -> Document {
    let angles = degrees.map(f64::to_radians);
    let frames = frames(seq, angles);
    let captions = captions(seq, degrees);
    let mut doc = Document::new()
        .set("viewBox", (0, 0, PANEL * 4.0, 270))
        .set("width", PANEL * 4.0)
        .set("height", 270)
        .add(Title::new(format!(
            "{seq}: {}",
            super::text::description(seq)
        )))
        .add(label(
            PANEL * 2.0,
            22.0,
            format!(
                "{seq}, θ = ({}°, {}°, {}°)",
                degrees[0], degrees[1], degrees[2]
            ),
        ));
    for (p, m) in frames.iter().enumerate() {
        let mut g = Group::new().set("id", format!("frame-{}", NAMES[p]));
        if p > 0 {
            for i in 0..3 {
                let e = std::array::from_fn(|j| f64::from(u8::from(i == j)));
                g = g.add(axis_line(p, e, "#999999", true));
            }
        }
        for i in 0..3 {
            let column = [m[0][i], m[1][i], m[2][i]];
            g = g.add(axis_line(p, column, COLOURS[i], false));
            let (x, y) = tip(p, column.map(|c| c * 1.15));
            g = g.add(label(x, y + 4.0, format!("{}{}", NAMES[p], i + 1)).set("fill", COLOURS[i]));
        }
        g = g.add(label(
            PANEL * p as f64 + PANEL / 2.0,
            255.0,
            captions[p].clone(),
        ));
        doc = doc.add(g);
    }
    doc
}
