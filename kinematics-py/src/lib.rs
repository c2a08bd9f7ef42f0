//! The compiled core of the `kinematics` Python package: a thin layer over
//! the runtime crate's batch kernels, in the manner of polars and
//! pydantic-core. One call, `Sequence._call`, takes the user's arrays as
//! they are: when every input is already a C-contiguous float32 or float64
//! array of the right core shape and one batch shape (and `out`, if given,
//! matches and does not overlap them), it reads them in place, allocates or
//! fills the output, runs the SIMD kernels with the GIL released (split over
//! threads for large arrays) and raises the package's exceptions itself, so
//! one orientation costs about a microsecond. Anything else (lists, other
//! dtypes, broadcasting, strides, aliasing) returns `None`, and the Python
//! side (`python/kinematics/__init__.py`) converts and calls again.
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
use numpy::{
    Element, PyArrayDyn, PyArrayMethods, PyReadonlyArray1, PyReadwriteArray1, PyUntypedArrayMethods,
};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyTuple;

/// From this many rows on, the work is split over the machine's threads.
/// Measured with `bench/bench.py` on 2 cores (ns per row, one thread against
/// split): at 4 000 rows 29 against 55, at 8 000 28 against 30, at 16 000 29
/// against 26, at 128 000 28 against 21; the split pays from about 10 000.
const PARALLEL_ROWS: usize = 16_384;

