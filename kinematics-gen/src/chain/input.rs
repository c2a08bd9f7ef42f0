//! The `chain!` grammar on tokens:
//!
//! ```text
//! chain!( #[attr]* VIS NAME = CHAIN )      CHAIN as tokens, or as one string literal
//! ```
//!
//! `CHAIN` is the language of `kinematics_spec::chain`. Written as tokens
//! (`Rz(q1) Tz(0.333) Rx(-90 deg)`), each token's text is joined with spaces
//! and read by the string grammar, and an error is spanned on the token that
//! holds its byte range; written as a string (`"Rx(-90°) …"`, where `°` may
//! stand), the error is spanned on the string.

use crate::input::ItemHead;
use kinematics_spec::chain::Chain;
use proc_macro2::{Delimiter, Span, TokenStream, TokenTree};
use syn::parse::{Parse, ParseStream};
use syn::{Attribute, Ident, LitStr, Token, Visibility};

/// A parsed `chain!` invocation.
pub struct ChainInput {
    /// The type to declare.
    pub head: ItemHead,
    /// The chain.
    pub chain: Chain,
    /// For a chain read from a URDF file, its absolute path, which the
    /// expansion includes so that cargo rebuilds when the file changes.
    pub file: Option<String>,
}

/// `urdf("path", base = "link", tip = "link")`, the path relative to the
/// invoking crate's `CARGO_MANIFEST_DIR`.
fn urdf(input: ParseStream) -> syn::Result<(Chain, String)> {
    let word: Ident = input.parse()?;
    let args;
    syn::parenthesized!(args in input);
    let path: LitStr = args.parse()?;
    let mut links: [Option<LitStr>; 2] = [None, None];
    while !args.is_empty() {
        args.parse::<Token![,]>()?;
        if args.is_empty() {
            break;
        }
        let key: Ident = args.parse()?;
        let slot = match key.to_string().as_str() {
            "base" => 0,
            "tip" => 1,
            _ => {
                return Err(syn::Error::new(
                    key.span(),
                    format!("expected `base = \"link\"` or `tip = \"link\"`, found `{key}`"),
                ));
            }
        };
        args.parse::<Token![=]>()?;
        links[slot] = Some(args.parse()?);
    }
    let [Some(base), Some(tip)] = links else {
        return Err(syn::Error::new(
            word.span(),
            "urdf(…) takes the file, then `base = \"link\"` and `tip = \"link\"`",
        ));
    };
    let dir = std::env::var("CARGO_MANIFEST_DIR").unwrap_or_else(|_| ".".into());
    let full = std::path::Path::new(&dir).join(path.value());
    let xml = std::fs::read_to_string(&full).map_err(|e| {
        syn::Error::new(path.span(), format!("cannot read {}: {e}", full.display()))
    })?;
    let text = super::urdf::chain_text(&xml, &base.value(), &tip.value())
        .map_err(|e| syn::Error::new(path.span(), e))?;
    let chain = text.parse::<Chain>().map_err(|e| {
        syn::Error::new(
            path.span(),
            format!("{e}, in the chain the file gives: {text}"),
        )
    })?;
    Ok((chain, full.display().to_string()))
}

impl Parse for ChainInput {
    fn parse(input: ParseStream) -> syn::Result<ChainInput> {
        let attrs = input.call(Attribute::parse_outer)?;
        let vis: Visibility = input.parse()?;
        if !(input.peek(Ident) && input.peek2(Token![=])) {
            return Err(input.error(
                "expected a type name and `=`, as in `pub Arm = Rz(q1) Tz(0.333) Rx(-90 deg) Rz(q2)`",
            ));
        }
        let name: Ident = input.parse()?;
        input.parse::<Token![=]>()?;
        if input.peek(Ident) && input.peek2(syn::token::Paren) && {
            let fork = input.fork();
            fork.parse::<Ident>()? == "urdf"
        } {
            let (chain, file) = urdf(input)?;
            return Ok(ChainInput {
                head: ItemHead { attrs, vis, name },
                chain,
                file: Some(file),
            });
        }
        let chain = if input.peek(LitStr) && {
            let fork = input.fork();
            fork.parse::<LitStr>()?;
            fork.is_empty()
        } {
            let lit: LitStr = input.parse()?;
            let text = lit.value();
            // A string's inside has no spans of its own on stable Rust: the
            // message says where in it.
            text.parse::<Chain>().map_err(|e| {
                let r = e.range();
                let at = if r.is_empty() {
                    "at the end of the string".to_owned()
                } else {
                    format!(
                        "at `{}`, bytes {}..{} of the string",
                        &text[r.clone()],
                        r.start,
                        r.end
                    )
                };
                syn::Error::new(lit.span(), format!("{e} ({at})"))
            })?
        } else {
            chain(input.parse::<TokenStream>()?)?
        };
        Ok(ChainInput {
            head: ItemHead { attrs, vis, name },
            chain,
            file: None,
        })
    }
}

