//! The runtime crate's lists, expanded from the one list of each rather than
//! written out by hand. From the quantity descriptor table: the declarations
//! of the `RotationSequence` trait (each quantity, the lanes form of each
//! fallible one, and their `_batch` and `_columns` forms) and the run-time
//! `Sequence`'s dispatch of the same methods. From `Spec::ALL`: the 24
//! prebuilt types, the variants of `Sequence`, and the `on_each!` macro that
//! dispatches its other methods. A quantity added to
//! `kinematics_spec::Quantity` appears in each without an edit here.

use crate::derivation::derive;
use crate::emit::rust::{arguments, bound, item, nalgebra, signature, value};
use crate::input::ItemHead;
use kinematics_spec::{Quantity, Shape, Spec};
use proc_macro2::TokenStream;
use quote::{format_ident, quote};

/// What `__runtime!` expands.
pub(crate) enum Api {
    /// Inside `trait RotationSequence { … }`: every quantity's declarations.
    Declarations,
    /// Inside `impl Sequence { … }`: every quantity's dispatch.
    Dispatch,
    /// The 24 prebuilt types of `kinematics::sequences`.
    Types,
    /// `pub enum Sequence` with one variant per spec, and `Sequence::ALL`.
    Variants,
    /// `macro_rules! on_each`: `on_each!(self, T => body)` matches on the
    /// variant and evaluates `body` with `T` the variant's generated type.
    OnEach,
}

/// Reads the macro's one word.
pub(crate) fn parse(tokens: TokenStream) -> syn::Result<Api> {
    let word: syn::Ident = syn::parse2(tokens)?;
    match word.to_string().as_str() {
        "declarations" => Ok(Api::Declarations),
        "dispatch" => Ok(Api::Dispatch),
        "types" => Ok(Api::Types),
        "variants" => Ok(Api::Variants),
        "on_each" => Ok(Api::OnEach),
        _ => Err(syn::Error::new(
            word.span(),
            "expected `declarations`, `dispatch`, `types`, `variants` or `on_each`",
        )),
    }
}

