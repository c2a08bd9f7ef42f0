//! The run-time [`Chain`]: a serial chain chosen while the program runs
//! (from a configuration string, DH rows, or a URDF file a robot vendor
//! ships), derived by the engine `chain!` uses, so its formulas are the
//! macro's, and evaluated by [`crate::interpreter`] instead of a compiler.

use crate::interpreter::{Code, LANES, Row};
use crate::{Joint, NotARotation, Twist};
use alloc::format;
use alloc::string::{String, ToString};
use alloc::vec;
use alloc::vec::Vec;
use core::fmt;
use core::str::FromStr;
use kinematics_gen::chain::derive::{ChainKinematics, columns, derive};
use kinematics_gen::chain::singular::Singular;
use kinematics_gen::chain::urdf::{self, angle};
use kinematics_gen::chain::walk::Pose;
use kinematics_spec::chain::{Chain as Spec, Motion, ParseChainError};
use nalgebra::{
    Isometry3, Matrix3, Matrix4, Matrix6xX, Rotation3, Translation3, UnitQuaternion, Vector3,
};

/// What a [`Chain`] could not be built from, or a call it could not answer.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum ChainError {
    /// The chain language did not read: the grammar's error, with the byte
    /// range of the offending token.
    Parse(ParseChainError),
    /// A named dimension of the chain was given no value.
    MissingDimension(String),
    /// A value was given for a name the chain does not have.
    UnknownDimension {
        /// The name given.
        name: String,
        /// The chain's names.
        known: Vec<String>,
    },
    /// The URDF could not be read, or has no path from the base to the tip:
    /// what is wrong, naming the joint or link.
    Urdf(String),
    /// A base or tool transform's rotation block is not a rotation.
    NotRigid(NotARotation),
    /// A base or tool transform is not homogeneous: an entry is not finite,
    /// or its last row is not `(0, 0, 0, 1)`.
    NotHomogeneous(String),
    /// A joint vector has the wrong length.
    Length {
        /// What the slice holds (`"q"`, `"qd"`, `"qdd"`, `"out"`).
        what: &'static str,
        /// The length expected.
        expected: usize,
        /// The length given.
        got: usize,
    },
}

impl fmt::Display for ChainError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ChainError::Parse(e) => write!(f, "{e} (bytes {:?})", e.range()),
            ChainError::MissingDimension(name) => write!(
                f,
                "the chain's length `{name}` has no value: give it to Chain::new"
            ),
            ChainError::UnknownDimension { name, known } => {
                write!(
                    f,
                    "the chain has no length `{name}`; its lengths: {known:?}"
                )
            }
            ChainError::Urdf(why) => write!(f, "{why}"),
            ChainError::NotRigid(e) => write!(f, "a base or tool transform is {e}"),
            ChainError::NotHomogeneous(m) => write!(
                f,
                "a base or tool transform must be finite and end in the row (0, 0, 0, 1); got {m}"
            ),
            ChainError::Length {
                what,
                expected,
                got,
            } => write!(f, "{what} has {got} values; this chain needs {expected}"),
        }
    }
}

impl core::error::Error for ChainError {}

/// One row of Denavit–Hartenberg parameters, as the Robotics Toolbox's
/// `DHRobot` reads its links: for a revolute joint θ = q + `offset`, for a
/// prismatic one d = q + `offset`; lengths in the unit of the chain, angles
/// in radians.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DhRow {
    /// θ, the rotation about z (its constant part for a revolute joint: use 0).
    pub theta: f64,
    /// d, the translation along z (its constant part for a prismatic joint: use 0).
    pub d: f64,
    /// a, the translation along x.
    pub a: f64,
    /// α, the rotation about x.
    pub alpha: f64,
    /// Added to the joint variable.
    pub offset: f64,
    /// Revolute (in θ) or prismatic (in d).
    pub joint: Joint,
}