/// Reads a chain from tokens; the error is spanned on the offending token
/// (on the whole invocation when something is missing at the end).
pub fn chain(tokens: TokenStream) -> syn::Result<Chain> {
    let mut pieces = Vec::new();
    flatten(tokens, &mut pieces);
    let mut text = String::new();
    let mut ranges = Vec::new();
    for (piece, span) in &pieces {
        if !text.is_empty() {
            text.push(' ');
        }
        ranges.push((text.len()..text.len() + piece.len(), *span));
        text.push_str(piece);
    }
    text.parse::<Chain>().map_err(|e| {
        let at = e.range().start;
        let span = ranges
            .iter()
            .find(|(r, _)| r.contains(&at))
            .map_or_else(Span::call_site, |(_, s)| *s);
        syn::Error::new(span, e)
    })
}

fn flatten(tokens: TokenStream, out: &mut Vec<(String, Span)>) {
    for tree in tokens {
        match tree {
            TokenTree::Group(g) => {
                let (open, close) = match g.delimiter() {
                    Delimiter::Parenthesis => ("(", ")"),
                    Delimiter::Bracket => ("[", "]"),
                    Delimiter::Brace => ("{", "}"),
                    Delimiter::None => ("", ""),
                };
                if !open.is_empty() {
                    out.push((open.into(), g.span_open()));
                }
                flatten(g.stream(), out);
                if !close.is_empty() {
                    out.push((close.into(), g.span_close()));
                }
            }
            tree => out.push((tree.to_string(), tree.span())),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use quote::quote;

    #[test]
    fn tokens_and_strings_read_alike() {
        let tokens: ChainInput =
            syn::parse2(quote!(pub Arm = Rz(q1) Tz(0.333) Rx(-90 deg) Rz(q2) Tx(a2))).unwrap();
        let string: ChainInput =
            syn::parse2(quote!(pub Arm = "Rz(q1) Tz(0.333) Rx(-90°) Rz(q2) Tx(a2)")).unwrap();
        assert_eq!(tokens.chain, string.chain);
        let suffixed = chain(quote!(Rx(90deg) Rz(q1))).unwrap();
        assert_eq!(suffixed.to_string(), "Rx(90°) Rz(q1)");
        let e = chain(quote!(Rz(q1) Rz(q3))).unwrap_err();
        assert!(e.to_string().contains("expected q2, found q3"), "{e}");
        // Tokens are read apart: `a 2` is not the dimension `a2`.
        let e = chain(quote!(Rz(q1) Tx(a 2))).unwrap_err();
        assert!(e.to_string().contains("expected `)`"), "{e}");
        let e = syn::parse2::<ChainInput>(quote!(Rz(q1))).err().unwrap();
        assert!(e.to_string().contains("expected a type name"), "{e}");
    }

    /// The error is spanned on the token the chain language names (the
    /// spans of tokens read from text carry their columns here, with
    /// `proc-macro2`'s `span-locations`, which the `cli` feature turns on).
    #[cfg(feature = "cli")]
    #[test]
    fn the_error_points_at_its_token() {
        let column = |text: &str| {
            let tokens: TokenStream = text.parse().unwrap();
            chain(tokens).unwrap_err().span().start().column
        };
        assert_eq!(column("Rz(q1) Tx(0.4) Rz(q3)"), 18);
        assert_eq!(column("Rz(q1) Tx(0.4) Qz(q2)"), 15);
        assert_eq!(column("Rz(q1) Tx(0.4 deg)"), 14);
    }
}
