//! The batch API against the scalar kernels: every `*_batch` method, for all
//! 24 sequences, in f32 and f64, element by element bit for bit (the lanes
//! and the scalar kernels evaluate the same `kinematics::sin_cos` lane by
//! lane, then the same arithmetic), with lengths that leave a scalar
//! remainder.

use kinematics::batch::{Lanes, WideF32x8};
use kinematics::nalgebra::{Matrix3, RealField, Rotation3, UnitQuaternion, Vector3};
use kinematics::{RotationSequence, sequences::*};

struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    }
}

fn inputs<T: RealField + Copy>(n: usize, scale: f64, seed: u64) -> Vec<Vector3<T>> {
    let mut rng = Rng(seed);
    (0..n)
        .map(|_| {
            Vector3::new(rng.next(), rng.next(), rng.next())
                .map(|x| nalgebra_convert::<T>(x * scale))
        })
        .collect()
}

fn nalgebra_convert<T: RealField + Copy>(x: f64) -> T {
    kinematics::nalgebra::convert(x)
}

/// The largest difference between two sequences of numbers, in ULPs of
/// their scale (the largest magnitude in either, at least 1).
fn ulps<T: RealField + Copy>(a: &[T], b: &[T], eps: T) -> T {
    let scale = a.iter().chain(b).fold(T::one(), |m, x| m.max(x.abs()));
    a.iter().zip(b).fold(T::zero(), |m, (x, y)| {
        m.max((*x - *y).abs() / (scale * eps))
    })
}

/// The singular factor F of the rate maps: cos θ2, or sin θ2 (symmetric).
fn factor<S: RotationSequence, T: Lanes>(_: &S, a: &Vector3<T>) -> T {
    if S::AXES[0] == S::AXES[2] {
        a[1].sin()
    } else {
        a[1].cos()
    }
}

/// |F| < 0.1, where the rate maps lose digits to their conditioning.
fn near_singular<S: RotationSequence, T: Lanes>(s: &S, a: &Vector3<T>) -> bool {
    factor(s, a).abs() < nalgebra_convert(0.1)
}

fn check<S: RotationSequence, T: Lanes>(s: &S, eps: T, n: usize) -> T {
    let (a, d, dd) = (
        inputs::<T>(n, 3.1, 1),
        inputs::<T>(n, 2.0, 2),
        inputs::<T>(n, 2.0, 3),
    );
    let mut worst = T::zero();
    let mut note = |x: T| worst = worst.max(x);
    let flat = |m: &Matrix3<T>| m.as_slice().to_vec();
    macro_rules! compare {
        ($batch:ident, $kernel:ident, $zero:expr, $flat:expr, $($arg:ident),+) => {{
            let mut out = vec![$zero; n];
            s.$batch($(&$arg),+, &mut out);
            for i in 0..n {
                let scalar = s.$kernel($(&$arg[i]),+);
                note(ulps(&$flat(&out[i]), &$flat(&scalar), eps));
            }
        }};
    }
    let v = |v: &Vector3<T>| v.as_slice().to_vec();
    compare!(base_to_body_batch, base_to_body, Matrix3::zeros(), flat, a);
    compare!(
        body_to_base_batch,
        body_to_base,
        Rotation3::identity(),
        |r: &Rotation3<T>| flat(r.matrix()),
        a
    );
    compare!(
        omega_map_body_batch,
        omega_map_body,
        Matrix3::zeros(),
        flat,
        a
    );
    compare!(
        omega_map_base_batch,
        omega_map_base,
        Matrix3::zeros(),
        flat,
        a
    );
    compare!(omega_body_batch, omega_body, Vector3::zeros(), v, a, d);
    compare!(omega_base_batch, omega_base, Vector3::zeros(), v, a, d);
    compare!(
        omega_dot_body_batch,
        omega_dot_body,
        Vector3::zeros(),
        v,
        a,
        d,
        dd
    );
    compare!(
        omega_dot_base_batch,
        omega_dot_base,
        Vector3::zeros(),
        v,
        a,
        d,
        dd
    );
    compare!(
        quaternion_batch,
        quaternion,
        UnitQuaternion::identity(),
        |q: &UnitQuaternion<T>| q.coords.as_slice().to_vec(),
        a
    );
    compare!(
        body_to_base_dot_batch,
        body_to_base_dot,
        Matrix3::zeros(),
        flat,
        a,
        d
    );
    // The rate maps where they are regular (|F| ≥ 0.1).
    let regular: Vec<usize> = (0..n).filter(|&i| !near_singular(s, &a[i])).collect();
    let pick = |v: &[Vector3<T>]| regular.iter().map(|&i| v[i]).collect::<Vec<_>>();
    let (ra, rd, rdd) = (pick(&a), pick(&d), pick(&dd));
    macro_rules! compare_checked {
        ($batch:ident, $kernel:ident, $($arg:ident),+) => {{
            let mut out = vec![Vector3::zeros(); ra.len()];
            s.$batch($(&$arg),+, &mut out).unwrap();
            for i in 0..ra.len() {
                let scalar = s.$kernel($(&$arg[i]),+).unwrap();
                // The map's own size, |inputs| / |F|, which its terms reach
                // before they cancel.
                let size = [$($arg[i].norm()),+][1..].iter().fold(T::zero(), |m, x| m.max(*x))
                    / factor(s, &ra[i]).abs();
                let mut padded = out[i].as_slice().to_vec();
                padded.push(size);
                let mut reference = scalar.as_slice().to_vec();
                reference.push(size);
                note(ulps(&padded, &reference, eps));
            }
        }};
    }
    compare_checked!(rates_from_omega_body_batch, rates_from_omega_body, ra, rd);
    compare_checked!(rates_from_omega_base_batch, rates_from_omega_base, ra, rd);
    compare_checked!(
        accels_from_omega_dot_body_batch,
        accels_from_omega_dot_body,
        ra,
        rd,
        rdd
    );
    compare_checked!(
        accels_from_omega_dot_base_batch,
        accels_from_omega_dot_base,
        ra,
        rd,
        rdd
    );
    compare!(
        body_to_base_partials_batch,
        body_to_base_partials,
        [Matrix3::zeros(); 3],
        |m: &[Matrix3<T>; 3]| m
            .iter()
            .flat_map(|m| m.as_slice().to_vec())
            .collect::<Vec<_>>(),
        a
    );
    worst
}