/// The quantities a [`Chain`] computes over many configurations with
/// [`Chain::batch`]; each is written per row in the row-major order of its
/// array (as NumPy reads it).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum ChainQuantity {
    /// `tool_to_base_matrix`, 4×4.
    ToolToBase,
    /// `jacobian_base`, 6×n.
    JacobianBase,
    /// `jacobian_tool`, 6×n.
    JacobianTool,
    /// `jacobian_base_dot`, 6×n, from `q` and `qd`.
    JacobianBaseDot,
    /// `tool_velocity` `(v, ω)`, 6, from `q` and `qd`.
    ToolVelocity,
    /// `tool_acceleration` `(a, α)`, 6, from `q`, `qd` and `qdd`.
    ToolAcceleration,
    /// `link_to_base`, n × 4×4: the matrices straight from the program, as
    /// `tool_to_base_matrix` gives the tool's (the `Isometry3`s of
    /// `link_to_base` round each rotation through a quaternion).
    LinkToBase,
    /// `singular_factors`, one per factor of det J.
    SingularFactors,
}

impl ChainQuantity {
    /// How many joint vectors it reads: 1 (`q`), 2 (`q`, `qd`) or 3.
    pub fn inputs(self) -> usize {
        match self {
            ChainQuantity::JacobianBaseDot | ChainQuantity::ToolVelocity => 2,
            ChainQuantity::ToolAcceleration => 3,
            _ => 1,
        }
    }
}

/// The factors of det J of a six-joint chain with a spherical wrist.
#[derive(Clone, Debug)]
struct Factors {
    conditions: Vec<String>,
    degrees: Vec<i32>,
    code: Code,
}

/// A serial chain built at run time, with the methods of a `chain!` type
/// and the same formulas.
///
/// ```
/// use kinematics::Chain;
/// // The planar two-link arm, lengths 1 and 0.5.
/// let arm = Chain::new("Rz(q1) Tx(l1) Rz(q2) Tx(l2)", &[("l1", 1.0), ("l2", 0.5)]).unwrap();
/// let p = arm.tool_to_base(&[0.3, 0.4]).unwrap().translation.vector;
/// assert!((p.x - (0.3f64.cos() + 0.5 * 0.7f64.cos())).abs() < 1e-15);
/// assert_eq!(arm.dof(), 2);
/// assert!(arm.formulas().contains("C12 = cos(q1 + q2)"));
/// // A configuration of the wrong length is an error, not a panic.
/// assert!(arm.jacobian_base(&[0.3]).is_err());
/// ```
#[derive(Clone, Debug)]
pub struct Chain {
    source: String,
    spec: Spec,
    dimensions: Vec<f64>,
    formulas: String,
    size: f64,
    pose: Code,
    links: Code,
    jacobian_base: Code,
    jacobian_tool: Code,
    jacobian_base_dot: Code,
    velocity: Code,
    acceleration: Code,
    singular: Option<Factors>,
}

/// `+ x` or `- |x|` after a joint variable, nothing for 0.
fn offset(x: f64, text: impl Fn(f64) -> String) -> String {
    if x == 0.0 {
        String::new()
    } else if x < 0.0 {
        format!(" - {}", text(-x))
    } else {
        format!(" + {}", text(x))
    }
}

/// A rigid transform in the chain language: `Tx Ty Tz Rz Ry Rx`, the
/// rotation by its body 3-2-1 angles.
fn rigid(m: &Matrix4<f64>) -> Result<String, ChainError> {
    let bottom = [m[(3, 0)], m[(3, 1)], m[(3, 2)], m[(3, 3)]];
    if bottom != [0.0, 0.0, 0.0, 1.0] || !m.iter().all(|x| x.is_finite()) {
        return Err(ChainError::NotHomogeneous(format!("{m}")));
    }
    let r: Matrix3<f64> = m.fixed_view::<3, 3>(0, 0).into_owned();
    let angles = crate::sequences::Body321
        .try_angles_from_body_to_base(&r)
        .map_err(ChainError::NotRigid)?;
    let mut text = String::new();
    for (axis, x) in ["x", "y", "z"]
        .iter()
        .zip([m[(0, 3)], m[(1, 3)], m[(2, 3)]])
    {
        if x != 0.0 {
            text.push_str(&format!("T{axis}({x}) "));
        }
    }
    for (axis, x) in ["z", "y", "x"]
        .iter()
        .zip([angles[0], angles[1], angles[2]])
    {
        if x != 0.0 {
            text.push_str(&format!("R{axis}({}) ", angle(x)));
        }
    }
    Ok(text)
}

