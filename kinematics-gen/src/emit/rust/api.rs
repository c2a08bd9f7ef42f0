//! The runtime crate's quantity methods, expanded from the descriptor table
//! rather than written out by hand: the declarations of the
//! `RotationSequence` trait (each quantity, the lanes form of each fallible
//! one, and their `_batch` and `_columns` forms) and the run-time
//! `Sequence`'s dispatch of the same methods to the 24 generated types.
//! A quantity added to `kinematics_spec::Quantity` appears in both without
//! an edit here.

use crate::emit::rust::{arguments, bound, nalgebra, signature};
use kinematics_spec::{Quantity, Shape, Spec};
use proc_macro2::TokenStream;
use quote::{format_ident, quote};

/// What `__quantities!` expands: the trait's declarations or the dispatch.
pub(crate) enum Api {
    /// Inside `trait RotationSequence { … }`.
    Declarations,
    /// Inside `impl Sequence { … }`.
    Dispatch,
}

/// Reads the macro's one word: `declarations` or `dispatch`.
pub(crate) fn parse(tokens: TokenStream) -> syn::Result<Api> {
    let word: syn::Ident = syn::parse2(tokens)?;
    match word.to_string().as_str() {
        "declarations" => Ok(Api::Declarations),
        "dispatch" => Ok(Api::Dispatch),
        _ => Err(syn::Error::new(
            word.span(),
            "expected `declarations` or `dispatch`",
        )),
    }
}

/// The items of `api`, for every quantity.
pub(crate) fn expand(api: &Api) -> TokenStream {
    let items = Quantity::ALL.into_iter().map(|q| match api {
        Api::Declarations => declarations(q),
        Api::Dispatch => dispatch(q),
    });
    quote!(#(#items)*)
}

/// The type a batch writes per element, and its number of scalars.
fn element(q: Quantity) -> (TokenStream, usize) {
    let na = nalgebra();
    let value = match q.shape() {
        Shape::Vector(_) => quote!(#na::Vector3<T>),
        Shape::Matrix(kinematics_spec::Matrix::BodyToBase) => quote!(#na::Rotation3<T>),
        Shape::Matrix(_) => quote!(#na::Matrix3<T>),
        Shape::Quaternion => quote!(#na::UnitQuaternion<T>),
        Shape::Partials(_) => quote!([#na::Matrix3<T>; 3]),
    };
    (value, q.shape().size())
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
    let (out, n) = element(q);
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

/// `match self { Sequence::Body123 => Body123.method(args), … }`.
fn on_each(method: &syn::Ident, args: &TokenStream) -> TokenStream {
    let arms = Spec::all().map(|s| {
        let t = format_ident!("{}", s.type_name());
        quote!(Sequence::#t => ::kinematics::RotationSequence::#method(&::kinematics::sequences::#t, #args))
    });
    quote!(match self { #(#arms),* })
}

fn dispatch(q: Quantity) -> TokenStream {
    let na = nalgebra();
    let name = format_ident!("{}", q.name());
    let (params, ret) = signature(q);
    let args = arguments(q);
    let summary = q.describe().summary;
    let scalar = on_each(&name, &args);
    let (out, n) = element(q);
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
