//! Checks that span more than one token: consecutive axes must differ. The
//! parser has already checked each axis on its own (serde's split between
//! local and cross-cutting checks).

use crate::input::SeqInput;
use crate::sequence::{Sequence, SequenceError};

/// Turns a parsed invocation into a [`Sequence`], or an error on the second
/// axis of each repeated pair (all of them, combined).
pub fn check(input: &SeqInput) -> syn::Result<Sequence> {
    let mut errors: Option<syn::Error> = None;
    for pair in input.axes.windows(2) {
        if pair[0].value == pair[1].value {
            let e = syn::Error::new(
                pair[1].span,
                format!(
                    "consecutive rotations must use different axes: this rotates twice about axis {}",
                    pair[1].value
                ),
            );
            match &mut errors {
                Some(all) => all.combine(e),
                None => errors = Some(e),
            }
        }
    }
    if let Some(e) = errors {
        return Err(e);
    }
    Sequence::new(input.axes.map(|a| a.value), input.frame).map_err(|e| {
        let at = match e {
            SequenceError::AxisOutOfRange { position, .. }
            | SequenceError::RepeatedAxis { position, .. } => input.axes[position].span,
        };
        syn::Error::new(at, e)
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use quote::quote;

    fn check_tokens(tokens: proc_macro2::TokenStream) -> syn::Result<Sequence> {
        check(&syn::parse2(tokens).unwrap())
    }

    #[test]
    fn repeated_axes_are_refused_each_time() {
        let e = check_tokens(quote!(3 - 3 - 3, body)).unwrap_err();
        assert_eq!(e.into_iter().count(), 2);
        let e = check_tokens(quote!(x - x - y, body)).unwrap_err();
        assert_eq!(
            e.to_string(),
            "consecutive rotations must use different axes: this rotates twice about axis 1"
        );
    }

    #[test]
    fn valid_sequences_pass() {
        assert_eq!(
            check_tokens(quote!(zyx, body)).unwrap().to_string(),
            "body 3-2-1"
        );
        assert_eq!(
            check_tokens(quote!(1 - 2 - 1, space)).unwrap().to_string(),
            "space 1-2-1"
        );
    }
}