impl Chain {
    /// The chain written in the chain language (the grammar of
    /// [`spec::chain`](crate::spec::chain), that of `chain!`), with a value
    /// for each named length.
    ///
    /// # Errors
    /// [`ChainError::Parse`] with the grammar's message and byte range,
    /// [`ChainError::MissingDimension`] or [`ChainError::UnknownDimension`].
    pub fn new(chain: &str, dimensions: &[(&str, f64)]) -> Result<Chain, ChainError> {
        let spec: Spec = chain.parse().map_err(ChainError::Parse)?;
        let names = spec.dimensions().to_vec();
        for (name, _) in dimensions {
            if !names.iter().any(|n| n == name) {
                return Err(ChainError::UnknownDimension {
                    name: (*name).to_string(),
                    known: names,
                });
            }
        }
        let values = names
            .iter()
            .map(|n| {
                dimensions
                    .iter()
                    .rev()
                    .find(|(name, _)| name == n)
                    .map(|&(_, v)| v)
                    .ok_or_else(|| ChainError::MissingDimension(n.clone()))
            })
            .collect::<Result<Vec<f64>, _>>()?;
        Ok(Chain::derived(chain.to_string(), spec, values))
    }

    /// The chain of Denavit–Hartenberg rows, standard (`Rz(θ) Tz(d) Tx(a)
    /// Rx(α)` per row) or modified (Craig's `Rx(α) Tx(a) Rz(θ) Tz(d)`), with
    /// the base transform before the first row and the tool transform after
    /// the last (4×4 homogeneous, body to base), as the Robotics Toolbox's
    /// `DHRobot(links, base=, tool=)` composes them. Angles that are
    /// multiples of 15° (to 1e-12 rad) are read as exact degrees.
    ///
    /// # Errors
    /// [`ChainError::NotHomogeneous`] or [`ChainError::NotRigid`] for a base
    /// or tool that is not a rigid transform; [`ChainError::Parse`] for
    /// non-finite parameters or no rows.
    pub fn from_dh(
        rows: &[DhRow],
        modified: bool,
        base: Option<&Matrix4<f64>>,
        tool: Option<&Matrix4<f64>>,
    ) -> Result<Chain, ChainError> {
        let mut text = String::new();
        if let Some(base) = base {
            text.push_str(&rigid(base)?);
        }
        for (i, row) in rows.iter().enumerate() {
            let q = i + 1;
            let (theta, d) = match row.joint {
                Joint::Revolute => (
                    format!("q{q}{}", offset(row.offset + row.theta, angle)),
                    format!("{}", row.d),
                ),
                Joint::Prismatic => (
                    angle(row.theta),
                    format!("q{q}{}", offset(row.offset + row.d, |x| format!("{x}"))),
                ),
            };
            let (a, alpha) = (format!("{}", row.a), angle(row.alpha));
            text.push_str(&if modified {
                format!("MDH(alpha={alpha}, a={a}, theta={theta}, d={d}) ")
            } else {
                format!("DH(theta={theta}, d={d}, a={a}, alpha={alpha}) ")
            });
        }
        if let Some(tool) = tool {
            text.push_str(&rigid(tool)?);
        }
        Chain::new(&text, &[])
    }

    /// The serial path from link `base` to link `tip` of a URDF document
    /// (its text), each joint's origin and motion written in the chain
    /// language.
    ///
    /// # Errors
    /// [`ChainError::Urdf`], naming the joint or link.
    pub fn from_urdf(xml: &str, base: &str, tip: &str) -> Result<Chain, ChainError> {
        let text = urdf::chain_text(xml, base, tip).map_err(ChainError::Urdf)?;
        Chain::new(&text, &[])
    }

    /// [`from_urdf`](Self::from_urdf) of a file.
    ///
    /// # Errors
    /// [`ChainError::Urdf`] if the file cannot be read, or as `from_urdf`.
    pub fn from_urdf_file(
        path: impl AsRef<std::path::Path>,
        base: &str,
        tip: &str,
    ) -> Result<Chain, ChainError> {
        let path = path.as_ref();
        let xml = std::fs::read_to_string(path)
            .map_err(|e| ChainError::Urdf(format!("cannot read {}: {e}", path.display())))?;
        Chain::from_urdf(&xml, base, tip)
    }

