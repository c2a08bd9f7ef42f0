//! The compiled core of the `kinematics` Python package: a thin layer over
//! the runtime crate's batch kernels, in the manner of polars and
//! pydantic-core. The Python side (`python/kinematics/__init__.py`) checks
//! dtypes and shapes, broadcasts, and hands this module flat C-contiguous
//! arrays of one float dtype; this module reads them in place as vectors and
//! matrices, runs the SIMD kernels with the GIL released (split over
//! threads for large arrays) and reports the first singular row's index.
//!
//! The quantities and their shapes come from the runtime's descriptor table
//! (`kinematics::spec::Quantity`, exported to Python as `QUANTITIES`): this
//! module names none of them. Their outputs are written row by row in the
//! descriptor's order (matrices row-major, as NumPy reads them).
//!
//! NumPy's `(n, 3, 3)` arrays are row-major and nalgebra's matrices
//! column-major, so an input buffer read as `Matrix3` is the transpose of the
//! NumPy matrix: a NumPy `[R]` is read as the `Rotation3` `[R]ᵀ` by the
//! extractions.

use bytemuck::Pod;
use kinematics::Sequence as Spec;
use kinematics::batch::Lanes;
use kinematics::nalgebra::{Matrix3, Quaternion, Rotation3, UnitQuaternion, Vector3};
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

/// What one call computes: a quantity of the descriptor table (read from
/// `kinematics::spec::Quantity`, not listed here), or one of the three
/// extractions, which are not quantities of the table.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Kernel {
    Quantity(kinematics::spec::Quantity),
    AnglesFromBaseToBody,
    AnglesFromBodyToBase,
    AnglesFromQuaternion,
}

impl Kernel {
    fn parse(name: &str) -> PyResult<Kernel> {
        if let Some(q) = kinematics::spec::Quantity::from_name(name) {
            return Ok(Kernel::Quantity(q));
        }
        Ok(match name {
            "angles_from_base_to_body" => Kernel::AnglesFromBaseToBody,
            "angles_from_body_to_base" => Kernel::AnglesFromBodyToBase,
            "angles_from_quaternion" => Kernel::AnglesFromQuaternion,
            other => {
                return Err(PyValueError::new_err(format!(
                    "no quantity named {other:?}"
                )));
            }
        })
    }

    /// Scalars per row of each input, in order.
    fn inputs(self) -> Vec<usize> {
        match self {
            Kernel::Quantity(q) => vec![3; q.inputs().len()],
            Kernel::AnglesFromBaseToBody | Kernel::AnglesFromBodyToBase => vec![9],
            Kernel::AnglesFromQuaternion => vec![4],
        }
    }

    /// Scalars per row of the output.
    fn output(self) -> usize {
        match self {
            Kernel::Quantity(q) => q.shape().size(),
            Kernel::AnglesFromBaseToBody
            | Kernel::AnglesFromBodyToBase
            | Kernel::AnglesFromQuaternion => 3,
        }
    }
}

fn vectors<T: Lanes + Pod>(x: &[T]) -> &[Vector3<T>] {
    bytemuck::cast_slice(x)
}

fn vectors_mut<T: Lanes + Pod>(x: &mut [T]) -> &mut [Vector3<T>] {
    bytemuck::cast_slice_mut(x)
}

/// Computes `k` for the rows `inputs` into `out`, all flat; the first
/// singular row, if any. A quantity runs the batch kernels through
/// `Sequence::__rows`, which writes the descriptor's order (matrices
/// row-major, as NumPy reads them); where a block holds a singular row, the
/// scalar form row by row decides exactly as a single call does, and with
/// `nan` writes NaN rows there and goes on.
fn compute<T: Lanes + Pod>(
    s: Spec,
    k: Kernel,
    inputs: &[&[T]],
    out: &mut [T],
    nan: bool,
) -> Option<usize> {
    let v = |i: usize| vectors(inputs[i]);
    match k {
        Kernel::Quantity(q) => {
            let vs: Vec<&[Vector3<T>]> = (0..inputs.len()).map(v).collect();
            if s.__rows(q, &vs, out).is_ok() {
                return None;
            }
            let width = q.shape().size();
            for (i, o) in out.chunks_exact_mut(width).enumerate() {
                let row: Vec<Vector3<T>> = vs.iter().map(|x| x[i]).collect();
                if s.__row(q, &row, o).is_err() {
                    if !nan {
                        return Some(i);
                    }
                    o.fill(T::zero() / T::zero());
                }
            }
        }
        // A NumPy [R] read column-major is [R]ᵀ, and the other way round.
        Kernel::AnglesFromBaseToBody => s.angles_from_body_to_base_batch(
            bytemuck::cast_slice::<T, Rotation3<T>>(inputs[0]),
            vectors_mut(out),
        ),
        Kernel::AnglesFromBodyToBase => s.angles_from_base_to_body_batch(
            bytemuck::cast_slice::<T, Matrix3<T>>(inputs[0]),
            vectors_mut(out),
        ),
        Kernel::AnglesFromQuaternion => {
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
    q: Kernel,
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
                    .zip(&sizes)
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
    q: Kernel,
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
        kinematics::Sequence::from_scipy(seq)
            .map(Sequence)
            .map_err(|e| PyValueError::new_err(e.to_string()))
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
        let q = Kernel::parse(quantity)?;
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
    // The descriptor table, from which the package builds its methods:
    // (name, input names, output shape, can fail, meaning).
    let quantities = kinematics::spec::Quantity::ALL
        .into_iter()
        .map(|q| {
            let inputs: Vec<&str> = q.inputs().iter().map(|i| i.name()).collect();
            Ok((
                q.name(),
                PyTuple::new(m.py(), inputs)?,
                PyTuple::new(m.py(), q.shape().dims())?,
                q.is_fallible(),
                q.meaning(),
            ))
        })
        .collect::<PyResult<Vec<_>>>()?;
    m.add("QUANTITIES", PyTuple::new(m.py(), quantities)?)?;
    Ok(())
}