/// Below this many output scalars a call keeps the GIL: releasing and
/// retaking it costs about as much as a hundred rows of a kernel.
const DETACHED_SCALARS: usize = 1024;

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

    /// The core dimensions of each input, in order.
    fn input_dims(self) -> Vec<&'static [usize]> {
        match self {
            Kernel::Quantity(q) => vec![&[3]; q.inputs().len()],
            Kernel::AnglesFromBaseToBody | Kernel::AnglesFromBodyToBase => vec![&[3, 3]],
            Kernel::AnglesFromQuaternion => vec![&[4]],
        }
    }

    /// The core dimensions of the output.
    fn output_dims(self) -> &'static [usize] {
        match self {
            Kernel::Quantity(q) => q.shape().dims(),
            _ => &[3],
        }
    }

    /// Whether the first input is angles (converted from degrees when asked).
    fn takes_angles(self) -> bool {
        matches!(self, Kernel::Quantity(_))
    }

    /// Whether the output is angles (converted to degrees when asked).
    fn gives_angles(self) -> bool {
        !self.takes_angles()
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
/// Why a call stopped at a row: the rate map is singular there, or the
/// quaternion there is zero, or (when checked) the matrix there is not a
/// rotation.
#[derive(Clone, Debug, PartialEq)]
enum Stop {
    Singular(usize),
    ZeroQuaternion(usize),
    NotARotation(usize, String),
}

impl Stop {
    fn row(&self) -> usize {
        match self {
            Stop::Singular(i) | Stop::ZeroQuaternion(i) | Stop::NotARotation(i, _) => *i,
        }
    }

    fn shifted(self, by: usize) -> Stop {
        match self {
            Stop::Singular(i) => Stop::Singular(i + by),
            Stop::ZeroQuaternion(i) => Stop::ZeroQuaternion(i + by),
            Stop::NotARotation(i, why) => Stop::NotARotation(i + by, why),
        }
    }
}

fn compute<T: Lanes + Pod>(
    s: Spec,
    k: Kernel,
    inputs: &[&[T]],
    out: &mut [T],
    nan: bool,
    check: bool,
) -> Result<(), Stop> {
    let v = |i: usize| vectors(inputs[i]);
    match k {
        Kernel::Quantity(q) => {
            let vs: Vec<&[Vector3<T>]> = (0..inputs.len()).map(v).collect();
            if s.__rows(q, &vs, out).is_ok() {
                return Ok(());
            }
            let width = q.shape().size();
            for (i, o) in out.chunks_exact_mut(width).enumerate() {
                let row: Vec<Vector3<T>> = vs.iter().map(|x| x[i]).collect();
                if s.__row(q, &row, o).is_err() {
                    if !nan {
                        return Err(Stop::Singular(i));
                    }
                    o.fill(T::zero() / T::zero());
                }
            }
        }
        // A NumPy [R] read column-major is [R]ᵀ, and the other way round.
        Kernel::AnglesFromBaseToBody | Kernel::AnglesFromBodyToBase if check => {
            let ms: &[Matrix3<T>] = bytemuck::cast_slice(inputs[0]);
            if let Some((i, e)) = ms
                .iter()
                .enumerate()
                .find_map(|(i, m)| kinematics::NotARotation::check(m).err().map(|e| (i, e)))
            {
                return Err(Stop::NotARotation(i, e.to_string()));
            }
            return compute(s, k, inputs, out, nan, false);
        }
        Kernel::AnglesFromBaseToBody => s.angles_from_body_to_base_batch(
            bytemuck::cast_slice::<T, Rotation3<T>>(inputs[0]),
            vectors_mut(out),
        ),
        Kernel::AnglesFromBodyToBase => s.angles_from_base_to_body_batch(
            bytemuck::cast_slice::<T, Matrix3<T>>(inputs[0]),
            vectors_mut(out),
        ),
        // A NumPy (x, y, z, w) row is nalgebra's quaternion layout; the
        // formulas read ratios, so any non-zero norm is read as is.
        Kernel::AnglesFromQuaternion => {
            let qs: &[UnitQuaternion<T>] = bytemuck::cast_slice(inputs[0]);
            if let Some(i) = qs.iter().position(|q| q.norm_squared() == T::zero()) {
                return Err(Stop::ZeroQuaternion(i));
            }
            s.angles_from_quaternion_batch(qs, vectors_mut(out));
        }
    }
    Ok(())
}

/// [`compute`] over row ranges on scoped threads when there are enough rows.
fn compute_rows<T: Lanes + Pod + Send + Sync>(
    s: Spec,
    q: Kernel,
    inputs: &[&[T]],
    out: &mut [T],
    nan: bool,
    check: bool,
) -> Result<(), Stop> {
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
    // Reading the environment costs more than a small call's kernel, and no
    // threshold below a thousand rows pays.
    if rows < 1024 || rows < setting("KINEMATICS_PARALLEL_ROWS").unwrap_or(PARALLEL_ROWS) {
        return compute(s, q, inputs, out, nan, check);
    }
    static AVAILABLE: std::sync::OnceLock<usize> = std::sync::OnceLock::new();
    let threads = setting("KINEMATICS_THREADS").unwrap_or_else(|| {
        *AVAILABLE.get_or_init(|| std::thread::available_parallelism().map_or(1, usize::from))
    });
    if threads < 2 {
        return compute(s, q, inputs, out, nan, check);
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
                scope.spawn(move || {
                    compute(s, q, &part, chunk, nan, check).map_err(|e| e.shifted(first))
                })
            })
            .collect();
        let stops = handles
            .into_iter()
            .filter_map(|h| h.join().expect("a kernel thread panicked").err());
        stops.min_by_key(Stop::row).map_or(Ok(()), Err)
    })
}

/// Whether two slices share any memory.
fn overlap<T>(a: &[T], b: &[T]) -> bool {
    let (a, b) = (a.as_ptr_range(), b.as_ptr_range());
    !a.is_empty() && !b.is_empty() && a.start < b.end && b.start < a.end
}

/// The options of one call, as the Python methods take them.
#[derive(Clone, Copy)]
struct Options {
    degrees: bool,
    nan: bool,
    check: bool,
}

