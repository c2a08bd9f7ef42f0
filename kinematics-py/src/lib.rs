//! The compiled core of the `kinematics` Python package: a thin layer over
//! the runtime crate's batch kernels, in the manner of polars and
//! pydantic-core. The Python side (`python/kinematics/__init__.py`) checks
//! dtypes and shapes, broadcasts, and hands this module flat C-contiguous
//! arrays of one float dtype; this module reads them in place as vectors and
//! matrices, runs the SIMD kernels with the GIL released (split over
//! threads for large arrays) and reports the first singular row's index.
//!
//! NumPy's `(n, 3, 3)` arrays are row-major and nalgebra's matrices
//! column-major, so a buffer read as `Matrix3` is the transpose of the NumPy
//! matrix: a NumPy `[R]` is read as the `Rotation3` `[R]ᵀ`, and the kernel
//! for NumPy's `base_to_body` is `body_to_base`, written in place.

use bytemuck::Pod;
use kinematics::batch::Lanes;
use kinematics::nalgebra::{Matrix3, Quaternion, Rotation3, UnitQuaternion, Vector3};
use kinematics::{Sequence as Spec, Singularity};
use numpy::{Element, PyReadonlyArray1, PyReadwriteArray1};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyTuple;

/// From this many rows on, the work is split over the machine's threads.
/// Measured with `bench/bench.py` on 2 cores (ns per row, one thread against
/// split): at 4 000 rows 29 against 55, at 8 000 28 against 30, at 16 000 29
/// against 26, at 128 000 28 against 21; the split pays from about 10 000.
const PARALLEL_ROWS: usize = 16_384;

/// A rotation sequence, in the Rust grammar (`"3-2-1 body"`).
#[pyclass(module = "kinematics._kinematics", name = "Sequence", frozen, eq, hash)]
#[derive(Clone, Copy, PartialEq, Eq, Hash)]
struct Sequence(Spec);

/// What one call computes, with the shape of its inputs and output per row.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Quantity {
    BaseToBody,
    BodyToBase,
    OmegaMapBody,
    OmegaMapBase,
    OmegaBody,
    OmegaBase,
    RatesFromOmegaBody,
    RatesFromOmegaBase,
    OmegaDotBody,
    OmegaDotBase,
    AccelsFromOmegaDotBody,
    AccelsFromOmegaDotBase,
    Quaternion,
    AnglesFromBaseToBody,
    AnglesFromBodyToBase,
    AnglesFromQuaternion,
}

impl Quantity {
    fn parse(name: &str) -> PyResult<Quantity> {
        Ok(match name {
            "base_to_body" => Quantity::BaseToBody,
            "body_to_base" => Quantity::BodyToBase,
            "omega_map_body" => Quantity::OmegaMapBody,
            "omega_map_base" => Quantity::OmegaMapBase,
            "omega_body" => Quantity::OmegaBody,
            "omega_base" => Quantity::OmegaBase,
            "rates_from_omega_body" => Quantity::RatesFromOmegaBody,
            "rates_from_omega_base" => Quantity::RatesFromOmegaBase,
            "omega_dot_body" => Quantity::OmegaDotBody,
            "omega_dot_base" => Quantity::OmegaDotBase,
            "accels_from_omega_dot_body" => Quantity::AccelsFromOmegaDotBody,
            "accels_from_omega_dot_base" => Quantity::AccelsFromOmegaDotBase,
            "quaternion" => Quantity::Quaternion,
            "angles_from_base_to_body" => Quantity::AnglesFromBaseToBody,
            "angles_from_body_to_base" => Quantity::AnglesFromBodyToBase,
            "angles_from_quaternion" => Quantity::AnglesFromQuaternion,
            other => {
                return Err(PyValueError::new_err(format!(
                    "no quantity named {other:?}"
                )));
            }
        })
    }

    /// Scalars per row of each input, in order.
    fn inputs(self) -> &'static [usize] {
        match self {
            Quantity::BaseToBody
            | Quantity::BodyToBase
            | Quantity::OmegaMapBody
            | Quantity::OmegaMapBase
            | Quantity::Quaternion => &[3],
            Quantity::OmegaBody
            | Quantity::OmegaBase
            | Quantity::RatesFromOmegaBody
            | Quantity::RatesFromOmegaBase => &[3, 3],
            Quantity::OmegaDotBody
            | Quantity::OmegaDotBase
            | Quantity::AccelsFromOmegaDotBody
            | Quantity::AccelsFromOmegaDotBase => &[3, 3, 3],
            Quantity::AnglesFromBaseToBody | Quantity::AnglesFromBodyToBase => &[9],
            Quantity::AnglesFromQuaternion => &[4],
        }
    }

    /// Scalars per row of the output.
    fn output(self) -> usize {
        match self {
            Quantity::BaseToBody
            | Quantity::BodyToBase
            | Quantity::OmegaMapBody
            | Quantity::OmegaMapBase => 9,
            Quantity::Quaternion => 4,
            _ => 3,
        }
    }
}