    fn derived(source: String, spec: Spec, dimensions: Vec<f64>) -> Chain {
        let k: ChainKinematics = derive(&spec);
        let links: Vec<_> = k.links.iter().flat_map(Pose::roots).collect();
        let singular = match &k.singular {
            Singular::Factors(f) => Some(Factors {
                conditions: k.singular_conditions(),
                degrees: f.iter().map(|f| f.degree).collect(),
                code: Code::new(&k, &f.iter().map(|f| f.value).collect::<Vec<_>>()),
            }),
            _ => None,
        };
        let size = spec
            .factors()
            .iter()
            .filter(|f| f.motion == Motion::Translation)
            .map(|f| f.value.constant.plain.abs())
            .sum::<f64>()
            + dimensions.iter().map(|d| d.abs()).sum::<f64>();
        Chain {
            formulas: kinematics_gen::emit::chain_table::table(&k),
            pose: Code::new(&k, &k.tool.roots()),
            links: Code::new(&k, &links),
            jacobian_base: Code::new(&k, &columns(&k.jacobian_base)),
            jacobian_tool: Code::new(&k, &columns(&k.jacobian_tool)),
            jacobian_base_dot: Code::new(&k, &columns(&k.jacobian_base_dot)),
            velocity: Code::new(&k, &k.velocity),
            acceleration: Code::new(&k, &k.acceleration),
            singular,
            size,
            dimensions,
            spec,
            source,
        }
    }

    /// The chain language it was built from (for DH rows and URDF files,
    /// as written for them): with [`dimensions`](Self::dimensions), what
    /// [`new`](Self::new) takes to build it again.
    pub fn source(&self) -> &str {
        &self.source
    }

    /// Each named length with its value, in order of first use.
    pub fn dimensions(&self) -> Vec<(&str, f64)> {
        self.spec
            .dimensions()
            .iter()
            .map(String::as_str)
            .zip(self.dimensions.iter().copied())
            .collect()
    }

    /// The number of joints.
    pub fn dof(&self) -> usize {
        self.spec.dof()
    }

    /// Each joint's kind, in order.
    pub fn joints(&self) -> &[Joint] {
        self.spec.joints()
    }

    /// The chain as elementary transforms (DH rows and URDF joints written
    /// out), in the chain language.
    pub fn spec(&self) -> &Spec {
        &self.spec
    }

    /// Every formula, as the table `chain!`'s `FORMULAS` holds.
    pub fn formulas(&self) -> &str {
        &self.formulas
    }

    /// Where det J vanishes, one condition a factor (six-joint chains with a
    /// spherical wrist; empty otherwise), as `chain!`'s `SINGULAR_FACTORS`.
    pub fn singular_conditions(&self) -> &[String] {
        self.singular.as_ref().map_or(&[], |f| &f.conditions)
    }

    fn check(&self, what: &'static str, x: &[f64]) -> Result<(), ChainError> {
        if x.len() == self.dof() {
            Ok(())
        } else {
            Err(ChainError::Length {
                what,
                expected: self.dof(),
                got: x.len(),
            })
        }
    }

    fn row<'a>(&'a self, q: &'a [f64], qd: &'a [f64], qdd: &'a [f64]) -> Row<'a> {
        Row {
            q,
            qd,
            qdd,
            dimensions: &self.dimensions,
        }
    }

    fn run(&self, code: &Code, q: &[f64], qd: &[f64], qdd: &[f64]) -> Vec<f64> {
        let mut out = vec![0.0; code.outputs()];
        code.run(self.row(q, qd, qdd), &mut out);
        out
    }

    /// The tool's pose, tool components to base components (rtb's `fkine`,
    /// Pinocchio's `oMf`), as `chain!`'s `tool_to_base`.
    ///
    /// # Errors
    /// [`ChainError::Length`] if `q` does not have [`dof`](Self::dof) values.
    pub fn tool_to_base(&self, q: &[f64]) -> Result<Isometry3<f64>, ChainError> {
        self.check("q", q)?;
        Ok(isometry(&self.run(&self.pose, q, &[], &[])))
    }

    /// [`tool_to_base`](Self::tool_to_base) as a 4×4 homogeneous transform.
    ///
    /// # Errors
    /// As `tool_to_base`.
    pub fn tool_to_base_matrix(&self, q: &[f64]) -> Result<Matrix4<f64>, ChainError> {
        self.check("q", q)?;
        Ok(homogeneous(&self.run(&self.pose, q, &[], &[])))
    }

    /// The inverse of [`tool_to_base`](Self::tool_to_base).
    ///
    /// # Errors
    /// As `tool_to_base`.
    pub fn base_to_tool(&self, q: &[f64]) -> Result<Isometry3<f64>, ChainError> {
        Ok(self.tool_to_base(q)?.inverse())
    }