/// The fast path for one dtype: `None` when an input or `out` is not as
/// [`Sequence::_call`] needs it.
fn call<'py, T: Lanes + Pod + Element + Send + Sync>(
    py: Python<'py>,
    s: Spec,
    k: Kernel,
    inputs: &Bound<'py, PyTuple>,
    out: Option<&Bound<'py, PyAny>>,
    options: Options,
) -> PyResult<Option<Bound<'py, PyAny>>> {
    let mut arrays = Vec::with_capacity(inputs.len());
    for x in inputs.iter() {
        match x.cast_exact::<PyArrayDyn<T>>() {
            Ok(a) => arrays.push(a.clone()),
            Err(_) => return Ok(None),
        }
    }
    let cores = k.input_dims();
    let first = arrays[0].shape();
    let batch = &first[..first.len().saturating_sub(cores[0].len())];
    for (a, core) in arrays.iter().zip(&cores) {
        let shape = a.shape();
        let fits = shape.len() >= core.len()
            && shape[shape.len() - core.len()..] == **core
            && shape[..shape.len() - core.len()] == *batch
            && a.is_c_contiguous();
        if !fits {
            return Ok(None);
        }
    }
    let shape: Vec<usize> = batch.iter().chain(k.output_dims()).copied().collect();
    let out = match out {
        // SAFETY: uninitialised, as `np.empty`; every element is written
        // below before the array is returned, and on an error it is dropped
        // unread.
        None => unsafe { PyArrayDyn::<T>::new(py, shape.as_slice(), false) },
        Some(o) => match o.cast_exact::<PyArrayDyn<T>>() {
            Ok(o) if o.shape() == shape.as_slice() && o.is_c_contiguous() => o.clone(),
            _ => return Ok(None),
        },
    };
    let readonly: Vec<_> = match arrays.iter().map(|a| a.try_readonly()).collect() {
        Ok(r) => r,
        Err(_) => return Ok(None),
    };
    // An `out` overlapping an input cannot be borrowed beside it: the Python
    // side copies that input and calls again.
    let Ok(mut writable) = out.try_readwrite() else {
        return Ok(None);
    };
    // A misaligned array has no slice: the Python side copies it.
    let Ok(mut slices) = readonly
        .iter()
        .map(|a| a.as_slice())
        .collect::<Result<Vec<&[T]>, _>>()
    else {
        return Ok(None);
    };
    let Ok(o) = writable.as_slice_mut() else {
        return Ok(None);
    };
    // The borrows above see an `out` that is an input's view, not one that
    // overlaps an input through another base object (`as_strided`, two
    // arrays over one buffer): compare the memory itself.
    if slices.iter().any(|x| overlap(x, o)) {
        return Ok(None);
    }
    let radians: Vec<T>;
    if options.degrees && k.takes_angles() {
        let per_degree = T::pi() / nalgebra::convert::<f64, T>(180.0);
        radians = slices[0].iter().map(|&x| x * per_degree).collect();
        slices[0] = &radians;
    }
    // Releasing the GIL costs more than a few rows' kernels.
    let stopped = if o.len() < DETACHED_SCALARS {
        compute_rows(s, k, &slices, o, options.nan, options.check)
    } else {
        py.detach(|| compute_rows(s, k, &slices, o, options.nan, options.check))
    };
    if let Err(stop) = stopped {
        return Err(raise(py, s, batch, stop));
    }
    if options.degrees && k.gives_angles() {
        let per_radian = nalgebra::convert::<f64, T>(180.0) / T::pi();
        o.iter_mut().for_each(|x| *x *= per_radian);
    }
    drop(writable);
    Ok(Some(out.into_any()))
}