#[test]
fn batches_match_the_scalar_kernels_bit_for_bit() {
    let mut worst32 = 0.0f32;
    let mut worst64 = 0.0f64;
    macro_rules! each {
        ($($s:ident),*) => {
            $(
                // Lanes and a remainder, and fewer elements than one lane.
                let w32 = check(&$s, f32::EPSILON, 8 * 37 + 5).max(check(&$s, f32::EPSILON, 3));
                let w64 = check(&$s, f64::EPSILON, 8 * 37 + 5).max(check(&$s, f64::EPSILON, 3));
                assert!(w32 == 0.0, "{} f32: {w32} ULPs", stringify!($s));
                assert!(w64 == 0.0, "{} f64: {w64} ULPs", stringify!($s));
                worst32 = worst32.max(w32);
                worst64 = worst64.max(w64);
            )*
        };
    }
    each!(
        Body123, Body132, Body213, Body231, Body312, Body321, Body121, Body131, Body212, Body232,
        Body313, Body323, Space123, Space132, Space213, Space231, Space312, Space321, Space121,
        Space131, Space212, Space232, Space313, Space323
    );
    println!(
        "batch vs scalar, worst over 24 sequences and 15 quantities: f32 {worst32:.2} ULPs, f64 {worst64:.2} ULPs"
    );
}

#[test]
#[should_panic(expected = "as long as the output")]
fn mismatched_lengths_panic() {
    let angles = vec![Vector3::<f32>::zeros(); 9];
    let mut out = vec![Matrix3::zeros(); 8];
    Body321.base_to_body_batch(&angles, &mut out);
}

/// The lane layout: the methods themselves on `Vector3<WideF32x8>`.
#[test]
fn lanes_are_eight_orientations() {
    let a: Vec<Vector3<f32>> = inputs(8, 3.0, 9);
    let lanes = Vector3::new(
        WideF32x8::from(std::array::from_fn::<f32, 8, _>(|l| a[l][0])),
        WideF32x8::from(std::array::from_fn::<f32, 8, _>(|l| a[l][1])),
        WideF32x8::from(std::array::from_fn::<f32, 8, _>(|l| a[l][2])),
    );
    let m = Body313.base_to_body(&lanes);
    for (l, angles) in a.iter().enumerate() {
        let want = Body313.base_to_body(angles);
        for (x, y) in m.iter().zip(want.iter()) {
            assert!((x.0.to_array()[l] - y).abs() <= 4.0 * f32::EPSILON);
        }
    }
}