fn vectors<T: Lanes + Pod>(x: &[T]) -> &[Vector3<T>] {
    bytemuck::cast_slice(x)
}

fn vectors_mut<T: Lanes + Pod>(x: &mut [T]) -> &mut [Vector3<T>] {
    bytemuck::cast_slice_mut(x)
}

/// Transposes each 3×3 block in place: column-major results become the
/// row-major matrices NumPy reads.
fn transpose_each<T: Pod>(out: &mut [T]) {
    for m in out.chunks_exact_mut(9) {
        m.swap(1, 3);
        m.swap(2, 6);
        m.swap(5, 7);
    }
}

/// A rate map or second-order inverse over rows: the batch kernel, and
/// where it reports a singular row, the scalar method row by row, which
/// decides exactly as a single call does. Returns the first singular row, or
/// with `nan`, writes NaN rows there and goes on.
fn checked<T: Lanes + Pod>(
    out: &mut [Vector3<T>],
    nan: bool,
    batch: impl Fn(&mut [Vector3<T>]) -> Result<(), Singularity>,
    scalar: impl Fn(usize) -> Result<Vector3<T>, Singularity>,
) -> Option<usize> {
    if batch(out).is_ok() {
        return None;
    }
    for (i, o) in out.iter_mut().enumerate() {
        match scalar(i) {
            Ok(v) => *o = v,
            Err(_) if nan => *o = Vector3::repeat(T::zero() / T::zero()),
            Err(_) => return Some(i),
        }
    }
    None
}

/// Computes `q` for the rows `inputs` into `out`, all flat; the first
/// singular row, if any.
fn compute<T: Lanes + Pod>(
    s: Spec,
    q: Quantity,
    inputs: &[&[T]],
    out: &mut [T],
    nan: bool,
) -> Option<usize> {
    let v = |k: usize| vectors(inputs[k]);
    match q {
        Quantity::BaseToBody => {
            s.body_to_base_batch(v(0), bytemuck::cast_slice_mut::<T, Rotation3<T>>(out))
        }
        Quantity::BodyToBase => {
            s.base_to_body_batch(v(0), bytemuck::cast_slice_mut::<T, Matrix3<T>>(out))
        }
        Quantity::OmegaMapBody => {
            s.omega_map_body_batch(v(0), bytemuck::cast_slice_mut(out));
            transpose_each(out);
        }
        Quantity::OmegaMapBase => {
            s.omega_map_base_batch(v(0), bytemuck::cast_slice_mut(out));
            transpose_each(out);
        }
        Quantity::OmegaBody => s.omega_body_batch(v(0), v(1), vectors_mut(out)),
        Quantity::OmegaBase => s.omega_base_batch(v(0), v(1), vectors_mut(out)),
        Quantity::OmegaDotBody => s.omega_dot_body_batch(v(0), v(1), v(2), vectors_mut(out)),
        Quantity::OmegaDotBase => s.omega_dot_base_batch(v(0), v(1), v(2), vectors_mut(out)),
        Quantity::RatesFromOmegaBody => {
            let (a, w) = (v(0), v(1));
            return checked(
                vectors_mut(out),
                nan,
                |o| s.rates_from_omega_body_batch(a, w, o),
                |i| s.rates_from_omega_body(&a[i], &w[i]),
            );
        }
        Quantity::RatesFromOmegaBase => {
            let (a, w) = (v(0), v(1));
            return checked(
                vectors_mut(out),
                nan,
                |o| s.rates_from_omega_base_batch(a, w, o),
                |i| s.rates_from_omega_base(&a[i], &w[i]),
            );
        }
        Quantity::AccelsFromOmegaDotBody => {
            let (a, d, w) = (v(0), v(1), v(2));
            return checked(
                vectors_mut(out),
                nan,
                |o| s.accels_from_omega_dot_body_batch(a, d, w, o),
                |i| s.accels_from_omega_dot_body(&a[i], &d[i], &w[i]),
            );
        }
        Quantity::AccelsFromOmegaDotBase => {
            let (a, d, w) = (v(0), v(1), v(2));
            return checked(
                vectors_mut(out),
                nan,
                |o| s.accels_from_omega_dot_base_batch(a, d, w, o),
                |i| s.accels_from_omega_dot_base(&a[i], &d[i], &w[i]),
            );
        }
        Quantity::Quaternion => {
            let mut qs = vec![UnitQuaternion::identity(); out.len() / 4];
            s.quaternion_batch(v(0), &mut qs);
            for (o, q) in out.chunks_exact_mut(4).zip(&qs) {
                o.copy_from_slice(q.coords.as_slice());
            }
        }
        // A NumPy [R] read column-major is [R]ᵀ, and the other way round.
        Quantity::AnglesFromBaseToBody => s.angles_from_body_to_base_batch(
            bytemuck::cast_slice::<T, Rotation3<T>>(inputs[0]),
            vectors_mut(out),
        ),
        Quantity::AnglesFromBodyToBase => s.angles_from_base_to_body_batch(
            bytemuck::cast_slice::<T, Matrix3<T>>(inputs[0]),
            vectors_mut(out),
        ),
        Quantity::AnglesFromQuaternion => {
            for (o, q) in vectors_mut(out).iter_mut().zip(inputs[0].chunks_exact(4)) {
                let q = UnitQuaternion::new_unchecked(Quaternion::new(q[3], q[0], q[1], q[2]));
                *o = s.angles_from_quaternion(&q);
            }
        }
    }
    None
}