    /// The pose of every link's frame (after each DH row, or after each
    /// joint's own factor), as `chain!`'s `link_to_base`.
    ///
    /// # Errors
    /// As `tool_to_base`.
    pub fn link_to_base(&self, q: &[f64]) -> Result<Vec<Isometry3<f64>>, ChainError> {
        self.check("q", q)?;
        Ok(self
            .run(&self.links, q, &[], &[])
            .chunks(12)
            .map(isometry)
            .collect())
    }

    /// The geometric Jacobian in base components, 6×n with rows (v, ω)
    /// (rtb's `jacob0`, Pinocchio's `LOCAL_WORLD_ALIGNED`).
    ///
    /// # Errors
    /// As `tool_to_base`.
    pub fn jacobian_base(&self, q: &[f64]) -> Result<Matrix6xX<f64>, ChainError> {
        self.check("q", q)?;
        Ok(Matrix6xX::from_column_slice(&self.run(
            &self.jacobian_base,
            q,
            &[],
            &[],
        )))
    }

    /// The geometric Jacobian in tool components, 6×n with rows (v, ω)
    /// (rtb's `jacobe`, Pinocchio's `LOCAL`).
    ///
    /// # Errors
    /// As `tool_to_base`.
    pub fn jacobian_tool(&self, q: &[f64]) -> Result<Matrix6xX<f64>, ChainError> {
        self.check("q", q)?;
        Ok(Matrix6xX::from_column_slice(&self.run(
            &self.jacobian_tool,
            q,
            &[],
            &[],
        )))
    }

    /// J̇, the time derivative of [`jacobian_base`](Self::jacobian_base) at
    /// joint rates `qd`.
    ///
    /// # Errors
    /// [`ChainError::Length`] if `q` or `qd` does not have `dof` values.
    pub fn jacobian_base_dot(&self, q: &[f64], qd: &[f64]) -> Result<Matrix6xX<f64>, ChainError> {
        self.check("q", q)?;
        self.check("qd", qd)?;
        Ok(Matrix6xX::from_column_slice(&self.run(
            &self.jacobian_base_dot,
            q,
            qd,
            &[],
        )))
    }

    /// The tool's velocity `J q̇` in base components.
    ///
    /// # Errors
    /// As `jacobian_base_dot`.
    pub fn tool_velocity(&self, q: &[f64], qd: &[f64]) -> Result<Twist<f64>, ChainError> {
        self.check("q", q)?;
        self.check("qd", qd)?;
        Ok(twist(&self.run(&self.velocity, q, qd, &[])))
    }

    /// The tool's acceleration `J q̈ + J̇ q̇` in base components.
    ///
    /// # Errors
    /// [`ChainError::Length`] if `q`, `qd` or `qdd` does not have `dof`
    /// values.
    pub fn tool_acceleration(
        &self,
        q: &[f64],
        qd: &[f64],
        qdd: &[f64],
    ) -> Result<Twist<f64>, ChainError> {
        self.check("q", q)?;
        self.check("qd", qd)?;
        self.check("qdd", qdd)?;
        Ok(twist(&self.run(&self.acceleration, q, qd, qdd)))
    }

    /// The factors of det J at `q`, in the order of
    /// [`singular_conditions`](Self::singular_conditions) (empty where det J
    /// does not factor).
    ///
    /// # Errors
    /// As `tool_to_base`.
    pub fn singular_factors(&self, q: &[f64]) -> Result<Vec<f64>, ChainError> {
        self.check("q", q)?;
        Ok(match &self.singular {
            Some(f) => self.run(&f.code, q, &[], &[]),
            None => Vec::new(),
        })
    }

    /// The first of [`singular_conditions`](Self::singular_conditions) that
    /// holds at `q` (a factor below √ε times the chain's size to the
    /// factor's power of length, as `chain!`'s `is_singular`), or `None`.
    ///
    /// # Errors
    /// As `tool_to_base`.
    pub fn is_singular(&self, q: &[f64]) -> Result<Option<&str>, ChainError> {
        let values = self.singular_factors(q)?;
        let Some(f) = &self.singular else {
            return Ok(None);
        };
        let threshold = crate::singularity_threshold::<f64>();
        Ok(values
            .iter()
            .zip(&f.degrees)
            .position(|(v, &d)| v.abs() < threshold * self.size.powi(d))
            .map(|i| f.conditions[i].as_str()))
    }