/// The package's exception for a stopped call, with the row's index into the
/// batch shape.
fn raise(py: Python<'_>, s: Spec, batch: &[usize], stop: Stop) -> PyErr {
    let mut rest = stop.row();
    let mut index = vec![0; batch.len()];
    for (i, n) in index.iter_mut().zip(batch).rev() {
        *i = rest % n;
        rest /= n;
    }
    let made = (|| -> PyResult<PyErr> {
        let index = PyTuple::new(py, index)?;
        let package = py.import("kinematics")?;
        Ok(match stop {
            Stop::Singular(_) => PyErr::from_value(package.getattr("Singularity")?.call1((
                s.name(),
                index,
                s.singularity(),
            ))?),
            Stop::NotARotation(_, why) => {
                PyErr::from_value(package.getattr("NotARotation")?.call1((index, why))?)
            }
            Stop::ZeroQuaternion(_) => PyValueError::new_err(format!(
                "quaternion at index {} has zero norm",
                index.repr()?
            )),
        })
    })();
    made.unwrap_or_else(|e| e)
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

    /// Computes `kernel` for `inputs` (a tuple of arrays) into `out` (or a
    /// new array): the result, or `None` when an input or `out` is not
    /// already a C-contiguous array of one float dtype, of the kernel's core
    /// shape and one batch shape, with `out` apart from the inputs. Raises
    /// `Singularity`, `NotARotation` or `ValueError` at the first row that
    /// stops the call.
    #[pyo3(signature = (kernel, inputs, out, degrees, nan, check))]
    #[allow(clippy::too_many_arguments)]
    fn _call<'py>(
        &self,
        py: Python<'py>,
        kernel: &str,
        inputs: &Bound<'py, PyTuple>,
        out: Option<Bound<'py, PyAny>>,
        degrees: bool,
        nan: bool,
        check: bool,
    ) -> PyResult<Option<Bound<'py, PyAny>>> {
        let k = Kernel::parse(kernel)?;
        if inputs.len() != k.inputs().len() {
            return Err(PyValueError::new_err(format!(
                "{kernel} takes {} inputs",
                k.inputs().len()
            )));
        }
        let options = Options {
            degrees,
            nan,
            check,
        };
        let dtype = inputs.get_item(0)?;
        if dtype.cast_exact::<PyArrayDyn<f32>>().is_ok() {
            call::<f32>(py, self.0, k, inputs, out.as_ref(), options)
        } else {
            call::<f64>(py, self.0, k, inputs, out.as_ref(), options)
        }
    }

    /// The factor the rate maps divide by: `"cos θ2"` or `"sin θ2"`.
    #[getter(SINGULAR_FACTOR)]
    fn singular_factor(&self) -> &'static str {
        self.0.singular_factor().name()
    }

    /// The sequence of the same axes reversed, in the other frame: the same
    /// rotation for the angles reversed.
    fn mirror(&self) -> Sequence {
        Sequence(self.0.mirror())
    }

    /// The extractions continued from the previous angles, float64 rows:
    /// `previous` holds a triple per row (`_near`), or is `None` or one
    /// triple to start a series (`series`), each row then continued from the
    /// one before.
    #[pyo3(signature = (kernel, rotations, previous, series, out))]
    fn _continued(
        &self,
        kernel: &str,
        rotations: PyReadonlyArray1<'_, f64>,
        previous: Option<PyReadonlyArray1<'_, f64>>,
        series: bool,
        mut out: PyReadwriteArray1<'_, f64>,
    ) -> PyResult<()> {
        let k = Kernel::parse(kernel)?;
        let width = k.inputs()[0];
        let thirds = |n: usize| n.is_multiple_of(3);
        if !thirds(out.len()) || !previous.as_ref().is_none_or(|p| thirds(p.len())) {
            return Err(PyValueError::new_err("previous and out must hold triples"));
        }
        let rotations = rotations
            .as_slice()
            .map_err(|e| PyValueError::new_err(e.to_string()))?;
        let out = vectors_mut(
            out.as_slice_mut()
                .map_err(|e| PyValueError::new_err(e.to_string()))?,
        );
        let previous: Option<Vec<Vector3<f64>>> = match &previous {
            Some(p) => Some(
                vectors(
                    p.as_slice()
                        .map_err(|e| PyValueError::new_err(e.to_string()))?,
                )
                .to_vec(),
            ),
            None => None,
        };
        let rows = out.len();
        let wanted = if series {
            usize::from(previous.is_some())
        } else {
            rows
        };
        if rotations.len() != rows * width || previous.as_ref().map_or(0, Vec::len) != wanted {
            return Err(PyValueError::new_err(
                "input and output lengths do not match",
            ));
        }
        let s = self.0;
        // A NumPy [R] read column-major is [R]ᵀ, and the other way round.
        let extract = |row: &[f64], near: Option<&Vector3<f64>>| -> PyResult<Vector3<f64>> {
            let m = || Matrix3::from_column_slice(row);
            Ok(match (k, near) {
                (Kernel::AnglesFromBaseToBody, Some(p)) => s.angles_from_body_to_base_near(&m(), p),
                (Kernel::AnglesFromBaseToBody, None) => s.angles_from_body_to_base(&m()),
                (Kernel::AnglesFromBodyToBase, Some(p)) => s.angles_from_base_to_body_near(&m(), p),
                (Kernel::AnglesFromBodyToBase, None) => s.angles_from_base_to_body(&m()),
                (Kernel::AnglesFromQuaternion, near) => {
                    let q = Quaternion::new(row[3], row[0], row[1], row[2]);
                    if q.norm_squared() == 0.0 {
                        return Err(PyValueError::new_err("a quaternion has zero norm"));
                    }
                    match near {
                        Some(p) => s.angles_from_quaternion_near(&q, p),
                        None => s.angles_from_quaternion(&q),
                    }
                }
                (Kernel::Quantity(_), _) => {
                    return Err(PyValueError::new_err(format!(
                        "{kernel} is not an extraction"
                    )));
                }
            })
        };
        let mut before = if series {
            previous.as_ref().map(|p| p[0])
        } else {
            None
        };
        for (i, (o, row)) in out
            .iter_mut()
            .zip(rotations.chunks_exact(width))
            .enumerate()
        {
            let near = if series {
                before.as_ref()
            } else {
                previous.as_ref().map(|p| &p[i])
            };
            *o = extract(row, near)?;
            before = Some(*o);
        }
        Ok(())
    }

    /// The sequence of a transforms3d axes string (`"rzyx"`, `"sxyz"`).
    #[staticmethod]
    fn from_transforms3d(axes: &str) -> PyResult<Self> {
        kinematics::Sequence::from_transforms3d(axes)
            .map(Sequence)
            .map_err(|e| PyValueError::new_err(e.to_string()))
    }

    /// The angles at each of `times` from `angles` at `times[0]`, by the
    /// error-controlled propagator, interval by interval; `omega(t)` is a
    /// Python callable.
    #[pyo3(signature = (angles, omega, along, times, tolerance))]
    fn _angles_adaptive(
        &self,
        py: Python<'_>,
        angles: [f64; 3],
        omega: Bound<'_, PyAny>,
        along: &str,
        times: Vec<f64>,
        tolerance: (f64, f64, f64, f64, usize),
    ) -> PyResult<Vec<[f64; 3]>> {
        let (along, tolerance) = (parse_along(along)?, tolerance_of(tolerance));
        let states = over_intervals(py, &omega, &times, Vector3::from(angles), |w, s, t0, t1| {
            kinematics::propagate::angles_adaptive(&self.0, s, w, along, t0, t1, &tolerance)
        })?;
        Ok(states.into_iter().map(Into::into).collect())
    }

    /// For pickling: the sequence is its name.
    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<(Bound<'py, PyAny>, (&'static str,))> {
        Ok((py.get_type::<Sequence>().into_any(), (self.0.name(),)))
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

/// A serial chain built at run time (`kinematics::Chain`), in the Rust
/// chain language or from DH rows or a URDF file.
#[pyclass(module = "kinematics._kinematics", name = "Chain", frozen)]
struct Chain(kinematics::Chain);

/// What `Chain(...)` takes: the chain language and the named lengths.
type ChainArgs = (String, Vec<(String, f64)>);

fn chain_error(e: kinematics::ChainError) -> PyErr {
    PyValueError::new_err(e.to_string())
}

fn chain_quantity(name: &str) -> PyResult<kinematics::ChainQuantity> {
    use kinematics::ChainQuantity as Q;
    Ok(match name {
        "tool_to_base" => Q::ToolToBase,
        "jacobian_base" => Q::JacobianBase,
        "jacobian_tool" => Q::JacobianTool,
        "jacobian_base_dot" => Q::JacobianBaseDot,
        "tool_velocity" => Q::ToolVelocity,
        "tool_acceleration" => Q::ToolAcceleration,
        "link_to_base" => Q::LinkToBase,
        "singular_factors" => Q::SingularFactors,
        other => {
            return Err(PyValueError::new_err(format!(
                "no chain quantity named {other:?}"
            )));
        }
    })
}

impl Chain {
    /// The output's core dimensions.
    fn core(&self, q: kinematics::ChainQuantity) -> Vec<usize> {
        use kinematics::ChainQuantity as Q;
        let n = self.0.dof();
        match q {
            Q::ToolToBase => vec![4, 4],
            Q::JacobianBase | Q::JacobianTool | Q::JacobianBaseDot => vec![6, n],
            Q::ToolVelocity | Q::ToolAcceleration => vec![6],
            Q::LinkToBase => vec![n, 4, 4],
            _ => vec![self.0.singular_conditions().len()],
        }
    }
}

#[pymethods]
impl Chain {
    #[new]
    #[pyo3(signature = (spec, dimensions = None))]
    fn new(spec: &str, dimensions: Option<Vec<(String, f64)>>) -> PyResult<Self> {
        let dimensions = dimensions.unwrap_or_default();
        let named: Vec<(&str, f64)> = dimensions.iter().map(|(n, v)| (n.as_str(), *v)).collect();
        kinematics::Chain::new(spec, &named)
            .map(Chain)
            .map_err(chain_error)
    }

    /// Rows of `(theta, d, a, alpha, offset, prismatic)`; `base` and `tool`
    /// 4×4 nested lists.
    #[staticmethod]
    #[pyo3(signature = (rows, modified, base, tool))]
    fn from_dh(
        rows: Vec<(f64, f64, f64, f64, f64, bool)>,
        modified: bool,
        base: Option<[[f64; 4]; 4]>,
        tool: Option<[[f64; 4]; 4]>,
    ) -> PyResult<Self> {
        let rows: Vec<kinematics::DhRow> = rows
            .into_iter()
            .map(
                |(theta, d, a, alpha, offset, prismatic)| kinematics::DhRow {
                    theta,
                    d,
                    a,
                    alpha,
                    offset,
                    joint: if prismatic {
                        kinematics::Joint::Prismatic
                    } else {
                        kinematics::Joint::Revolute
                    },
                },
            )
            .collect();
        let matrix = |m: [[f64; 4]; 4]| nalgebra::Matrix4::from_fn(|i, j| m[i][j]);
        let (base, tool) = (base.map(matrix), tool.map(matrix));
        kinematics::Chain::from_dh(&rows, modified, base.as_ref(), tool.as_ref())
            .map(Chain)
            .map_err(chain_error)
    }

    #[staticmethod]
    fn from_urdf_file(path: std::path::PathBuf, base: &str, tip: &str) -> PyResult<Self> {
        kinematics::Chain::from_urdf_file(path, base, tip)
            .map(Chain)
            .map_err(chain_error)
    }

    #[staticmethod]
    fn from_urdf(xml: &str, base: &str, tip: &str) -> PyResult<Self> {
        kinematics::Chain::from_urdf(xml, base, tip)
            .map(Chain)
            .map_err(chain_error)
    }

    #[getter]
    fn dof(&self) -> usize {
        self.0.dof()
    }

    /// `"R"` or `"P"` per joint.
    #[getter]
    fn joints(&self) -> Vec<&'static str> {
        self.0
            .joints()
            .iter()
            .map(|j| match j {
                kinematics::Joint::Revolute => "R",
                kinematics::Joint::Prismatic => "P",
            })
            .collect()
    }

    #[getter(FORMULAS)]
    fn formulas(&self) -> &str {
        self.0.formulas()
    }

    #[getter(CHAIN)]
    fn chain(&self) -> String {
        self.0.spec().to_string()
    }

    #[getter(SINGULAR_FACTORS)]
    fn singular_conditions(&self) -> Vec<String> {
        self.0.singular_conditions().to_vec()
    }

    fn __repr__(&self) -> String {
        format!("Chain({:?})", self.0.spec().to_string())
    }

    /// For pickling: the chain language it was built from, and its lengths.
    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<(Bound<'py, PyAny>, ChainArgs)> {
        let dims = self
            .0
            .dimensions()
            .into_iter()
            .map(|(n, v)| (n.to_owned(), v))
            .collect();
        Ok((
            py.get_type::<Chain>().into_any(),
            (self.0.source().to_owned(), dims),
        ))
    }

    /// `quantity` of every row of `inputs` (C-contiguous float64 arrays of
    /// shape (..., dof), one batch shape), into a new array of shape
    /// (..., *core); `None` when the inputs are not so, for the Python side to
    /// convert and call again.
    fn _call<'py>(
        &self,
        py: Python<'py>,
        quantity: &str,
        inputs: &Bound<'py, PyTuple>,
    ) -> PyResult<Option<Bound<'py, PyAny>>> {
        let q = chain_quantity(quantity)?;
        if inputs.len() != q.inputs() {
            return Err(PyValueError::new_err(format!(
                "{quantity} takes {} arrays",
                q.inputs()
            )));
        }
        let mut arrays = Vec::with_capacity(3);
        for x in inputs.iter() {
            match x.cast_exact::<PyArrayDyn<f64>>() {
                Ok(a) => arrays.push(a.clone()),
                Err(_) => return Ok(None),
            }
        }
        let n = self.0.dof();
        let shape = arrays[0].shape().to_vec();
        let fits = |a: &Bound<'py, PyArrayDyn<f64>>| {
            a.shape() == shape.as_slice() && a.is_c_contiguous() && shape.last() == Some(&n)
        };
        if !arrays.iter().all(fits) {
            return Ok(None);
        }
        let batch = &shape[..shape.len() - 1];
        let out_shape: Vec<usize> = batch.iter().copied().chain(self.core(q)).collect();
        // SAFETY: uninitialised, as `np.empty`; `batch` writes every element.
        let out = unsafe { PyArrayDyn::<f64>::new(py, out_shape.as_slice(), false) };
        let readonly = arrays
            .iter()
            .map(|a| a.try_readonly())
            .collect::<Result<Vec<_>, _>>()
            .map_err(|_| {
                PyValueError::new_err("an input array is being written by another call")
            })?;
        // A misaligned array has no slice: the Python side copies it.
        let Ok(slices) = readonly
            .iter()
            .map(|a| a.as_slice())
            .collect::<Result<Vec<&[f64]>, _>>()
        else {
            return Ok(None);
        };
        let mut writable = out.readwrite();
        let o = writable
            .as_slice_mut()
            .expect("new, so aligned and C-contiguous");
        let (qd, qdd) = (
            slices.get(1).copied().unwrap_or(&[]),
            slices.get(2).copied().unwrap_or(&[]),
        );
        let small = o.len() < DETACHED_SCALARS;
        let (chain, first) = (&self.0, slices[0]);
        let mut run = move || chain.batch(q, first, qd, qdd, o);
        let done = if small { run() } else { py.detach(run) };
        done.map_err(chain_error)?;
        drop(writable);
        Ok(Some(out.into_any()))
    }

    /// Whether each row of flat `q` is singular: the first condition that
    /// holds, or `None`.
    fn _singular(&self, q: PyReadonlyArray1<'_, f64>) -> PyResult<Vec<Option<String>>> {
        let q = q
            .as_slice()
            .map_err(|e| PyValueError::new_err(e.to_string()))?;
        q.chunks(self.0.dof().max(1))
            .map(|row| {
                self.0
                    .is_singular(row)
                    .map(|c| c.map(str::to_owned))
                    .map_err(chain_error)
            })
            .collect()
    }
}