/// [`compute`] over row ranges on scoped threads when there are enough rows.
fn compute_rows<T: Lanes + Pod + Send + Sync>(
    s: Spec,
    q: Quantity,
    inputs: &[&[T]],
    out: &mut [T],
    nan: bool,
) -> Option<usize> {
    let (sizes, width) = (q.inputs(), q.output());
    let rows = out.len() / width;
    // KINEMATICS_PARALLEL_ROWS moves the threshold and KINEMATICS_THREADS
    // caps the threads, so that the benchmark can measure where splitting
    // pays. The machine's parallelism is read once: it reads cgroup files,
    // which costs more than a small call's kernel.
    let setting = |name: &str| {
        std::env::var(name)
            .ok()
            .and_then(|t| t.parse::<usize>().ok())
    };
    if rows < setting("KINEMATICS_PARALLEL_ROWS").unwrap_or(PARALLEL_ROWS) {
        return compute(s, q, inputs, out, nan);
    }
    static AVAILABLE: std::sync::OnceLock<usize> = std::sync::OnceLock::new();
    let threads = setting("KINEMATICS_THREADS").unwrap_or_else(|| {
        *AVAILABLE.get_or_init(|| std::thread::available_parallelism().map_or(1, usize::from))
    });
    if threads < 2 {
        return compute(s, q, inputs, out, nan);
    }
    let per = rows.div_ceil(threads);
    std::thread::scope(|scope| {
        let handles: Vec<_> = out
            .chunks_mut(per * width)
            .enumerate()
            .map(|(c, chunk)| {
                let first = c * per;
                let last = first + chunk.len() / width;
                let part: Vec<&[T]> = inputs
                    .iter()
                    .zip(sizes)
                    .map(|(x, k)| &x[first * k..last * k])
                    .collect();
                scope.spawn(move || compute(s, q, &part, chunk, nan).map(|i| first + i))
            })
            .collect();
        handles
            .into_iter()
            .filter_map(|h| h.join().expect("a kernel thread panicked"))
            .min()
    })
}

