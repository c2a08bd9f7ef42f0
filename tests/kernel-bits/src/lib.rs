//! Every kernel's results, as bits, over a fixed set of inputs.
//!
//! Builds with debug assertions evaluate sines and cosines one value at a
//! time (`kinematics/src/sin_cos/scalar.rs`), release builds in SIMD
//! registers; the two must agree to the bit, and so must everything computed
//! from them. [`table`] evaluates every scalar kernel of the 24 sequences
//! (of six in `f32`), the batches of three and a `chain!` arm, and prints one line per
//! kernel with a hash of all its result bits; this crate's test compares the
//! table of the build it runs in (unoptimised under `cargo test`) with the
//! one its binary prints from a release build.

use core::fmt::Write;
use kinematics::nalgebra::{Matrix3, RealField, SVector, UnitQuaternion, Vector3};
use kinematics::prelude::*;
use kinematics::sequences::*;

// A gimbal stack carrying a two-link arm with a prismatic last joint:
// rotations about all three axes, named lengths, a translation joint.
kinematics::chain!(pub GimbalArm =
    Rz(q1) Ry(q2) Rx(q3) Tx(l1) Rz(q4) Tx(l2) Rx(90 deg) Tz(q5)
);

/// How many input points the test and the binary use by default.
pub const POINTS: usize = 2000;

/// A float's bits, widened to 64.
pub trait Bits: kinematics::batch::Lanes + RealField + Copy {
    /// The IEEE representation.
    fn bits(self) -> u64;
    /// `x`, rounded to this type.
    fn of(x: f64) -> Self;
}

impl Bits for f64 {
    fn bits(self) -> u64 {
        self.to_bits()
    }
    fn of(x: f64) -> Self {
        x
    }
}

impl Bits for f32 {
    fn bits(self) -> u64 {
        u64::from(self.to_bits())
    }
    fn of(x: f64) -> Self {
        x as f32
    }
}

/// FNV-1a over the bits of the values seen.
struct Hash(u64, usize);

impl Hash {
    fn new() -> Self {
        Hash(0xcbf2_9ce4_8422_2325, 0)
    }
    fn all<T: Bits>(&mut self, values: &[T]) {
        for v in values {
            for byte in v.bits().to_le_bytes() {
                self.0 = (self.0 ^ u64::from(byte)).wrapping_mul(0x0100_0000_01b3);
            }
            self.1 += 1;
        }
    }
    /// A `Result`: its values, or a marker and the error's text.
    fn result<T: Bits, E: core::fmt::Display>(&mut self, r: Result<&[T], E>) {
        match r {
            Ok(values) => self.all(values),
            Err(e) => {
                for byte in e.to_string().bytes() {
                    self.0 = (self.0 ^ u64::from(byte)).wrapping_mul(0x0100_0000_01b3);
                }
                self.1 += 1;
            }
        }
    }
}

/// The inputs: angles over several turns, at and beside the multiples of
/// π/2 (where the reduction is hardest and the rate maps are singular),
/// large angles beyond both precisions' fast paths, and rates and
/// accelerations of a few rad/s.
pub fn inputs(n: usize) -> Vec<[f64; 9]> {
    let mut state = 0x2545_f491_4f6c_dd1d_u64;
    let mut next = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    let half_pi = core::f64::consts::FRAC_PI_2;
    (0..n)
        .map(|i| {
            let mut v: [f64; 9] = core::array::from_fn(|_| next());
            match i % 8 {
                0 => v[1] = half_pi * f64::from((i % 5) as u32),
                1 => v[1] = (half_pi * 3.0).next_up(),
                2 => v[0] *= 3.0e6,
                3 => v[2] += 300.0,
                _ => v[..3].iter_mut().for_each(|a| *a *= 20.0),
            }
            v[3..].iter_mut().for_each(|r| *r *= 6.0);
            v
        })
        .collect()
}