fn parse_along(along: &str) -> PyResult<kinematics::propagate::Along> {
    match along {
        "body" => Ok(kinematics::propagate::Along::Body),
        "base" => Ok(kinematics::propagate::Along::Base),
        other => Err(PyValueError::new_err(format!(
            "along must be 'body' or 'base'; got {other:?}"
        ))),
    }
}

/// `(absolute, relative, min_step, initial_step, max_steps)` as the Rust
/// tolerance, by name.
fn tolerance_of(t: (f64, f64, f64, f64, usize)) -> kinematics::propagate::Tolerance<f64> {
    kinematics::propagate::Tolerance::absolute(t.0)
        .with_relative(t.1)
        .with_min_step(t.2)
        .with_initial_step(t.3)
        .with_max_steps(t.4)
}

/// ω(t) from the Python callable; a Python error is kept in `failed` (and
/// the propagation fed NaN, so that it stops at once).
fn call_omega(
    omega: &Bound<'_, PyAny>,
    t: f64,
    failed: &std::cell::RefCell<Option<PyErr>>,
) -> Vector3<f64> {
    let value = omega.call1((t,)).and_then(|w| {
        let w: Vec<f64> = w.extract()?;
        <[f64; 3]>::try_from(w).map_err(|w| {
            PyValueError::new_err(format!("omega(t) must return 3 numbers; got {}", w.len()))
        })
    });
    match value {
        Ok(w) => Vector3::from(w),
        Err(e) => {
            failed.borrow_mut().get_or_insert(e);
            Vector3::repeat(f64::NAN)
        }
    }
}

