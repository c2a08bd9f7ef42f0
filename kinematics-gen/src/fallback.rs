//! What `seq!` emits beside an error, after thiserror's `fallback.rs`: a
//! stand-in of the right shape, so that the code using the sequence still type
//! checks and the user sees the one real error instead of a cascade.

use crate::input::{Form, ItemHead};
use proc_macro2::TokenStream;
use quote::quote;

/// The error, plus the item's name bound to a valid sequence (item form), a
/// valid sequence value (expression form), or nothing (an item whose name
/// could not be read).
pub fn expand(form: &Form, error: syn::Error) -> TokenStream {
    let error = error.into_compile_error();
    match form {
        Form::Item(ItemHead { vis, name, .. }) => quote! {
            #error
            #vis use ::kinematics::sequences::Body123 as #name;
        },
        Form::UnnamedItem => error,
        Form::Expression => quote! {{
            #error
            ::kinematics::sequences::Body123
        }},
    }
}