/// The scalar kernels' lines of one sequence at one precision. Not inlined:
/// each is called once, and the 48 inlined into [`table`] made one function
/// that took the optimiser minutes.
#[inline(never)]
fn scalar_kernels<S: RotationSequence, T: Bits>(s: S, points: &[[f64; 9]], out: &mut String) {
    let name = Into::<kinematics::Sequence>::into(s).spec().to_string();
    let precision = core::any::type_name::<T>();
    let v =
        |p: &[f64; 9], at: usize| Vector3::new(T::of(p[at]), T::of(p[at + 1]), T::of(p[at + 2]));
    let mut line = |kernel: &str, f: &dyn Fn(&mut Hash, &[f64; 9])| {
        let mut h = Hash::new();
        for p in points {
            f(&mut h, p);
        }
        writeln!(out, "{name} {precision} {kernel} {} {:016x}", h.1, h.0).unwrap();
    };
    line("base_to_body", &|h, p| {
        h.all(s.base_to_body(&v(p, 0)).as_slice())
    });
    line("body_to_base", &|h, p| {
        h.all(s.body_to_base(&v(p, 0)).matrix().as_slice())
    });
    line("omega_map_body", &|h, p| {
        h.all(s.omega_map_body(&v(p, 0)).as_slice())
    });
    line("omega_map_base", &|h, p| {
        h.all(s.omega_map_base(&v(p, 0)).as_slice())
    });
    line("omega_body", &|h, p| {
        h.all(s.omega_body(&v(p, 0), &v(p, 3)).as_slice())
    });
    line("omega_base", &|h, p| {
        h.all(s.omega_base(&v(p, 0), &v(p, 3)).as_slice())
    });
    line("rates_from_omega_body", &|h, p| {
        h.result(
            s.rates_from_omega_body(&v(p, 0), &v(p, 3))
                .as_ref()
                .map(|x| x.as_slice()),
        )
    });
    line("rates_from_omega_base", &|h, p| {
        h.result(
            s.rates_from_omega_base(&v(p, 0), &v(p, 3))
                .as_ref()
                .map(|x| x.as_slice()),
        )
    });
    line("omega_dot_body", &|h, p| {
        h.all(s.omega_dot_body(&v(p, 0), &v(p, 3), &v(p, 6)).as_slice())
    });
    line("omega_dot_base", &|h, p| {
        h.all(s.omega_dot_base(&v(p, 0), &v(p, 3), &v(p, 6)).as_slice())
    });
    line("accels_from_omega_dot_body", &|h, p| {
        let r = s.accels_from_omega_dot_body(&v(p, 0), &v(p, 3), &v(p, 6));
        h.result(r.as_ref().map(|x| x.as_slice()))
    });
    line("accels_from_omega_dot_base", &|h, p| {
        let r = s.accels_from_omega_dot_base(&v(p, 0), &v(p, 3), &v(p, 6));
        h.result(r.as_ref().map(|x| x.as_slice()))
    });
    line("quaternion", &|h, p| {
        h.all(s.quaternion(&v(p, 0)).coords.as_slice())
    });
    line("body_to_base_dot", &|h, p| {
        h.all(s.body_to_base_dot(&v(p, 0), &v(p, 3)).as_slice())
    });
    line("body_to_base_partials", &|h, p| {
        for m in s.body_to_base_partials(&v(p, 0)) {
            h.all(m.as_slice());
        }
    });
    line("angles_from_base_to_body", &|h, p| {
        h.all(
            s.angles_from_base_to_body(&s.base_to_body(&v(p, 0)))
                .as_slice(),
        )
    });
    line("angles_from_body_to_base", &|h, p| {
        h.all(
            s.angles_from_body_to_base(&s.body_to_base(&v(p, 0)))
                .as_slice(),
        )
    });
    line("angles_from_quaternion", &|h, p| {
        h.all(s.angles_from_quaternion(&s.quaternion(&v(p, 0))).as_slice())
    });
    line("angles_from_quaternion_near", &|h, p| {
        h.all(
            s.angles_from_quaternion_near(&s.quaternion(&v(p, 0)), &v(p, 3))
                .as_slice(),
        )
    });
    line("angles_from_base_to_body_near", &|h, p| {
        h.all(
            s.angles_from_base_to_body_near(&s.base_to_body(&v(p, 0)), &v(p, 3))
                .as_slice(),
        )
    });
    line("transform", &|h, p| {
        h.all(s.transform(&v(p, 0), &v(p, 3)).to_homogeneous().as_slice())
    });
}