/// A singular element stops the batch with the scalar method's error, in a
/// full chunk and in the remainder.
#[test]
fn rate_batches_stop_at_the_singularity() {
    let n = 8 * 3 + 3;
    let mut a: Vec<Vector3<f32>> = inputs(n, 1.0, 4);
    let w: Vec<Vector3<f32>> = inputs(n, 1.0, 5);
    let mut out = vec![Vector3::zeros(); n];
    assert!(
        Body321
            .rates_from_omega_body_batch(&a, &w, &mut out)
            .is_ok()
    );
    for (i, o) in out.iter().enumerate() {
        assert!((o - Body321.rates_from_omega_body(&a[i], &w[i]).unwrap()).norm() < 1e-5);
    }
    for at in [11, n - 1] {
        let mut locked = a.clone();
        locked[at][1] = std::f32::consts::FRAC_PI_2;
        let err = Body321
            .rates_from_omega_body_batch(&locked, &w, &mut out)
            .unwrap_err();
        assert_eq!(
            err,
            Body321
                .rates_from_omega_body(&locked[at], &w[at])
                .unwrap_err()
        );
        assert!(
            Body321
                .accels_from_omega_dot_base_batch(&locked, &w, &w, &mut out)
                .is_err()
        );
    }
    a[3][1] = 0.0;
    assert!(
        Body313
            .rates_from_omega_base_batch(&a, &w, &mut out)
            .is_err()
    );
}

/// The run-time `Sequence` dispatches every batch method to its type.
#[test]
fn the_runtime_sequence_runs_the_same_batches() {
    use kinematics::Sequence;
    let n = 8 * 2 + 1;
    let (a, d): (Vec<Vector3<f64>>, Vec<Vector3<f64>>) = (inputs(n, 1.2, 6), inputs(n, 1.0, 7));
    for s in Sequence::ALL {
        let mut out = vec![Matrix3::zeros(); n];
        s.base_to_body_batch(&a, &mut out);
        let mut quaternions = vec![UnitQuaternion::identity(); n];
        s.quaternion_batch(&a, &mut quaternions);
        let mut rates = vec![Vector3::zeros(); n];
        let regular = a.iter().all(|x| !s.is_singular(x));
        assert_eq!(
            s.rates_from_omega_body_batch(&a, &d, &mut rates).is_ok(),
            regular
        );
        for i in 0..n {
            assert!((out[i] - s.base_to_body(&a[i])).abs().max() < 1e-15, "{s}");
            assert!(
                (quaternions[i].coords - s.quaternion(&a[i]).coords).norm() < 1e-15,
                "{s}"
            );
            if regular {
                let want = s.rates_from_omega_body(&a[i], &d[i]).unwrap();
                assert!(
                    (rates[i] - want).norm() <= 1e-13 * (1.0 + want.norm()),
                    "{s}"
                );
            }
        }
    }
}