/// Runs one dtype: borrows the flat arrays, checks their lengths against
/// `rows`, releases the GIL for the kernels.
fn run<T: Lanes + Pod + Element + Send + Sync>(
    py: Python<'_>,
    s: Spec,
    q: Quantity,
    inputs: &[Bound<'_, PyAny>],
    out: &Bound<'_, PyAny>,
    nan: bool,
) -> PyResult<Option<usize>> {
    let arrays = inputs
        .iter()
        .map(|x| x.extract::<PyReadonlyArray1<T>>())
        .collect::<PyResult<Vec<_>>>()?;
    let mut out = out.extract::<PyReadwriteArray1<T>>()?;
    let width = q.output();
    let out_slice = out
        .as_slice_mut()
        .map_err(|e| PyValueError::new_err(e.to_string()))?;
    let rows = out_slice.len() / width;
    let mut slices = Vec::with_capacity(arrays.len());
    for (a, k) in arrays.iter().zip(q.inputs()) {
        let x = a
            .as_slice()
            .map_err(|e| PyValueError::new_err(e.to_string()))?;
        if x.len() != rows * k || out_slice.len() != rows * width {
            return Err(PyValueError::new_err(
                "input and output lengths do not match",
            ));
        }
        slices.push(x);
    }
    Ok(py.detach(|| compute_rows(s, q, &slices, out_slice, nan)))
}

#[pymethods]
impl Sequence {
    #[new]
    fn new(spec: &str) -> PyResult<Self> {
        spec.parse()
            .map(Sequence)
            .map_err(|e| PyValueError::new_err(e.to_string()))
    }

    /// The sequence of a SciPy `Rotation.from_euler` string: uppercase
    /// letters are intrinsic (body), lowercase extrinsic (space).
    #[staticmethod]
    fn from_scipy(seq: &str) -> PyResult<Self> {
        let frame = if seq.len() == 3 && seq.chars().all(|c| "XYZ".contains(c)) {
            "body"
        } else if seq.len() == 3 && seq.chars().all(|c| "xyz".contains(c)) {
            "space"
        } else {
            return Err(PyValueError::new_err(format!(
                "expected three axis letters, all uppercase (intrinsic: body) or all \
                 lowercase (extrinsic: space), such as \"ZYX\" or \"xyz\"; got {seq:?}"
            )));
        };
        Sequence::new(&format!("{} {frame}", seq.to_lowercase()))
    }

    /// The sequence in words, e.g. `"body 3-2-1"`.
    #[getter(NAME)]
    fn name(&self) -> &'static str {
        self.0.name()
    }

    /// The axes, 1-based, in order of application.
    #[getter(AXES)]
    fn axes<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyTuple>> {
        PyTuple::new(py, self.0.axes())
    }

    /// `"body"` or `"space"`.
    #[getter(FRAME)]
    fn frame(&self) -> &'static str {
        match self.0.frame() {
            kinematics::Frame::Body => "body",
            kinematics::Frame::Space => "space",
        }
    }

    /// Where the rate maps are singular: `"cos θ2 = 0"` or `"sin θ2 = 0"`.
    #[getter(SINGULARITY)]
    fn singularity(&self) -> &'static str {
        self.0.singularity()
    }

    /// Every formula, as the textbook table `kinematics-gen` prints.
    #[getter(FORMULAS)]
    fn formulas(&self) -> &'static str {
        self.0.formulas()
    }

    fn __repr__(&self) -> String {
        format!("Sequence('{}')", self.0.name())
    }

    fn __str__(&self) -> &'static str {
        self.0.name()
    }

    /// Computes `quantity` for flat C-contiguous rows of one float dtype into
    /// `out`; returns the first singular row, or `None`.
    #[pyo3(signature = (quantity, inputs, out, nan))]
    fn _compute(
        &self,
        py: Python<'_>,
        quantity: &str,
        inputs: Vec<Bound<'_, PyAny>>,
        out: Bound<'_, PyAny>,
        nan: bool,
    ) -> PyResult<Option<usize>> {
        let q = Quantity::parse(quantity)?;
        if inputs.len() != q.inputs().len() {
            return Err(PyValueError::new_err(format!(
                "{quantity} takes {} inputs",
                q.inputs().len()
            )));
        }
        if out.extract::<PyReadwriteArray1<f64>>().is_ok() {
            run::<f64>(py, self.0, q, &inputs, &out, nan)
        } else if out.extract::<PyReadwriteArray1<f32>>().is_ok() {
            run::<f32>(py, self.0, q, &inputs, &out, nan)
        } else {
            Err(PyTypeError::new_err(
                "out must be a float32 or float64 array",
            ))
        }
    }

    /// Whether the rate maps are singular at each row of flat angles: the
    /// test a single call applies.
    fn _is_singular(&self, angles: Bound<'_, PyAny>, out: Bound<'_, PyAny>) -> PyResult<()> {
        fn fill<T: Lanes + Pod + Element>(
            s: Spec,
            angles: &Bound<'_, PyAny>,
            out: &mut [bool],
        ) -> PyResult<()> {
            let a = angles.extract::<PyReadonlyArray1<T>>()?;
            let a = a
                .as_slice()
                .map_err(|e| PyValueError::new_err(e.to_string()))?;
            for (o, x) in out.iter_mut().zip(vectors(a)) {
                *o = s.is_singular(x);
            }
            Ok(())
        }
        let mut out = out.extract::<PyReadwriteArray1<bool>>()?;
        let out = out
            .as_slice_mut()
            .map_err(|e| PyValueError::new_err(e.to_string()))?;
        if fill::<f64>(self.0, &angles, out).is_err() {
            fill::<f32>(self.0, &angles, out)?;
        }
        Ok(())
    }
}

/// The compiled core of the `kinematics` package.
#[pymodule]
fn _kinematics(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Sequence>()?;
    let all: Vec<Sequence> = Spec::ALL.into_iter().map(Sequence).collect();
    m.add("SEQUENCES", PyTuple::new(m.py(), all)?)?;
    m.add("PARALLEL_ROWS", PARALLEL_ROWS)?;
    Ok(())
}
