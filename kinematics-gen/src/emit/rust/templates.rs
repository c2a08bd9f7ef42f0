//! The Rust printer's methods that are not straight-line polynomials but
//! fixed templates filled in per sequence: reading the angles back from the
//! matrix (the [`crate::recipe`], with its gimbal-lock branch), and the small
//! methods built on generated ones and on the runtime crate (`try_` forms,
//! angles from a quaternion, the singularity test, the rigid transform).

use crate::derivation::Kinematics;
use crate::emit::text;
use crate::poly::Var;
use crate::recipe::{Entry, Term};
use proc_macro2::TokenStream;
use quote::{format_ident, quote};

fn nalgebra() -> TokenStream {
    quote!(::kinematics::__private::nalgebra)
}

fn bound() -> TokenStream {
    let na = nalgebra();
    quote!(T: #na::RealField + ::core::marker::Copy)
}

/// `±r[(i, j)]`.
fn entry(e: Entry) -> TokenStream {
    let (i, j) = (e.row, e.col);
    if e.sign < 0 {
        quote!(-r[(#i, #j)])
    } else {
        quote!(r[(#i, #j)])
    }
}

/// `Σ ±coefficient · r[(i, j)]` with coefficients 1, S3 or C3.
fn combination(terms: &[Term]) -> TokenStream {
    let mut sum = TokenStream::new();
    for (i, t) in terms.iter().enumerate() {
        let (mono, c) = t
            .coefficient
            .terms()
            .next()
            .expect("a coefficient is a single term");
        let e = entry(Entry { sign: 1, ..t.entry });
        let factor = match mono.factors().next() {
            None => e,
            Some((v, 1)) if v == Var::sin(2) => quote!(s3 * #e),
            Some((v, 1)) if v == Var::cos(2) => quote!(c3 * #e),
            Some(other) => unreachable!("coefficient {other:?} is not 1, S3 or C3"),
        };
        let negative = (c < 0) != (t.entry.sign < 0);
        sum.extend(match (i, negative) {
            (0, true) => quote!(-#factor),
            (0, false) => factor,
            (_, true) => quote!(- #factor),
            (_, false) => quote!(+ #factor),
        });
    }
    sum
}

/// The inherent methods.
pub fn methods(k: &Kinematics) -> TokenStream {
    let na = nalgebra();
    let complex = quote!(<T as #na::ComplexField>);
    let real = quote!(<T as #na::RealField>);
    let bound = bound();
    let recipe = &k.angle_recipe;
    let variant = format_ident!("{}", k.sequence.type_name());
    let symmetric = k.sequence.singular_factor().is_sine();
    let [y3, x3] = recipe.last.map(entry);
    let middle = entry(recipe.middle);
    let theta2 = if symmetric {
        quote!(#real::atan2(f, #middle))
    } else {
        quote!(#real::atan2(#middle, f))
    };
    let theta2_lanes = if symmetric {
        quote!(<T as ::kinematics::batch::Lanes>::lanes_atan2(f, #middle))
    } else {
        quote!(<T as ::kinematics::batch::Lanes>::lanes_atan2(#middle, f))
    };
    let [y1, x1] = [&recipe.first[0], &recipe.first[1]].map(|t| combination(t));
    let singular = if symmetric {
        quote!(#complex::sin(angles[1]))
    } else {
        quote!(#complex::cos(angles[1]))
    };
    let range = if symmetric {
        "θ2 in [0, π]"
    } else {
        "θ2 in [−π/2, π/2]"
    };
    let f_name = k.sequence.singular_factor().name();
    let recipe_text = text::recipe(k);
    let extract_doc = format!(
        "The angles of a base-to-body rotation `[R]` (Kamman's convention, the inverse of \
         `base_to_body`), given as any [`Orientation`](::kinematics::Orientation): a \
         `Matrix3` or `Rotation3`, or a quaternion of the base-to-body rotation (read from \
         its components, as `angles_from_quaternion` reads its conjugate). A matrix is read \
         with `atan2` only (reference 001, 2.66 and 2.74, for every \
         sequence):\n\n```text\n{recipe_text}```\n\n\
         Ranges: {range}; θ1 and θ3 in (−π, π]. θ2 comes from atan2 of an entry against \
         F = {f_name} rebuilt as a hypot, never from asin or acos of an entry, so it stays \
         accurate at the singularity. θ1 is read after the θ3 rotation is undone, so the \
         angles rebuild the matrix to rounding error even next to gimbal lock.\n\n\
         At gimbal lock, when F is at most \
         [`gimbal_lock_threshold`](::kinematics::gimbal_lock_threshold) (4ε: there θ1 and θ3 \
         are no longer separable within rounding), θ3 = 0 and θ1 carries the whole rotation. \
         Any finite matrix gives finite angles (a multiple of a rotation gives its angles); \
         use `try_angles_from_base_to_body` to reject matrices that are not rotations."
    );
    quote! {
        #[doc = #extract_doc]
        #[must_use]
        pub fn angles_from_base_to_body<R>(&self, r: &R) -> #na::Vector3<R::Scalar>
        where
            R: ::kinematics::Orientation + ?::core::marker::Sized,
        {
            ::kinematics::__private::angles_base_to_body(
                ::kinematics::Sequence::#variant.spec(),
                r,
                |m| self.angles_from_matrix(m),
            )
        }

        /// The matrix formulas of `angles_from_base_to_body`.
        #[doc(hidden)]
        #[inline]
        fn angles_from_matrix<T>(&self, r: &#na::Matrix3<T>) -> #na::Vector3<T> where #bound {
            let zero = #na::zero::<T>();
            let y3: T = #y3;
            let x3: T = #x3;
            let f = #complex::hypot(y3, x3);
            let (s3, c3, theta3) = if f <= ::kinematics::gimbal_lock_threshold::<T>() {
                (zero, #na::one::<T>(), zero)
            } else {
                (y3 / f, x3 / f, ::kinematics::__private::atan2_half_open(y3, x3))
            };
            let theta2 = #theta2;
            let y1: T = #y1;
            let x1: T = #x1;
            #na::Vector3::new(::kinematics::__private::atan2_half_open(y1, x1), theta2, theta3)
        }

        /// `angles_from_base_to_body` on SIMD lanes (`T::Simd` is `WideF64x4` for
        /// `f64`, `WideF32x8` for `f32`), for `angles_from_base_to_body_batch`: the same
        /// recipe with `atan2` and the square root on lanes, and the gimbal-lock case
        /// chosen lane by lane instead of by a branch. The same ranges; within a few
        /// ULPs of the scalar method (`wide`'s `atan2` is not libm's).
        // Always inlined, here and in the trait's forwarder: with two or three
        // vector `atan2`s the compiler kept it out of line, so a batch stored each
        // gathered matrix to the stack for the call, and the f32 slices took 1.4×
        // the time of the lanes form (1.15× inlined; the f64 ones 1.29× → 1.05×).
        #[inline(always)]
        #[must_use]
        pub fn angles_from_base_to_body_lanes<T: ::kinematics::batch::Lanes>(
            &self,
            r: &#na::Matrix3<T::Simd>,
        ) -> #na::Vector3<T::Simd> {
            let splat = <T::Simd as #na::SimdValue>::splat;
            let (zero, one) = (splat(#na::zero::<T>()), splat(#na::one::<T>()));
            let y3: T::Simd = #y3;
            let x3: T::Simd = #x3;
            // The entries of a rotation are at most 1: no overflow without hypot.
            let f = <T::Simd as #na::SimdComplexField>::simd_sqrt(y3 * y3 + x3 * x3);
            let locked = <T::Simd as #na::SimdPartialOrd>::simd_le(
                f,
                splat(::kinematics::gimbal_lock_threshold::<T>()),
            );
            let divisor = <T::Simd as #na::SimdValue>::select(one, locked, f);
            let s3 = <T::Simd as #na::SimdValue>::select(zero, locked, y3 / divisor);
            let c3 = <T::Simd as #na::SimdValue>::select(one, locked, x3 / divisor);
            let theta3 = <T::Simd as #na::SimdValue>::select(
                zero,
                locked,
                ::kinematics::__private::lanes_atan2_half_open::<T>(y3, x3),
            );
            let theta2 = #theta2_lanes;
            let y1: T::Simd = #y1;
            let x1: T::Simd = #x1;
            #na::Vector3::new(::kinematics::__private::lanes_atan2_half_open::<T>(y1, x1), theta2, theta3)
        }

        /// The angles of a body-to-base rotation `[R]ᵀ` (the robotics texts' ᴬ_B R),
        /// as any [`Orientation`](::kinematics::Orientation): a matrix or `Rotation3` by
        /// `angles_from_base_to_body` of its transpose, a quaternion from its components
        /// (Bernardes & Viollet 2022, as SciPy does), with the same ranges and
        /// gimbal-lock convention.
        #[must_use]
        pub fn angles_from_body_to_base<R>(&self, rotation: &R) -> #na::Vector3<R::Scalar>
        where
            R: ::kinematics::Orientation + ?::core::marker::Sized,
        {
            ::kinematics::__private::angles_body_to_base(
                ::kinematics::Sequence::#variant.spec(),
                rotation,
                |m| self.angles_from_matrix(m),
            )
        }

        /// `angles_from_base_to_body`, for a rotation that is checked to be one
        /// first.
        ///
        /// # Errors
        ///
        /// [`NotARotation`](::kinematics::NotARotation) when an entry of its matrix is
        /// not finite (a zero quaternion), when `[R][R]ᵀ` differs from the identity by
        /// more than [`rotation_tolerance`](::kinematics::rotation_tolerance) in any
        /// entry (a `UnitQuaternion` that is not of unit norm), or when the determinant
        /// is not positive (a reflection).
        pub fn try_angles_from_base_to_body<R>(
            &self,
            r: &R,
        ) -> ::core::result::Result<#na::Vector3<R::Scalar>, ::kinematics::NotARotation>
        where
            R: ::kinematics::Orientation + ?::core::marker::Sized,
        {
            ::kinematics::NotARotation::check(&::kinematics::Orientation::rotation_matrix(r))?;
            ::core::result::Result::Ok(self.angles_from_base_to_body(r))
        }

        /// `angles_from_body_to_base`, for a rotation that is checked to be one first,
        /// as `try_angles_from_base_to_body` checks.
        ///
        /// # Errors
        ///
        /// [`NotARotation`](::kinematics::NotARotation), as `try_angles_from_base_to_body`.
        pub fn try_angles_from_body_to_base<R>(
            &self,
            rotation: &R,
        ) -> ::core::result::Result<#na::Vector3<R::Scalar>, ::kinematics::NotARotation>
        where
            R: ::kinematics::Orientation + ?::core::marker::Sized,
        {
            ::kinematics::NotARotation::check(&::kinematics::Orientation::rotation_matrix(rotation))?;
            ::core::result::Result::Ok(self.angles_from_body_to_base(rotation))
        }

        /// The angles of a body-to-base rotation given as a quaternion, read
        /// directly from its components (Bernardes & Viollet 2022, as SciPy does),
        /// without forming the matrix; a `Quaternion` of any non-zero norm gives the
        /// angles of its normalisation. The same as `angles_from_body_to_base`, which
        /// takes the same inputs (a quaternion is body-to-base in this crate). Ranges
        /// and the gimbal-lock convention are those of `angles_from_base_to_body`; `q`
        /// and `−q` give the same angles.
        #[must_use]
        pub fn angles_from_quaternion<R>(&self, q: &R) -> #na::Vector3<R::Scalar>
        where
            R: ::kinematics::Orientation + ?::core::marker::Sized,
        {
            self.angles_from_body_to_base(q)
        }

        /// Whether the rate maps are singular at these angles: whether the singular
        /// factor is below [`singularity_threshold`](::kinematics::singularity_threshold),
        /// exactly the test `rates_from_omega_body` and `rates_from_omega_base` apply.
        #[must_use]
        pub fn is_singular<T>(&self, angles: &#na::Vector3<T>) -> bool where #bound {
            #complex::abs(#singular) < ::kinematics::singularity_threshold::<T>()
        }

        /// The rigid transform from body to base coordinates (reference 001, 2.18):
        /// the rotation `body_to_base` (from the closed-form `quaternion`) and the
        /// translation `origin`, the body origin in base components. Apply it to a
        /// `Point3` to map a point, to a `Vector3` to map a free vector (rotation only).
        #[must_use]
        pub fn transform<T>(&self, angles: &#na::Vector3<T>, origin: &#na::Vector3<T>) -> #na::Isometry3<T> where #bound {
            #na::Isometry3::from_parts(<#na::Translation3<T> as ::core::convert::From<#na::Vector3<T>>>::from(*origin), self.quaternion(angles))
        }
    }
}

/// The `RotationSequence` methods forwarding to the inherent ones.
pub fn forwards() -> TokenStream {
    let na = nalgebra();
    let bound = bound();
    quote! {
        #[inline]
        fn angles_from_base_to_body<R>(&self, r: &R) -> #na::Vector3<R::Scalar>
        where
            R: ::kinematics::Orientation + ?::core::marker::Sized,
        {
            Self::angles_from_base_to_body(self, r)
        }
        // Always inlined: see the inherent method.
        #[inline(always)]
        fn angles_from_base_to_body_lanes<T: ::kinematics::batch::Lanes>(
            &self,
            r: &#na::Matrix3<T::Simd>,
        ) -> #na::Vector3<T::Simd> {
            Self::angles_from_base_to_body_lanes::<T>(self, r)
        }
        #[inline]
        fn angles_from_body_to_base<R>(&self, rotation: &R) -> #na::Vector3<R::Scalar>
        where
            R: ::kinematics::Orientation + ?::core::marker::Sized,
        {
            Self::angles_from_body_to_base(self, rotation)
        }
        #[inline]
        fn try_angles_from_base_to_body<R>(
            &self,
            r: &R,
        ) -> ::core::result::Result<#na::Vector3<R::Scalar>, ::kinematics::NotARotation>
        where
            R: ::kinematics::Orientation + ?::core::marker::Sized,
        {
            Self::try_angles_from_base_to_body(self, r)
        }
        #[inline]
        fn try_angles_from_body_to_base<R>(
            &self,
            rotation: &R,
        ) -> ::core::result::Result<#na::Vector3<R::Scalar>, ::kinematics::NotARotation>
        where
            R: ::kinematics::Orientation + ?::core::marker::Sized,
        {
            Self::try_angles_from_body_to_base(self, rotation)
        }
        #[inline]
        fn angles_from_quaternion<R>(&self, q: &R) -> #na::Vector3<R::Scalar>
        where
            R: ::kinematics::Orientation + ?::core::marker::Sized,
        {
            Self::angles_from_quaternion(self, q)
        }
        #[inline]
        fn is_singular<T>(&self, angles: &#na::Vector3<T>) -> bool where #bound {
            Self::is_singular(self, angles)
        }
        #[inline]
        fn transform<T>(&self, angles: &#na::Vector3<T>, origin: &#na::Vector3<T>) -> #na::Isometry3<T> where #bound {
            Self::transform(self, angles, origin)
        }
    }
}