/// Batched extraction on lanes (`wide`'s atan2, the lock case per lane)
/// against the scalar extraction, for all 24 sequences in f32 and f64:
/// random rotations and the boundary ones (angles of ±π, ±π/2, 0, gimbal
/// lock), the documented ranges exactly, and within 4 ULPs of π.
#[test]
fn batched_extraction_matches_the_scalar_one() {
    fn one<T: Lanes>(s: kinematics::Sequence, eps: T) -> T {
        let pi = T::pi();
        let values = [
            -pi,
            -T::frac_pi_2(),
            -T::zero(),
            T::zero(),
            T::frac_pi_2(),
            pi,
        ];
        let mut angles = inputs::<T>(8 * 40 + 3, 3.1, 11);
        for x in values {
            for y in values {
                angles.push(Vector3::new(x, y, pi - x));
                angles.push(Vector3::new(y, x, nalgebra_convert(0.3)));
            }
        }
        let rs: Vec<Matrix3<T>> = angles.iter().map(|a| s.base_to_body(a)).collect();
        let rotations: Vec<Rotation3<T>> = angles.iter().map(|a| s.body_to_base(a)).collect();
        let mut from_r = vec![Vector3::zeros(); rs.len()];
        let mut from_rotation = vec![Vector3::zeros(); rs.len()];
        s.angles_from_base_to_body_batch(&rs, &mut from_r);
        s.angles_from_body_to_base_batch(&rotations, &mut from_rotation);
        // Quaternions, every other one negated (the same rotation): the
        // lanes read the sign lane by lane.
        let qs: Vec<UnitQuaternion<T>> = angles
            .iter()
            .enumerate()
            .map(|(i, a)| {
                let q = s.quaternion(a);
                if i % 2 == 1 {
                    UnitQuaternion::new_unchecked(-q.into_inner())
                } else {
                    q
                }
            })
            .collect();
        let mut from_q = vec![Vector3::zeros(); qs.len()];
        s.angles_from_quaternion_batch(&qs, &mut from_q);
        let symmetric = s.axes()[0] == s.axes()[2];
        let mut worst = T::zero();
        for i in 0..rs.len() {
            let scalar = s.angles_from_base_to_body(&rs[i]);
            let scalar_q = s.angles_from_quaternion(&qs[i]);
            for (got, scalar) in [
                (from_r[i], scalar),
                (from_rotation[i], scalar),
                (from_q[i], scalar_q),
            ] {
                assert!(
                    got[0] > -pi && got[0] <= pi && got[2] > -pi && got[2] <= pi,
                    "{s} {got:?}"
                );
                let middle = if symmetric {
                    got[1] >= T::zero() && got[1] <= pi
                } else {
                    got[1].abs() <= T::frac_pi_2()
                };
                assert!(middle, "{s} {got:?}");
                // Compare on the circle: π and −π + δ are neighbours.
                for k in 0..3 {
                    let d = (got[k] - scalar[k]).abs();
                    let d = d.min(T::two_pi() - d);
                    worst = worst.max(d / (pi * eps));
                }
                let rebuilt = s.base_to_body(&got) - rs[i];
                assert!(
                    rebuilt.abs().max() <= nalgebra_convert::<T>(16.0) * eps,
                    "{s} {got:?}"
                );
            }
        }
        worst
    }
    let (mut w32, mut w64) = (0.0f32, 0.0f64);
    for s in kinematics::Sequence::ALL {
        w32 = w32.max(one(s, f32::EPSILON));
        w64 = w64.max(one(s, f64::EPSILON));
    }
    println!("batched extraction vs scalar: f32 {w32:.2}, f64 {w64:.2} ULPs of π");
    assert!(w32 <= 4.0 && w64 <= 4.0, "f32 {w32}, f64 {w64}");
}

/// Every length from 0 to 17, so that every count of elements after the
/// last whole chunk of lanes comes up in both widths: the extraction
/// batches give each element within 4 ULPs of π of its single call.
#[test]
fn batched_extraction_of_every_short_length() {
    fn lengths<T: Lanes>(eps: T) {
        let tolerance = nalgebra_convert::<T>(4.0) * T::pi() * eps;
        for n in 0..=17 {
            let angles = inputs::<T>(n, 1.5, 40 + n as u64);
            let rs: Vec<Matrix3<T>> = angles.iter().map(|a| Body321.base_to_body(a)).collect();
            let qs: Vec<UnitQuaternion<T>> = angles.iter().map(|a| Body321.quaternion(a)).collect();
            let mut from_r = vec![Vector3::zeros(); n];
            let mut from_q = vec![Vector3::zeros(); n];
            Body321.angles_from_base_to_body_batch(&rs, &mut from_r);
            Body321.angles_from_quaternion_batch(&qs, &mut from_q);
            for i in 0..n {
                let r = Body321.angles_from_base_to_body(&rs[i]);
                let q = Body321.angles_from_quaternion(&qs[i]);
                assert!((from_r[i] - r).amax() <= tolerance, "{n} elements, {i}");
                assert!((from_q[i] - q).amax() <= tolerance, "{n} elements, {i}");
            }
        }
    }
    lengths(f64::EPSILON);
    lengths(f32::EPSILON);
}

/// Three columns as slices.
fn refs<T>(c: &[Vec<T>; 3]) -> [&[T]; 3] {
    [c[0].as_slice(), c[1].as_slice(), c[2].as_slice()]
}

