//! The Rust printer of chains: the item `chain!(pub Arm = …)` expands to.
//!
//! Each method is straight-line code over the nodes of the chain's shared
//! graph that its outputs need: the sines and cosines of the revolute joints
//! in `kinematics::sin_cos::packed` calls of up to four angles (one SIMD
//! register for `f64`), the angle sums (`s23 = s2·c3 + c2·s3`), then one
//! temporary `tN` per operation. Generic over `T: SimdRealField + Copy` (so
//! it runs on nalgebra's SIMD lanes) except where nalgebra's pose types need
//! `RealField`; every path is absolute, through `::kinematics::__private`.

use crate::chain::derive::{ChainKinematics, columns};
use crate::chain::expr::{Id, Sym};
use crate::chain::input::ChainInput;
use crate::chain::program::{self, Op, Operand, Program, Target};
use crate::chain::singular::Singular;
use crate::chain::walk::Pose;
use crate::emit::chain_table;
use kinematics_spec::chain::Joint;
use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};

fn nalgebra() -> TokenStream {
    quote!(::kinematics::__private::nalgebra)
}

fn constant(x: f64) -> TokenStream {
    let na = nalgebra();
    if x == 0.0 {
        quote!(#na::zero::<T>())
    } else if x == 1.0 {
        quote!(#na::one::<T>())
    } else {
        let lit = Literal::f64_suffixed(x);
        quote!(#na::convert::<f64, T>(#lit))
    }
}

fn operand(k: &ChainKinematics, o: Operand) -> TokenStream {
    match o {
        Operand::Const(x) => constant(x),
        Operand::Sym(s) => {
            let i = format_ident!("{}", program::identifier(k, s));
            quote!(#i)
        }
        Operand::Temp(n) => {
            let t = format_ident!("t{n}");
            quote!(#t)
        }
    }
}

/// The statements of a program, and its outputs as operands.
fn statements(k: &ChainKinematics, roots: &[Id]) -> (Vec<TokenStream>, Vec<TokenStream>) {
    let na = nalgebra();
    let p = Program::new(k, roots);
    let mut out = Vec::new();
    // Each joint vector read, as a slice: unoptimised, nalgebra's `Index` is a
    // chain of calls per element, a slice's one bounds test.
    for array in ["q", "qd", "qdd"] {
        let read = (array == "q" && !p.trig.is_empty())
            || p.inputs.iter().any(|&s| program::source(k, s).0 == array);
        if read {
            let array = format_ident!("{array}");
            out.push(quote!(let #array: &[T] = #array.as_slice();));
        }
    }
    for chunk in p.trig.chunks(4) {
        let pattern = chunk.iter().map(|&(j, sin, cos)| {
            let bind = |on: bool, s: Sym| {
                if on {
                    let i = format_ident!("{}", program::identifier(k, s));
                    quote!(#i)
                } else {
                    quote!(_)
                }
            };
            let (s, c) = (bind(sin, Sym::Sin(j)), bind(cos, Sym::Cos(j)));
            quote!((#s, #c))
        });
        let args = chunk.iter().map(|&(j, _, _)| {
            let j = Literal::usize_unsuffixed(j.get());
            quote!(q[#j])
        });
        out.push(quote!(let [#(#pattern),*] = ::kinematics::sin_cos::packed([#(#args),*]);));
    }
    for &s in &p.inputs {
        let name = format_ident!("{}", program::identifier(k, s));
        let (array, at) = program::source(k, s);
        out.push(if array.is_empty() {
            let field = format_ident!("{at}");
            quote!(let #name: T = #na::convert::<f64, T>(self.#field);)
        } else {
            let array = format_ident!("{array}");
            let at = Literal::usize_unsuffixed(at.parse().expect("an index"));
            quote!(let #name: T = #array[#at];)
        });
    }
    for &(target, op) in &p.statements {
        let o = |x| operand(k, x);
        let value = match op {
            Op::Add(a, b) => {
                let (a, b) = (o(a), o(b));
                quote!(#a + #b)
            }
            Op::Sub(a, b) => {
                let (a, b) = (o(a), o(b));
                quote!(#a - #b)
            }
            Op::Mul(a, b) => {
                let (a, b) = (o(a), o(b));
                quote!(#a * #b)
            }
            Op::Neg(a) => {
                let a = o(a);
                quote!(-#a)
            }
            Op::Copy(a) => o(a),
        };
        let name = match target {
            Target::Temp(n) => format_ident!("t{n}"),
            Target::Sym(s) => format_ident!("{}", program::identifier(k, s)),
        };
        out.push(quote!(let #name: T = #value;));
    }
    let outputs = p.outputs.iter().map(|&x| operand(k, x)).collect();
    (out, outputs)
}

/// A `Pose`'s twelve operands as an `Isometry3<T>`.
fn isometry(outs: &[TokenStream]) -> TokenStream {
    let na = nalgebra();
    let (r, p) = (&outs[..9], &outs[9..]);
    quote! {
        #na::Isometry3::from_parts(
            #na::Translation3::new(#(#p),*),
            #na::UnitQuaternion::from_rotation_matrix(
                &#na::Rotation3::from_matrix_unchecked(#na::Matrix3::new(#(#r),*)),
            ),
        )
    }
}

/// A 6×n matrix from its operands, column by column.
fn six_by_n(outs: &[TokenStream], n: usize) -> TokenStream {
    let na = nalgebra();
    let cols = outs.chunks(6).map(|c| quote!([#(#c),*]));
    let n = Literal::usize_unsuffixed(n);
    quote!(#na::SMatrix::<T, 6, #n>::from_data(#na::ArrayStorage([#(#cols),*])))
}

/// One method: name, doc, inputs (`q`, `qd`, `qdd`), whether it needs
/// `RealField`, its outputs and how they become the return value.
struct Method {
    name: &'static str,
    doc: String,
    inputs: usize,
    real: bool,
    ret: TokenStream,
    roots: Vec<Id>,
    build: fn(&[TokenStream], usize) -> TokenStream,
}

fn methods(k: &ChainKinematics) -> Vec<Method> {
    let na = nalgebra();
    let n = k.chain.dof();
    let nl = Literal::usize_unsuffixed(n);
    let matrix = quote!(#na::SMatrix<T, 6, #nl>);
    let twist = quote!(::kinematics::Twist<T>);
    let build_twist = |o: &[TokenStream], _: usize| {
        let na = nalgebra();
        let (v, w) = (&o[..3], &o[3..]);
        quote!(::kinematics::Twist {
            linear: #na::Vector3::new(#(#v),*),
            angular: #na::Vector3::new(#(#w),*),
        })
    };
    vec![
        Method {
            name: "tool_to_base",
            doc: "The tool's pose: tool components to base components (the active pose, \
                  rtb's `fkine`, Pinocchio's `oMf`); the rotation is the product of the \
                  factors' rotations, the translation the tool origin in base components."
                .into(),
            inputs: 1,
            real: true,
            ret: quote!(#na::Isometry3<T>),
            roots: k.tool.roots(),
            build: |o, _| isometry(o),
        },
        Method {
            name: "tool_to_base_matrix",
            doc: "[`tool_to_base`](Self::tool_to_base) as a 4×4 homogeneous transform \
                  `[R p; 0 1]`, straight-line (no quaternion), for SIMD lanes and batches."
                .into(),
            inputs: 1,
            real: false,
            ret: quote!(#na::Matrix4<T>),
            roots: k.tool.roots(),
            build: |o, _| {
                let na = nalgebra();
                let (r, p) = (&o[..9], &o[9..]);
                let (r0, r1, r2) = (&r[..3], &r[3..6], &r[6..]);
                let (p0, p1, p2) = (&p[0], &p[1], &p[2]);
                quote!(#na::Matrix4::new(
                    #(#r0,)* #p0, #(#r1,)* #p1, #(#r2,)* #p2,
                    #na::zero::<T>(), #na::zero::<T>(), #na::zero::<T>(), #na::one::<T>()
                ))
            },
        },
        Method {
            name: "jacobian_base",
            doc: "The geometric Jacobian in base components, 6×n with rows (v, ω): \
                  column j maps q̇j to the velocity of the tool origin and the angular \
                  velocity of the tool (rtb's `jacob0`, Pinocchio's `LOCAL_WORLD_ALIGNED`). \
                  A revolute column is `(z × (p − o), z)`, a prismatic one `(z, 0)`."
                .into(),
            inputs: 1,
            real: false,
            ret: matrix.clone(),
            roots: columns(&k.jacobian_base),
            build: six_by_n,
        },
        Method {
            name: "jacobian_tool",
            doc: "The geometric Jacobian in tool components, 6×n with rows (v, ω) \
                  (rtb's `jacobe`, Pinocchio's `LOCAL`): `jacobian_base` with both \
                  blocks multiplied by Rᵀ."
                .into(),
            inputs: 1,
            real: false,
            ret: matrix.clone(),
            roots: columns(&k.jacobian_tool),
            build: six_by_n,
        },
        Method {
            name: "jacobian_base_dot",
            doc: "J̇, the time derivative of [`jacobian_base`](Self::jacobian_base) \
                  (base components, rows (v, ω)) at joint rates `qd`: \
                  `tool acceleration = J q̈ + J̇ q̇`."
                .into(),
            inputs: 2,
            real: false,
            ret: matrix,
            roots: columns(&k.jacobian_base_dot),
            build: six_by_n,
        },
        Method {
            name: "tool_velocity",
            doc: "The tool's velocity `J q̇` in base components: `linear` the velocity of \
                  the tool origin, `angular` the angular velocity of the tool."
                .into(),
            inputs: 2,
            real: false,
            ret: twist.clone(),
            roots: k.velocity.to_vec(),
            build: build_twist,
        },
        Method {
            name: "tool_acceleration",
            doc: "The tool's acceleration `J q̈ + J̇ q̇` in base components: `linear` the \
                  acceleration of the tool origin, `angular` the angular acceleration."
                .into(),
            inputs: 3,
            real: false,
            ret: twist,
            roots: k.acceleration.to_vec(),
            build: build_twist,
        },
    ]
}

fn method(k: &ChainKinematics, m: &Method) -> TokenStream {
    let na = nalgebra();
    let n = Literal::usize_unsuffixed(k.chain.dof());
    let name = format_ident!("{}", m.name);
    let names = ["q", "qd", "qdd"].map(|s| format_ident!("{s}"));
    let names = &names[..m.inputs];
    let (stmts, outs) = statements(k, &m.roots);
    let stmts = &stmts;
    let value = (m.build)(&outs, k.chain.dof());
    let bound = if m.real {
        quote!(T: #na::RealField + ::core::marker::Copy)
    } else {
        quote!(T: #na::SimdRealField + ::core::marker::Copy)
    };
    let ret = &m.ret;
    let doc = format!(
        "{}\n\nJoint variables `q` (radians for revolute joints, the chain's length unit \
         for prismatic ones), `q1` first; `qd` their rates, `qdd` their accelerations.",
        m.doc
    );
    quote! {
        #[doc = #doc]
        #[inline]
        #[must_use]
        #[allow(clippy::too_many_lines, clippy::unreadable_literal, clippy::approx_constant)]
        pub fn #name<T>(&self, #(#names: &#na::SVector<T, #n>),*) -> #ret where #bound {
            #(#stmts)*
            #value
        }
    }
}

/// The batch form of a matrix-valued method: slices of configurations in,
/// a slice of results out, each chunk of `T::LANES` run on SIMD lanes.
fn batch(k: &ChainKinematics, m: &Method) -> TokenStream {
    let na = nalgebra();
    let n = Literal::usize_unsuffixed(k.chain.dof());
    let name = format_ident!("{}", m.name);
    let batch = format_ident!("{}_batch", m.name);
    let names: Vec<_> = ["q", "qd", "qdd"][..m.inputs]
        .iter()
        .map(|s| format_ident!("{s}"))
        .collect();
    let ret = &m.ret;
    let doc = format!(
        "[`{0}`](Self::{0}) of each element of the input slices into `out`, chunks of \
         `T::LANES` (4 for `f64`, 8 for `f32`) at a time on SIMD lanes, the rest one by one: \
         the same results as the scalar method, bit for bit.\n\n# Panics\n\nIf an input \
         slice and `out` differ in length.",
        m.name
    );
    quote! {
        #[doc = #doc]
        #[inline]
        pub fn #batch<T: ::kinematics::batch::Lanes>(
            &self,
            #(#names: &[#na::SVector<T, #n>],)*
            out: &mut [#ret],
        ) {
            ::kinematics::__private::chain_batch(
                [#(#names),*],
                out,
                |[#(#names),*]| self.#name(#(#names),*),
                |[#(#names),*]| self.#name(#(#names),*),
            );
        }
    }
}

/// The columns form of a matrix-valued method: each joint's values as one
/// slice, each output entry (row-major) as one slice.
fn columns_form(k: &ChainKinematics, m: &Method) -> TokenStream {
    let n = k.chain.dof();
    let nl = Literal::usize_unsuffixed(n);
    let name = format_ident!("{}", m.name);
    let columns = format_ident!("{}_columns", m.name);
    let (rows, cols) = if m.name == "tool_to_base_matrix" {
        (4, 4)
    } else {
        (6, n)
    };
    let entries = Literal::usize_unsuffixed(rows * cols);
    let names: Vec<_> = ["q", "qd", "qdd"][..m.inputs]
        .iter()
        .map(|s| format_ident!("{s}"))
        .collect();
    let doc = format!(
        "[`{0}`](Self::{0}) over columns: each input as {n} slices (one per joint, `q1` \
         first), each of the {1} output entries as its own slice, row-major (slice `i * {2} + j` \
         holds entry (i, j)); chunks of `T::LANES` run on SIMD lanes with one load or store per \
         slice, the rest one by one, with the scalar method's results bit for bit.\n\n\
         # Panics\n\nIf the slices differ in length.",
        m.name,
        rows * cols,
        cols
    );
    quote! {
        #[doc = #doc]
        #[inline]
        pub fn #columns<T: ::kinematics::batch::Lanes>(
            &self,
            #(#names: [&[T]; #nl],)*
            out: [&mut [T]; #entries],
        ) {
            ::kinematics::__private::chain_columns(
                [#(#names),*],
                out,
                |[#(#names),*]| self.#name(#(#names),*),
                |[#(#names),*]| self.#name(#(#names),*),
            );
        }
    }
}

/// The item form: the struct (its fields the named dimensions), its consts
/// and its methods.
pub fn item(input: &ChainInput, k: &ChainKinematics) -> TokenStream {
    let na = nalgebra();
    let crate::input::ItemHead { attrs, vis, name } = &input.head;
    let n = k.chain.dof();
    let nl = Literal::usize_unsuffixed(n);
    let spec = k.chain.to_string();
    let table = chain_table::table(k);
    let joints = k.chain.joints().iter().map(|j| match j {
        Joint::Revolute => quote!(::kinematics::Joint::Revolute),
        Joint::Prismatic => quote!(::kinematics::Joint::Prismatic),
    });
    let dims: Vec<proc_macro2::Ident> = k
        .chain
        .dimensions()
        .iter()
        .map(|d| format_ident!("{d}"))
        .collect();
    let struct_doc = format!(
        "A serial chain of {n} joints, generated by `kinematics::chain!`: poses are active \
         (link or tool components to base components), Jacobians have rows (v, ω), and the \
         formulas are [`FORMULAS`](Self::FORMULAS). From the base to the tool:\n\n\
         ```text\n{spec}\n```"
    );
    let declaration = if dims.is_empty() {
        quote! {
            #[derive(
                ::core::clone::Clone, ::core::marker::Copy, ::core::fmt::Debug,
                ::core::default::Default, ::core::cmp::PartialEq, ::core::cmp::Eq,
                ::core::hash::Hash
            )]
            #vis struct #name;
        }
    } else {
        let field_docs = dims
            .iter()
            .map(|d| format!("The named dimension `{d}` of the chain, a length."));
        quote! {
            #[derive(
                ::core::clone::Clone, ::core::marker::Copy, ::core::fmt::Debug,
                ::core::default::Default, ::core::cmp::PartialEq
            )]
            #vis struct #name {
                #(#[doc = #field_docs] pub #dims: f64,)*
            }
        }
    };
    let links_at = k
        .chain
        .links()
        .iter()
        .map(|&l| Literal::usize_unsuffixed(l));
    let methods = methods(k);
    let bodies = methods.iter().map(|m| method(k, m));
    let batches = methods
        .iter()
        .filter(|m| !m.real && m.name != "tool_velocity" && m.name != "tool_acceleration")
        .map(|m| {
            let (slices, columns) = (batch(k, m), columns_form(k, m));
            quote!(#slices #columns)
        });
    let links = link_method(k);
    let singular = singular_methods(k);
    let terms = point_method(k);
    // A URDF file is read by the macro; including its bytes makes cargo
    // rebuild when it changes.
    let tracked = input.file.as_ref().map(|f| {
        quote!(
            const _: &[u8] = ::core::include_bytes!(#f);
        )
    });
    quote! {
        #tracked
        #(#attrs)*
        #[doc = ""]
        #[doc = #struct_doc]
        #declaration

        impl #name {
            /// The number of joints.
            pub const DOF: usize = #nl;
            /// Each joint's kind, `q1` first.
            pub const JOINTS: [::kinematics::Joint; #nl] = [#(#joints),*];
            /// For each link, the number of factors of [`CHAIN`](Self::CHAIN) before
            /// its frame (see [`link_to_base`](Self::link_to_base)).
            pub const LINKS: [usize; #nl] = [#(#links_at),*];
            /// The chain in elementary transforms, base to tool (DH rows written out).
            pub const CHAIN: &'static str = {
                // Behind a const item: rustdoc shows a macro-generated literal
                // with every non-ASCII character escaped (`\u{b0}`).
                const CHAIN: &str = #spec;
                CHAIN
            };
            /// Every formula, as a table in plain text: what `kinematics-gen --chain`
            /// prints for this chain.
            pub const FORMULAS: &'static str = {
                const TABLE: &str = #table;
                TABLE
            };
            #(#bodies)*
            #(#batches)*
            #links
            #singular
            #terms

            /// The tool's orientation as the angles of rotation sequence `seq`
            /// ([`SerialChain::tool_angles`](::kinematics::SerialChain::tool_angles)).
            #[inline]
            pub fn tool_angles<S: ::kinematics::RotationSequence, T>(
                &self,
                seq: &S,
                q: &#na::SVector<T, #nl>,
            ) -> #na::Vector3<T>
            where T: #na::RealField + ::core::marker::Copy {
                <Self as ::kinematics::SerialChain<#nl>>::tool_angles(self, seq, q)
            }

            /// The analytic Jacobian for rotation sequence `seq`, rows (v, θ̇)
            /// ([`SerialChain::analytic_jacobian`](::kinematics::SerialChain::analytic_jacobian)).
            ///
            /// # Errors
            /// The sequence's [`Singularity`](::kinematics::Singularity) at the tool's orientation.
            #[inline]
            pub fn analytic_jacobian<S: ::kinematics::RotationSequence, T>(
                &self,
                seq: &S,
                q: &#na::SVector<T, #nl>,
            ) -> ::core::result::Result<#na::SMatrix<T, 6, #nl>, ::kinematics::Singularity>
            where T: #na::RealField + ::core::marker::Copy {
                <Self as ::kinematics::SerialChain<#nl>>::analytic_jacobian(self, seq, q)
            }

            /// The rates of the tool's angles in `seq`
            /// ([`SerialChain::tool_angle_rates`](::kinematics::SerialChain::tool_angle_rates)).
            ///
            /// # Errors
            /// The sequence's [`Singularity`](::kinematics::Singularity) at the tool's orientation.
            #[inline]
            pub fn tool_angle_rates<S: ::kinematics::RotationSequence, T>(
                &self,
                seq: &S,
                q: &#na::SVector<T, #nl>,
                qd: &#na::SVector<T, #nl>,
            ) -> ::core::result::Result<#na::Vector3<T>, ::kinematics::Singularity>
            where T: #na::RealField + ::core::marker::Copy {
                <Self as ::kinematics::SerialChain<#nl>>::tool_angle_rates(self, seq, q, qd)
            }

            /// The accelerations of the tool's angles in `seq`
            /// ([`SerialChain::tool_angle_accels`](::kinematics::SerialChain::tool_angle_accels)).
            ///
            /// # Errors
            /// The sequence's [`Singularity`](::kinematics::Singularity) at the tool's orientation.
            #[inline]
            pub fn tool_angle_accels<S: ::kinematics::RotationSequence, T>(
                &self,
                seq: &S,
                q: &#na::SVector<T, #nl>,
                qd: &#na::SVector<T, #nl>,
                qdd: &#na::SVector<T, #nl>,
            ) -> ::core::result::Result<#na::Vector3<T>, ::kinematics::Singularity>
            where T: #na::RealField + ::core::marker::Copy {
                <Self as ::kinematics::SerialChain<#nl>>::tool_angle_accels(self, seq, q, qd, qdd)
            }

            /// The inverse of [`tool_to_base`](Self::tool_to_base): base components to
            /// tool components.
            #[inline]
            #[must_use]
            pub fn base_to_tool<T>(&self, q: &#na::SVector<T, #nl>) -> #na::Isometry3<T>
            where T: #na::RealField + ::core::marker::Copy {
                self.tool_to_base(q).inverse()
            }
        }

        impl ::kinematics::SerialChain<#nl> for #name {
            #[inline]
            fn tool_to_base_matrix<T>(&self, q: &#na::SVector<T, #nl>) -> #na::Matrix4<T>
            where T: #na::SimdRealField + ::core::marker::Copy {
                #name::tool_to_base_matrix(self, q)
            }
            #[inline]
            fn jacobian_base<T>(&self, q: &#na::SVector<T, #nl>) -> #na::SMatrix<T, 6, #nl>
            where T: #na::SimdRealField + ::core::marker::Copy {
                #name::jacobian_base(self, q)
            }
            #[inline]
            fn tool_velocity<T>(
                &self,
                q: &#na::SVector<T, #nl>,
                qd: &#na::SVector<T, #nl>,
            ) -> ::kinematics::Twist<T>
            where T: #na::SimdRealField + ::core::marker::Copy {
                #name::tool_velocity(self, q, qd)
            }
            #[inline]
            fn tool_acceleration<T>(
                &self,
                q: &#na::SVector<T, #nl>,
                qd: &#na::SVector<T, #nl>,
                qdd: &#na::SVector<T, #nl>,
            ) -> ::kinematics::Twist<T>
            where T: #na::SimdRealField + ::core::marker::Copy {
                #name::tool_acceleration(self, q, qd, qdd)
            }
        }
    }
}

/// The item `chain!(pub Chain = …)` expands to, formatted by prettyplease.
#[cfg(feature = "cli")]
pub fn pretty(k: &ChainKinematics) -> String {
    let input = ChainInput {
        head: crate::input::ItemHead {
            attrs: Vec::new(),
            vis: syn::parse_quote!(pub),
            name: format_ident!("Chain"),
        },
        chain: k.chain.clone(),
        file: None,
    };
    let file: syn::File = syn::parse2(item(&input, k)).expect("the expansion is valid Rust");
    prettyplease::unparse(&file)
}

/// `tool_point_acceleration`: (7.64) term by term.
fn point_method(k: &ChainKinematics) -> TokenStream {
    let na = nalgebra();
    let n = Literal::usize_unsuffixed(k.chain.dof());
    let roots: Vec<Id> = k.point_acceleration.iter().flatten().copied().collect();
    let (stmts, outs) = statements(k, &roots);
    let [o, t, c, co, r] = [0, 1, 2, 3, 4].map(|i| {
        let v = &outs[3 * i..3 * i + 3];
        quote!(#na::Vector3::new(#(#v),*))
    });
    quote! {
        /// The tool origin's acceleration term by term, as reference 002's (7.64)
        /// names them, with frame 1 the link before the last joint and the point
        /// the tool origin, all in base components: `origin` the acceleration of
        /// that link's point on the last joint's axis, `transverse` α × r,
        /// `centripetal` ω × (ω × r), `coriolis` 2 ω × v (v the velocity the last
        /// joint gives the tool), `relative` the last joint's own contribution
        /// (r from that point to the tool origin; ω, α of the link). Their
        /// [`total`](::kinematics::motion::PointAcceleration::total) is
        /// `tool_acceleration(q, qd, qdd).linear`.
        #[inline]
        #[must_use]
        #[allow(clippy::too_many_lines, clippy::unreadable_literal, clippy::approx_constant)]
        pub fn tool_point_acceleration<T>(
            &self,
            q: &#na::SVector<T, #n>,
            qd: &#na::SVector<T, #n>,
            qdd: &#na::SVector<T, #n>,
        ) -> ::kinematics::motion::PointAcceleration<T>
        where T: #na::RealField + ::core::marker::Copy {
            #(#stmts)*
            ::kinematics::motion::PointAcceleration {
                origin: #o,
                transverse: #t,
                centripetal: #c,
                coriolis: #co,
                relative: #r,
            }
        }
    }
}

/// `SINGULAR_FACTORS`, `singular_factors` and `is_singular`, for a chain
/// whose det J factors.
fn singular_methods(k: &ChainKinematics) -> TokenStream {
    let Singular::Factors(factors) = &k.singular else {
        return TokenStream::new();
    };
    let na = nalgebra();
    let n = Literal::usize_unsuffixed(k.chain.dof());
    let count = Literal::usize_unsuffixed(factors.len());
    let conditions = k.singular_conditions();
    let roots: Vec<Id> = factors.iter().map(|f| f.value).collect();
    let (stmts, outs) = statements(k, &roots);
    // The chain's size: its constant lengths and its named ones.
    let constant: f64 = k
        .chain
        .factors()
        .iter()
        .filter(|f| f.motion == kinematics_spec::chain::Motion::Translation)
        .map(|f| f.value.constant.plain.abs())
        .sum();
    let constant = Literal::f64_suffixed(constant);
    let dims = k.chain.dimensions().iter().map(|d| {
        let d = format_ident!("{d}");
        quote!(+ <T as #na::ComplexField>::abs(#na::convert::<f64, T>(self.#d)))
    });
    let checks = factors.iter().enumerate().map(|(i, f)| {
        let i = Literal::usize_unsuffixed(i);
        let degree = f.degree;
        quote! {
            if <T as #na::ComplexField>::abs(factors[#i])
                < threshold * <T as #na::ComplexField>::powi(size, #degree)
            {
                return ::core::option::Option::Some(Self::SINGULAR_FACTORS[#i]);
            }
        }
    });
    let list = conditions.join("; ");
    let doc = format!(
        "The factors of det J at `q`, in the order of          [`SINGULAR_FACTORS`](Self::SINGULAR_FACTORS): {list}. det J is their product, up          to sign."
    );
    quote! {
        /// Where det J vanishes, one condition a factor: J is block-triangular at the
        /// wrist centre, so det J is the wrist's factor times the arm's.
        pub const SINGULAR_FACTORS: [&'static str; #count] = {
            const FACTORS: [&str; #count] = [#(#conditions),*];
            FACTORS
        };

        #[doc = #doc]
        #[inline]
        #[must_use]
        #[allow(clippy::too_many_lines, clippy::unreadable_literal, clippy::approx_constant)]
        pub fn singular_factors<T>(&self, q: &#na::SVector<T, #n>) -> [T; #count]
        where T: #na::SimdRealField + ::core::marker::Copy {
            #(#stmts)*
            [#(#outs),*]
        }

        /// The first of [`SINGULAR_FACTORS`](Self::SINGULAR_FACTORS) that holds at `q`:
        /// a factor whose magnitude is below
        /// [`singularity_threshold`](::kinematics::singularity_threshold) (√ε) times the
        /// chain's size (the sum of its constant and named lengths) to the factor's
        /// power of length; `None` where J is invertible.
        #[must_use]
        pub fn is_singular<T>(&self, q: &#na::SVector<T, #n>) -> ::core::option::Option<&'static str>
        where T: #na::RealField + ::core::marker::Copy {
            let factors = self.singular_factors(q);
            let size: T = #na::convert::<f64, T>(#constant) #(#dims)*;
            let threshold = ::kinematics::singularity_threshold::<T>();
            #(#checks)*
            ::core::option::Option::None
        }
    }
}

/// `link_to_base`: the pose of every link's frame.
fn link_method(k: &ChainKinematics) -> TokenStream {
    let na = nalgebra();
    let n = Literal::usize_unsuffixed(k.chain.dof());
    let roots: Vec<Id> = k.links.iter().flat_map(Pose::roots).collect();
    let (stmts, outs) = statements(k, &roots);
    let stmts = &stmts;
    let poses = outs.chunks(12).map(isometry);
    quote! {
        /// The pose of each link's frame, link components to base components: the
        /// frame after each joint's DH row (DH frame i; Craig's frame {i} for
        /// modified DH), or right after the joint's own factor in elementary form.
        #[inline]
        #[must_use]
        #[allow(clippy::too_many_lines, clippy::unreadable_literal, clippy::approx_constant)]
        pub fn link_to_base<T>(&self, q: &#na::SVector<T, #n>) -> [#na::Isometry3<T>; #n]
        where T: #na::RealField + ::core::marker::Copy {
            #(#stmts)*
            [#(#poses),*]
        }
    }
}
