//! The `seq!` grammar on tokens:
//!
//! ```text
//! seq!( [#[attr]* VIS NAME =] SPEC )
//! ```
//!
//! The item head is Rust syntax, read with syn. `SPEC` is the language of
//! `kinematics-spec`, the one the CLI and `kinematics::Sequence::from_str`
//! read from strings: the tokens become the same lexemes a string gives
//! (`3-2-1` arrives as literal, `-`, literal, `-`, literal, exactly as the
//! string `"3-2-1"` lexes), and that crate's parser gives the verdict, spanned
//! here on the offending token.

use kinematics_spec::Spec;
use kinematics_spec::{At, Lexeme};
use proc_macro2::{Delimiter, Span, TokenStream, TokenTree};
use syn::parse::{Parse, ParseStream, Parser};
use syn::{Attribute, Ident, Token, Visibility};

/// The optional `#[attrs] VIS NAME =` head of the item form.
#[derive(Clone)]
pub struct ItemHead {
    /// Outer attributes (e.g. docs) for the generated struct.
    pub attrs: Vec<Attribute>,
    /// Visibility of the generated struct.
    pub vis: Visibility,
    /// Name of the generated struct.
    pub name: Ident,
}

/// A parsed `seq!` invocation.
#[derive(Clone)]
pub struct SeqInput {
    /// `Some` for the item form `seq!(pub Aircraft = 3-2-1, body)`.
    pub item: Option<ItemHead>,
    /// The sequence.
    pub spec: Spec,
}

impl Parse for SeqInput {
    fn parse(input: ParseStream) -> syn::Result<SeqInput> {
        let item = parse_head(input)?;
        let spec = spec(input.parse::<TokenStream>()?)?;
        Ok(SeqInput { item, spec })
    }
}

/// Reads a spec from tokens with the shared grammar; the error is spanned on
/// the token it concerns (the last token when something is missing at the
/// end).
pub fn spec(tokens: TokenStream) -> syn::Result<Spec> {
    let mut lexed = Vec::new();
    lex(tokens, &mut lexed);
    let (lexemes, spans): (Vec<Lexeme>, Vec<Span>) = lexed.into_iter().unzip();
    kinematics_spec::parse(&lexemes).map_err(|e| {
        // Something missing at the end is reported on the last token written
        // (after the axes, where a frame belongs), or on the whole call when
        // nothing was.
        let span = match e.at {
            At::Lexeme(i) => spans[i],
            At::End => spans.last().copied().unwrap_or_else(Span::call_site),
        };
        syn::Error::new(span, e.problem)
    })
}

/// Tokens as lexemes: each token's text through the string lexer
/// `kinematics_spec::lex`, every lexeme spanned on its token, so that tokens
/// give exactly the lexemes their text gives (`3.2` is `3`, `.`, `2` either
/// way, and `"body"` is a quote, a word and a quote). Invisible groups (a
/// `$spec` passed through `macro_rules!`) are opened.
fn lex(tokens: TokenStream, out: &mut Vec<(Lexeme, Span)>) {
    for tree in tokens {
        match tree {
            TokenTree::Group(g) if g.delimiter() == Delimiter::None => lex(g.stream(), out),
            tree => {
                let span = tree.span();
                let text = tree.to_string();
                out.extend(
                    kinematics_spec::lex(&text)
                        .into_iter()
                        .map(|(l, _)| (l, span)),
                );
            }
        }
    }
}

/// What the start of an invocation says about its form, read even when the
/// rest is malformed, so the fallback can emit a stand-in of the right shape.
pub enum Form {
    /// The item form with its head.
    Item(ItemHead),
    /// Attributes or a visibility without a usable name: an item, unnamed.
    UnnamedItem,
    /// The expression form.
    Expression,
}

/// Reads only the head of an invocation; see [`Form`].
pub fn form(tokens: TokenStream) -> Form {
    let parser = |input: ParseStream| {
        let attrs = input.call(Attribute::parse_outer)?;
        let vis: Visibility = input.parse()?;
        let item = !attrs.is_empty() || !matches!(vis, Visibility::Inherited);
        let named = input.peek(Ident) && input.peek2(Token![=]);
        let form = match (named, item) {
            (true, _) => Form::Item(ItemHead {
                attrs,
                vis,
                name: input.parse()?,
            }),
            (false, true) => Form::UnnamedItem,
            (false, false) => Form::Expression,
        };
        input.parse::<TokenStream>()?;
        Ok(form)
    };
    parser.parse2(tokens).unwrap_or(Form::UnnamedItem)
}

fn parse_head(input: ParseStream) -> syn::Result<Option<ItemHead>> {
    let attrs = input.call(Attribute::parse_outer)?;
    let vis: Visibility = input.parse()?;
    let named = input.peek(Ident) && input.peek2(Token![=]);
    if !named {
        if !attrs.is_empty() || !matches!(vis, Visibility::Inherited) {
            return Err(
                input.error("expected a type name and `=`, as in `pub Aircraft = 3-2-1, body`")
            );
        }
        return Ok(None);
    }
    let name: Ident = input.parse()?;
    input.parse::<Token![=]>()?;
    Ok(Some(ItemHead { attrs, vis, name }))
}