/// The batches' lines of one sequence at one precision.
#[inline(never)]
fn batches<S: RotationSequence, T: Bits>(s: S, points: &[[f64; 9]], out: &mut String) {
    let name = Into::<kinematics::Sequence>::into(s).spec().to_string();
    let precision = core::any::type_name::<T>();
    let v =
        |p: &[f64; 9], at: usize| Vector3::new(T::of(p[at]), T::of(p[at + 1]), T::of(p[at + 2]));
    let angles: Vec<Vector3<T>> = points.iter().map(|p| v(p, 0)).collect();
    let rates: Vec<Vector3<T>> = points.iter().map(|p| v(p, 3)).collect();
    let accels: Vec<Vector3<T>> = points.iter().map(|p| v(p, 6)).collect();
    let mut batch = |kernel: &str, values: &mut dyn FnMut(&mut Hash)| {
        let mut h = Hash::new();
        values(&mut h);
        writeln!(out, "{name} {precision} {kernel} {} {:016x}", h.1, h.0).unwrap();
    };
    let mut matrices = vec![Matrix3::zeros(); points.len()];
    let mut vectors = vec![Vector3::zeros(); points.len()];
    batch("base_to_body_batch", &mut |h| {
        s.base_to_body_batch(&angles, &mut matrices);
        matrices.iter().for_each(|m| h.all(m.as_slice()));
    });
    batch("omega_dot_body_batch", &mut |h| {
        s.omega_dot_body_batch(&angles, &rates, &accels, &mut vectors);
        vectors.iter().for_each(|x| h.all(x.as_slice()));
    });
    batch("rates_from_omega_base_batch", &mut |h| {
        // Singular points stop a checked batch; the regular ones run.
        let regular: Vec<usize> = (0..angles.len())
            .filter(|&i| !s.is_singular(&angles[i]))
            .collect();
        let a: Vec<_> = regular.iter().map(|&i| angles[i]).collect();
        let w: Vec<_> = regular.iter().map(|&i| rates[i]).collect();
        let mut out = vec![Vector3::zeros(); a.len()];
        h.result::<T, _>(
            s.rates_from_omega_base_batch(&a, &w, &mut out)
                .map(|()| &[][..]),
        );
        out.iter().for_each(|x| h.all(x.as_slice()));
    });
    batch("angles_from_base_to_body_batch", &mut |h| {
        s.base_to_body_batch(&angles, &mut matrices);
        s.angles_from_base_to_body_batch(&matrices, &mut vectors);
        vectors.iter().for_each(|x| h.all(x.as_slice()));
    });
    batch("angles_from_quaternion_batch", &mut |h| {
        let qs: Vec<UnitQuaternion<T>> = angles.iter().map(|a| s.quaternion(a)).collect();
        s.angles_from_quaternion_batch(&qs, &mut vectors);
        vectors.iter().for_each(|x| h.all(x.as_slice()));
    });
}

/// The lines of the gimbal arm at one precision.
#[inline(never)]
fn arm<T: Bits>(points: &[[f64; 9]], out: &mut String) {
    let arm = GimbalArm { l1: 0.4, l2: 0.3 };
    let precision = core::any::type_name::<T>();
    let q = |p: &[f64; 9], at: usize| SVector::<T, 5>::from_fn(|i, _| T::of(p[(at + i) % 9]));
    let mut line = |kernel: &str, f: &dyn Fn(&mut Hash, &[f64; 9])| {
        let mut h = Hash::new();
        for p in points {
            f(&mut h, p);
        }
        writeln!(out, "gimbal-arm {precision} {kernel} {} {:016x}", h.1, h.0).unwrap();
    };
    line("tool_to_base_matrix", &|h, p| {
        h.all(arm.tool_to_base_matrix(&q(p, 0)).as_slice())
    });
    line("jacobian_base", &|h, p| {
        h.all(arm.jacobian_base(&q(p, 0)).as_slice())
    });
    line("tool_velocity", &|h, p| {
        h.all(arm.tool_velocity(&q(p, 0), &q(p, 3)).to_vector().as_slice())
    });
    line("tool_acceleration", &|h, p| {
        h.all(
            arm.tool_acceleration(&q(p, 0), &q(p, 3), &q(p, 6))
                .to_vector()
                .as_slice(),
        )
    });
}

/// The whole table: one line per sequence, precision and kernel (the
/// sequence, the type, the kernel, how many values, their hash), then the
/// arm's.
pub fn table(n: usize) -> String {
    let points = inputs(n);
    let mut out = String::new();
    macro_rules! each {
        ($kernels:ident, $t:ty: $($s:ident),*) => {$(
            $kernels::<_, $t>($s, &points, &mut out);
        )*};
    }
    each!(
        scalar_kernels, f64: Body123, Body132, Body213, Body231, Body312, Body321, Body121,
        Body131, Body212, Body232, Body313, Body323, Space123, Space132, Space213, Space231,
        Space312, Space321, Space121, Space131, Space212, Space232, Space313, Space323
    );
    // `f32` for six sequences and the batches for three, both frames and
    // both kinds: the code between the two builds differs only in the sines
    // and cosines, which these reach in every form, and each further set
    // adds a sixth to the release build that CI waits on.
    each!(scalar_kernels, f32: Body123, Body321, Body313, Space132, Space231, Space212);
    each!(batches, f64: Body321, Body313, Space212);
    each!(batches, f32: Body321, Body313, Space212);
    arm::<f64>(&points, &mut out);
    arm::<f32>(&points, &mut out);
    out
}