/// The `*_columns` forms compute exactly what the `*_batch` forms compute
/// (the same kernels on the same lanes, and the scalar kernel for the
/// remainder), laid out as documented: one column per component in, one per
/// entry out, matrices row-major, the Euler parameters scalar first, the
/// Jacobians one matrix after another. For all 24 sequences, f32 and f64.
fn columns_equal_batches<T: Lanes>(n: usize) {
    let (a, d, dd) = (
        inputs::<T>(n, 3.1, 4),
        inputs::<T>(n, 2.0, 5),
        inputs::<T>(n, 2.0, 6),
    );
    let cols =
        |v: &[Vector3<T>]| -> [Vec<T>; 3] { [0, 1, 2].map(|c| v.iter().map(|x| x[c]).collect()) };
    let (ca, cd, cdd) = (cols(&a), cols(&d), cols(&dd));
    let row_major = |m: &Matrix3<T>| -> Vec<T> { (0..9).map(|k| m[(k / 3, k % 3)]).collect() };
    for s in kinematics::Sequence::ALL {
        macro_rules! same {
            ($columns:ident, $batch:ident, $zero:expr, $entries:expr, $width:literal, $($arg:ident / $col:ident),+) => {{
                let mut batch = vec![$zero; n];
                s.$batch($(&$arg),+, &mut batch);
                let mut out: Vec<Vec<T>> = vec![vec![T::zero(); n]; $width];
                let mut slots: Vec<&mut [T]> = out.iter_mut().map(|c| c.as_mut_slice()).collect();
                let slots: [&mut [T]; $width] = core::array::from_fn(|_| slots.remove(0));
                s.$columns($(refs(&$col)),+, slots);
                for i in 0..n {
                    let expected: Vec<T> = $entries(&batch[i]);
                    let got: Vec<T> = (0..$width).map(|k| out[k][i]).collect();
                    assert_eq!(got, expected, "{s} {} element {i}", stringify!($columns));
                }
            }};
        }
        let v = |x: &Vector3<T>| x.as_slice().to_vec();
        same!(
            base_to_body_columns,
            base_to_body_batch,
            Matrix3::zeros(),
            row_major,
            9,
            a / ca
        );
        same!(
            body_to_base_columns,
            body_to_base_batch,
            Rotation3::identity(),
            |r: &Rotation3<T>| row_major(r.matrix()),
            9,
            a / ca
        );
        same!(
            omega_map_body_columns,
            omega_map_body_batch,
            Matrix3::zeros(),
            row_major,
            9,
            a / ca
        );
        same!(
            omega_map_base_columns,
            omega_map_base_batch,
            Matrix3::zeros(),
            row_major,
            9,
            a / ca
        );
        same!(
            omega_body_columns,
            omega_body_batch,
            Vector3::zeros(),
            v,
            3,
            a / ca,
            d / cd
        );
        same!(
            omega_base_columns,
            omega_base_batch,
            Vector3::zeros(),
            v,
            3,
            a / ca,
            d / cd
        );
        same!(
            omega_dot_body_columns,
            omega_dot_body_batch,
            Vector3::zeros(),
            v,
            3,
            a / ca,
            d / cd,
            dd / cdd
        );
        same!(
            omega_dot_base_columns,
            omega_dot_base_batch,
            Vector3::zeros(),
            v,
            3,
            a / ca,
            d / cd,
            dd / cdd
        );
        same!(
            quaternion_columns,
            quaternion_batch,
            UnitQuaternion::identity(),
            |q: &UnitQuaternion<T>| vec![q.w, q.i, q.j, q.k],
            4,
            a / ca
        );
        same!(
            body_to_base_dot_columns,
            body_to_base_dot_batch,
            Matrix3::zeros(),
            row_major,
            9,
            a / ca,
            d / cd
        );
        same!(
            body_to_base_partials_columns,
            body_to_base_partials_batch,
            [Matrix3::zeros(); 3],
            |m: &[Matrix3<T>; 3]| m.iter().flat_map(row_major).collect(),
            27,
            a / ca
        );
        // The rate maps away from lock (|F| ≥ 0.1, as above), and at lock.
        let regular: Vec<usize> = (0..n)
            .filter(|&i| {
                let f = if s.singular_factor().is_sine() {
                    a[i][1].sin()
                } else {
                    a[i][1].cos()
                };
                f.abs() >= nalgebra_convert(0.1)
            })
            .collect();
        let pick = |v: &[Vector3<T>]| regular.iter().map(|&i| v[i]).collect::<Vec<_>>();
        let (ra, rd, rdd) = (pick(&a), pick(&d), pick(&dd));
        let (cra, crd, crdd) = (cols(&ra), cols(&rd), cols(&rdd));
        let m = ra.len();
        macro_rules! same_checked {
            ($columns:ident, $batch:ident, $($arg:ident / $col:ident),+) => {{
                let mut batch = vec![Vector3::zeros(); m];
                s.$batch($(&$arg),+, &mut batch).unwrap();
                let mut out = [vec![T::zero(); m], vec![T::zero(); m], vec![T::zero(); m]];
                let [o1, o2, o3] = &mut out;
                s.$columns($(refs(&$col)),+, [o1.as_mut_slice(), o2.as_mut_slice(), o3.as_mut_slice()]).unwrap();
                for i in 0..m {
                    assert_eq!([out[0][i], out[1][i], out[2][i]], [batch[i][0], batch[i][1], batch[i][2]], "{s} {}", stringify!($columns));
                }
            }};
        }
        same_checked!(
            rates_from_omega_body_columns,
            rates_from_omega_body_batch,
            ra / cra,
            rd / crd
        );
        same_checked!(
            rates_from_omega_base_columns,
            rates_from_omega_base_batch,
            ra / cra,
            rd / crd
        );
        same_checked!(
            accels_from_omega_dot_body_columns,
            accels_from_omega_dot_body_batch,
            ra / cra,
            rd / crd,
            rdd / crdd
        );
        same_checked!(
            accels_from_omega_dot_base_columns,
            accels_from_omega_dot_base_batch,
            ra / cra,
            rd / crd,
            rdd / crdd
        );
        // An element at lock, in the lanes and in the remainder: the error
        // of the batch form, and the chunks before it written.
        for at in [9, n - 2].into_iter().filter(|&at| at < n) {
            let mut locked = a.clone();
            locked[at][1] = if s.singular_factor().is_sine() {
                T::zero()
            } else {
                T::frac_pi_2()
            };
            let mut cl = cols(&locked);
            cl[1][at] = locked[at][1];
            let mut batch = vec![Vector3::zeros(); n];
            let batch_error = s
                .rates_from_omega_body_batch(&locked, &d, &mut batch)
                .unwrap_err();
            let mut out = [vec![T::zero(); n], vec![T::zero(); n], vec![T::zero(); n]];
            let [o1, o2, o3] = &mut out;
            let error = s
                .rates_from_omega_body_columns(
                    refs(&cl),
                    refs(&cd),
                    [o1.as_mut_slice(), o2.as_mut_slice(), o3.as_mut_slice()],
                )
                .unwrap_err();
            assert_eq!(error, batch_error, "{s}");
            assert_eq!(error.condition(), s.singularity());
            assert_eq!(out[0][0], batch[0][0], "{s}");
        }
    }
}