/// The package's `PropagationError` for the Rust one.
fn propagation_error(py: Python<'_>, e: &kinematics::propagate::PropagationError) -> PyErr {
    use kinematics::propagate::Reason;
    let reason = match e.reason() {
        Reason::Singular(_) => "singular",
        Reason::StepTooSmall { .. } => "step too small",
        Reason::TooManySteps => "too many steps",
        _ => "not finite",
    };
    let made = py
        .import("kinematics")
        .and_then(|k| k.getattr("PropagationError"))
        .and_then(|c| c.call1((e.time(), reason, e.to_string())));
    match made {
        Ok(exception) => PyErr::from_value(exception),
        Err(err) => err,
    }
}

/// The body-to-base quaternion (scalar last) at each of `times` from `q` at
/// `times[0]`, by the error-controlled propagator.
#[pyfunction]
#[pyo3(signature = (q, omega, along, times, tolerance))]
fn _quaternion_adaptive(
    py: Python<'_>,
    q: [f64; 4],
    omega: Bound<'_, PyAny>,
    along: &str,
    times: Vec<f64>,
    tolerance: (f64, f64, f64, f64, usize),
) -> PyResult<Vec<[f64; 4]>> {
    let (along, tolerance) = (parse_along(along)?, tolerance_of(tolerance));
    let raw = Quaternion::new(q[3], q[0], q[1], q[2]);
    if raw.norm().partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
        return Err(PyValueError::new_err("the quaternion has zero norm"));
    }
    let start = UnitQuaternion::from_quaternion(raw);
    let states = over_intervals(py, &omega, &times, start, |w, s, t0, t1| {
        kinematics::propagate::quaternion_adaptive(s, w, along, t0, t1, &tolerance)
    })?;
    Ok(states
        .iter()
        .map(|s| {
            let c = s.quaternion().coords;
            [c[0], c[1], c[2], c[3]]
        })
        .collect())
}

/// A propagator's state at each of `times` from `start` at `times[0]`, one
/// `step` per interval, with `omega(t)` the Python callable; its own errors
/// come back as they are, the propagator's as `PropagationError`.
fn over_intervals<S: Copy>(
    py: Python<'_>,
    omega: &Bound<'_, PyAny>,
    times: &[f64],
    start: S,
    step: impl Fn(
        &dyn Fn(f64) -> Vector3<f64>,
        &S,
        f64,
        f64,
    ) -> Result<S, kinematics::propagate::PropagationError>,
) -> PyResult<Vec<S>> {
    let failed = std::cell::RefCell::new(None);
    let omega = |t: f64| call_omega(omega, t, &failed);
    let mut states = vec![start];
    for w in times.windows(2) {
        let next = step(&omega, states.last().expect("the start"), w[0], w[1]);
        if let Some(e) = failed.borrow_mut().take() {
            return Err(e);
        }
        states.push(next.map_err(|e| propagation_error(py, &e))?);
    }
    Ok(states)
}

/// The compiled core of the `kinematics` package.
#[pymodule]
fn _kinematics(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Sequence>()?;
    m.add_class::<Chain>()?;
    m.add_function(wrap_pyfunction!(_quaternion_adaptive, m)?)?;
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