/// The items of `api`.
pub(crate) fn expand(api: &Api) -> TokenStream {
    match api {
        Api::Declarations => Quantity::ALL.into_iter().map(declarations).collect(),
        Api::Dispatch => {
            let methods: TokenStream = Quantity::ALL.into_iter().map(dispatch).collect();
            let rows = rows();
            quote!(#methods #rows)
        }
        Api::Types => Spec::all().map(prebuilt).collect(),
        Api::Variants => variants(),
        Api::OnEach => on_each_macro(),
    }
}

/// The prebuilt type of one spec, as `seq!(pub Body321 = 3-2-1, body)`
/// writes it.
fn prebuilt(spec: Spec) -> TokenStream {
    let head = ItemHead {
        attrs: Vec::new(),
        vis: syn::parse_quote!(pub),
        name: format_ident!("{}", spec.type_name()),
    };
    item(&head, &derive(&spec))
}

/// The enum of the 24, in the order of `Spec::ALL`.
fn variants() -> TokenStream {
    let names: Vec<_> = Spec::all()
        .map(|s| format_ident!("{}", s.type_name()))
        .collect();
    let docs =
        Spec::all().map(|s| format!("{s}: [`{0}`](::kinematics::sequences::{0}).", s.type_name()));
    quote! {
        /// One of the 24 rotation sequences, chosen at run time: a view of
        /// its [`Spec`](::kinematics::spec::Spec), with the methods of the
        /// generated type of the same axes and frame.
        ///
        /// ```
        /// use kinematics::{Sequence, nalgebra::Vector3};
        /// let s: Sequence = "zyx intrinsic".parse().unwrap();
        /// assert_eq!(s, Sequence::Body321);
        /// assert_eq!(s.to_string(), "body 3-2-1");
        /// let r = s.base_to_body(&Vector3::new(0.3, -0.2, 0.1));
        /// assert_eq!(r, kinematics::sequences::Body321.base_to_body(&Vector3::new(0.3, -0.2, 0.1)));
        /// ```
        #[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
        pub enum Sequence {
            #(#[doc = #docs] #names,)*
        }

        impl Sequence {
            /// All 24, in the order of [`Spec::ALL`](::kinematics::spec::Spec::ALL):
            /// the 12 body-fixed patterns, then the 12 space-fixed ones.
            pub const ALL: [Sequence; 24] = [#(Sequence::#names),*];
        }
    }
}

/// `macro_rules! on_each`, with one arm per variant.
fn on_each_macro() -> TokenStream {
    let arms = Spec::all().map(|s| {
        let t = format_ident!("{}", s.type_name());
        quote!(Sequence::#t => {
            use ::kinematics::sequences::#t as $ty;
            $body
        })
    });
    quote! {
        /// `on_each!(self, T => body)`: `body` with `T` the generated type
        /// of the variant `self` is.
        macro_rules! on_each {
            ($self:expr, $ty:ident => $body:expr) => {
                match $self { #(#arms),* }
            };
        }
    }
}

/// The trait method's documentation: the descriptor's summary, its example
/// and, where it can fail, the error.
fn doc(q: Quantity) -> String {
    let d = q.describe();
    let mut doc = d.summary.to_owned();
    if let Some(example) = d.example {
        doc.push_str(&format!("\n\n```\n{example}\n```"));
    }
    if q.is_fallible() {
        doc.push_str(
            "\n\n# Errors\n[`Singularity`](::kinematics::Singularity) where the rate maps are \
             singular.",
        );
    }
    doc
}

fn declarations(q: Quantity) -> TokenStream {
    let na = nalgebra();
    let name = format_ident!("{}", q.name());
    let (params, ret) = signature(q);
    let bound = bound(q);
    let args = arguments(q);
    let doc = doc(q);
    let (out, n) = (value(q), q.shape().size());
    let batch = format_ident!("{}_batch", q.name());
    let columns = format_ident!("{}_columns", q.name());
    let batch_doc = format!(
        "[`{0}`](Self::{0}) of every element, in SIMD lanes.",
        q.name()
    );
    let columns_doc = format!(
        "[`{0}`](Self::{0}) of every element, in SIMD lanes, over columns.",
        q.name()
    );
    if q.is_fallible() {
        let lanes = format_ident!("{}_lanes", q.name());
        let lanes_doc = format!(
            "`{}` without the singularity test, for SIMD lanes: the results and each lane's singular factor.",
            q.name()
        );
        quote! {
            #[doc = #doc]
            fn #name<T>(&self, #params) -> #ret where #bound;
            #[doc = #lanes_doc]
            fn #lanes<T>(&self, #params) -> (#na::Vector3<T>, T)
            where T: #na::SimdRealField + ::core::marker::Copy;
            checked_batch! {
                #[doc = #batch_doc]
                #batch => #lanes, #name(#args)
            }
            checked_columns! {
                #[doc = #columns_doc]
                #columns => #lanes, #name(#args)
            }
        }
    } else {
        quote! {
            #[doc = #doc]
            fn #name<T>(&self, #params) -> #ret where #bound;
            batch! {
                #[doc = #batch_doc]
                #batch => #name(#args) -> #out
            }
            columns! {
                #[doc = #columns_doc]
                #columns => #name(#args) -> #out, #n
            }
        }
    }
}

/// The generated type's `method(args)` for the variant `self` is, through
/// `on_each!` (which `__runtime!(on_each)` defines before).
fn on_each(method: &syn::Ident, args: &TokenStream) -> TokenStream {
    quote!(on_each!(self, S => ::kinematics::RotationSequence::#method(&S, #args)))
}

fn dispatch(q: Quantity) -> TokenStream {
    let na = nalgebra();
    let name = format_ident!("{}", q.name());
    let (params, ret) = signature(q);
    let args = arguments(q);
    let summary = q.describe().summary;
    let scalar = on_each(&name, &args);
    let (out, n) = (value(q), q.shape().size());
    let batch = format_ident!("{}_batch", q.name());
    let columns = format_ident!("{}_columns", q.name());
    let names: Vec<_> = q
        .inputs()
        .iter()
        .map(|i| format_ident!("{}", i.name()))
        .collect();
    let slices = quote!(#(#names: &[#na::Vector3<T>],)*);
    let cols = quote!(#(#names: [&[T]; 3],)*);
    let batch_body = on_each(&batch, &quote!(#(#names,)* out));
    let columns_body = on_each(&columns, &quote!(#(#names,)* out));
    let link = |m: &syn::Ident| {
        format!("[`RotationSequence::{m}`](::kinematics::RotationSequence::{m}) for this sequence.")
    };
    let (batch_doc, columns_doc) = (link(&batch), link(&columns));
    let (batch_ret, columns_ret, errors) = if q.is_fallible() {
        (
            quote!(-> ::core::result::Result<(), ::kinematics::Singularity>),
            quote!(-> ::core::result::Result<(), ::kinematics::Singularity>),
            quote!(#[doc = "\n# Errors\n[`Singularity`](::kinematics::Singularity) for the first singular element."]),
        )
    } else {
        (quote!(), quote!(), quote!())
    };
    let columns_out = if q.is_fallible() {
        quote!([&mut [T]; 3])
    } else {
        quote!([&mut [T]; #n])
    };
    quote! {
        #[doc = #summary]
        #errors
        pub fn #name<T: #na::RealField + ::core::marker::Copy>(self, #params) -> #ret {
            #scalar
        }
        #[doc = #batch_doc]
        #errors
        #[doc = "\n# Panics\nIf an input slice and `out` differ in length."]
        pub fn #batch<T: ::kinematics::batch::Lanes>(self, #slices out: &mut [#out]) #batch_ret {
            #batch_body
        }
        #[doc = #columns_doc]
        #errors
        #[doc = "\n# Panics\nIf the columns, in and out, differ in length."]
        pub fn #columns<T: ::kinematics::batch::Lanes>(self, #cols out: #columns_out) #columns_ret {
            #columns_body
        }
    }
}

/// Writes element `v` of quantity `q` into the flat row `o`, in the
/// descriptor's order: matrices row-major, the Euler parameters scalar
/// first, the Jacobians one matrix after the other.
fn write_row(q: Quantity) -> TokenStream {
    let matrix = |m: TokenStream, at: TokenStream| {
        quote! {
            for i in 0..3 {
                for j in 0..3 {
                    o[#at + 3 * i + j] = #m[(i, j)];
                }
            }
        }
    };
    match q.shape() {
        Shape::Vector(_) => quote!(o.copy_from_slice(v.as_slice());),
        Shape::Matrix(kinematics_spec::Matrix::BodyToBase) => matrix(quote!(v.matrix()), quote!(0)),
        Shape::Matrix(_) => matrix(quote!(v), quote!(0)),
        Shape::Quaternion => quote! {
            let c = &v.coords;
            o[0] = c[3];
            o[1] = c[0];
            o[2] = c[1];
            o[3] = c[2];
        },
        Shape::Partials(_) => {
            let each = matrix(quote!(v[k]), quote!(9 * k));
            quote!(for k in 0..3 { #each })
        }
    }
}

/// The value an output buffer starts from.
fn initial(q: Quantity) -> TokenStream {
    let na = nalgebra();
    match q.shape() {
        Shape::Vector(_) => quote!(#na::Vector3::<T>::zeros()),
        Shape::Matrix(kinematics_spec::Matrix::BodyToBase) => {
            quote!(#na::Rotation3::<T>::identity())
        }
        Shape::Matrix(_) => quote!(#na::Matrix3::<T>::zeros()),
        Shape::Quaternion => quote!(#na::UnitQuaternion::<T>::identity()),
        Shape::Partials(_) => quote!([#na::Matrix3::<T>::zeros(); 3]),
    }
}

/// `Sequence::__rows` and `__row`: any quantity, chosen by its descriptor
/// entry, over flat rows in the descriptor's output order. Bindings (the
/// Python package) call these instead of naming each quantity.
fn rows() -> TokenStream {
    let na = nalgebra();
    let arms = Quantity::ALL.into_iter().map(|q| {
        let variant = format_ident!("{}", format!("{q:?}"));
        let batch = format_ident!("{}_batch", q.name());
        let n = q.shape().size();
        let init = initial(q);
        let write = write_row(q);
        let args = (0..q.inputs().len()).map(|k| quote!(&inputs[#k][lo..lo + n]));
        let call = if q.is_fallible() {
            quote!(self.#batch(#(#args,)* &mut buf[..n])?;)
        } else {
            quote!(self.#batch(#(#args,)* &mut buf[..n]);)
        };
        quote! {
            ::kinematics::spec::Quantity::#variant => {
                let mut buf = [#init; BLOCK];
                for (b, rows) in out.chunks_mut(BLOCK * #n).enumerate() {
                    let (n, lo) = (rows.len() / #n, b * BLOCK);
                    #call
                    for (o, v) in rows.chunks_exact_mut(#n).zip(&buf[..n]) {
                        #write
                    }
                }
            }
        }
    });
    let row_arms = Quantity::ALL.into_iter().map(|q| {
        let variant = format_ident!("{}", format!("{q:?}"));
        let name = format_ident!("{}", q.name());
        let write = write_row(q);
        let args = (0..q.inputs().len()).map(|k| quote!(&inputs[#k]));
        let value = if q.is_fallible() {
            quote!(self.#name(#(#args),*)?)
        } else {
            quote!(self.#name(#(#args),*))
        };
        quote! {
            ::kinematics::spec::Quantity::#variant => {
                let v = &#value;
                #write
            }
        }
    });
    quote! {
        /// For bindings: quantity `q` of every row, its inputs as slices of
        /// vectors (in the descriptor's order) and `out` flat, row by row in
        /// the descriptor's output order (matrices row-major, the Euler
        /// parameters scalar first). Stops at the first block holding a
        /// singular row; [`__row`](Self::__row) then tells which.
        ///
        /// # Panics
        /// If an input is shorter than `out` has rows.
        #[doc(hidden)]
        pub fn __rows<T: ::kinematics::batch::Lanes>(
            self,
            q: ::kinematics::spec::Quantity,
            inputs: &[&[#na::Vector3<T>]],
            out: &mut [T],
        ) -> ::core::result::Result<(), ::kinematics::Singularity> {
            const BLOCK: usize = 64;
            match q {
                #(#arms)*
                // The arms above are generated from the same table as the
                // enum, so every quantity has one.
                _ => ::core::unreachable!("a quantity without an arm"),
            }
            ::core::result::Result::Ok(())
        }

        /// For bindings: quantity `q` of one row, into the flat `out` in the
        /// descriptor's output order.
        ///
        /// # Errors
        /// [`Singularity`](::kinematics::Singularity) where the quantity is singular.
        #[doc(hidden)]
        pub fn __row<T: #na::RealField + ::core::marker::Copy>(
            self,
            q: ::kinematics::spec::Quantity,
            inputs: &[#na::Vector3<T>],
            o: &mut [T],
        ) -> ::core::result::Result<(), ::kinematics::Singularity> {
            match q {
                #(#row_arms)*
                _ => ::core::unreachable!("a quantity without an arm"),
            }
            ::core::result::Result::Ok(())
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each trait method's documentation is its descriptor's summary, then
    /// its example as a doctest, then an `# Errors` section exactly where
    /// the quantity can fail.
    #[test]
    fn each_declaration_is_documented_from_its_descriptor() {
        for q in Quantity::ALL {
            let (d, doc) = (q.describe(), doc(q));
            assert!(doc.starts_with(d.summary), "{doc}");
            if let Some(example) = d.example {
                assert!(doc.contains(&format!("\n\n```\n{example}\n```")), "{doc}");
            }
            assert_eq!(doc.contains("\n\n# Errors\n"), q.is_fallible(), "{doc}");
        }
        assert!(Quantity::ALL.iter().any(|q| q.describe().example.is_some()));
        assert!(Quantity::ALL.iter().any(|q| q.is_fallible()));
    }
}