#[test]
fn columns_equal_the_batches_exactly() {
    // Lanes and a remainder, and fewer elements than one lane.
    for n in [8 * 13 + 5, 3] {
        columns_equal_batches::<f32>(n);
        columns_equal_batches::<f64>(n);
    }
}

#[test]
#[should_panic(expected = "every column, in and out, must have the same length")]
fn columns_of_different_lengths_panic() {
    // An input column longer than the outputs, which indexing alone would
    // not notice.
    let (a, b, c) = (vec![0.1f64; 10], vec![0.2; 9], vec![0.3; 9]);
    let mut r = vec![vec![0.0; 9]; 9];
    let [r11, r12, r13, r21, r22, r23, r31, r32, r33] = &mut r[..] else {
        unreachable!()
    };
    Body321.base_to_body_columns([&a, &b, &c], [r11, r12, r13, r21, r22, r23, r31, r32, r33]);
}

/// A singular factor exactly at the threshold is not singular, in the
/// scalar method, the batch and the columns alike: sin θ2 of θ2 = √ε is √ε
/// itself in `f64` (θ2³/6 is below half an ULP of it).
#[test]
fn a_factor_at_the_threshold_is_not_singular() {
    let t = kinematics::singularity_threshold::<f64>();
    let angles = vec![Vector3::new(0.3, t, -0.2); 9];
    let omega = vec![Vector3::new(0.1, 0.2, 0.3); 9];
    assert_eq!(
        kinematics::sin_cos::packed([t])[0].0,
        t,
        "sin θ2 is the threshold"
    );
    let scalar = Body313
        .rates_from_omega_body(&angles[0], &omega[0])
        .expect("at the threshold");
    let mut out = vec![Vector3::zeros(); 9];
    Body313
        .rates_from_omega_body_batch(&angles, &omega, &mut out)
        .expect("batch at the threshold");
    assert!(out.iter().all(|o| *o == scalar));
    let col = |k: usize, v: &[Vector3<f64>]| -> Vec<f64> { v.iter().map(|x| x[k]).collect() };
    let (a, w) = (
        [0, 1, 2].map(|k| col(k, &angles)),
        [0, 1, 2].map(|k| col(k, &omega)),
    );
    let mut r = vec![vec![0.0; 9]; 3];
    let [r1, r2, r3] = &mut r[..] else {
        unreachable!()
    };
    Body313
        .rates_from_omega_body_columns(refs(&a), refs(&w), [r1, r2, r3])
        .expect("columns at the threshold");
    assert_eq!(
        [r[0][8], r[1][8], r[2][8]],
        [scalar[0], scalar[1], scalar[2]]
    );
    // Just below it, all three refuse.
    let below = vec![Vector3::new(0.3, t.next_down(), -0.2); 9];
    assert!(Body313.rates_from_omega_body(&below[0], &omega[0]).is_err());
    assert!(
        Body313
            .rates_from_omega_body_batch(&below, &omega, &mut out)
            .is_err()
    );
    let b = [0, 1, 2].map(|k| col(k, &below));
    let [r1, r2, r3] = &mut r[..] else {
        unreachable!()
    };
    assert!(
        Body313
            .rates_from_omega_body_columns(refs(&b), refs(&w), [r1, r2, r3])
            .is_err()
    );
    // Element 0 at the threshold and element 1 below it, in one chunk of
    // lanes: the batch reports element 1's factor, as its single call does.
    let mut mixed = angles.clone();
    mixed[1] = below[1];
    let single = Body313
        .rates_from_omega_body(&mixed[1], &omega[1])
        .unwrap_err();
    let batch = Body313
        .rates_from_omega_body_batch(&mixed, &omega, &mut out)
        .unwrap_err();
    assert_eq!(batch, single);
}