#[cfg(test)]
mod tests {
    use super::*;
    use kinematics_spec::Frame;
    use quote::quote;

    fn parse(tokens: TokenStream) -> syn::Result<SeqInput> {
        syn::parse2(tokens)
    }

    fn axes(tokens: TokenStream) -> [u8; 3] {
        parse(tokens).unwrap().spec.axes()
    }

    fn error(tokens: TokenStream) -> String {
        parse(tokens).err().expect("should not parse").to_string()
    }

    #[test]
    fn every_spelling_of_axes() {
        assert_eq!(axes(quote!(3 - 2 - 1, body)), [3, 2, 1]);
        assert_eq!(axes(quote!(x - y - z, body)), [1, 2, 3]);
        assert_eq!(axes(quote!(X - Y - Z, body)), [1, 2, 3]);
        assert_eq!(axes(quote!(xyz, space)), [1, 2, 3]);
        assert_eq!(axes(quote!(ZYX, space)), [3, 2, 1]);
        assert_eq!(axes(quote!(313, space)), [3, 1, 3]);
        assert_eq!(axes(quote!(3 - 1 - 3, space,)), [3, 1, 3]);
        assert_eq!(axes(quote!(body, 3 - 1 - 3)), [3, 1, 3]);
        let spec = proc_macro2::Group::new(Delimiter::None, quote!(3 - 1 - 2, body));
        assert_eq!(axes(quote!(#spec)), [3, 1, 2]);
    }

    #[test]
    fn frames_and_aliases() {
        let frame = |t| parse(t).unwrap().spec.frame();
        assert_eq!(frame(quote!(3 - 2 - 1, intrinsic)), Frame::Body);
        assert_eq!(frame(quote!(3 - 2 - 1, extrinsic)), Frame::Space);
        assert_eq!(frame(quote!(3 - 2 - 1, Space)), Frame::Space);
    }

    #[test]
    fn item_form() {
        let input = parse(quote!(#[doc = "x"] pub(crate) Aircraft = 3-2-1, body)).unwrap();
        let head = input.item.unwrap();
        assert_eq!(head.name, "Aircraft");
        assert_eq!(head.attrs.len(), 1);
        assert!(parse(quote!(3 - 2 - 1, body)).unwrap().item.is_none());
        assert!(
            matches!(form(quote!(pub Aircraft = 3-3-1, bdy)), Form::Item(h) if h.name == "Aircraft")
        );
        assert!(matches!(
            form(quote!(pub fn = 3-2-1, body)),
            Form::UnnamedItem
        ));
        assert!(matches!(form(quote!(3 - 2 - 1, body)), Form::Expression));
        assert!(matches!(form(quote!(zyx, body)), Form::Expression));
        assert!(matches!(
            form(quote!(Plane = 3 - 2 - 1, body)),
            Form::Item(_)
        ));
    }

    #[test]
    fn token_errors_are_the_shared_messages() {
        assert_eq!(
            error(quote!(3u8 - 2 - 1, body)),
            "an axis is a plain digit 1, 2 or 3, without a suffix: not `3u8`"
        );
        assert_eq!(
            error(quote!("321", body)),
            "expected three axes, such as `3-2-1` or `zyx`, found a quote: write the spec without quotes"
        );
        assert_eq!(
            error(quote!(3 - 2 - 1, "body")),
            "expected `body` (or `intrinsic`) or `space` (or `extrinsic`), found a quote: write the spec without quotes"
        );
        assert_eq!(
            error(quote!(3 - 2 - 1, body, extra)),
            "unexpected `extra`: the axes and the frame are complete; only a `,` may follow them"
        );
        assert_eq!(
            error(quote!(pub 3-2-1, body)),
            "expected a type name and `=`, as in `pub Aircraft = 3-2-1, body`"
        );
    }

    #[test]
    fn invisible_groups_are_opened_and_others_are_not() {
        // `(3-2-1)` is a group the user wrote: not axes.
        assert!(parse(quote!((3 - 2 - 1), body)).is_err());
        assert!(parse(quote!([zyx], body)).is_err());
        // A `$spec` from `macro_rules!` arrives in an invisible group, whose
        // tokens keep their own spans for the error.
        let inner: TokenStream = "3-3-1, body".parse().unwrap();
        let group = proc_macro2::Group::new(Delimiter::None, inner);
        let e = spec(quote!(#group)).unwrap_err();
        assert_eq!(e.span().start().column, 2);
    }

    #[test]
    fn errors_are_spanned_on_the_token() {
        let tokens: TokenStream = "3-2-1, bdy".parse().unwrap();
        let e = spec(tokens).unwrap_err();
        assert_eq!(e.span().start().column, 7);
        let tokens: TokenStream = "3-3-1, body".parse().unwrap();
        assert_eq!(spec(tokens).unwrap_err().span().start().column, 2);
    }
}