    /// The values per row of `quantity`, in the row-major order of its array.
    pub fn width(&self, quantity: ChainQuantity) -> usize {
        let n = self.dof();
        match quantity {
            ChainQuantity::ToolToBase => 16,
            ChainQuantity::JacobianBase
            | ChainQuantity::JacobianTool
            | ChainQuantity::JacobianBaseDot => 6 * n,
            ChainQuantity::ToolVelocity | ChainQuantity::ToolAcceleration => 6,
            ChainQuantity::LinkToBase => 16 * n,
            ChainQuantity::SingularFactors => self.singular_conditions().len(),
        }
    }

    fn code(&self, quantity: ChainQuantity) -> Option<&Code> {
        Some(match quantity {
            ChainQuantity::ToolToBase => &self.pose,
            ChainQuantity::JacobianBase => &self.jacobian_base,
            ChainQuantity::JacobianTool => &self.jacobian_tool,
            ChainQuantity::JacobianBaseDot => &self.jacobian_base_dot,
            ChainQuantity::ToolVelocity => &self.velocity,
            ChainQuantity::ToolAcceleration => &self.acceleration,
            ChainQuantity::LinkToBase => &self.links,
            ChainQuantity::SingularFactors => &self.singular.as_ref()?.code,
        })
    }

    /// `quantity` for every configuration: `q`, `qd`, `qdd` hold one row of
    /// `dof` values per configuration (those `quantity` does not read may be
    /// empty), `out` one row of [`width`](Self::width) values, written in
    /// the row-major order of the quantity's array (a 4×4 pose row by row, a
    /// Jacobian 6 rows of n). Sixteen rows run at once, on
    /// the machine's threads from 16 384 rows; each row's values are those of
    /// the single-configuration method to the bit.
    ///
    /// ```
    /// use kinematics::{Chain, ChainQuantity};
    /// let arm: Chain = "Rz(q1) Tx(1) Rz(q2) Tx(0.5)".parse().unwrap();
    /// let q: Vec<f64> = (0..20).map(|i| 0.1 * i as f64).collect(); // 10 configurations
    /// let mut out = vec![0.0; 10 * arm.width(ChainQuantity::JacobianBase)];
    /// arm.batch(ChainQuantity::JacobianBase, &q, &[], &[], &mut out).unwrap();
    /// let j = arm.jacobian_base(&q[6..8]).unwrap(); // configuration 3
    /// assert_eq!(out[3 * 12 + 1], j[(0, 1)]); // row 0, column 1
    /// ```
    ///
    /// # Errors
    /// [`ChainError::Length`] if a slice's length is not rows × its width.
    pub fn batch(
        &self,
        quantity: ChainQuantity,
        q: &[f64],
        qd: &[f64],
        qdd: &[f64],
        out: &mut [f64],
    ) -> Result<(), ChainError> {
        let n = self.dof().max(1);
        let rows = q.len() / n;
        let width = self.width(quantity);
        let slices = [("q", q), ("qd", qd), ("qdd", qdd)];
        for (k, (what, x)) in slices.iter().enumerate() {
            let expected = if k < quantity.inputs() {
                rows * self.dof()
            } else {
                x.len()
            };
            if x.len() != expected || q.len() != rows * self.dof() {
                return Err(ChainError::Length {
                    what,
                    expected,
                    got: x.len(),
                });
            }
        }
        if out.len() != rows * width {
            return Err(ChainError::Length {
                what: "out",
                expected: rows * width,
                got: out.len(),
            });
        }
        let Some(code) = self.code(quantity) else {
            return Ok(());
        };
        // The slices it does not read are not sliced.
        let unused: &[f64] = &[];
        let inputs = [
            q,
            if quantity.inputs() > 1 { qd } else { unused },
            if quantity.inputs() > 2 { qdd } else { unused },
        ];
        let threads = threads(rows);
        if threads < 2 {
            self.rows(quantity, code, inputs, 0, out);
            return Ok(());
        }
        let per = rows.div_ceil(threads);
        std::thread::scope(|scope| {
            for (c, chunk) in out.chunks_mut(per * width).enumerate() {
                scope.spawn(move || self.rows(quantity, code, inputs, c * per, chunk));
            }
        });
        Ok(())
    }