/// Found by the Python suite's property tests: a batched extraction gave
/// finite angles for a matrix or quaternion with a NaN entry where the single
/// call gives NaN. Rows with a NaN or infinite entry, in the lanes and in the
/// remainder, give the single call's bits (the others are within ULPs of it,
/// `batched_extraction_matches_the_scalar_one`).
#[test]
fn batched_extraction_of_non_finite_rows_is_the_single_calls() {
    // Two rows in the first lanes, one in the second, one in the remainder.
    const BAD: [usize; 4] = [0, 3, 9, 20];
    fn same<S: RotationSequence>(s: S) {
        let angles = inputs::<f64>(21, 3.0, 7);
        let mut matrices: Vec<Matrix3<f64>> = angles.iter().map(|a| s.base_to_body(a)).collect();
        let mut quaternions: Vec<UnitQuaternion<f64>> =
            angles.iter().map(|a| s.quaternion(a)).collect();
        for (i, bad) in BAD
            .into_iter()
            .zip([f64::NAN, f64::INFINITY, f64::NEG_INFINITY, f64::NAN])
        {
            matrices[i][(i % 3, (i / 3) % 3)] = bad;
            let mut q = quaternions[i].into_inner();
            q.coords[i % 4] = bad;
            quaternions[i] = UnitQuaternion::new_unchecked(q);
        }
        let rotations: Vec<Rotation3<f64>> = matrices
            .iter()
            .map(|m| Rotation3::from_matrix_unchecked(m.transpose()))
            .collect();
        let bits = |v: &Vector3<f64>| v.map(f64::to_bits);
        let mut out = vec![Vector3::zeros(); angles.len()];
        s.angles_from_base_to_body_batch(&matrices, &mut out);
        for &i in &BAD {
            assert_eq!(
                bits(&out[i]),
                bits(&s.angles_from_base_to_body(&matrices[i])),
                "{i}"
            );
        }
        s.angles_from_body_to_base_batch(&rotations, &mut out);
        for &i in &BAD {
            assert_eq!(
                bits(&out[i]),
                bits(&s.angles_from_body_to_base(&rotations[i])),
                "{i}"
            );
        }
        s.angles_from_quaternion_batch(&quaternions, &mut out);
        for &i in &BAD {
            assert_eq!(
                bits(&out[i]),
                bits(&s.angles_from_quaternion(&quaternions[i])),
                "{i}"
            );
        }
    }
    same(Body123);
    same(Body313);
    same(Space321);
    same(Space212);
}