    /// Rows `first..` of a batch into `out`, [`LANES`] at a time.
    fn rows(
        &self,
        quantity: ChainQuantity,
        code: &Code,
        inputs: [&[f64]; 3],
        first: usize,
        out: &mut [f64],
    ) {
        let n = self.dof();
        let width = self.width(quantity);
        let raw = code.outputs();
        fn at(x: &[f64], r: usize, n: usize) -> &[f64] {
            if x.is_empty() {
                x
            } else {
                &x[r * n..(r + 1) * n]
            }
        }
        let mut scratch = vec![0.0; LANES * raw];
        let mut blocks = out.chunks_mut(LANES * width);
        let mut r = first;
        for block in &mut blocks {
            let count = block.len() / width;
            if count == LANES {
                let rows: [Row<'_>; LANES] = core::array::from_fn(|l| {
                    self.row(
                        at(inputs[0], r + l, n),
                        at(inputs[1], r + l, n),
                        at(inputs[2], r + l, n),
                    )
                });
                let mut parts = scratch.chunks_mut(raw);
                let lanes: [&mut [f64]; LANES] =
                    core::array::from_fn(|_| parts.next().expect("LANES parts"));
                code.run_lanes(rows, lanes);
            } else {
                for l in 0..count {
                    let row = self.row(
                        at(inputs[0], r + l, n),
                        at(inputs[1], r + l, n),
                        at(inputs[2], r + l, n),
                    );
                    code.run(row, &mut scratch[l * raw..(l + 1) * raw]);
                }
            }
            for (o, s) in block.chunks_mut(width).zip(scratch.chunks(raw)) {
                arrange(quantity, n, s, o);
            }
            r += count;
        }
    }
}

/// From this many rows on, a batch is split over the machine's threads.
/// Measured on the Panda's pose (2 cores): at 4096 rows two threads took
/// 598 µs against one thread's 551 µs, the threads' start-up eating the gain.
const PARALLEL_ROWS: usize = 16_384;

fn threads(rows: usize) -> usize {
    if rows < PARALLEL_ROWS {
        return 1;
    }
    static AVAILABLE: std::sync::OnceLock<usize> = std::sync::OnceLock::new();
    *AVAILABLE.get_or_init(|| std::thread::available_parallelism().map_or(1, usize::from))
}

/// A program's outputs (`raw`) in the row-major order of the quantity's
/// array (`out`).
fn arrange(quantity: ChainQuantity, n: usize, raw: &[f64], out: &mut [f64]) {
    match quantity {
        ChainQuantity::ToolToBase => out.copy_from_slice(homogeneous(raw).transpose().as_slice()),
        ChainQuantity::LinkToBase => {
            for (o, pose) in out.chunks_mut(16).zip(raw.chunks(12)) {
                o.copy_from_slice(homogeneous(pose).transpose().as_slice());
            }
        }
        ChainQuantity::JacobianBase
        | ChainQuantity::JacobianTool
        | ChainQuantity::JacobianBaseDot => {
            for i in 0..6 {
                for j in 0..n {
                    out[i * n + j] = raw[j * 6 + i];
                }
            }
        }
        ChainQuantity::ToolVelocity
        | ChainQuantity::ToolAcceleration
        | ChainQuantity::SingularFactors => out.copy_from_slice(raw),
    }
}

/// Twelve pose values (rotation row-major, then the origin) as a 4×4.
fn homogeneous(o: &[f64]) -> Matrix4<f64> {
    Matrix4::new(
        o[0], o[1], o[2], o[9], o[3], o[4], o[5], o[10], o[6], o[7], o[8], o[11], 0.0, 0.0, 0.0,
        1.0,
    )
}

/// Twelve pose values as an `Isometry3`, as `chain!`'s `tool_to_base` builds it.
fn isometry(o: &[f64]) -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::new(o[9], o[10], o[11]),
        UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(Matrix3::new(
            o[0], o[1], o[2], o[3], o[4], o[5], o[6], o[7], o[8],
        ))),
    )
}

fn twist(o: &[f64]) -> Twist<f64> {
    Twist {
        linear: Vector3::new(o[0], o[1], o[2]),
        angular: Vector3::new(o[3], o[4], o[5]),
    }
}

/// A chain without named lengths, in the chain language.
impl FromStr for Chain {
    type Err = ChainError;

    fn from_str(s: &str) -> Result<Chain, ChainError> {
        Chain::new(s, &[])
    }
}
